// `fourlegs sweep` on this machine: a plan of short matches played two at once, killed in the
// middle and resumed by the same command, which plays only what is not complete; a failed match
// is listed with its reason; the summary of the folder. Real launchers, real matches.

#include "support/launch.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <signal.h>
#include <sys/stat.h>

#include <filesystem>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using fourlegs::testing::exit_code;
using fourlegs::testing::kBin;
using fourlegs::testing::processes_mentioning;
using fourlegs::testing::read_json;
using fourlegs::testing::read_text;
using fourlegs::testing::spawn;
using fourlegs::testing::TempDir;
using fourlegs::testing::write_file;

bool finished(const fs::path& run) {
  const auto results = read_json(run / "results.json");
  return results.is_object() && results.value("outcome", "") == "finished";
}

// The inode and modification time of a file: a skipped match's results.json keeps both.
std::pair<ino_t, long> identity(const fs::path& file) {
  struct stat info {};
  ::stat(file.c_str(), &info);
  return {info.st_ino, info.st_mtim.tv_nsec + info.st_mtim.tv_sec * 1000000000L};
}

const char* const kPlan = R"(name: resume
seeds: 1-2
jobs: 2
config:
  game: {half_duration_s: 20, halves: 1}
  teams: {blue: {robots: 2}, red: {robots: 2}}
variants:
  - name: thesis
  - name: baseline
    blue: baseline
)";

TEST(Sweep, LocalSweepResumesAfterAKillAndIsSummarised) {
  TempDir dir("fourlegs-sweep");
  const fs::path plan = write_file(dir.path(), "plan.yaml", kPlan);
  const fs::path out = dir.path() / "out";
  const std::vector<std::string> command = {(kBin / "fourlegs").string(), "sweep", plan.string(), "--out",
                                            out.string()};
  auto sweep = spawn(command, dir.path() / "first.txt");
  // Kill the sweep (SIGKILL: no chance to tidy up) once its first match is complete.
  const std::vector<fs::path> runs = {out / "thesis/seed-1", out / "thesis/seed-2", out / "baseline/seed-1",
                                      out / "baseline/seed-2"};
  const auto deadline = std::chrono::steady_clock::now() + 180s;
  auto any_finished = [&] { return std::any_of(runs.begin(), runs.end(), finished); };
  while (!any_finished() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(any_finished()) << read_text(dir.path() / "first.txt");
  ::kill(sweep.pid, SIGKILL);
  sweep.wait(10s);
  std::vector<fs::path> done_before;
  for (const auto& run : runs) {
    if (finished(run)) done_before.push_back(run);
  }
  ASSERT_FALSE(done_before.empty());
  ASSERT_LT(done_before.size(), runs.size()) << "the kill came after the last match";
  const auto kept = identity(done_before[0] / "results.json");

  // The same command again: it waits for the killed sweep's matches to stop (their folders stay
  // locked until they have), and plays only the matches that are not complete.
  const auto second = exit_code(spawn(command, dir.path() / "second.txt").wait(300s));
  const std::string said = read_text(dir.path() / "second.txt");
  EXPECT_EQ(second, 0) << said;
  EXPECT_NE(said.find(std::to_string(done_before.size()) + " complete already, " +
                      std::to_string(runs.size() - done_before.size()) + " to play"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("4 of 4 matches complete"), std::string::npos) << said;
  for (const auto& run : runs) EXPECT_TRUE(finished(run)) << run << "\n" << said;
  EXPECT_EQ(identity(done_before[0] / "results.json"), kept) << "a complete match was played again";
  // Two at once, each on its own domain.
  std::set<int> domains;
  for (const auto& run : runs) {
    const auto results = read_json(run / "results.json");
    if (results.is_object()) domains.insert(results.value("domain_id", -1));
  }
  EXPECT_GE(domains.size(), 2u);
  auto summary = spawn({(kBin / "fourlegs").string(), "sweep", "summary", out.string()}, dir.path() / "summary.txt");
  const int summary_code = exit_code(summary.wait(60s));
  const std::string table = read_text(dir.path() / "summary.txt");
  ASSERT_EQ(summary_code, 0) << table;
  EXPECT_NE(table.find("| thesis | 2 | 0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| baseline | 2 | 0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("thesis - baseline:"), std::string::npos) << table;
  EXPECT_NE(table.find("paired t-test over 2 seeds"), std::string::npos) << table;
  const std::string csv = read_text(out / "summary/matches.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;
  EXPECT_FALSE(cv::imread((out / "summary/goal_difference.png").string()).empty());
  EXPECT_TRUE(processes_mentioning(dir.path().string()).empty());
}

TEST(Sweep, AFailedMatchIsListedWithItsReasonAndPlayedAgainOnResume) {
  TempDir dir("fourlegs-sweep");
  write_file(dir.path(), "impossible.gcs", "expect \"five goals at once\" score is 5-0 within 1s\n");
  const fs::path plan = write_file(dir.path(), "plan.yaml", R"(seeds: 3
config:
  game: {half_duration_s: 5, halves: 1}
  teams: {blue: {robots: 1}, red: {robots: 1}}
variants:
  - name: scripted
    script: impossible.gcs
)");
  const fs::path out = dir.path() / "out";
  const std::vector<std::string> command = {(kBin / "fourlegs").string(), "sweep", plan.string(), "--out",
                                            out.string()};
  EXPECT_EQ(exit_code(spawn(command, dir.path() / "first.txt").wait(120s)), 1);
  const std::string first = read_text(dir.path() / "first.txt");
  EXPECT_NE(first.find("scripted/seed-3: FAILED"), std::string::npos) << first;
  EXPECT_NE(first.find("five goals at once"), std::string::npos) << first;
  EXPECT_NE(first.find("0 of 1 match complete"), std::string::npos) << first;
  EXPECT_EQ(exit_code(spawn(command, dir.path() / "second.txt").wait(120s)), 1);
  const std::string second = read_text(dir.path() / "second.txt");
  EXPECT_NE(second.find("0 complete already, 1 to play"), std::string::npos) << second;
  // A plan changed under a folder of played matches is refused, not mixed into it.
  write_file(dir.path(), "plan.yaml", R"(seeds: 3
config:
  game: {half_duration_s: 6, halves: 1}
variants:
  - name: scripted
    script: impossible.gcs
)");
  EXPECT_EQ(exit_code(spawn(command, dir.path() / "third.txt").wait(60s)), 2);
  const std::string third = read_text(dir.path() / "third.txt");
  EXPECT_NE(third.find("variant 'scripted' has another config"), std::string::npos) << third;
  EXPECT_TRUE(processes_mentioning(dir.path().string()).empty());
}

TEST(Sweep, BadPlansAndFoldersExit2WithTheReason) {
  TempDir dir("fourlegs-sweep");
  const fs::path plan = write_file(dir.path(), "plan.yaml", "variants:\n  - name: a\n    colour: blue\n");
  EXPECT_EQ(
      exit_code(spawn({(kBin / "fourlegs").string(), "sweep", plan.string(), "--out", (dir.path() / "o").string()},
                      dir.path() / "bad.txt")
                    .wait(30s)),
      2);
  const std::string bad = read_text(dir.path() / "bad.txt");
  EXPECT_NE(bad.find(plan.string() + ":3: 'variants[0].colour' is not a plan setting"), std::string::npos) << bad;
  EXPECT_EQ(exit_code(spawn({(kBin / "fourlegs").string(), "sweep", "summary", dir.path().string()},
                            dir.path() / "summary.txt")
                          .wait(30s)),
            2);
  EXPECT_NE(read_text(dir.path() / "summary.txt").find("sweep.json"), std::string::npos);
}

}  // namespace
