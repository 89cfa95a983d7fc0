#pragma once
// Stalls (docs/evaluation.md): PLAYING time during which the ball stays within kStallRadiusCm of one
// spot. A game whose ball does not move is frozen, whatever its score says; the controller
// measures every stall, names one in its log when it passes kStallReportMs (with the robots
// near the ball, their roles and activities), and writes them into its status file, so into
// results.json.
//
// The spot is where the ball was when the stall began; the stall ends when the ball is more
// than kStallRadiusCm from it (the next one begins there), or when the game leaves PLAYING
// (a stoppage is not a freeze: a goal, a half's end).

#include <fourlegs/game_controller/phase.hpp>
#include <fourlegs/league/frames.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::game_controller {

inline constexpr double kStallRadiusCm = 20.0;
inline constexpr std::uint64_t kStallReportMs = 10000;  // a stall this long is named and counted

// A robot near the ball when a stall was named, as the controller saw it.
struct StallRobot {
  std::string label;  // "blue 4"
  double distance_cm = 0.0;
  std::string role;      // the role of its last team message, or "unknown"
  std::string activity;  // the activity of its last team message, or ""
};

struct Stall {
  int half = 0;                     // 0-based
  std::uint64_t start_game_ms = 0;  // playing time of the match when it began
  std::uint64_t start_sim_ms = 0;   // simulator time when it began
  league::Point place;              // the spot (world frame, cm)
  std::uint64_t duration_ms = 0;    // PLAYING time so far
  std::vector<StallRobot> robots;   // near the ball when it was named
  bool ongoing = false;
};

class StallWatch {
 public:
  // One world frame: `dt_ms` of simulator time passed in `phase`, the ball now at `ball`.
  // Returns the stall when it has just passed kStallReportMs (once per stall), for the caller
  // to name it (and fill in `robots` with name_robots).
  std::optional<Stall> add(Phase phase, int half, league::Point ball, std::uint64_t dt_ms, std::uint64_t game_time_ms,
                           std::uint64_t sim_time_ms);
  // The robots near the ball of the stall named last.
  void name_robots(std::vector<StallRobot> robots);

  // The longest stall of the match (ongoing included), in PLAYING ms.
  std::uint64_t longest_ms() const;
  // Stalls over kStallReportMs, ended and ongoing, in order.
  std::vector<Stall> long_stalls() const;
  // {longest_still_ball_ms, stalls_over_10s, stalls: [{half, start_game_s, start_sim_s, x_cm,
  // y_cm, duration_s, ongoing, robots: [...]}], radius_cm, report_s}
  nlohmann::json to_json() const;

 private:
  void end_current();

  std::optional<Stall> current_;
  bool current_named_ = false;
  std::vector<Stall> named_;  // ended stalls over kStallReportMs
  std::uint64_t longest_ended_ms_ = 0;
};

// One stall as a log line: "stall: the ball within 20 cm of (x, y) for 10.0 s since ...; near it:
// blue 4 (12 cm, attacker, attacker: grab dribble ...), ...".
std::string describe_stall(const Stall& stall);

}  // namespace fourlegs::game_controller
