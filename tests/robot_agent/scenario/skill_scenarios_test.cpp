// Skill scenarios of issue 6, and the goalie's clear of issue 7: one robot of the thesis's team
// (full stack: vision, world model, behaviour, actuation) on the simulator, lockstep, 20 seeded
// runs each. Each scenario prints its success rate and asserts a floor. The ball-holding rule is
// checked in every run: no robot ever holds the ball for 3 s.

#include <fourlegs/experiments/sim_team.hpp>

#include <fourlegs/league/field.hpp>
#include <fourlegs/league/penalties.hpp>
#include <fourlegs/role/goalie.hpp>
#include <fourlegs/world_sim/types.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <random>
#include <string>

namespace {

using namespace fourlegs;
using fourlegs::experiments::SimTeam;

constexpr int kRuns = 20;
constexpr int kBlue1 = 0;  // slot of blue player 1, the goalie
constexpr int kBlue2 = 1;  // slot of blue player 2
constexpr int kRed2 = 5;   // slot of red player 2
constexpr std::uint32_t kBallHoldingLimitMs = 3000;

struct Outcome {
  bool success = false;
  std::uint32_t max_holding_ms = 0;
};

struct Tally {
  int successes = 0;
  std::uint32_t max_holding_ms = 0;
};

// Runs a scenario kRuns times with seeds 1..kRuns; `run` sets it up and plays it.
Tally run_scenario(const char* name, const std::function<Outcome(std::uint32_t seed)>& run) {
  Tally tally;
  for (std::uint32_t seed = 1; seed <= kRuns; ++seed) {
    const Outcome outcome = run(seed);
    if (outcome.success) ++tally.successes;
    tally.max_holding_ms = std::max(tally.max_holding_ms, outcome.max_holding_ms);
  }
  std::printf("[scenario] %-40s %2d / %d  (%.0f %%), longest hold %u ms\n", name, tally.successes, kRuns,
              100.0 * tally.successes / kRuns, tally.max_holding_ms);
  return tally;
}

// Plays up to `frames`, stopping early once `done` holds; tracks the longest hold.
Outcome play(SimTeam& team, int frames, const std::function<bool()>& done) {
  Outcome outcome;
  for (int i = 0; i < frames; ++i) {
    team.step();
    // Holding is a foul while the ball is in play: without a referee here, a ball out of the
    // field stays where it went (a robot that had dribbled past the goal pinned it against the
    // goal's back for 7 s).
    if (!league::is_ball_out_of_field(team.ball_world())) {
      outcome.max_holding_ms = std::max(outcome.max_holding_ms, team.sim().physics().holding_ms());
    }
    if (done()) {
      outcome.success = true;
      return outcome;
    }
  }
  return outcome;
}

bool holds_ball(const SimTeam& team, int slot) { return team.sim().physics().ball_holder() == slot; }

TEST(SkillScenario, FindsABallPlacedBehindTheRobot) {
  const Tally tally = run_scenario("find a ball placed behind", [](std::uint32_t seed) {
    SimTeam team(seed, {kBlue2});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> lateral(-60.0, 60.0);
    team.place_robot(kBlue2, {181.5, 250.0, 90.0});
    const league::Point ball{181.5 + lateral(rng), 150.0};
    team.place_ball(ball);
    // Found: the robot sees the ball where it is, and faces it.
    return play(team, 30 * 8, [&] {
      const auto& model = team.robot(kBlue2).stack->world_model();
      if (!model.ball.visible) return false;
      const league::Pose truth = team.pose_world(kBlue2);
      return std::abs(league::relative_heading_deg(truth, team.ball_world())) < 30.0;
    });
  });
  EXPECT_GE(tally.successes, 18);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

TEST(SkillScenario, GrabsAStationaryBall) {
  const Tally tally = run_scenario("grab a stationary ball", [](std::uint32_t seed) {
    SimTeam team(seed, {kBlue2});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> lateral(-20.0, 20.0);
    std::uniform_real_distribution<double> ahead(50.0, 90.0);
    team.place_robot(kBlue2, {181.5, 200.0, 90.0});
    team.place_ball({181.5 + lateral(rng), 200.0 + ahead(rng)});
    return play(team, 30 * 10, [&] { return holds_ball(team, kBlue2); });
  });
  EXPECT_GE(tally.successes, 14);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

TEST(SkillScenario, GrabsASlowlyRollingBall) {
  const Tally tally = run_scenario("grab a slowly rolling ball", [](std::uint32_t seed) {
    SimTeam team(seed, {kBlue2});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> across(-25.0, 25.0);
    team.place_robot(kBlue2, {181.5, 200.0, 90.0});
    team.place_ball({150.0, 300.0});
    team.sim().roll_ball({across(rng) + 15.0, -20.0});
    return play(team, 30 * 10, [&] { return holds_ball(team, kBlue2); });
  });
  EXPECT_GE(tally.successes, 10);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

TEST(SkillScenario, DribblesAndShootsIntoAnEmptyGoal) {
  const Tally tally = run_scenario("dribble and shoot into an empty goal", [](std::uint32_t seed) {
    SimTeam team(seed, {kBlue2});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> lateral(-60.0, 60.0);
    team.place_robot(kBlue2, {181.5 + lateral(rng), 300.0, 90.0});
    team.place_ball({181.5 + lateral(rng), 360.0});
    return play(team, 30 * 30, [&] { return league::ball_in_goal(team.ball_world()) == league::FieldEnd::Target; });
  });
  EXPECT_GE(tally.successes, 10);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

TEST(SkillScenario, DodgesAStationaryRobotInTheWay) {
  // Thesis 4.4.2: the ball 50 cm from a stationary red robot that stands between it and the
  // target goal; the attacker grabs the ball and grab dribbles toward the goal, dodging.
  const Tally tally = run_scenario("dodge a stationary robot in the way", [](std::uint32_t seed) {
    SimTeam team(seed, {kBlue2}, player::BehaviourKind::Thesis, player::BehaviourKind::Baseline, {kRed2});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> lateral(-10.0, 10.0);
    const double x = 181.5 + lateral(rng);
    constexpr double kBallY = 400.0;
    team.place_robot(kBlue2, {x, kBallY - 25.0, 90.0});
    team.place_ball({x, kBallY});
    team.place_robot(kRed2, {181.5, kBallY + 50.0 + 15.0, 270.0});
    // Past the obstacle with the ball, having grabbed it, without shoving the obstacle aside:
    // the ball beyond the red robot's front and the red robot within 15 cm of its spot.
    const league::Pose obstacle = team.pose_world(kRed2);
    bool grabbed = false;
    return play(team, 30 * 15, [&] {
      grabbed = grabbed || holds_ball(team, kBlue2);
      const league::Pose now = team.pose_world(kRed2);
      const bool obstacle_stood = league::distance_cm({now.x_cm, now.y_cm}, {obstacle.x_cm, obstacle.y_cm}) < 15.0;
      return grabbed && obstacle_stood && team.ball_world().y_cm > obstacle.y_cm;
    });
  });
  EXPECT_GE(tally.successes, 8);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

TEST(SkillScenario, KeepsTheBallInNearAnEdge) {
  int goals = 0;
  const Tally tally = run_scenario("keep the ball in near an edge", [&](std::uint32_t seed) {
    SimTeam team(seed, {kBlue2});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> along(220.0, 380.0);
    const double y = along(rng);
    team.place_robot(kBlue2, {60.0, y - 60.0, 100.0});
    team.place_ball({25.0, y});
    // Success: the robot reaches the ball and the ball does not leave the field for 12 s, but
    // into the target goal: a goal is the best of outcomes, not a ball out (7 of 20 runs, which
    // start nearer that goal, end in one; the referee gives a goal, not a throw-in).
    bool touched = false;
    const auto scored = [&] { return league::ball_in_goal(team.ball_world()) == league::FieldEnd::Target; };
    Outcome outcome = play(team, 30 * 12, [&] {
      if (league::is_ball_out_of_field(team.ball_world())) return true;
      touched = touched || team.sim().physics().last_touch() == kBlue2;
      return false;
    });
    outcome.success = touched && (!league::is_ball_out_of_field(team.ball_world()) || scored());
    if (scored()) ++goals;
    return outcome;
  });
  std::printf("[scenario] keep the ball in near an edge: %d of the runs end in a goal\n", goals);
  // Issue 22's target: 17 of 20.
  EXPECT_GE(tally.successes, 17);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

// The same at the right touch line in the own half, where no run can end in a goal.
TEST(SkillScenario, KeepsTheBallInNearAnEdgeInItsOwnHalf) {
  const Tally tally = run_scenario("keep the ball in near an edge, own half", [](std::uint32_t seed) {
    SimTeam team(seed, {kBlue2});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> along(120.0, 260.0);
    const double y = along(rng);
    team.place_robot(kBlue2, {league::kFieldWidthCm - 60.0, y - 60.0, 80.0});
    team.place_ball({league::kFieldWidthCm - 25.0, y});
    bool touched = false;
    Outcome outcome = play(team, 30 * 12, [&] {
      if (league::is_ball_out_of_field(team.ball_world())) return true;
      touched = touched || team.sim().physics().last_touch() == kBlue2;
      return false;
    });
    outcome.success = touched && !league::is_ball_out_of_field(team.ball_world());
    return outcome;
  });
  EXPECT_GE(tally.successes, 17);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

// Issue 7: the goalie (player 1) clears the ball. Blue defends the goal at world y = 0, so the
// world frame is blue's team frame. A ball the goalie has cleared is out of its clear area (the
// box and 15 cm around it, role::should_goalie_clear), and not in its own goal; the goalie must
// not leave the field doing it (the referee's rule, league::is_leaving_field).
struct ClearWatch {
  bool touched = false;
  bool left_field = false;
  bool own_goal = false;
};

bool outside_clear_area(league::Point ball) {
  constexpr double kMargin = role::kGoalieClearMarginCm;
  return ball.y_cm > league::GOALBOX_DEPTH + kMargin || ball.x_cm < league::MIN_GOALBOX_EDGE_X - kMargin ||
         ball.x_cm > league::MAX_GOALBOX_EDGE_X + kMargin;
}

Outcome play_clear(SimTeam& team, ClearWatch& watch, int frames) {
  Outcome outcome = play(team, frames, [&] {
    watch.touched = watch.touched || team.sim().physics().last_touch() == kBlue1;
    const league::Pose goalie = team.pose_world(kBlue1);
    watch.left_field = watch.left_field || league::is_leaving_field({goalie.x_cm, goalie.y_cm});
    watch.own_goal = watch.own_goal || league::ball_in_goal(team.ball_world()) == league::FieldEnd::Own;
    return watch.left_field || watch.own_goal || (watch.touched && outside_clear_area(team.ball_world()));
  });
  outcome.success = watch.touched && !watch.left_field && !watch.own_goal && outside_clear_area(team.ball_world());
  return outcome;
}

// The goalie at its box centre facing upfield, the ball where `ball_at` puts it for the seed;
// counts the runs in which the goalie left the field.
Tally run_goalie_clear(const char* name, const std::function<league::Point(std::uint32_t seed)>& ball_at,
                       int& left_field) {
  const Tally tally = run_scenario(name, [&](std::uint32_t seed) {
    SimTeam team(seed, {kBlue1});
    team.place_robot(kBlue1, {181.5, 35.0, 90.0});
    team.place_ball(ball_at(seed));
    ClearWatch watch;
    const Outcome outcome = play_clear(team, watch, 30 * 10);
    if (watch.left_field) ++left_field;
    return outcome;
  });
  std::printf("[scenario] goalie left the field in %d of %d runs\n", left_field, kRuns);
  return tally;
}

// A ball beside the own goal: min..max cm outside a post (the left one for odd seeds), at y in
// [min_y, max_y) (negative: past the goal line).
league::Point beside_own_goal(std::uint32_t seed, double min_off_post_cm, double max_off_post_cm, double min_y_cm,
                              double max_y_cm) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> off_post(min_off_post_cm, max_off_post_cm);
  std::uniform_real_distribution<double> along(min_y_cm, max_y_cm);
  const bool left = seed % 2 == 1;
  const double post_x = left ? league::kFieldWidthCm / 2.0 - league::kGoalWidthCm / 2.0
                             : league::kFieldWidthCm / 2.0 + league::kGoalWidthCm / 2.0;
  const double x = left ? post_x - off_post(rng) : post_x + off_post(rng);
  return league::Point{x, along(rng)};
}

TEST(GoalieScenario, ClearsABallInItsBox) {
  int left_field = 0;
  const Tally tally = run_goalie_clear(
      "goalie clears a ball in its box",
      [](std::uint32_t seed) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> across(league::MIN_GOALBOX_EDGE_X + 10.0,
                                                      league::MAX_GOALBOX_EDGE_X - 10.0);
        std::uniform_real_distribution<double> deep(15.0, league::GOALBOX_DEPTH - 5.0);
        const double x = across(rng);
        return league::Point{x, deep(rng) + 10.0};
      },
      left_field);
  EXPECT_GE(tally.successes, 18);
  EXPECT_EQ(left_field, 0);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

TEST(GoalieScenario, ClearsABallByItsGoalLine) {
  // The hard case: the ball a few cm from the goal line, beside the goal and inside the clear
  // area. Clearing it upfield from behind would take the goalie over the line.
  int left_field = 0;
  const Tally tally = run_goalie_clear(
      "goalie clears a ball by its goal line",
      [](std::uint32_t seed) { return beside_own_goal(seed, 5.0, 35.0, 5.0, 20.0); }, left_field);
  EXPECT_GE(tally.successes, 15);
  EXPECT_EQ(left_field, 0);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

TEST(GoalieScenario, ClearsABallJustBehindItsGoalLine) {
  // Issue 14: the ball up to 4 cm past the goal line beside the goal (still in play), where the
  // field players' guard keeps them away: the goalie must clear it.
  int left_field = 0;
  const Tally tally = run_goalie_clear(
      "goalie clears a ball just behind its goal line",
      [](std::uint32_t seed) { return beside_own_goal(seed, 5.0, 40.0, -4.0, 0.0); }, left_field);
  EXPECT_GE(tally.successes, 12);
  EXPECT_EQ(left_field, 0);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

// Issue 7, the field guard (locomotion.hpp guard_walk): a field player chasing the ball where
// the straight way runs through its own goal box, or after a ball rolling out over a touch
// line, stays out of the box and on the field (the referee's rules, by the true pose).
TEST(FieldGuardScenario, AChaseAcrossTheOwnGoalBoxGoesRoundIt) {
  int entered_box = 0;
  const Tally tally = run_scenario("chase across the own goal box", [&](std::uint32_t seed) {
    SimTeam team(seed, {kBlue2});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-10.0, 10.0);
    const bool from_left = seed % 2 == 1;
    team.place_robot(kBlue2, {from_left ? 80.0 : 283.0, 95.0 + jitter(rng), from_left ? 0.0 : 180.0});
    team.place_ball({from_left ? 275.0 + jitter(rng) : 88.0 + jitter(rng), 30.0 + jitter(rng)});
    bool in_box = false;
    Outcome outcome = play(team, 30 * 15, [&] {
      const league::Pose robot = team.pose_world(kBlue2);
      in_box = in_box || league::is_in_own_goal_box({robot.x_cm, robot.y_cm});
      return team.sim().physics().last_touch() == kBlue2;
    });
    if (in_box) ++entered_box;
    outcome.success = outcome.success && !in_box;
    return outcome;
  });
  std::printf("[scenario] entered its own goal box in %d of %d runs\n", entered_box, kRuns);
  EXPECT_GE(tally.successes, 17);
  EXPECT_LE(entered_box, 1);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

TEST(FieldGuardScenario, AChaseAfterABallGoingOutStaysOnTheField) {
  int left_field = 0;
  const Tally tally = run_scenario("chase a ball going out", [&](std::uint32_t seed) {
    SimTeam team(seed, {kBlue2});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> along(150.0, 400.0);
    std::uniform_real_distribution<double> speed(60.0, 120.0);
    const double y = along(rng);
    const bool left = seed % 2 == 1;
    team.place_robot(kBlue2, {left ? 110.0 : 253.0, y, left ? 180.0 : 0.0});
    team.place_ball({left ? 60.0 : 303.0, y});
    team.sim().roll_ball({left ? -speed(rng) : speed(rng), 0.0});
    bool out = false;
    Outcome outcome = play(team, 30 * 8, [&] {
      const league::Pose robot = team.pose_world(kBlue2);
      out = out || league::is_leaving_field({robot.x_cm, robot.y_cm});
      return false;
    });
    if (out) ++left_field;
    outcome.success = !out;
    return outcome;
  });
  std::printf("[scenario] left the field in %d of %d runs\n", left_field, kRuns);
  EXPECT_LE(left_field, 1);
  EXPECT_LT(tally.max_holding_ms, kBallHoldingLimitMs);
}

}  // namespace
