// Reproducible lock-step matches (DESIGN.md "Clock modes", docs/determinism.md): the same config
// and seed give the same match frame for frame across all ten processes, with network faults
// from a script and with a CPU-burning process beside it; another seed gives another match. Each
// test plays whole 4 v 4 matches as a user would and compares what they left: the world's hash
// chain (`fourlegs compare`), the controller's journal, and the game and every robot's final
// beliefs in results.json.

#include "support/launch.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using json = nlohmann::json;
using namespace fourlegs::testing;

const char* kRobots[] = {"robot_agent/blue/1", "robot_agent/blue/2", "robot_agent/blue/3", "robot_agent/blue/4",
                         "robot_agent/red/1",  "robot_agent/red/2",  "robot_agent/red/3",  "robot_agent/red/4"};

// A 2-minute half, 4 v 4 (the default teams: the thesis's blue against the baseline red).
std::string two_minutes(uint32_t seed, bool faults) {
  return "match: {seed: " + std::to_string(seed) + ", fault_injection: " + (faults ? "true" : "false") +
         "}\n"
         "game: {half_duration_s: 120, halves: 1}\n";
}

// The warnings in a run's logs (peers lost at the end aside): a freeze, a late sample, a slow
// start say why two runs parted.
std::string warnings_of(const fs::path& run) {
  std::string warnings;
  for (const auto& entry : fs::directory_iterator(run)) {
    if (entry.path().extension() != ".log") continue;
    std::ifstream log(entry.path());
    std::string line;
    while (std::getline(log, line)) {
      if (line.find("warning") != std::string::npos && line.find("lost peer") == std::string::npos) {
        warnings += "  " + line + "\n";
      }
    }
  }
  return warnings;
}

struct PlayedRun {
  fs::path dir;
  json results;
};

PlayedRun play(const TempDir& temp, const std::string& name, const std::string& config_yaml,
               const std::string& script = "") {
  const fs::path config = write_file(temp.path(), name + ".yaml", config_yaml);
  std::vector<std::string> extra{"--no-video"};
  if (!script.empty()) extra = {"--no-video", "--script", write_file(temp.path(), name + ".gcs", script).string()};
  const fs::path dir = temp.path() / name;
  const auto started = std::chrono::steady_clock::now();
  const PlayedMatch match = play_match(kBin, config, dir, extra, 300s);
  std::cout << name << ": " << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()
            << " s of wall time\n"
            << warnings_of(dir);
  EXPECT_EQ(match.exit_code, 0) << match.output;
  EXPECT_TRUE(match.results.is_object()) << match.output;
  return {dir, match.results};
}

std::string file_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `fourlegs compare A B`: its exit code (0 identical, 1 different) and what it printed.
std::pair<int, std::string> compare(const TempDir& temp, const PlayedRun& a, const PlayedRun& b) {
  const fs::path out = temp.path() / "compare.txt";
  Spawned process = spawn({(kBin / "fourlegs").string(), "compare", a.dir.string(), b.dir.string()}, out);
  return {exit_code(process.wait(60s)), read_text(out)};
}

const json& status(const PlayedRun& run, const std::string& process) {
  return run.results["processes"][process]["status"];
}

// Everything two runs of one seed must share: the world frame for frame, the journal line for
// line, and the game's and every robot's fields in results.json (wall-clock ones aside).
// `killed`: a robot the script kills. The controller counts the team messages it hears as they
// arrive, and how many a killed robot still sent depends on when the signal landed (the world
// does not wait for it), so that one count is a wall-clock figure; the messages its steps used
// (frame_delivery) are not.
void expect_identical(const TempDir& temp, const PlayedRun& a, const PlayedRun& b, const std::string& killed = "") {
  const auto [code, printed] = compare(temp, a, b);
  EXPECT_EQ(code, 0) << printed;
  EXPECT_EQ(a.results["fingerprint"], b.results["fingerprint"]);
  EXPECT_FALSE(a.results["fingerprint"]["every_30_s"].empty()) << "a chain every 30 s";
  EXPECT_EQ(a.results["final_state"], b.results["final_state"]);
  EXPECT_EQ(a.results["stalls"], b.results["stalls"]);
  EXPECT_EQ(a.results["script"], b.results["script"]);
  const std::string journal = file_text(a.dir / "game_controller.journal");
  EXPECT_GT(journal.size(), 1000u);
  EXPECT_EQ(journal, file_text(b.dir / "game_controller.journal")) << "the journals differ";
  for (const char* field : {"decisions", "score", "team_statistics", "frame_delivery"}) {
    EXPECT_EQ(status(a, "game_controller")[field], status(b, "game_controller")[field]) << field;
  }
  json heard_a = status(a, "game_controller")["team_messages_heard"];
  json heard_b = status(b, "game_controller")["team_messages_heard"];
  if (!killed.empty()) {
    heard_a.erase(killed);
    heard_b.erase(killed);
  }
  EXPECT_EQ(heard_a, heard_b) << "team_messages_heard";
  EXPECT_GE(heard_a.size(), 7u) << "the controller heard the robots";
  for (const char* robot : kRobots) {
    for (const char* field : {"frames", "teammates_heard", "team_messages_sent", "world_model"}) {
      EXPECT_EQ(status(a, robot)[field], status(b, robot)[field]) << robot << " " << field;
    }
  }
  EXPECT_EQ(status(a, "world_sim")["frozen_events"], 0) << "a freeze is a wall-clock decision";
}

TEST(Determinism, ALockstepMatchRunTwiceIsTheSameMatch) {
  TempDir temp;
  const PlayedRun a = play(temp, "a", two_minutes(7, false));
  const PlayedRun b = play(temp, "b", two_minutes(7, false));
  expect_identical(temp, a, b);
}

// 30 % team-message loss on blue, a partition of blue 2 from its team, a delay with jitter on red
// and a heal: the same messages are dropped and delayed in both runs, frame for frame.
TEST(Determinism, TheSameNetworkFaultsDropTheSameMessages) {
  TempDir temp;
  const std::string script =
      "at 0:10 net loss 0.3 team blue\n"
      "at 0:30 net partition blue 2 from blue\n"
      "at 0:50 net delay 100ms jitter 50ms team red\n"
      "at 1:10 net heal\n";
  const PlayedRun a = play(temp, "a", two_minutes(5, true), script);
  const PlayedRun b = play(temp, "b", two_minutes(5, true), script);
  expect_identical(temp, a, b);
  const json& blue3 = status(a, "robot_agent/blue/3")["faults"];
  EXPECT_EQ(blue3["level"], "frame") << blue3.dump();
  EXPECT_GT(blue3["dropped_loss"].get<int>(), 50) << blue3.dump();
  EXPECT_GT(blue3["dropped_partition"].get<int>(), 50) << blue3.dump();
  EXPECT_GT(status(a, "robot_agent/red/3")["faults"]["delayed"].get<int>(), 50);
  for (const char* robot : kRobots) {
    EXPECT_EQ(status(a, robot)["faults"], status(b, robot)["faults"]) << robot;
    EXPECT_EQ(status(a, robot)["faults"]["late"], 0) << robot;
  }
}

// A robot killed and restarted by the script, and a stalled simulator: the kill takes the robot
// out at its frame, the restarted process joins at the frame after the restart, the stall only
// stops the clock.
TEST(Determinism, AScriptedKillRestartAndStallRepeat) {
  TempDir temp;
  const std::string one_minute = "match: {seed: 9}\ngame: {half_duration_s: 60, halves: 1}\n";
  const std::string script =
      "at 0:10 kill blue 2\n"
      "at 0:20 restart blue 2\n"
      "expect \"blue 2 is back\" alive of blue 2 within 1s\n"
      "at 0:40 stall sim 1s\n";
  const PlayedRun a = play(temp, "a", one_minute, script);
  const PlayedRun b = play(temp, "b", one_minute, script);
  expect_identical(temp, a, b, "robot_agent/blue/2");
  EXPECT_EQ(a.results["processes"]["robot_agent/blue/2"]["restarts"], 1);
  EXPECT_EQ(a.results["script"]["failed"], false) << a.results["script"].dump();
}

// CPU time a process has used, from /proc/PID/stat (utime + stime, in clock ticks).
long cpu_ticks(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  long utime = 0;
  long stime = 0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14) utime = std::stol(field);
    if (i == 15) stime = std::stol(field);
  }
  return utime + stime;
}

// Two busy loops, one per core of the reference machine, take CPU from the match's processes
// while it plays: in lock-step that changes how fast the match runs, never what happens in it.
TEST(Determinism, ABusyMachineChangesNothingButTheSpeed) {
  TempDir temp;
  const PlayedRun quiet = play(temp, "quiet", two_minutes(3, false));
  std::vector<Spawned> burners;
  for (int core = 0; core < 2; ++core) {
    burners.push_back(spawn({"/bin/sh", "-c", "while :; do :; done"}, temp.path() / "burner.txt"));
  }
  const PlayedRun busy = play(temp, "busy", two_minutes(3, false));
  long burnt = 0;
  for (auto& burner : burners) {
    burnt += cpu_ticks(burner.pid);
    kill(burner.pid, SIGKILL);
    burner.wait(10s);
  }
  EXPECT_GT(burnt, 5 * sysconf(_SC_CLK_TCK)) << "the burners ran beside the match";
  expect_identical(temp, quiet, busy);
}

TEST(Determinism, TwoSeedsGiveTwoMatches) {
  TempDir temp;
  const std::string half_minute = "game: {half_duration_s: 30, halves: 1}\n";
  const PlayedRun one = play(temp, "one", "match: {seed: 1}\n" + half_minute);
  const PlayedRun two = play(temp, "two", "match: {seed: 2}\n" + half_minute);
  const auto [code, printed] = compare(temp, one, two);
  EXPECT_EQ(code, 1) << printed;
  EXPECT_NE(printed.find("first difference: frame"), std::string::npos) << printed;
  EXPECT_NE(one.results["fingerprint"]["chain"], two.results["fingerprint"]["chain"]);
}

}  // namespace
