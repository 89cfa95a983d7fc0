#pragma once
// The pictures of a whole match (<run>/summary.png): the score over time, the number of
// attackers each team has over time (thesis 6.3: a team should have one), each robot's
// localisation error over time (its believed position, from its team messages, against the
// truth), and every penalty on a timeline per robot. Fed the match's samples in time order
// (from the match log), it keeps the series and draws them with OpenCV.

#include <fourlegs/idl/game_state.h>
#include <fourlegs/idl/team_message.h>
#include <fourlegs/idl/world_state.h>

#include <opencv2/core.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace fourlegs::monitor {

class MatchSummary {
 public:
  // Series are sampled once per second of game time.
  static constexpr double kBinS = 1.0;
  // A role is counted while its team message is at most this old.
  static constexpr double kRoleFreshS = 2.0;

  struct ScoreChange {
    double time_s;
    int blue;
    int red;
  };
  struct Count {
    double time_s;
    std::array<int, 2> attackers;  // by colour
  };
  struct Error {
    double time_s;
    double error_cm;
  };
  struct Penalty {
    int slot;  // team * 4 + player - 1
    int code;
    double start_s;
    double end_s;
  };

  // Localisation against the truth over the match, per team, from every team message of an
  // active, unpenalised robot (the believed position it says against where it is).
  static constexpr double kLostCm = 100.0;   // a message this far off is a lost robot
  static constexpr double kLostLongS = 3.0;  // ... and a run of them this long is a long one
  struct LocalisationFigures {
    std::size_t samples = 0;
    double median_cm = 0.0;
    double p95_cm = 0.0;
    double max_cm = 0.0;
    // One robot's runs of messages more than kLostCm off, from the first of them to the first
    // message back within it (or the robot's penalty, or the end): the longest, and how many
    // lasted longer than kLostLongS.
    double longest_lost_s = 0.0;
    int long_lost_runs = 0;
  };
  LocalisationFigures localisation(int team) const;

  void on_world(const WorldState& world);
  void on_game(const GameState& game);
  void on_team(const TeamMessage& message);
  // Closes what is still open (a penalty running at the end) at the last time seen.
  void finish();

  const std::vector<ScoreChange>& score() const { return score_; }
  const std::vector<Count>& attackers() const { return attackers_; }
  const std::vector<Error>& errors(int slot) const { return errors_.at(static_cast<size_t>(slot)); }
  const std::vector<Penalty>& penalties() const { return penalties_; }
  double end_s() const { return now_s_; }

  // The four panels, one above the other, game minutes along the bottom.
  cv::Mat render() const;

 private:
  void advance_to(double time_s);

  double now_s_ = 0;
  double next_bin_s_ = 0;
  std::optional<WorldState> world_;
  struct Heard {
    double time_s = -1e9;
    int role = 0;
  };
  std::array<Heard, 8> heard_{};
  std::array<double, 8> error_sum_{};
  std::array<int, 8> error_count_{};
  std::vector<ScoreChange> score_;
  std::vector<Count> attackers_;
  std::array<std::vector<Error>, 8> errors_;
  std::vector<Penalty> penalties_;
  std::array<std::optional<Penalty>, 8> open_penalty_;
  void end_lost_run(std::size_t slot, double end_s);
  std::array<std::vector<double>, 2> errors_cm_;       // by colour, every message
  std::array<std::optional<double>, 8> lost_since_s_;  // a run of lost messages goes on since
  std::array<double, 8> last_lost_s_{};
  std::array<std::vector<double>, 2> lost_runs_s_;  // by colour, every run's length
};

}  // namespace fourlegs::monitor
