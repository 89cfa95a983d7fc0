// Issue 14: the default match froze for minutes with the ball near a touch line in the
// opponents' half, a thesis attacker on it and an opponent near. These scenarios set that
// situation, and the others of full matches' stalls, up on the simulator with the robots' full
// stacks (SimTeam: vision, world model, behaviour, actuation, lockstep) under the real referee
// (SimReferee: throw-ins, penalties), and measure stalls as the controller does (StallWatch:
// the ball within 20 cm of one spot). A goal ends a run.
//
// Two measures: the longest still ball of a run, and the still ball with a robot at it (an
// unpenalised robot within kAtTheBallCm), which is a frozen game. The first passes 20 s in at
// most one run of ten and 40 s in none: a robot that never comes to the ball is a freeze too.
// The second passes 10 s in at most two runs of ten. The scenarios' few robots make some throw-ins far from everyone (a
// lone attacker walking 250 cm from the goal line to the halfway point takes 10 s; in a match a teammate is nearer):
// that wait is a still ball, and no freeze.
//
// STALL_TRACE=N in the environment prints every N frames of each run (15: every half second):
// the ball, and each robot's true pose, role, ball percept and lost frames, head joints, paws,
// rear-leg effort, walk and activity. STALL_SEEDS=A-B (or one seed, A) plays seeds A..B instead
// of 1..kRuns, to look at one run or to count over more seeds; the thresholds stay those of
// kRuns runs.

#include <fourlegs/experiments/sim_referee.hpp>
#include <fourlegs/experiments/sim_team.hpp>

#include <fourlegs/game_controller/stall_watch.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/robot_id.hpp>
#include <fourlegs/world_sim/types.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace fourlegs;
using fourlegs::experiments::SimReferee;
using fourlegs::experiments::SimTeam;

constexpr int kRuns = 10;
constexpr int kBlue1 = 0;  // slot of blue player 1: the goalie
constexpr int kBlue2 = 1;  // slot of blue player 2
constexpr int kBlue3 = 2;  // slot of blue player 3
constexpr int kBlue4 = 3;  // slot of blue player 4
constexpr int kRed1 = 4;   // slot of red player 1: the goalie
constexpr int kRed3 = 6;   // slot of red player 3: the baseline's attackers are 2 and 3
constexpr int kRed4 = 7;   // slot of red player 4: the baseline's defender
constexpr int kFrames = 30 * 40;
constexpr std::uint64_t kFrameMs = 33;
// Issue 14's target for whole matches: no stall over 20 s. Here a lone attacker, with nobody to
// share the ball, has the whole of a slow case to itself: a throw-in 290 cm away (11 s of walk),
// then a grab that the physics did not hold while the robot's check passed it (thesis 3.2.7:
// the ball out of view counts as under the chin), then the follow hint walking away from it
// for 2 s. Over seeds 1-40 of the eight scenarios, 4 runs of 320 passed 20 s, with the
// localisation of before and after odometry trusted each effort for its own part: so one run
// of ten may pass 20 s, and none kLongestStallCapMs. A still ball with a robot at it past 10 s
// in two runs of ten at most.
constexpr std::uint64_t kLongestStallMs = 20000;
constexpr int kMaxLongStillRuns = 1;
constexpr std::uint64_t kLongestStallCapMs = 40000;
constexpr int kMaxStalledRuns = 2;
// A robot this near the ball (body centre to ball centre) is at it: a dribble, a grab, a duel.
constexpr double kAtTheBallCm = 50.0;

struct StallRun {
  std::uint64_t longest_ms = 0;
  std::uint64_t longest_at_the_ball_ms = 0;  // with a robot at the ball
  std::uint32_t max_holding_ms = 0;
  int balls_out = 0;
  int penalties = 0;
  bool goal = false;
  bool team_emptied = false;
};

// Whether one of the scenario's teams has field players (2..4) but none of them on the field.
bool side_without_field_players(const SimTeam& team, const game_controller::GameStatus& status) {
  for (int side = 0; side < 2; ++side) {
    bool has_field_player = false;
    bool one_on_field = false;
    for (int player = 2; player <= league::kPlayersPerTeam; ++player) {
      if (!team.has_stack(world_sim::slot_of(side, player))) continue;
      has_field_player = true;
      one_on_field = one_on_field ||
                     status.players[static_cast<std::size_t>(side)][static_cast<std::size_t>(player - 1)].penalty ==
                         league::Penalty::None;
    }
    if (has_field_player && !one_on_field) return true;
  }
  return false;
}

void print_trace(const SimTeam& team, int frame) {
  std::printf("t %.1f ball (%.0f, %.0f)\n", frame / 30.0, team.ball_world().x_cm, team.ball_world().y_cm);
  for (int slot = 0; slot < world_sim::kRobotSlots; ++slot) {
    if (!team.has_stack(slot)) continue;
    const auto& robot = const_cast<SimTeam&>(team).robot(slot);
    const league::Pose pose = team.pose_world(slot);
    const auto& model = robot.stack->world_model();
    const auto& walk = robot.last_output.command.walk;
    const league::Pose world_self = league::team_to_world(model.self.pose, robot.team);
    const league::Point gps_ball = league::team_to_world(model.ball.global, robot.team);
    std::printf(
        "  slot %d at (%.0f, %.0f, %.0f) believed (%.0f, %.0f, %.0f) %s | gps ball (%.0f, %.0f) | seen %d h %.0f d "
        "%.0f lost %d | head %.0f %.0f %.0f | paws %d%d "
        "effort %.2f | walk %.0f %.0f %.0f | %s\n",
        slot, pose.x_cm, pose.y_cm, pose.heading_deg, world_self.x_cm, world_self.y_cm, world_self.heading_deg,
        std::string(league::role_name(robot.stack->player().role())).c_str(), gps_ball.x_cm, gps_ball.y_cm,
        model.ball.visible, model.ball.weighted_heading_deg, model.ball.weighted_distance_cm, model.ball.lost_frames,
        model.body.head.tilt_deg, model.body.head.pan_deg, model.body.head.crane_deg, model.body.paw_left,
        model.body.paw_right, model.body.rear_leg_effort, walk.forward_cm_s(), walk.left_cm_s(), walk.turn_ccw_deg_s(),
        robot.stack->player().activity().c_str());
  }
}

// Whether an unpenalised robot of the scenario is within kAtTheBallCm of the ball.
bool robot_at_the_ball(const SimTeam& team, const game_controller::GameStatus& status) {
  for (int slot = 0; slot < world_sim::kRobotSlots; ++slot) {
    if (!team.has_stack(slot)) continue;
    const auto side = static_cast<std::size_t>(slot / league::kPlayersPerTeam);
    const auto player = static_cast<std::size_t>(league::player_of_slot(slot) - 1);
    if (status.players[side][player].penalty != league::Penalty::None) continue;
    const league::Pose pose = team.pose_world(slot);
    if (league::distance_cm({pose.x_cm, pose.y_cm}, team.ball_world()) <= kAtTheBallCm) return true;
  }
  return false;
}

// Plays up to kFrames under the referee, measuring stalls as the controller does; a ball out
// is placed for its throw-in and play goes on; a goal ends the run.
StallRun play_watching_stalls(SimTeam& team, SimReferee& referee) {
  StallRun run;
  game_controller::StallWatch watch;
  // The same stalls, counting only the frames with a robot at the ball.
  game_controller::StallWatch at_the_ball;
  const char* trace_env = std::getenv("STALL_TRACE");
  const int trace_every = trace_env ? std::max(1, std::atoi(trace_env)) : 0;
  for (int i = 0; i < kFrames; ++i) {
    team.step();
    referee.judge();
    if (trace_every > 0 && i % trace_every == 0) print_trace(team, i);
    run.max_holding_ms = std::max(run.max_holding_ms, team.sim().physics().holding_ms());
    const auto& status = referee.referee().status();
    watch.add(status.phase, status.half, team.ball_world(), kFrameMs, status.game_time_ms,
              team.sim().physics().sim_time_ms());
    at_the_ball.add(status.phase, status.half, team.ball_world(), robot_at_the_ball(team, status) ? kFrameMs : 0,
                    status.game_time_ms, team.sim().physics().sim_time_ms());
    if (status.score[0] + status.score[1] > 0) {
      run.goal = true;
      break;
    }
    // A penalty that leaves a side of the scenario without a field player on the field ends the
    // run: in a match its teammates would play on (a lone robot's 30 s off is no freeze).
    if (side_without_field_players(team, status)) {
      run.team_emptied = true;
      break;
    }
  }
  for (const auto& decision : referee.decisions()) {
    if (decision.kind == game_controller::Decision::BallOut) ++run.balls_out;
    if (decision.kind == game_controller::Decision::Penalty) {
      ++run.penalties;
      std::printf("  [referee] %.1f s: %s\n", static_cast<double>(decision.game_time_ms) / 1000.0,
                  decision.reason.c_str());
    }
  }
  run.longest_ms = watch.longest_ms();
  run.longest_at_the_ball_ms = at_the_ball.longest_ms();
  return run;
}

struct Tally {
  int stalled = 0;     // runs with a still ball and a robot at it for kStallReportMs
  int long_still = 0;  // runs with a still ball of kLongestStallMs or more
  std::uint64_t longest_ms = 0;
  std::uint64_t longest_at_the_ball_ms = 0;
  std::uint32_t max_holding_ms = 0;
  int refused_requests = 0;
};

struct SeedRange {
  std::uint32_t first = 1;
  std::uint32_t last = kRuns;
};

// 1..kRuns, or STALL_SEEDS: "A-B" or "A" with 1 <= A <= B. A malformed value is named and the
// default kept.
SeedRange seed_range() {
  const char* env = std::getenv("STALL_SEEDS");
  if (env == nullptr) return {};
  unsigned first = 0;
  unsigned last = 0;
  char tail = 0;
  const int fields = std::sscanf(env, "%u-%u%c", &first, &last, &tail);
  if (fields == 1) last = first;
  if ((fields == 1 || fields == 2) && first >= 1 && last >= first) return {first, last};
  std::fprintf(stderr, "STALL_SEEDS=\"%s\" is not A-B or A with 1 <= A <= B; playing seeds 1-%d\n", env, kRuns);
  return {};
}

using SetUp = std::function<void(SimTeam&, SimReferee&, std::mt19937&, std::uint32_t)>;

// Plays a scenario with seeds 1..kRuns on a SimTeam of `slots` under the referee; `set_up`
// places the robots and the ball. Prints each run and the tally.
Tally run_seeds(const char* name, const std::vector<int>& slots, const SetUp& set_up) {
  Tally tally;
  const SeedRange seeds = seed_range();
  for (std::uint32_t seed = seeds.first; seed <= seeds.last; ++seed) {
    SimTeam team(seed, slots);
    SimReferee referee(team);
    std::mt19937 rng(seed);
    set_up(team, referee, rng, seed);
    const StallRun run = play_watching_stalls(team, referee);
    std::printf(
        "[stall] %s seed %u: longest still ball %.1f s, with a robot at it %.1f s; %d balls out, %d penalties%s; "
        "longest hold %u ms\n",
        name, seed, static_cast<double>(run.longest_ms) / 1000.0,
        static_cast<double>(run.longest_at_the_ball_ms) / 1000.0, run.balls_out, run.penalties,
        run.goal ? ", then a goal" : (run.team_emptied ? ", then a side without field players" : ""),
        run.max_holding_ms);
    if (run.longest_at_the_ball_ms >= game_controller::kStallReportMs) ++tally.stalled;
    if (run.longest_ms >= kLongestStallMs) ++tally.long_still;
    tally.longest_ms = std::max(tally.longest_ms, run.longest_ms);
    tally.longest_at_the_ball_ms = std::max(tally.longest_at_the_ball_ms, run.longest_at_the_ball_ms);
    tally.max_holding_ms = std::max(tally.max_holding_ms, run.max_holding_ms);
    tally.refused_requests += referee.refused_requests();
  }
  std::printf(
      "[scenario] %-40s stalled with a robot at the ball in %d / %u, the longest %.1f s; the longest still ball "
      "%.1f s\n",
      name, tally.stalled, seeds.last - seeds.first + 1, static_cast<double>(tally.longest_at_the_ball_ms) / 1000.0,
      static_cast<double>(tally.longest_ms) / 1000.0);
  return tally;
}

void expect_no_freeze(const Tally& tally) {
  EXPECT_LE(tally.stalled, kMaxStalledRuns);
  EXPECT_LE(tally.long_still, kMaxLongStillRuns);
  EXPECT_LT(tally.longest_ms, kLongestStallCapMs);
  EXPECT_EQ(tally.refused_requests, 0);
}

// A pose `distance_cm` from `point` in a random direction, facing anywhere, on the field.
league::Pose pose_around(league::Point point, double distance_cm, std::mt19937& rng) {
  std::uniform_real_distribution<double> bearing(0.0, 360.0);
  std::uniform_real_distribution<double> heading(0.0, 360.0);
  for (;;) {
    const double b = league::deg_to_rad(bearing(rng));
    const league::Point p{point.x_cm + distance_cm * std::cos(b), point.y_cm + distance_cm * std::sin(b)};
    if (p.x_cm > 5.0 && p.x_cm < league::kFieldWidthCm - 5.0 && p.y_cm > 5.0 && p.y_cm < league::kFieldLengthCm - 5.0) {
      return league::Pose{p.x_cm, p.y_cm, heading(rng)};
    }
  }
}

// The situation of the video: blue 4 (the thesis, the only blue robot: the attacker) on
// the ball near a touch line in red's half, facing along the line or toward it, red 4 (the
// baseline's defender, which stands at its position) about 40 cm away.
Tally run_touch_line_duels(const char* name, bool right_touch_line) {
  return run_seeds(name, {kBlue4, kRed4}, [&](SimTeam& team, SimReferee&, std::mt19937& rng, std::uint32_t) {
    std::uniform_real_distribution<double> along(330.0, 470.0);
    std::uniform_real_distribution<double> off_line(4.0, 14.0);
    std::uniform_real_distribution<double> toward_line(0.0, 1.0);
    std::uniform_real_distribution<double> jitter(-10.0, 10.0);
    const double y = along(rng);
    const double side = right_touch_line ? 1.0 : -1.0;
    const double line_x = right_touch_line ? league::kFieldWidthCm : 0.0;
    const league::Point ball{line_x - side * off_line(rng), y};
    // Blue on the ball from the inside, turned toward the touch line by up to 60 degrees.
    const double out_heading = right_touch_line ? 0.0 : 180.0;
    const double heading = 90.0 + (out_heading - 90.0) * toward_line(rng) * 2.0 / 3.0;
    const double h = league::deg_to_rad(heading);
    team.place_robot(kBlue4, {ball.x_cm - 22.0 * std::cos(h), ball.y_cm - 22.0 * std::sin(h), heading});
    team.place_ball(ball);
    // Red 4 40 cm away, upfield (toward the goal blue attacks), facing the ball.
    team.place_robot(kRed4, {ball.x_cm - side * (20.0 + jitter(rng)), ball.y_cm + 35.0 + jitter(rng), 250.0});
  });
}

// The freeze of the default match (seed 1, second half, 438 s): blue 3 came to the ball on the
// left touch line in red's half; red 3 (the baseline's chase) walked into it head on and pinned
// it with its back on the line; the ball lay 30 cm away on the line, beside blue 3's shoulder.
// Blue 2 is on the field too, far from the ball (the robot on the line need not be the
// attacker), and blue's goalie in its goal.
Tally run_pinned_at_the_touch_line(const char* name, bool right_touch_line) {
  return run_seeds(name, {kBlue1, kBlue2, kBlue4, kRed3},
                   [&](SimTeam& team, SimReferee&, std::mt19937& rng, std::uint32_t seed) {
                     team.place_robot(kBlue1, {181.5, 20.0, 90.0});
                     team.place_robot(kBlue2, {181.5, 200.0, 90.0});
                     std::uniform_real_distribution<double> along(330.0, 470.0);
                     std::uniform_real_distribution<double> jitter(-5.0, 5.0);
                     const double y = along(rng);
                     const double side = right_touch_line ? 1.0 : -1.0;  // toward the line
                     const double line_x = right_touch_line ? league::kFieldWidthCm : 0.0;
                     const double into_field = right_touch_line ? 180.0 : 0.0;
                     // Blue with its back on the line, facing into the field; red nose to nose with it.
                     team.place_robot(kBlue4, {line_x - side * 3.0, y, into_field + jitter(rng)});
                     team.place_robot(kRed3, {line_x - side * 33.0, y + jitter(rng), into_field + 180.0 + jitter(rng)});
                     team.place_ball({line_x - side * 1.0, y + (seed % 2 == 0 ? 32.0 : -32.0) + jitter(rng)});
                   });
}

// The stalls of full matches after a throw-in (issue 14, seed 4: 12 to 26 s): red kicked the
// ball out in its defending half, the referee put it 100 cm from red's goal line, 40 cm inside
// a touch line, and the thesis's attacker and supporter stood 40 to 50 cm from it and did not
// touch it. Blue hears the ball-out signal (red kicked it out) as from the game controller.
Tally run_after_a_throw_in(const char* name, bool left_side) {
  return run_seeds(
      name, {kBlue3, kBlue4, kRed1, kRed4}, [&](SimTeam& team, SimReferee& referee, std::mt19937& rng, std::uint32_t) {
        const league::Point point = left_side ? league::Point{40.0, 442.0} : league::Point{323.0, 442.0};
        team.place_robot(kBlue4, pose_around(point, 37.0, rng));
        team.place_robot(kBlue3, pose_around(point, 48.0, rng));
        team.place_robot(kRed4, pose_around(point, 78.0, rng));
        team.place_robot(kRed1, {181.5, league::kFieldLengthCm - 20.0, 270.0});
        // Red kicked it out over its goal line beside its goal: the referee places it 100 cm from
        // that line on that side and signals the ball out.
        referee.ball_out(league::Team::Red, {left_side ? 0.0 : league::kFieldWidthCm, league::kFieldLengthCm - 40.0});
        if (league::distance_cm(team.ball_world(), point) > 1.0) throw std::logic_error("not at the throw-in point");
      });
}

// A full match's stall (seed 4, 20 s): the ball beside red's goal, 13 cm from the goal line,
// blue's attacker 19 cm from it dribbling, red's goalie 24 cm from it lining up to clear; the
// two robots locked together. Here the referee's goalie pushing ends such a lock.
Tally run_beside_the_goal(const char* name, bool left_side) {
  return run_seeds(name, {kBlue3, kRed1}, [&](SimTeam& team, SimReferee&, std::mt19937& rng, std::uint32_t) {
    const double side = left_side ? -1.0 : 1.0;
    const league::Point ball{league::kFieldCentre.x_cm + side * 54.0, league::kFieldLengthCm - 13.0};
    team.place_robot(kBlue3, pose_around(ball, 24.0, rng));
    team.place_robot(kRed1, pose_around(ball, 29.0, rng));
    team.place_ball(ball);
  });
}

TEST(StallScenario, AnAttackerAndTheGoalieAtABallBesideTheGoalOnTheRight) {
  const Tally tally = run_beside_the_goal("attacker and goalie beside the goal, right", false);
  expect_no_freeze(tally);
}

TEST(StallScenario, AnAttackerAndTheGoalieAtABallBesideTheGoalOnTheLeft) {
  const Tally tally = run_beside_the_goal("attacker and goalie beside the goal, left", true);
  expect_no_freeze(tally);
}

TEST(StallScenario, AfterAThrowInNearTheOpponentsGoalOnTheLeft) {
  const Tally tally = run_after_a_throw_in("throw-in near red's goal, left", true);
  expect_no_freeze(tally);
}

TEST(StallScenario, AfterAThrowInNearTheOpponentsGoalOnTheRight) {
  const Tally tally = run_after_a_throw_in("throw-in near red's goal, right", false);
  expect_no_freeze(tally);
}

TEST(StallScenario, AnAttackerPinnedAtTheLeftTouchLineByAnOpponent) {
  const Tally tally = run_pinned_at_the_touch_line("pinned at the left touch line", false);
  expect_no_freeze(tally);
}

TEST(StallScenario, AnAttackerPinnedAtTheRightTouchLineByAnOpponent) {
  const Tally tally = run_pinned_at_the_touch_line("pinned at the right touch line", true);
  expect_no_freeze(tally);
}

TEST(StallScenario, AnAttackerOnTheBallAtTheRightTouchLineWithAnOpponentNear) {
  const Tally tally = run_touch_line_duels("right touch line duel", true);
  expect_no_freeze(tally);
  EXPECT_LT(tally.max_holding_ms, 3000u);
}

TEST(StallScenario, AnAttackerOnTheBallAtTheLeftTouchLineWithAnOpponentNear) {
  const Tally tally = run_touch_line_duels("left touch line duel", false);
  expect_no_freeze(tally);
  EXPECT_LT(tally.max_holding_ms, 3000u);
}

}  // namespace
