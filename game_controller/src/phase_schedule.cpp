#include <fourlegs/game_controller/phase_schedule.hpp>

#include <algorithm>

namespace fourlegs::game_controller {

ScheduledState scheduled_state(const runtime::MatchConfig& config, uint64_t sim_time_ms) {
  const uint64_t half_ms = static_cast<uint64_t>(config.half_duration_s) * 1000;
  const uint64_t initial_ms = static_cast<uint64_t>(config.initial_s) * 1000;
  const uint64_t ready_ms = static_cast<uint64_t>(config.ready_s) * 1000;
  const uint64_t set_ms = static_cast<uint64_t>(config.set_s) * 1000;

  ScheduledState state;
  state.secs_remaining = static_cast<uint32_t>(config.half_duration_s);
  uint64_t t = sim_time_ms;
  if (t < initial_ms) return state;
  t -= initial_ms;
  for (int half = 0; half < config.halves; ++half) {
    state.first_half = half == 0;
    state.secs_remaining = static_cast<uint32_t>(config.half_duration_s);
    if (t < ready_ms) {
      state.phase = Phase::Ready;
      return state;
    }
    t -= ready_ms;
    if (t < set_ms) {
      state.phase = Phase::Set;
      return state;
    }
    t -= set_ms;
    if (t < half_ms) {
      state.phase = Phase::Playing;
      state.secs_remaining = static_cast<uint32_t>((half_ms - t + 999) / 1000);
      state.playing_ms += t;
      return state;
    }
    t -= half_ms;
    state.playing_ms += half_ms;
  }
  state.phase = Phase::Finished;
  state.first_half = config.halves == 1;
  state.secs_remaining = 0;
  return state;
}

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::Initial: return "INITIAL";
    case Phase::Ready: return "READY";
    case Phase::Set: return "SET";
    case Phase::Playing: return "PLAYING";
    case Phase::Finished: return "FINISHED";
  }
  return "UNKNOWN";
}

}  // namespace fourlegs::game_controller
