#pragma once
// The timed walk through the game states that the controller shell runs until the 2005
// rules land (issue 4): INITIAL -> READY -> SET -> PLAYING for each half, then FINISHED.
// Time is simulator time, so a lock-step match that runs faster than real time keeps its
// game clock honest.

#include <fourlegs/runtime/config.hpp>

#include <cstdint>

namespace fourlegs::game_controller {

enum class Phase : uint8_t { Initial = 0, Ready = 1, Set = 2, Playing = 3, Finished = 4 };

struct ScheduledState {
  Phase phase = Phase::Initial;
  bool first_half = true;
  uint32_t secs_remaining = 0;  // of the current half
  uint64_t playing_ms = 0;      // playing time elapsed over the whole match
};

ScheduledState scheduled_state(const runtime::MatchConfig& config, uint64_t sim_time_ms);
const char* phase_name(Phase phase);

}  // namespace fourlegs::game_controller
