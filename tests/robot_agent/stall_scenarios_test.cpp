// Issue 14: the default match froze for minutes with the ball near a touch line in the
// opponents' half, a thesis attacker on it and an opponent near. These scenarios set that
// situation up on the simulator with the robots' full stacks (SimTeam: vision, world model,
// behaviour, actuation, lockstep) and measure stalls as the controller does (StallWatch: the
// ball within 20 cm of one spot): the ball must not stall for 10 s. A ball that leaves the
// field ends a run (the referee would place it for a throw-in: play goes on).
//
// STALL_TRACE=1 in the environment prints every half second of each run: the ball, and each
// robot's true pose, role, ball percept, paws, rear-leg effort, walk and activity.

#include "../support/sim_team.hpp"

#include <fourlegs/game_controller/stall_watch.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/world_sim/types.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace fourlegs;
using fourlegs::testing::SimTeam;

constexpr int kRuns = 10;
constexpr int kBlue2 = 1;  // slot of blue player 2
constexpr int kBlue4 = 3;  // slot of blue player 4
constexpr int kRed3 = 6;   // slot of red player 3: the baseline's attackers are 2 and 3
constexpr int kRed4 = 7;   // slot of red player 4: the baseline's defender
constexpr int kFrames = 30 * 40;
constexpr std::uint64_t kFrameMs = 33;
// Issue 14's target for whole matches: no stall over 20 s. A run here may stall past 10 s once
// in ten (a baseline robot stuck on a beacon beside the ball, the thesis's robots finding it).
constexpr std::uint64_t kLongestStallMs = 20000;
constexpr int kMaxStalledRuns = 1;

struct StallRun {
  std::uint64_t longest_ms = 0;
  std::uint32_t max_holding_ms = 0;
  bool ball_out = false;
};

// Plays up to kFrames, measuring stalls; stops once the ball is out of the field.
StallRun play_watching_stalls(SimTeam& team) {
  StallRun run;
  game_controller::StallWatch watch;
  const bool trace = std::getenv("STALL_TRACE") != nullptr;
  for (int i = 0; i < kFrames; ++i) {
    team.step();
    if (trace && i % 15 == 0) {
      std::printf("t %.1f ball (%.0f, %.0f)\n", i / 30.0, team.ball_world().x_cm, team.ball_world().y_cm);
      for (int slot = 0; slot < world_sim::kRobotSlots; ++slot) {
        if (!team.has_stack(slot)) continue;
        const auto& robot = team.robot(slot);
        const league::Pose pose = team.pose_world(slot);
        const auto& model = robot.stack->world_model();
        const auto& walk = robot.last_output.command.walk;
        std::printf(
            "  slot %d at (%.0f, %.0f, %.0f) %s | seen %d h %.0f d %.0f paws %d%d effort %.2f | walk %.0f %.0f %.0f "
            "| %s\n",
            slot, pose.x_cm, pose.y_cm, pose.heading_deg,
            std::string(league::role_name(robot.stack->player().role())).c_str(), model.ball.visible,
            model.ball.weighted_heading_deg, model.ball.weighted_distance_cm, model.body.paw_left, model.body.paw_right,
            model.body.rear_leg_effort, walk.forward_cm_s(), walk.left_cm_s(), walk.turn_ccw_deg_s(),
            robot.stack->player().activity().c_str());
      }
    }
    run.max_holding_ms = std::max(run.max_holding_ms, team.sim().physics().holding_ms());
    const league::Point ball = team.ball_world();
    watch.add(game_controller::Phase::Playing, 0, ball, kFrameMs, static_cast<std::uint64_t>(i) * kFrameMs,
              static_cast<std::uint64_t>(i) * kFrameMs);
    if (league::is_ball_out_of_field(ball) || league::ball_in_goal(ball)) {
      run.ball_out = true;
      break;
    }
  }
  run.longest_ms = watch.longest_ms();
  return run;
}

struct Tally {
  int stalled = 0;
  std::uint64_t longest_ms = 0;
  std::uint32_t max_holding_ms = 0;
};

// Plays a scenario with seeds 1..kRuns on a SimTeam of `slots`; `set_up` places the robots and
// the ball. Prints each run and the tally.
Tally run_seeds(const char* name, const std::vector<int>& slots,
                const std::function<void(SimTeam&, std::mt19937&, std::uint32_t)>& set_up) {
  Tally tally;
  for (std::uint32_t seed = 1; seed <= kRuns; ++seed) {
    SimTeam team(seed, slots);
    std::mt19937 rng(seed);
    set_up(team, rng, seed);
    const StallRun run = play_watching_stalls(team);
    std::printf("[stall] %s seed %u: longest still ball %.1f s%s, longest hold %u ms\n", name, seed,
                static_cast<double>(run.longest_ms) / 1000.0, run.ball_out ? " (then out)" : "", run.max_holding_ms);
    if (run.longest_ms >= game_controller::kStallReportMs) ++tally.stalled;
    tally.longest_ms = std::max(tally.longest_ms, run.longest_ms);
    tally.max_holding_ms = std::max(tally.max_holding_ms, run.max_holding_ms);
  }
  std::printf("[scenario] %-40s stalled in %d / %d, the longest %.1f s\n", name, tally.stalled, kRuns,
              static_cast<double>(tally.longest_ms) / 1000.0);
  return tally;
}

// The situation of the video: blue 4 (the thesis, the only blue robot: the attacker) on
// the ball near a touch line in red's half, facing along the line or toward it, red 4 (the
// baseline's defender, which stands at its position) about 40 cm away.
Tally run_touch_line_duels(const char* name, bool right_touch_line) {
  return run_seeds(name, {kBlue4, kRed4}, [&](SimTeam& team, std::mt19937& rng, std::uint32_t) {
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
// Blue 2 is on the field too, far from the ball: the robot on the line need not be the attacker.
Tally run_pinned_at_the_touch_line(const char* name, bool right_touch_line) {
  return run_seeds(name, {kBlue2, kBlue4, kRed3}, [&](SimTeam& team, std::mt19937& rng, std::uint32_t seed) {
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

TEST(StallScenario, AnAttackerPinnedAtTheLeftTouchLineByAnOpponent) {
  const Tally tally = run_pinned_at_the_touch_line("pinned at the left touch line", false);
  EXPECT_LE(tally.stalled, kMaxStalledRuns);
  EXPECT_LT(tally.longest_ms, kLongestStallMs);
}

TEST(StallScenario, AnAttackerPinnedAtTheRightTouchLineByAnOpponent) {
  const Tally tally = run_pinned_at_the_touch_line("pinned at the right touch line", true);
  EXPECT_LE(tally.stalled, kMaxStalledRuns);
  EXPECT_LT(tally.longest_ms, kLongestStallMs);
}

TEST(StallScenario, AnAttackerOnTheBallAtTheRightTouchLineWithAnOpponentNear) {
  const Tally tally = run_touch_line_duels("right touch line duel", true);
  EXPECT_LE(tally.stalled, kMaxStalledRuns);
  EXPECT_LT(tally.longest_ms, kLongestStallMs);
  EXPECT_LT(tally.max_holding_ms, 3000u);
}

TEST(StallScenario, AnAttackerOnTheBallAtTheLeftTouchLineWithAnOpponentNear) {
  const Tally tally = run_touch_line_duels("left touch line duel", false);
  EXPECT_LE(tally.stalled, kMaxStalledRuns);
  EXPECT_LT(tally.longest_ms, kLongestStallMs);
  EXPECT_LT(tally.max_holding_ms, 3000u);
}

}  // namespace
