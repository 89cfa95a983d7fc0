// `fourlegs sweep` on this machine: a plan of short matches played two at once, killed in the
// middle and resumed by the same command, which plays only what is not complete; a failed match
// is listed with its reason; the summary of the folder. And on Slurm: a real single-node cluster
// (munged, slurmctld and slurmd as root in a temp folder, deploy/tools/slurm_local.sh) runs the
// sweep as an sbatch array job. Real launchers, real matches, real Slurm.

#include "support/launch.hpp"
#include "support/temp_dir.hpp"
#include "support/terminal.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <signal.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using fourlegs::testing::exit_code;
using fourlegs::testing::kBin;
using fourlegs::testing::processes_mentioning;
using fourlegs::testing::read_json;
using fourlegs::testing::read_text;
using fourlegs::testing::run_on_terminal;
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
  game: {half_duration_s: 10, halves: 1}
  teams: {blue: {robots: 2}, red: {robots: 2}}
slurm:
  cpus_per_task: 1
  time_limit: "00:10:00"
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
  // On a terminal, as a user runs it: with the progress line.
  const auto [second, said] = run_on_terminal(command, 300s);
  EXPECT_EQ(second, 0) << said;
  EXPECT_TRUE(std::regex_search(said, std::regex(R"(\] [1-4]/4 done, [0-2] running, 0 failed, about \d+ s left)")))
      << said;
  // (A match of the killed sweep that was in its last frames may have finished meanwhile.)
  std::smatch counts;
  ASSERT_TRUE(std::regex_search(said, counts, std::regex(R"((\d+) complete already, (\d+) to play)"))) << said;
  EXPECT_GE(std::stoul(counts[1]), done_before.size()) << said;
  EXPECT_GE(std::stoul(counts[2]), 1u) << said;
  EXPECT_EQ(std::stoul(counts[1]) + std::stoul(counts[2]), runs.size()) << said;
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
  EXPECT_NE(table.find("| thesis | 2 | 0 | 0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| baseline | 2 | 0 | 0 |"), std::string::npos) << table;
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

// A private Slurm cluster for one test, stopped (with whatever is left of its jobs) at the end.
class SlurmCluster {
 public:
  static const fs::path& script() {
    static const fs::path path = fs::path(FOURLEGS_SOURCE_DIR) / "deploy/tools/slurm_local.sh";
    return path;
  }
  // Why it cannot run here, or "" when it can.
  static std::string unavailable(const fs::path& scratch) {
    const fs::path said = scratch / "available.txt";
    const std::string command = "bash '" + script().string() + "' available > '" + said.string() + "' 2>&1";
    return std::system(command.c_str()) == 0 ? "" : read_text(said);
  }
  explicit SlurmCluster(fs::path dir) : dir_(std::move(dir)) {
    const fs::path said = dir_.string() + ".start.txt";
    const std::string command =
        "bash '" + script().string() + "' start '" + dir_.string() + "' 2 > '" + said.string() + "' 2>&1";
    started_ = std::system(command.c_str()) == 0;
    start_output_ = read_text(said);
    if (started_) ::setenv("SLURM_CONF", (dir_ / "slurm.conf").c_str(), 1);
  }
  ~SlurmCluster() {
    const std::string command = "bash '" + script().string() + "' stop '" + dir_.string() + "' > /dev/null 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << "slurm_local.sh stop " << dir_;
    ::unsetenv("SLURM_CONF");
  }
  SlurmCluster(const SlurmCluster&) = delete;
  SlurmCluster& operator=(const SlurmCluster&) = delete;
  bool started() const { return started_; }
  const std::string& start_output() const { return start_output_; }

 private:
  fs::path dir_;
  bool started_ = false;
  std::string start_output_;
};

TEST(Sweep, SlurmArrayJobPlaysTheSweepOnASingleNodeCluster) {
  TempDir dir("fourlegs-slurm");
  // munged wants every folder above its socket searchable by all (mkdtemp makes 0700).
  fs::permissions(dir.path(),
                  fs::perms::group_exec | fs::perms::others_exec | fs::perms::group_read | fs::perms::others_read,
                  fs::perm_options::add);
  if (const auto why = SlurmCluster::unavailable(dir.path()); !why.empty()) {
    GTEST_SKIP() << "no single-node Slurm here (deploy/setup.sh installs it; it runs as root): " << why;
  }
  const fs::path plan = write_file(dir.path(), "plan.yaml", kPlan);
  const fs::path out = dir.path() / "out";
  {
    SlurmCluster cluster(dir.path() / "cluster");
    ASSERT_TRUE(cluster.started()) << cluster.start_output();
    const std::vector<std::string> command = {
        (kBin / "fourlegs").string(), "sweep", plan.string(), "--out", out.string(), "--engine", "slurm"};
    const int code = exit_code(spawn(command, dir.path() / "slurm.txt").wait(400s));
    const std::string said = read_text(dir.path() / "slurm.txt");
    ASSERT_EQ(code, 0) << said << read_text(out / "slurm/task-0.out");
    EXPECT_NE(said.find("submitted Slurm job "), std::string::npos) << said;
    EXPECT_NE(said.find("4 of 4 matches complete"), std::string::npos) << said;
    const std::string sbatch = read_text(out / "slurm/sweep.sbatch");
    EXPECT_NE(sbatch.find("#SBATCH --array=0-3\n"), std::string::npos) << sbatch;
    EXPECT_NE(sbatch.find("#SBATCH --cpus-per-task=1\n"), std::string::npos) << sbatch;
    for (const char* run : {"thesis/seed-1", "thesis/seed-2", "baseline/seed-1", "baseline/seed-2"}) {
      EXPECT_TRUE(finished(out / run)) << run << "\n" << said;
      // Each task wrote its own output; the task played its match as `sweep --task`.
      EXPECT_TRUE(fs::exists(out / run / "launcher.log")) << run;
    }
    // --no-wait: the job id at once; the same command afterwards finds the match complete.
    const fs::path more = write_file(dir.path(), "more.yaml", std::string(kPlan) + "  - name: extra\n    seeds: 5\n");
    const std::vector<std::string> no_wait = {
        (kBin / "fourlegs").string(), "sweep", more.string(), "--out", out.string(), "--engine", "slurm", "--no-wait"};
    ASSERT_EQ(exit_code(spawn(no_wait, dir.path() / "no_wait.txt").wait(60s)), 0)
        << read_text(dir.path() / "no_wait.txt");
    const std::string submitted = read_text(dir.path() / "no_wait.txt");
    EXPECT_NE(submitted.find("4 complete already, 1 to play"), std::string::npos) << submitted;
    EXPECT_NE(submitted.find("squeue -j "), std::string::npos) << submitted;
    const auto deadline = std::chrono::steady_clock::now() + 300s;
    while (!finished(out / "extra/seed-5") && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(500ms);
    }
    EXPECT_TRUE(finished(out / "extra/seed-5")) << read_text(out / "slurm/task-4.out");
    EXPECT_NE(read_text(out / "slurm/sweep.sbatch").find("#SBATCH --array=4\n"), std::string::npos);
  }
  auto summary = spawn({(kBin / "fourlegs").string(), "sweep", "summary", out.string()}, dir.path() / "summary.txt");
  ASSERT_EQ(exit_code(summary.wait(60s)), 0) << read_text(dir.path() / "summary.txt");
  const std::string table = read_text(dir.path() / "summary.txt");
  EXPECT_NE(table.find("| thesis | 2 | 0 | 0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| extra | 1 | 0 | 0 |"), std::string::npos) << table;
  EXPECT_TRUE(processes_mentioning(dir.path().string()).empty());
}

}  // namespace
