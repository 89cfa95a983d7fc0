// The thesis's experiments at a small N on the real stack and simulator: every condition gets its
// runs, and with the calibrated reality gap the effects the thesis locates in the robot's camera
// appear (docs/experiments.md gives the tables at the N the docs report). Then `fourlegs
// experiment` as a user runs it: table, CSV and plot, exit codes.

#include "support/launch.hpp"
#include "support/temp_dir.hpp"

#include <fourlegs/experiments/dodge.hpp>
#include <fourlegs/experiments/experiment.hpp>
#include <fourlegs/experiments/spin_tracking.hpp>

#include <gtest/gtest.h>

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
