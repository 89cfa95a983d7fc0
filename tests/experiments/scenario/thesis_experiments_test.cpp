// The thesis's experiments at a small N on the real stack and simulator: every condition gets its
// runs, and with the calibrated reality gap the effects the thesis locates in the robot's camera
// appear (docs/experiments.md gives the tables at the N the docs report). Then `fourlegs
// experiment` as a user runs it: table, CSV and plot, exit codes.

#include "support/launch.hpp"
#include "support/temp_dir.hpp"

#include <fourlegs/experiments/attacker.hpp>
#include <fourlegs/experiments/dodge.hpp>
#include <fourlegs/experiments/experiment.hpp>
#include <fourlegs/experiments/line_up.hpp>
#include <fourlegs/experiments/sim_team.hpp>
#include <fourlegs/experiments/spin_tracking.hpp>
#include <fourlegs/league/field.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fourlegs::experiments {
namespace {

// Small enough for CI, large enough that the directions are not a coin's luck.
constexpr int kSpinRuns = 12;

const ConditionRow& row_at(const ExperimentResult& result, const std::string& variant, double distance_cm) {
  for (const ConditionRow& row : result.rows) {
    if (row.variant == variant && row.x == distance_cm) return row;
  }
  throw std::logic_error("no row " + variant);
}

double unseen_share(const ConditionRow& row) {
  return static_cast<double>(row.counts[static_cast<std::size_t>(SpinOutcome::Unseen)]) / row.runs();
}

// Runs an experiment with the calibrated gap at `runs` per condition and prints its table.
ExperimentResult run_calibrated(ExperimentResult (*run)(const ExperimentOptions&), int runs) {
  ExperimentOptions options;
  options.runs = runs;
  options.gap = world_sim::calibrated_gap();
  ExperimentResult result = run(options);
  std::ostringstream table;
  print_result(result, table);
  std::printf("%s", table.str().c_str());
  return result;
}

TEST(SpinTracking, WithTheCalibratedGapTrackingFallsWithDistanceAsInTable23) {
  const ExperimentResult result = run_calibrated(run_spin_tracking, kSpinRuns);
  ASSERT_EQ(result.rows.size(), 14u);  // 2 variants x (6 distances of the tables + 280 cm)
  for (const ConditionRow& row : result.rows) EXPECT_EQ(row.runs(), kSpinRuns) << row.variant << " " << row.condition;
  const ConditionRow& near = row_at(result, "with clip", 130);
  const ConditionRow& far = row_at(result, "with clip", 250);
  EXPECT_GT(near.success_rate(), far.success_rate()) << "Table 2.3 falls from 98 % to 57 %";
  EXPECT_GE(near.success_rate(), 0.85);
  // 2.4.1: "at this distance [280 cm], the robot could not detect the ball at all while it was
  // spinning around": the motion blur, not a cut-off, hides it.
  EXPECT_GE(unseen_share(row_at(result, "with clip", 280)), 0.5);
}

TEST(SpinTracking, TheIdealWorldSeesEveryBallWhileSpinning) {
  // Without the reality gap a spinning robot sees a ball at 280 cm as well as at 50 cm: what the
  // gap is for.
  ExperimentOptions options;
  options.runs = 4;
  options.gap = world_sim::ideal_world();
  const ExperimentResult result = run_spin_tracking(options);
  for (const ConditionRow& row : result.rows) EXPECT_EQ(unseen_share(row), 0.0) << row.variant << " " << row.condition;
  EXPECT_GT(row_at(result, "with clip", 280).success_rate(), 0.7);
}

TEST(Dodge, EveryRunIsCountedAndTheAttackerDodges) {
  constexpr int kRuns = 6;
  const ExperimentResult result = run_calibrated(run_dodge, kRuns);
  ASSERT_EQ(result.rows.size(), 2u);  // 40 and 50 cm
  for (const ConditionRow& row : result.rows) {
    EXPECT_EQ(row.runs(), kRuns) << row.condition;
    ASSERT_EQ(row.thesis_counts.size(), 3u);
    // The dodge of Algorithm 4.5 starts in most runs: success or dodge failed.
    const int dodged = row.counts[static_cast<std::size_t>(DodgeOutcome::Success)] +
                       row.counts[static_cast<std::size_t>(DodgeOutcome::DodgeFailed)];
    EXPECT_GE(dodged, kRuns / 2) << row.condition;
  }
}

TEST(LineUp, DribblingScoresMoreOftenThanTurningOnlyAsInTables41And42) {
  constexpr int kRuns = 30;
  const ExperimentResult result = run_calibrated(run_line_up, kRuns);
  ASSERT_EQ(result.rows.size(), 2u);  // turn only, dribble
  for (const ConditionRow& row : result.rows) {
    EXPECT_EQ(row.runs(), kRuns) << row.condition;
    ASSERT_EQ(row.thesis_counts.size(), 6u);
    // Nearly every run grabs the ball and ends in a shot or a release: the counts are the thesis's.
    EXPECT_LE(row.counts[static_cast<std::size_t>(LineUpOutcome::NoGrab)] +
                  row.counts[static_cast<std::size_t>(LineUpOutcome::Lost)],
              kRuns / 10)
        << row.condition;
  }
  const ConditionRow& turn_only = result.rows[0];
  const ConditionRow& dribble = result.rows[1];
  EXPECT_GT(dribble.success_rate(), turn_only.success_rate() + 0.1) << "Table 4.1: 25.9 %, Table 4.2: 53.7 %";
  // The turn-only grab turn misses to the sides as well as into the robot in the centre (Table 4.1: 9, 10 and 6).
  const auto missed = [&](LineUpOutcome outcome) { return turn_only.counts[static_cast<std::size_t>(outcome)]; };
  EXPECT_GT(missed(LineUpOutcome::MissedLeft) + missed(LineUpOutcome::MissedRight), 0);
  EXPECT_GT(missed(LineUpOutcome::MissedCentre), 0);
  EXPECT_TRUE(result.directions_hold());
}

// The greatest forward speed the attacker's stack commands while it has grabbed the ball, before
// its first kick: the line-up variant reaches the walk through the whole stack.
double forward_with_ball(skill::LineUp line_up) {
  player::BehaviourOptions options;
  options.dribble.line_up = line_up;
  SimTeam team(7, {1}, player::BehaviourKind::Thesis, player::BehaviourKind::Baseline, {4}, world_sim::calibrated_gap(),
               options);
  team.place_robot(4, {league::TARGET_GOAL_X, league::kFieldLengthCm - 25.0, 270.0});
  team.place_ball({league::TARGET_GOAL_X + 30.0, league::kFieldLengthCm - 75.0});
  team.place_robot(1, {league::TARGET_GOAL_X + 60.0, league::kFieldLengthCm - 115.0, 127.0});
  double forward = -1.0;
  bool kicked = false;
  for (int frame = 0; frame < 300 && !kicked; ++frame) {
    team.step([&](const SimRobot& robot) {
      // The grab dribble after the grab, not the grab motion's own step in.
      const bool dribbling = robot.stack->player().activity().rfind("attacker: grab dribble", 0) == 0;
      if (robot.slot != 1 || !robot.stack->player().holds_ball() || !dribbling) return;
      kicked = kicked || robot.last_output.command.kick != ers7::Kick::None;
      if (!kicked && robot.last_output.command.walk.walk_type == actuation::WalkType::GrabDribble) {
        forward = std::max(forward, robot.last_output.command.walk.forward);
      }
    });
  }
  return forward;
}

TEST(LineUp, TheVariantIsTheDribblersOptionInTheWholeStack) {
  const double turn_only = forward_with_ball(skill::LineUp::TurnOnly);
  const double dribble = forward_with_ball(skill::LineUp::Dribble);
  EXPECT_EQ(turn_only, 0.0) << "turning only: no forward step with the ball";
  EXPECT_GT(dribble, 0.0) << "the dribble walks towards the gap";
}

TEST(Attacker3Min, FewerGoalsWithAGoalieAndEveryGrabCounted) {
  constexpr int kRuns = 3;
  const ExperimentResult result = run_calibrated(run_attacker, kRuns);
  ASSERT_EQ(result.rows.size(), 2u);  // with and without the goalie
  ASSERT_EQ(result.figures.size(), 1u);
  for (const ConditionRow& row : result.rows) {
    ASSERT_EQ(row.figures.size(), 1u);
    ASSERT_EQ(row.thesis_figures.size(), 1u);
    // 3 minutes of an attacker: many grab attempts (the thesis counted 14 to 24 a run).
    EXPECT_GE(row.runs(), 8 * kRuns) << row.condition;
    EXPECT_GT(row.success_rate(), 0.6) << row.condition;
  }
  const double with_goalie = result.rows[0].figures[0];
  const double without_goalie = result.rows[1].figures[0];
  EXPECT_GT(without_goalie, 3.0) << "Table 6.2: 6 to 10 goals in 3 minutes";
  EXPECT_LT(with_goalie, without_goalie) << "Table 6.1 against 6.2";
  EXPECT_TRUE(result.directions_hold());
}

TEST(Attacker3Min, TheGoalieIsTheThesisGoalieAndTheBallComesBack) {
  const AttackerRunCounts with_goalie = attacker_run(2, true, world_sim::calibrated_gap());
  const AttackerRunCounts alone = attacker_run(2, false, world_sim::calibrated_gap());
  // The ball went out and came back at a throw-in point, or the attacker could not have gone on
  // scoring for 3 minutes.
  EXPECT_GT(alone.goals + alone.balls_out, 2);
  EXPECT_GE(with_goalie.grab_success, 5);
  EXPECT_LE(with_goalie.goals, alone.goals);
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream file(path);
  return {std::istreambuf_iterator<char>(file), {}};
}

TEST(ExperimentCommand, WritesTheTableTheCsvAndThePlot) {
  fourlegs::testing::TempDir dir("fourlegs-experiment");
  const auto out = dir.path() / "output.txt";
  auto run = fourlegs::testing::spawn(
      {(fourlegs::testing::kBin / "fourlegs").string(), "experiment", "spin-tracking", "--runs", "1", "--seed", "3",
       "--out", (dir.path() / "results").string(), "--calibrated"},
      out);
  const int status = run.wait(std::chrono::seconds(120));
  const std::string text = read_file(out);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_LE(WEXITSTATUS(status), 1) << text;  // 1 when a bound fails at N = 1
  EXPECT_NE(text.find("1 runs per condition, seeds 3 to 3"), std::string::npos) << text;
  EXPECT_NE(text.find("Table 2.3"), std::string::npos);
  EXPECT_NE(text.find("14/14 runs"), std::string::npos) << "the progress bar";
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "results" / "spin-tracking.csv"));
  EXPECT_GT(std::filesystem::file_size(dir.path() / "results" / "spin-tracking.png"), 1000u);
}

TEST(ExperimentCommand, ListsAndRefusesWhatItDoesNotKnow) {
  fourlegs::testing::TempDir dir("fourlegs-experiment");
  const auto out = dir.path() / "output.txt";
  const std::string bin = (fourlegs::testing::kBin / "fourlegs").string();
  auto list = fourlegs::testing::spawn({bin, "experiment", "--list"}, out);
  int status = list.wait(std::chrono::seconds(30));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  for (const Experiment& experiment : all_experiments()) {
    EXPECT_NE(read_file(out).find(experiment.name), std::string::npos) << experiment.name;
  }
  auto unknown = fourlegs::testing::spawn({bin, "experiment", "no-such"}, out);
  status = unknown.wait(std::chrono::seconds(30));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(read_file(out).find("fourlegs experiment --list"), std::string::npos);
  std::ofstream(dir.path() / "bad.yaml") << "reality_gap: {camera_exposure_ms: -3}\n";
  auto bad = fourlegs::testing::spawn(
      {bin, "experiment", "spin-tracking", "--config", (dir.path() / "bad.yaml").string()}, out);
  status = bad.wait(std::chrono::seconds(30));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(read_file(out).find("reality_gap.camera_exposure_ms"), std::string::npos) << read_file(out);
}

}  // namespace
}  // namespace fourlegs::experiments
