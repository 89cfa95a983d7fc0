#pragma once

// Inputs the referee's tests share: a short game and a calm field.

#include <fourlegs/game_controller/rules.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/robot_id.hpp>

#include <cstdint>

namespace fourlegs::game_controller::fixtures {

// One simulator frame as the controller is stepped: whole milliseconds.
inline constexpr std::uint64_t kFrameMs = 33;

// Ten-second halves and short initial, ready and set phases; the 2005 penalty times.
inline RulesConfig short_game() {
  RulesConfig config;
  config.half_duration_s = 10;
  config.halves = 2;
  config.initial_s = 1;
  config.ready_limit_s = 3;
  config.set_s = 1;
  return config;
}

// Every robot active and legal: in its own half, away from lines and goal boxes.
inline WorldView calm_world() {
  WorldView view;
  view.ball_cm = league::kFieldCentre;
  for (int team = 0; team < 2; ++team) {
    for (int player = 1; player <= 4; ++player) {
      const league::Pose in_team_frame{60.0 + 60.0 * player, player == 1 ? 30.0 : 150.0, 90.0};
      view.robots[league::slot_of(team, player)] = {
          true, league::team_to_world(in_team_frame, static_cast<league::Team>(team))};
    }
  }
  return view;
}

}  // namespace fourlegs::game_controller::fixtures
