#pragma once
// The real referee (game_controller::Referee) over a SimTeam, as the game_controller process
// runs it over world_sim: each frame it judges the simulator's truth (goals, ball out with the
// throw-in placement, ball holding, goalie pushing, illegal defender, leaving), its requests
// (placing the ball, removing and returning robots) go to the simulator, and every robot hears
// its game state (its own penalty, the team's, the ball-out signal) as from gc/state. Scenarios
// of frozen games (docs/evaluation.md) play on it, so the rules that end a freeze take part.

#include <fourlegs/experiments/sim_team.hpp>

#include <fourlegs/game_controller/rules.hpp>

#include <vector>

namespace fourlegs::experiments {

// A referee's game for scenarios: PLAYING from the start, one long half.
game_controller::RulesConfig scenario_rules();

// The controller's state as one robot hears it: the referee's status as gc/state, read with the
// robot's own game_info_from.
localisation::GameInfo game_info_of(const game_controller::GameStatus& status, league::Team team, int player);

class SimReferee {
 public:
  // Takes over `team`'s game state: from now on each robot hears this referee.
  explicit SimReferee(SimTeam& team, const game_controller::RulesConfig& config = scenario_rules());
  SimReferee(const SimReferee&) = delete;
  SimReferee& operator=(const SimReferee&) = delete;

  // Call after each SimTeam::step(): the referee sees this frame and its requests are done.
  void judge();
  // The referee's ball-out command (a scenario's start): the ball placed at its throw-in point
  // and the ball-out signal sent. Throws std::invalid_argument if the referee refuses.
  void ball_out(league::Team kicked_out_by, league::Point exit_world);

  const game_controller::Referee& referee() const { return referee_; }
  const std::vector<game_controller::Decision>& decisions() const { return decisions_; }
  int penalties(league::Penalty penalty) const;
  // Requests the simulator refused (a bad place, an unknown robot): a scenario asserts none.
  int refused_requests() const { return refused_; }

 private:
  game_controller::WorldView world_view() const;
  void carry_out(const game_controller::SimRequest& request);

  SimTeam& team_;
  game_controller::Referee referee_;
  std::vector<game_controller::Decision> decisions_;
  int refused_ = 0;
};

}  // namespace fourlegs::experiments
