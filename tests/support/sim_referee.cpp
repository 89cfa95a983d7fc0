#include "sim_referee.hpp"

#include <fourlegs/world_sim/types.hpp>

#include <stdexcept>

namespace fourlegs::testing {

using game_controller::Phase;
using game_controller::SimRequest;

game_controller::RulesConfig scenario_rules() {
  game_controller::RulesConfig config;
  config.half_duration_s = 3600;
  config.halves = 1;
  config.auto_advance = false;
  return config;
}

localisation::GameInfo game_info_of(const game_controller::GameStatus& status, league::Team team, int player) {
  const auto own = static_cast<std::size_t>(team);
  const auto other = static_cast<std::size_t>(league::opponent(team));
  localisation::GameInfo info;
  info.heard = true;
  info.state = static_cast<int>(status.phase);
  info.first_half = status.first_half;
  info.own_kick_off = status.kick_off_team == static_cast<std::uint8_t>(team);
  info.secs_remaining = static_cast<int>(status.secs_remaining);
  const auto& players = status.players[own];
  info.penalised = players[static_cast<std::size_t>(player - 1)].penalty != league::Penalty::None;
  info.secs_till_unpenalised = players[static_cast<std::size_t>(player - 1)].secs_till_unpenalised;
  for (std::size_t mate = 0; mate < info.player_penalised.size(); ++mate) {
    info.player_penalised[mate] = players[mate].penalty != league::Penalty::None;
  }
  info.formation = status.formation[own];
  if (status.drop_in_team != game_controller::kNoDropInTeam) info.drop_in_by_own_team = status.drop_in_team == own;
  info.drop_in_time_s = static_cast<int>(status.drop_in_time);
  info.own_score = status.score[own];
  info.opponent_score = status.score[other];
  return info;
}

SimReferee::SimReferee(SimTeam& team, const game_controller::RulesConfig& config) : team_(team), referee_(config) {
  referee_.update(world_view());
  if (auto error = referee_.set_phase(Phase::Playing)) throw std::logic_error("referee: " + *error);
  referee_.take_sim_requests();  // the kick-off placement: the scenario has placed everything
  referee_.update(world_view());
  team_.set_game_source(
      [this](league::Team robot_team, int player) { return game_info_of(referee_.status(), robot_team, player); });
}

game_controller::WorldView SimReferee::world_view() const {
  const world_sim::Simulation& sim = team_.sim();
  const world_sim::Physics& physics = sim.physics();
  game_controller::WorldView view;
  view.sim_time_ms = physics.sim_time_ms();
  const Eigen::Vector3d ball = physics.ball_position_cm();
  view.ball_cm = {ball.x(), ball.y()};
  view.ball_z_cm = ball.z();
  for (int slot = 0; slot < world_sim::kRobotSlots; ++slot) {
    const world_sim::RobotState state = sim.robot(slot);
    view.robots[static_cast<std::size_t>(slot)] = {sim.takes_part(slot) && state.on_field, state.pose};
  }
  view.last_touch_slot = physics.last_touch();
  view.holder_slot = physics.ball_holder();
  view.holding_ms = physics.holding_ms();
  return view;
}

void SimReferee::carry_out(const SimRequest& request) {
  world_sim::ControlRequest control;
  control.kind = static_cast<world_sim::ControlRequest::Kind>(request.kind);
  control.place = request.place;
  if (request.player >= 1) control.slot = world_sim::slot_of(std::max(request.team, 0), request.player);
  control.kicking_off = static_cast<league::Team>(std::max(request.team, 0));
  if (team_.sim().control(control)) ++refused_;
}

void SimReferee::judge() {
  for (const auto& decision : referee_.update(world_view())) decisions_.push_back(decision);
  for (const auto& request : referee_.take_sim_requests()) carry_out(request);
}

void SimReferee::ball_out(league::Team kicked_out_by, league::Point exit_world) {
  if (auto error = referee_.ball_out(static_cast<int>(kicked_out_by), exit_world)) {
    throw std::invalid_argument("referee: ball out: " + *error);
  }
  for (const auto& decision : referee_.take_decisions()) decisions_.push_back(decision);
  for (const auto& request : referee_.take_sim_requests()) carry_out(request);
}

int SimReferee::penalties(league::Penalty penalty) const {
  int count = 0;
  for (const auto& decision : decisions_) {
    if (decision.kind == game_controller::Decision::Penalty &&
        decision.penalty == static_cast<std::uint16_t>(penalty)) {
      ++count;
    }
  }
  return count;
}

}  // namespace fourlegs::testing
