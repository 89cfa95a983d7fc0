#include "support/temp_dir.hpp"

#include <fourlegs/sweep/summary.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace fourlegs::sweep {
namespace {

namespace fs = std::filesystem;
using fourlegs::testing::TempDir;
using json = nlohmann::json;

// What the launcher's results.json holds of a finished match, as far as the summary reads it.
json finished(int blue, int red, double one_share, std::map<std::string, int> penalties, int grabs, int attempts,
              double wall_s) {
  const double playing_ms = 100000;
  json agents = json::object();
  agents["robot_agent/blue/1"] = {
      {"status", {{"world_model", {{"grabs", {{"successes", grabs}, {"attempts", attempts}}}}}}}};
  agents["robot_agent/red/1"] = {{"status", {{"world_model", {{"grabs", {{"successes", 50}, {"attempts", 50}}}}}}}};
  return {{"outcome", "finished"},
          {"ok", true},
          {"wall_s", wall_s},
          {"final_state", {{"state", "FINISHED"}, {"score", {{"blue", blue}, {"red", red}}}}},
          {"controller",
           {{"team_statistics",
             {{"playing_ms", playing_ms},
              {"blue",
               {{"attackers_ms",
                 {{"one", one_share * playing_ms}, {"zero", (1 - one_share) * playing_ms}, {"two_or_more", 0}}},
                {"penalties", penalties}}},
              {"red", {{"penalties", {{"illegal_defender", 3}}}}}}}}},
          {"stalls", {{"stalls_over_10s", 1}, {"longest_still_ball_s", 12.5}}},
          {"processes", agents}};
}

struct Sweep {
  TempDir dir;
  json description = {{"name", "made-by-hand"},
                      {"variants", json::array({{{"name", "a"}, {"game_s", 1200}}, {{"name", "b"}, {"game_s", 1200}}})},
                      {"runs", json::array()}};
  void run(const std::string& variant, int seed, const std::optional<json>& results, const std::string& log = "") {
    const std::string dir_name = variant + "/seed-" + std::to_string(seed);
    description["runs"].push_back({{"variant", variant}, {"seed", seed}, {"repeat", 0}, {"dir", dir_name}});
    if (!results && log.empty()) return;  // never played
    fs::create_directories(dir.path() / dir_name);
    if (results) std::ofstream(dir.path() / dir_name / "results.json") << results->dump();
    if (!log.empty()) std::ofstream(dir.path() / dir_name / "launcher.log") << log;
  }
  SweepSummary summarise() {
    std::ofstream(dir.path() / "sweep.json") << description.dump();
    return sweep::summarise(dir.path());
  }
};

TEST(SweepSummary, RowsPerVariantWithIntervalsAndAPairedComparison) {
  Sweep sweep;
  // a wins every seed by more than b does on the same seed.
  sweep.run("a", 1, finished(5, 0, 0.98, {{"leaving_the_field", 2}}, 40, 44, 150));
  sweep.run("a", 2, finished(3, 1, 0.96, {{"leaving_the_field", 1}, {"illegal_defender", 1}}, 30, 40, 160));
  sweep.run("a", 3, finished(6, 1, 0.97, {}, 50, 50, 140));
  sweep.run("b", 1, finished(1, 1, 0.90, {}, 0, 0, 150));
  sweep.run("b", 2, finished(0, 1, 0.92, {{"illegal_defender", 4}}, 0, 0, 150));
  sweep.run("b", 3, finished(2, 0, 0.91, {}, 0, 0, 150));
  // A failed match, one that never wrote results, and one not played: listed, never averaged.
  sweep.run("b", 4, json{{"outcome", "failed"}, {"failures", {"world_sim exited with code 1"}}});
  sweep.run("b", 5, std::nullopt, "fourlegs match: domain 9 is in use\n");
  sweep.run("b", 6, std::nullopt);
  // A match being played: its folder's lock is held (here by the test, as a launcher would).
  sweep.run("b", 7, std::nullopt, "game: PLAYING (first half)\n");
  fs::create_directories(run_lock_path(sweep.dir.path(), "b/seed-7").parent_path());
  const int lock = ::open(run_lock_path(sweep.dir.path(), "b/seed-7").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_EQ(::flock(lock, LOCK_EX | LOCK_NB), 0);
  const SweepSummary summary = sweep.summarise();
  ::close(lock);
  EXPECT_EQ(summary.name, "made-by-hand");
  ASSERT_EQ(summary.variants.size(), 2u);
  const auto& a = summary.variants[0];
  EXPECT_EQ(a.finished, 3);
  EXPECT_EQ(a.wins, 3);
  EXPECT_DOUBLE_EQ(a.goals_for.mean, 14.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.goal_difference.mean, 4.0);  // 5, 2, 5
  // sd of 5, 2, 5 is sqrt(3); the interval is t(0.975, 2) = 4.3027 times sd / sqrt(3).
  EXPECT_NEAR(a.goal_difference.half_width, 4.3027, 1e-3);
  EXPECT_NEAR(a.one_attacker.mean, 0.97, 1e-12);
  EXPECT_DOUBLE_EQ(a.blue_penalties.mean, 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.penalties.at("leaving_the_field").mean, 1.0);
  EXPECT_DOUBLE_EQ(a.penalties.at("illegal_defender").mean, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.grabs.mean, 40.0);  // blue's only: red's 50 are not counted
  EXPECT_NEAR(a.speed.mean, (1200.0 / 150 + 1200.0 / 160 + 1200.0 / 140) / 3.0, 1e-12);
  const auto& b = summary.variants[1];
  EXPECT_EQ(b.finished, 3);
  EXPECT_EQ(b.failed, 2);
  EXPECT_EQ(b.missing, 2);
  EXPECT_EQ(b.wins, 1);
  EXPECT_EQ(b.draws, 1);
  EXPECT_EQ(b.losses, 1);
  EXPECT_EQ(b.grab_success.n, 0);  // no grab motions, so no rate
  ASSERT_EQ(summary.comparisons.size(), 1u);
  const auto& c = summary.comparisons[0].goal_difference;
  EXPECT_TRUE(c.paired);  // seeds 1-3 were played by both
  EXPECT_EQ(c.n_a, 3);
  EXPECT_DOUBLE_EQ(c.difference, 11.0 / 3.0);  // 5 - 0, 2 - (-1), 5 - 2
  EXPECT_LT(c.p, 0.05);
  EXPECT_EQ(summary.matches[6].status, MatchStatus::Failed);
  EXPECT_NE(summary.matches[6].reason.find("world_sim exited with code 1"), std::string::npos);
  EXPECT_EQ(summary.matches[7].status, MatchStatus::Failed);
  EXPECT_NE(summary.matches[7].reason.find("domain 9 is in use"), std::string::npos);
  EXPECT_EQ(summary.matches[8].status, MatchStatus::Missing);
  EXPECT_EQ(summary.matches[9].status, MatchStatus::Running);
  EXPECT_EQ(summary.matches[9].reason, "being played");

  std::ostringstream text;
  print_summary(summary, text);
  EXPECT_NE(text.str().find("| a | 3 | 0 | 0 | 3-0-0 | 4.67 ["), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("paired t-test over 3 seeds"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("b/seed-4 (failed): world_sim exited with code 1"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("b/seed-6 (missing): not played yet"), std::string::npos) << text.str();

  const auto files = write_summary_files(summary, sweep.dir.path() / "summary");
  ASSERT_EQ(files.size(), 5u);
  std::ifstream csv(sweep.dir.path() / "summary" / "matches.csv");
  std::string header;
  std::getline(csv, header);
  const auto columns = std::count(header.begin(), header.end(), ',');
  int lines = 0;
  for (std::string line; std::getline(csv, line); ++lines) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;  // failed rows keep the columns
  }
  EXPECT_EQ(lines, 10);
  EXPECT_NE(header.find("blue_leaving_the_field"), std::string::npos);
  for (const char* plot : {"goal_difference.png", "attackers.png"}) {
    const cv::Mat image = cv::imread((sweep.dir.path() / "summary" / plot).string());
    EXPECT_FALSE(image.empty()) << plot;
  }
}

TEST(SweepSummary, UnpairedVariantsAreComparedByWelch) {
  Sweep sweep;
  sweep.run("a", 1, finished(4, 0, 0.98, {}, 1, 1, 100));
  sweep.run("a", 2, finished(5, 0, 0.98, {}, 1, 1, 100));
  sweep.run("b", 3, finished(0, 0, 0.98, {}, 1, 1, 100));
  sweep.run("b", 4, finished(1, 0, 0.98, {}, 1, 1, 100));
  const auto summary = sweep.summarise();
  ASSERT_EQ(summary.comparisons.size(), 1u);
  EXPECT_FALSE(summary.comparisons[0].goal_difference.paired);
  EXPECT_TRUE(summary.comparisons[0].goal_difference.valid);
  EXPECT_DOUBLE_EQ(summary.comparisons[0].goal_difference.difference, 4.0);
}

TEST(SweepSummary, AFolderThatIsNoSweepIsAClearError) {
  TempDir dir;
  try {
    (void)summarise(dir.path());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.json"), std::string::npos) << e.what();
  }
  std::ofstream(dir.path() / "sweep.json") << R"({"variants": 3})";
  EXPECT_THROW((void)summarise(dir.path()), std::runtime_error);
}

TEST(SweepSummary, ADamagedResultsFileIsAFailedMatch) {
  Sweep sweep;
  sweep.run("a", 1, std::nullopt, "started\n");
  std::ofstream(sweep.dir.path() / "a/seed-1/results.json") << "{\"outcome\": \"fini";
  sweep.run("a", 2, json{{"outcome", "finished"}});  // finished but without its figures
  const auto summary = sweep.summarise();
  EXPECT_EQ(summary.matches[0].status, MatchStatus::Failed);
  EXPECT_NE(summary.matches[0].reason.find("not valid JSON"), std::string::npos);
  EXPECT_EQ(summary.matches[1].status, MatchStatus::Failed);
  EXPECT_FALSE(results_complete(sweep.dir.path() / "a/seed-1/results.json"));
}

}  // namespace
}  // namespace fourlegs::sweep
