// The experiment runner's output on a result made by hand: our counts beside the thesis's in the
// table, one CSV line per outcome, a plot with a line per variant, the progress bar and the
// checks' verdicts.

#include "support/temp_dir.hpp"

#include <fourlegs/experiments/experiment.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fourlegs::experiments {
namespace {

ExperimentResult two_variant_result() {
  ExperimentResult result;
  result.name = "made-up";
  result.title = "a made-up experiment";
  result.x_label = "distance (cm)";
  result.outcomes = {"success", "lost"};
  result.thesis_outcomes = {"success", "failed"};
  result.runs_per_condition = 10;
  result.seed = 5;
  result.rows = {{"plain", 50, "50 cm", {9, 1}, {28, 0}},
                 {"plain", 130, "130 cm", {2, 8}, {11, 56}},
                 {"better", 50, "50 cm", {10, 0}, {50, 1}},
                 {"better", 130, "130 cm", {7, 3}, {}}};
  result.checks = {{"better beats plain at 130 cm", true, true}, {"plain at most 10 % at 130 cm", false, false}};
  return result;
}

TEST(ConditionRow, RatesComeFromTheCounts) {
  const ConditionRow row{"v", 1, "c", {3, 1, 0}, {5, 15}};
  EXPECT_EQ(row.runs(), 4);
  EXPECT_DOUBLE_EQ(row.success_rate(), 0.75);
  ASSERT_TRUE(row.thesis_success_rate().has_value());
  EXPECT_DOUBLE_EQ(*row.thesis_success_rate(), 0.25);
  const ConditionRow empty{"v", 1, "c", {0, 0}, {}};
  EXPECT_DOUBLE_EQ(empty.success_rate(), 0.0);
  EXPECT_FALSE(empty.thesis_success_rate().has_value());
}

TEST(ExperimentResult, DirectionsAndBoundsAreJudgedApart) {
  ExperimentResult result = two_variant_result();
  EXPECT_TRUE(result.directions_hold());
  EXPECT_FALSE(result.all_checks_hold());
  result.checks[0].holds = false;
  EXPECT_FALSE(result.directions_hold());
  result.checks = {};
  EXPECT_TRUE(result.all_checks_hold());
}

TEST(PrintResult, OursStandsBesideTheThesisWithEveryVerdict) {
  std::ostringstream out;
  print_result(two_variant_result(), out);
  const std::string text = out.str();
  EXPECT_NE(text.find("a made-up experiment"), std::string::npos);
  EXPECT_NE(text.find("seeds 5 to 14"), std::string::npos);
  EXPECT_NE(text.find("thesis failed"), std::string::npos);
  EXPECT_NE(text.find("20.0%"), std::string::npos);  // ours, plain at 130 cm
  EXPECT_NE(text.find("16.4%"), std::string::npos);  // the thesis's 11 of 67
  EXPECT_NE(text.find("holds  direction  better beats plain"), std::string::npos);
  EXPECT_NE(text.find("FAILS  bound      plain at most"), std::string::npos);
}

TEST(WriteCsv, OneLinePerConditionAndOutcome) {
  fourlegs::testing::TempDir dir("fourlegs-experiment");
  const auto path = write_csv(two_variant_result(), dir.path() / "out");
  ASSERT_EQ(path, dir.path() / "out" / "made-up.csv");
  std::ifstream file(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  // A header, 2 of ours for each of 4 rows, 2 of the thesis's for the 3 rows that have them.
  ASSERT_EQ(lines.size(), 1u + 8u + 6u);
  EXPECT_EQ(lines[0], "experiment,variant,condition,x,source,outcome,count,runs,success_rate");
  EXPECT_EQ(lines[5], "made-up,plain,130 cm,130,ours,success,2,10,0.2000");
  EXPECT_EQ(lines[7], "made-up,plain,130 cm,130,thesis,success,11,67,0.1642");
}

TEST(WritePlot, ALinePerVariantInItsColour) {
  fourlegs::testing::TempDir dir("fourlegs-experiment");
  const auto path = write_plot(two_variant_result(), dir.path());
  const cv::Mat image = cv::imread(path.string());
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 720);
  EXPECT_EQ(image.rows, 480);
  // Both series' colours appear (first: blue-ish BGR 200, 90, 20; second: orange-ish 30, 110, 230).
  const auto count_near = [&](cv::Vec3b colour) {
    int count = 0;
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
        if (std::abs(p[0] - colour[0]) + std::abs(p[1] - colour[1]) + std::abs(p[2] - colour[2]) < 30) ++count;
      }
    }
    return count;
  };
  EXPECT_GT(count_near({200, 90, 20}), 100);
  EXPECT_GT(count_near({30, 110, 230}), 100);
}

TEST(WritePlot, AnUnwritableFolderIsNamed) {
  fourlegs::testing::TempDir dir("fourlegs-experiment");
  const auto blocker = dir.path() / "file";
  std::ofstream(blocker) << "not a folder";
  EXPECT_THROW(write_csv(two_variant_result(), blocker / "sub"), std::exception);
}

TEST(ProgressBar, RedrawsInPlaceAndEndsTheLine) {
  std::ostringstream out;
  ProgressBar bar(out, "x");
  bar.update(0, 4);
  bar.update(2, 4);
  bar.update(4, 4);
  bar.finish();
  const std::string text = out.str();
  EXPECT_NE(text.find("\rx [               "
                      "               ] 0/4 runs"),
            std::string::npos);
  EXPECT_NE(text.find("] 2/4 runs"), std::string::npos);
  EXPECT_NE(text.find("\rx [==============================] 4/4 runs\n"), std::string::npos);
}

TEST(WriteCsv, FiguresComeBesideTheCountsWithTheirRuns) {
  fourlegs::testing::TempDir dir("fourlegs-experiment");
  ExperimentResult result = two_variant_result();
  result.figures = {"goals per run"};
  result.rows[0].figures = {2.5};
  result.rows[0].thesis_figures = {4.2};
  std::ostringstream table;
  print_result(result, table);
  EXPECT_NE(table.str().find("thesis goals per run"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("2.50"), std::string::npos);
  EXPECT_NE(table.str().find("4.20"), std::string::npos);
  std::ifstream file(write_csv(result, dir.path()));
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1u + 8u + 6u + 2u);
  EXPECT_EQ(lines[3], "made-up,plain,50 cm,50,ours,goals per run,2.5000,10,");
  EXPECT_EQ(lines[4], "made-up,plain,50 cm,50,thesis,goals per run,4.2000,,");
}

TEST(RunCounter, SeedsFollowOnAndEveryRunIsCountedAndReported) {
  ExperimentOptions options;
  options.seed = 7;
  std::vector<std::pair<int, int>> reports;
  options.progress = [&](int done, int total) { reports.emplace_back(done, total); };
  RunCounter counter(options, 5);
  ConditionRow row{"v", 1, "c", {0, 0}, {}};
  std::vector<std::uint32_t> seeds;
  counter.count(row, 3, [&](std::uint32_t seed) {
    seeds.push_back(seed);
    return static_cast<std::size_t>(seed % 2);  // 7, 9: outcome 1; 8: outcome 0
  });
  EXPECT_EQ(seeds, (std::vector<std::uint32_t>{7, 8, 9}));
  EXPECT_EQ(row.counts, (std::vector<int>{1, 2}));
  counter.each(2, [&](std::uint32_t seed) { seeds.push_back(seed); });
  EXPECT_EQ(seeds.back(), 8u) << "each condition starts again at the first seed";
  ASSERT_EQ(reports.size(), 5u);
  EXPECT_EQ(reports.back(), std::make_pair(5, 5));
}

TEST(Registry, EveryExperimentIsFoundByName) {
  ASSERT_FALSE(all_experiments().empty());
  for (const Experiment& experiment : all_experiments()) {
    EXPECT_EQ(find_experiment(experiment.name), &experiment);
    EXPECT_GT(experiment.default_runs, 0);
    EXPECT_FALSE(experiment.summary.empty());
  }
  EXPECT_EQ(find_experiment("no-such-experiment"), nullptr);
}

}  // namespace
}  // namespace fourlegs::experiments
