#include <fourlegs/experiments/sim_referee.hpp>

#include <fourlegs/game_controller/controller_idl.hpp>
#include <fourlegs/stack/robot_idl.hpp>
#include <fourlegs/world_sim/sim_idl.hpp>

#include <stdexcept>

namespace fourlegs::experiments {

using game_controller::Phase;
using game_controller::SimRequest;

game_controller::RulesConfig scenario_rules() {
  game_controller::RulesConfig config;
  config.half_duration_s = 3600;
  config.halves = 1;
  config.auto_advance = false;
  return config;
}

// Through the same conversions as the processes: the referee's status as gc/state, read as the
// robot's shell reads it.
localisation::GameInfo game_info_of(const game_controller::GameStatus& status, league::Team team, int player) {
  return stack::game_info_from(game_controller::to_game_state(status, Header{}), team, player, 0);
}

SimReferee::SimReferee(SimTeam& team, const game_controller::RulesConfig& config) : team_(team), referee_(config) {
  referee_.update(world_view());
  if (auto error = referee_.set_phase(Phase::Playing)) throw std::logic_error("referee: " + *error);
  referee_.take_sim_requests();  // the kick-off placement: the scenario has placed everything
  referee_.update(world_view());
  team_.set_game_source(
      [this](league::Team robot_team, int player) { return game_info_of(referee_.status(), robot_team, player); });
}

// The simulator's ground truth as world_sim publishes it on sim/world, read as the controller
// reads it.
game_controller::WorldView SimReferee::world_view() const {
  return game_controller::to_world_view(world_sim::world_state_from(team_.sim(), Header{}, 0, ""));
}

// As sim/control: the controller's message, read as the simulator reads it.
void SimReferee::carry_out(const SimRequest& request) {
  const auto control = world_sim::control_request_from(game_controller::to_sim_control(request, 0, Header{}));
  if (!control || team_.sim().control(*control)) ++refused_;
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

}  // namespace fourlegs::experiments
