#include <fourlegs/game_controller/bridge.hpp>

#include <algorithm>

namespace fourlegs::game_controller {

JournalState to_journal_state(const RefereeSnapshot& snapshot) {
  const GameStatus& status = snapshot.status;
  JournalState state;
  state.phase = static_cast<uint32_t>(status.phase);
  state.first_half = status.first_half;
  state.kick_off_team = status.kick_off_team;
  state.secs_remaining = status.secs_remaining;
  state.game_time_ms = status.game_time_ms;
  state.drop_in_team = status.drop_in_team;
  state.drop_in_time = status.drop_in_time;
  state.revision = status.revision;
  state.first_kick_off_team = static_cast<uint32_t>(snapshot.first_kick_off_team);
  for (size_t team = 0; team < 2; ++team) {
    state.score[team] = status.score[team];
    state.formation[team] = status.formation[team];
    for (size_t player = 0; player < static_cast<size_t>(league::kPlayersPerTeam); ++player) {
      const auto& from = status.players[team][player];
      auto& to = state.players[team][player];
      to.penalty = static_cast<uint32_t>(from.penalty);
      to.secs_till_unpenalised = from.secs_till_unpenalised;
      to.penalty_remaining_ms =
          snapshot.penalty_remaining_ms[league::slot_of(static_cast<int>(team), static_cast<int>(player) + 1)];
    }
  }
  return state;
}

RefereeSnapshot to_referee_snapshot(const JournalState& state, const RulesConfig& config) {
  RefereeSnapshot snapshot;
  GameStatus& status = snapshot.status;
  status.phase = static_cast<Phase>(std::min<uint32_t>(state.phase, static_cast<uint32_t>(Phase::Finished)));
  status.first_half = state.first_half;
  status.half = state.first_half ? 0 : std::max(config.halves - 1, 0);
  status.kick_off_team = static_cast<uint8_t>(state.kick_off_team > 1 ? 0 : state.kick_off_team);
  status.secs_remaining = state.secs_remaining;
  status.game_time_ms = state.game_time_ms;
  status.drop_in_team = static_cast<uint8_t>(std::min<uint32_t>(state.drop_in_team, kNoDropInTeam));
  status.drop_in_time = state.drop_in_time;
  status.revision = static_cast<uint32_t>(state.revision);
  const uint64_t half_ms = static_cast<uint64_t>(config.half_duration_s) * 1000;
  const uint64_t earlier_halves_ms = static_cast<uint64_t>(status.half) * half_ms;
  snapshot.half_elapsed_ms = state.game_time_ms > earlier_halves_ms ? state.game_time_ms - earlier_halves_ms : 0;
  snapshot.drop_in_elapsed_ms = static_cast<uint64_t>(state.drop_in_time) * 1000;
  snapshot.first_kick_off_team = state.first_kick_off_team == 1 ? league::Team::Red : league::Team::Blue;
  for (size_t team = 0; team < 2; ++team) {
    status.score[team] = static_cast<uint16_t>(state.score[team]);
    status.formation[team] = static_cast<uint8_t>(state.formation[team]);
    for (size_t player = 0; player < static_cast<size_t>(league::kPlayersPerTeam); ++player) {
      const auto& from = state.players[team][player];
      auto& to = status.players[team][player];
      to.penalty = league::penalty_from_code(static_cast<uint16_t>(from.penalty)).value_or(league::Penalty::None);
      to.secs_till_unpenalised = static_cast<uint16_t>(from.secs_till_unpenalised);
      snapshot.penalty_remaining_ms[league::slot_of(static_cast<int>(team), static_cast<int>(player) + 1)] =
          from.penalty_remaining_ms;
    }
  }
  return snapshot;
}

GameControlData to_gc_packet(const GameStatus& status) {
  GameControlData data;
  data.state = static_cast<uint32_t>(status.phase);
  data.first_half = status.first_half ? 1 : 0;
  data.kick_off_team = status.kick_off_team;
  data.secs_remaining = status.secs_remaining;
  data.drop_in_team = status.drop_in_team;
  data.drop_in_time = status.drop_in_time;
  for (size_t team = 0; team < 2; ++team) {
    auto& out = data.teams[team];
    out.team_number = static_cast<uint32_t>(team + 1);
    out.team_colour = static_cast<uint32_t>(team);
    out.score = status.score[team];
    for (size_t player = 0; player < static_cast<size_t>(league::kPlayersPerTeam); ++player) {
      out.players[player].penalty = static_cast<uint32_t>(status.players[team][player].penalty);
      out.players[player].secs_till_unpenalised = status.players[team][player].secs_till_unpenalised;
    }
  }
  return data;
}

}  // namespace fourlegs::game_controller
