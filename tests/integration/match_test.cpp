// Multi-process tests: the launcher plays short matches with every process separate, over
// real Fast DDS on loopback. Every check reads what the processes report (results.json and
// their status files), never their log text.

#include "support/launch.hpp"
#include "support/temp_dir.hpp"

#include <fourlegs/comms/participant.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using json = nlohmann::json;

using fourlegs::testing::kBin;
using fourlegs::testing::TempDir;

using fourlegs::testing::exit_code;
using fourlegs::testing::match_command;
using fourlegs::testing::play_match;
using fourlegs::testing::PlayedMatch;
using fourlegs::testing::processes_mentioning;
using fourlegs::testing::read_json;
using fourlegs::testing::read_text;
using fourlegs::testing::spawn;
using fourlegs::testing::Spawned;
using fourlegs::testing::write_file;

std::set<std::string> shm_files() {
  std::set<std::string> files;
  for (const auto& entry : fs::directory_iterator("/dev/shm")) files.insert(entry.path().filename());
  return files;
}

fs::path write_config(const fs::path& dir, const std::string& yaml) { return write_file(dir, "match.yaml", yaml); }

TEST(Match, EveryAgentHearsTheControllerAndEveryTeammate) {
  TempDir temp;
  const auto shm_before = shm_files();
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 4}, red: {robots: 4}}\n"
                                   "game: {half_duration_s: 4, halves: 2, initial_s: 1, ready_s: 1, set_s: 1}\n"
                                   // Generous, so a freeze means a robot that stopped answering,
                                   // not a loaded machine.
                                   "sim: {frame_timeout_ms: 2000}\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {}, 120s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  EXPECT_EQ(match.output.find('\r'), std::string::npos) << "no progress line when the output is not a terminal";

  const json& results = match.results;
  ASSERT_TRUE(results.is_object());
  EXPECT_EQ(results["outcome"], "finished");
  EXPECT_TRUE(results["failures"].empty()) << results["failures"].dump();
  EXPECT_EQ(results["final_state"]["state"], "FINISHED");
  EXPECT_GT(results["discovery_s"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(run / "config.yaml"));
  ASSERT_EQ(results["processes"].size(), 10u);

  for (const std::string colour : {"blue", "red"}) {
    for (int player = 1; player <= 4; ++player) {
      const std::string name = "robot_agent/" + colour + "/" + std::to_string(player);
      SCOPED_TRACE(name);
      const json& process = results["processes"][name];
      EXPECT_EQ(process["exit_code"], 0);
      EXPECT_TRUE(fs::exists(process["log"].get<std::string>()));
      const json& status = process["status"];
      ASSERT_TRUE(status.is_object());
      EXPECT_GT(status["game_states_received"].get<int>(), 0);
      EXPECT_EQ(status["last_game_state"], 4) << "the agent saw the game finish";
      EXPECT_GT(status["frames"].get<int>(), 0);
      EXPECT_EQ(status["commands_sent"], status["frames"]) << "every frame answered";
      for (int mate = 1; mate <= 4; ++mate) {
        if (mate == player) continue;
        EXPECT_GT(status["teammates_heard"].value(std::to_string(mate), 0), 0) << "teammate " << mate;
      }
      EXPECT_EQ(status["teammates_heard"].count(std::to_string(player)), 0u) << "its own messages are not counted";
      EXPECT_EQ(status["team_messages_rejected"], 0);
      // A frozen robot shows: its activity and how long it has not changed.
      const json& model = status["world_model"];
      EXPECT_TRUE(model["activity"].is_string());
      EXPECT_GE(model["activity_unchanged_s"].get<double>(), 0.0);
      EXPECT_LE(model["activity_unchanged_s"].get<double>(), 2.0 * 4 + 10.0);
      EXPECT_GE(model["still_s"].get<double>(), 0.0);
    }
  }
  // The stalls, measured by the controller, on top of results.json. The game's 8 s of
  // play cannot hold a stall over 10 s.
  const json& stalls = results["stalls"];
  ASSERT_TRUE(stalls.is_object()) << results.dump();
  EXPECT_GE(stalls["longest_still_ball_s"].get<double>(), 0.0);
  EXPECT_LE(stalls["longest_still_ball_s"].get<double>(), 8.5);
  EXPECT_EQ(stalls["stalls_over_10s"], 0);
  EXPECT_TRUE(stalls["stalls"].is_array());
  EXPECT_EQ(stalls, results["processes"]["game_controller"]["status"]["stalls"]);
  const json& sim = results["processes"]["world_sim"]["status"];
  EXPECT_GT(sim["frame"].get<int>(), 300);
  // The world's fingerprint: a line for every frame from 0, the last chain on top of results.json.
  std::istringstream trace(read_text(run / "world.fingerprint"));
  std::string line;
  std::string last_chain;
  int frames = 0;
  while (std::getline(trace, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    int frame = -1;
    fields >> frame >> last_chain;
    ASSERT_EQ(frame, frames) << line;
    ++frames;
  }
  EXPECT_GT(frames, 300);
  ASSERT_TRUE(results["fingerprint"].is_object()) << results.dump();
  EXPECT_EQ(results["fingerprint"]["chain"], last_chain);
  EXPECT_EQ(results["fingerprint"]["frame"], frames - 1);
  auto same = spawn({(kBin / "fourlegs").string(), "compare", run.string(), run.string()}, temp.path() / "compare.txt");
  EXPECT_EQ(exit_code(same.wait(10s)), 0) << read_text(temp.path() / "compare.txt");
  EXPECT_NE(read_text(temp.path() / "compare.txt").find("the world agrees in all"), std::string::npos);
  // Whether the lock-step simulator ever went on without a robot is a timing check of the
  // optimised processes: Scenario.LockStepWaitsForEveryRobot (instrumented, ten processes on two
  // cores miss the barrier's 2 s now and then).
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
  EXPECT_EQ(shm_files(), shm_before) << "a process left shared-memory files behind";
}

// `fourlegs compare` on two hand-made traces: the first differing frame and part, the exit code.
TEST(Compare, NamesTheFirstFrameAndPartWhereTwoRunsDiffer) {
  TempDir temp;
  const std::string header = "# fourlegs world fingerprint 2\n";
  std::string zeros;  // game, delivery and the eight robot slots
  for (int part = 0; part < 10; ++part) zeros += " 0000000000000000";
  const auto frame_line = [&](int frame, const std::string& chain, const std::string& ball) {
    return std::to_string(frame) + " " + chain + " " + ball + " 0000000000000000 0000000000000000" + zeros + "\n";
  };
  const fs::path a = write_file(temp.path(), "a.fingerprint",
                                header + frame_line(0, "00000000000000a0", "0000000000000001") +
                                    frame_line(1, "00000000000000a1", "0000000000000001"));
  const fs::path b = write_file(temp.path(), "b.fingerprint",
                                header + frame_line(0, "00000000000000a0", "0000000000000001") +
                                    frame_line(1, "00000000000000b1", "0000000000000002"));
  auto differ = spawn({(kBin / "fourlegs").string(), "compare", a.string(), b.string()}, temp.path() / "out.txt");
  EXPECT_EQ(exit_code(differ.wait(10s)), 1);
  const std::string out = read_text(temp.path() / "out.txt");
  EXPECT_NE(out.find("first difference: frame 1 (0.03 s), after 1 identical frames"), std::string::npos) << out;
  EXPECT_NE(out.find("differs there: ball"), std::string::npos) << out;

  const fs::path broken = write_file(temp.path(), "broken.fingerprint", header + "1 nothing\n");
  auto refused = spawn({(kBin / "fourlegs").string(), "compare", a.string(), broken.string()}, temp.path() / "err.txt");
  EXPECT_EQ(exit_code(refused.wait(10s)), 2);
  EXPECT_NE(read_text(temp.path() / "err.txt").find("broken.fingerprint:2: expected 15 fields"), std::string::npos)
      << read_text(temp.path() / "err.txt");
}

TEST(Match, OneTeamWithFewerRobotsFromTheCommandLine) {
  TempDir temp;
  const auto config =
      write_config(temp.path(), "game: {half_duration_s: 2, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match =
      play_match(kBin, config, run, {"--team", "red", "--robots", "2", "--clock", "realtime", "--seed", "5"}, 60s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  const json& results = match.results;
  EXPECT_EQ(results["clock"], "realtime");
  EXPECT_EQ(results["seed"], 5);
  ASSERT_EQ(results["processes"].size(), 4u);
  EXPECT_TRUE(results["processes"].contains("robot_agent/red/2"));
  EXPECT_EQ(results["processes"]["robot_agent/red/1"]["status"]["teammates_heard"].value("2", 0) > 0, true);
}

TEST(Match, ACrashedAgentIsNamedAndTheLauncherFails) {
  TempDir temp;
  const auto config = write_config(
      temp.path(), "game: {half_duration_s: 60, halves: 1}\nteams: {blue: {robots: 2}, red: {robots: 2}}\n");
  const fs::path run = temp.path() / "run";
  auto launcher = spawn(match_command(kBin, config, run), temp.path() / "out.txt");
  // Wait until the agent is up, then kill it the hard way.
  const std::string victim = "--team red --player 2 --config " + (run / "config.yaml").string();
  std::vector<pid_t> pids;
  for (int i = 0; i < 500 && pids.empty(); ++i) {
    std::this_thread::sleep_for(20ms);
    pids = processes_mentioning(victim);
  }
  ASSERT_EQ(pids.size(), 1u);
  std::this_thread::sleep_for(1s);
  kill(pids[0], SIGKILL);
  EXPECT_EQ(exit_code(launcher.wait(30s)), 1);
  const json results = read_json(run / "results.json");
  EXPECT_EQ(results["outcome"], "failed");
  ASSERT_FALSE(results["failures"].empty());
  EXPECT_NE(results["failures"][0].get<std::string>().find("robot_agent/red/2 was killed by signal 9"),
            std::string::npos)
      << results["failures"].dump();
  EXPECT_EQ(results["processes"]["robot_agent/red/2"]["signal"], 9);
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

// results.json on a full disk (its temp file is /dev/full): the match fails and names the file,
// rather than printing "results:" over a file that is not there.
TEST(Match, ResultsThatCannotBeWrittenFailTheMatchAndAreNamed) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 1}, red: {robots: 1}}\n"
                                   "game: {half_duration_s: 2, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const fs::path run = temp.path() / "run";
  fs::create_directories(run);
  fs::create_symlink("/dev/full", run / "results.json.tmp");
  const PlayedMatch match = play_match(kBin, config, run, {"--no-video"}, 60s);
  EXPECT_EQ(match.exit_code, 1) << match.output;
  EXPECT_NE(match.output.find("FAILED: cannot write " + (run / "results.json").string() +
                              ": writing its temp file failed: No space left on device"),
            std::string::npos)
      << match.output;
  EXPECT_EQ(match.output.find("results: "), std::string::npos) << match.output;
  EXPECT_FALSE(fs::exists(run / "results.json"));
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

// A tmpfs of 64 KiB mounted for the test and unmounted whatever happens.
class TinyFileSystem {
 public:
  explicit TinyFileSystem(const fs::path& at) : at_(at) {
    fs::create_directories(at_);
    mounted_ = ::mount("tmpfs", at_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, "size=64k,mode=0755") == 0;
  }
  ~TinyFileSystem() {
    if (mounted_) ::umount2(at_.c_str(), MNT_DETACH);
  }
  TinyFileSystem(const TinyFileSystem&) = delete;
  TinyFileSystem& operator=(const TinyFileSystem&) = delete;
  bool mounted() const { return mounted_; }

 private:
  fs::path at_;
  bool mounted_ = false;
};

// A match on a file system that fills up: the status files, the journal, the fingerprint and
// results.json cannot all be written. The launcher exits non-zero and names every file that was
// lost; nothing is left as an empty file that looks like a result.
TEST(Match, AFullFileSystemFailsTheMatchAndNamesTheFilesLost) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a tiny tmpfs needs root; run the tests as root (CI does)";
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 1}}\n"
                                   "game: {half_duration_s: 4, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  TinyFileSystem tiny(temp.path() / "tiny");
  ASSERT_TRUE(tiny.mounted()) << "mount tmpfs: " << std::strerror(errno);
  const fs::path run = temp.path() / "tiny" / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--no-video"}, 90s);
  EXPECT_EQ(match.exit_code, 1) << match.output;
  std::vector<std::string> failed;
  std::istringstream lines(match.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("FAILED: ", 0) == 0) failed.push_back(line);
  }
  ASSERT_FALSE(failed.empty()) << match.output;
  for (const auto& line : failed) EXPECT_NE(line.find(run.string()), std::string::npos) << "names no file: " << line;
  EXPECT_NE(match.output.find("status"), std::string::npos) << match.output;
  EXPECT_EQ(match.output.find("results: "), std::string::npos) << "results.json was not written: " << match.output;
  for (const auto& entry : fs::directory_iterator(run)) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_TRUE(read_json(entry.path()).is_object()) << entry.path() << " is there but not a whole JSON file";
  }
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

// One match per domain: a second launcher given the domain of a running match refuses to start,
// and a simulator of another match (another match id) brought onto the domain is heard as such:
// no referee counts its frames, and the match plays on as if it were not there.
TEST(Match, AnotherMatchOnTheSameDomainIsRefusedOrIgnored) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "match: {clock: realtime}\n"
                                   "teams: {blue: {robots: 1}}\n"
                                   "game: {half_duration_s: 6, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const int domain = fourlegs::comms::pick_free_domain(static_cast<uint32_t>(getpid()) * 7919u);
  const fs::path run = temp.path() / "run";
  auto first = spawn(match_command(kBin, config, run, {"--domain", std::to_string(domain), "--no-video"}),
                     temp.path() / "first.txt");
  for (int i = 0; i < 500 && !fs::exists(run / "world_sim.status.json"); ++i) std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(fs::exists(run / "world_sim.status.json")) << read_text(temp.path() / "first.txt");

  auto second = spawn(match_command(kBin, config, temp.path() / "second", {"--domain", std::to_string(domain)}),
                      temp.path() / "second.txt");
  EXPECT_EQ(exit_code(second.wait(20s)), 2);
  const std::string refused = read_text(temp.path() / "second.txt");
  EXPECT_NE(refused.find("domain " + std::to_string(domain) + " is in use"), std::string::npos) << refused;
  EXPECT_FALSE(fs::exists(temp.path() / "second"));

  const auto intruder_config = write_file(temp.path(), "intruder.yaml", "match: {clock: realtime, id: intruder}\n");
  auto intruder = spawn({(kBin / "world_sim").string(), "--config", intruder_config.string(), "--domain",
                         std::to_string(domain), "--status-file", (temp.path() / "intruder.json").string()},
                        temp.path() / "intruder.txt");
  EXPECT_EQ(exit_code(first.wait(60s)), 0) << read_text(temp.path() / "first.txt");
  kill(intruder.pid, SIGTERM);
  EXPECT_EQ(exit_code(intruder.wait(10s)), 0);
  const json results = read_json(run / "results.json");
  const json& referee = results["processes"]["game_controller"]["status"]["match"];
  EXPECT_EQ(referee["id"], results["match_id"]);
  EXPECT_EQ(results["match_id"].get<std::string>().size(), 16u);
  EXPECT_GE(referee["other_match_participants"].get<int>(), 1) << referee.dump();
  EXPECT_GT(referee["other_match_samples_dropped"].get<int>(), 0) << referee.dump();
  // The intruder's clock never reached the game: 6 s of play, no more, and the game finished.
  EXPECT_EQ(results["final_state"]["state"], "FINISHED");
  const int playing_ms = results["controller"]["team_statistics"]["playing_ms"].get<int>();
  EXPECT_GE(playing_ms, 5900);
  EXPECT_LE(playing_ms, 6100);
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

TEST(Match, InterruptStopsEverythingAndLeavesNothingBehind) {
  TempDir temp;
  const auto config = write_config(temp.path(), "game: {half_duration_s: 600, halves: 2}\n");
  const fs::path run = temp.path() / "run";
  auto launcher = spawn(match_command(kBin, config, run), temp.path() / "out.txt");
  for (int i = 0; i < 500 && !fs::exists(run / "world_sim.status.json"); ++i) std::this_thread::sleep_for(20ms);
  std::this_thread::sleep_for(1s);
  kill(launcher.pid, SIGINT);
  EXPECT_EQ(exit_code(launcher.wait(15s)), 130);
  const json results = read_json(run / "results.json");
  EXPECT_EQ(results["outcome"], "interrupted");
  for (const auto& [name, process] : results["processes"].items()) {
    EXPECT_EQ(process["signal"], 0) << name << " had to be killed";
  }
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

TEST(Match, BadConfigIsRejectedBeforeAnythingStarts) {
  TempDir temp;
  const auto config = write_config(temp.path(), "teams: {blue: {robots: 9}}\n");
  auto launcher = spawn(match_command(kBin, config, temp.path() / "run"), temp.path() / "out.txt");
  EXPECT_EQ(exit_code(launcher.wait(10s)), 2);
  EXPECT_NE(read_text(temp.path() / "out.txt").find("teams.blue.robots"), std::string::npos);
  EXPECT_FALSE(fs::exists(temp.path() / "run"));
}

// Every bad command line exits 2 as the README says, not with CLI11's own codes (105 for a
// failed check, 109 for an unknown option), and --help exits 0.
TEST(Match, EveryBadCommandLineExits2) {
  TempDir temp;
  const std::string launcher = (kBin / "fourlegs").string();
  const std::vector<std::vector<std::string>> bad{
      {launcher, "match", temp.path().string()},                     // a folder for the config
      {launcher, "match", (temp.path() / "missing.yaml").string()},  // no such file
      {launcher, "match", "--half-secs", "0"},                       // out of range
      {launcher, "match", "--monitor", "port"},                      // not a port number
      {launcher, "replay", "/nonexistent.mcap", "--info"},           // no such log
      {launcher, "match", "--clock", "sometimes"},                   // not a clock
      {launcher, "match", "--no-such-option"},                       // unknown
      {launcher, "compare", temp.path().string()},                   // one run only
      {launcher},                                                    // no subcommand
      {launcher, "sweep", (temp.path() / "missing.yaml").string(), "--out", temp.path().string()},  // no plan
      {launcher, "sweep", temp.path().string()},                           // a folder for the plan, no --out
      {launcher, "sweep", "summary", (temp.path() / "nowhere").string()},  // no such folder
      {launcher, "sweep", "summary", temp.path().string()},                // a folder without sweep.json
      {launcher, "sweep", "--engine", "cloud"},                            // not an engine
      {launcher, "sweep", "--jobs", "0"},                                  // out of range
      {(kBin / "world_sim").string(), "--config", temp.path().string()},   // a shell, a folder
      {(kBin / "colour_calibrate").string(), "--images", "0"},             // the calibration tool
      {(kBin / "colour_calibrate").string(), "--no-such-option"},
  };
  for (const auto& argv : bad) {
    std::string line;
    for (const auto& arg : argv) line += arg + " ";
    SCOPED_TRACE(line);
    auto process = spawn(argv, temp.path() / "out.txt");
    EXPECT_EQ(exit_code(process.wait(10s)), 2) << read_text(temp.path() / "out.txt");
  }
  auto help = spawn({launcher, "match", "--help"}, temp.path() / "help.txt");
  EXPECT_EQ(exit_code(help.wait(10s)), 0);
  EXPECT_NE(read_text(temp.path() / "help.txt").find("--half-secs"), std::string::npos);
}

TEST(ProcessShell, EachProcessExitsWithinASecondOfSigterm) {
  TempDir temp;
  const auto config = write_config(temp.path(), "match: {domain_id: 0}\n");
  const std::vector<std::vector<std::string>> commands{
      {(kBin / "world_sim").string()},
      {(kBin / "game_controller").string()},
      {(kBin / "robot_agent").string(), "--team", "blue", "--player", "3"}};
  for (auto command : commands) {
    SCOPED_TRACE(command[0]);
    // A domain of its own, so this never joins another test's match.
    const int domain = 150 + static_cast<int>(getpid() % 60);
    command.insert(command.end(), {"--config", config.string(), "--domain", std::to_string(domain), "--status-file",
                                   (temp.path() / "status.json").string()});
    auto process = spawn(command, temp.path() / "out.txt");
    for (int i = 0; i < 250 && !fs::exists(temp.path() / "status.json"); ++i) std::this_thread::sleep_for(20ms);
    ASSERT_TRUE(fs::exists(temp.path() / "status.json")) << read_text(temp.path() / "out.txt");
    const auto start = std::chrono::steady_clock::now();
    kill(process.pid, SIGTERM);
    EXPECT_EQ(exit_code(process.wait(5s)), 0);
    EXPECT_LT(std::chrono::steady_clock::now() - start, 1s);
    fs::remove(temp.path() / "status.json");
  }
}

// A fingerprint trace that cannot be written (a full disk: /dev/full) is said in the simulator's
// status, not lost in silence.
TEST(WorldSim, ATraceThatCannotBeWrittenIsSaid) {
  TempDir temp;
  const auto config = write_config(temp.path(), "match: {domain_id: 0}\n");
  const int domain = 150 + static_cast<int>(getpid() % 60);
  const fs::path status_path = temp.path() / "status.json";
  auto sim = spawn({(kBin / "world_sim").string(), "--config", config.string(), "--domain", std::to_string(domain),
                    "--status-file", status_path.string(), "--fingerprint", "/dev/full"},
                   temp.path() / "out.txt");
  std::string error;
  for (int i = 0; i < 250 && error.empty(); ++i) {
    std::this_thread::sleep_for(20ms);
    const json status = read_json(status_path);
    if (status.is_object()) error = status["fingerprint"].value("trace_error", "");
  }
  kill(sim.pid, SIGTERM);
  EXPECT_EQ(exit_code(sim.wait(5s)), 0);
  EXPECT_EQ(error.rfind("cannot write /dev/full after frame 0", 0), 0u) << error << read_text(temp.path() / "out.txt");
}

TEST(ProcessShell, BadArgumentsAndConfigGetAClearErrorAndExitCode) {
  TempDir temp;
  const auto bad = write_config(temp.path(), "sim: {frame_timeout: 5}\n");
  auto process = spawn({(kBin / "world_sim").string(), "--config", bad.string()}, temp.path() / "out.txt");
  EXPECT_EQ(exit_code(process.wait(10s)), 2);
  EXPECT_NE(read_text(temp.path() / "out.txt").find("sim.frame_timeout"), std::string::npos);

  auto agent = spawn({(kBin / "robot_agent").string(), "--team", "green", "--player", "1"}, temp.path() / "out.txt");
  EXPECT_EQ(exit_code(agent.wait(10s)), 2);
  EXPECT_NE(read_text(temp.path() / "out.txt").find("--team"), std::string::npos);
}

TEST(Match, WritesAMatchVideoInGameTimeAndAFinalPicture) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 2}, red: {robots: 2}}\n"
                                   "game: {half_duration_s: 3, halves: 1, initial_s: 1, ready_s: 1, set_s: 1}\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {}, 60s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  const json& results = match.results;
  ASSERT_TRUE(results.is_object());
  const json& video = results["video"];
  ASSERT_TRUE(video.is_object()) << results.dump();
  ASSERT_EQ(video["path"], (run / "match.avi").string()) << video.dump();
  ASSERT_GT(fs::file_size(run / "match.avi"), 0u);
  cv::VideoCapture capture((run / "match.avi").string());
  ASSERT_TRUE(capture.isOpened());
  const double frames = capture.get(cv::CAP_PROP_FRAME_COUNT);
  EXPECT_GT(frames, 0.0);
  EXPECT_EQ(frames, video["frames_written"].get<double>());
  // About 6 s of game time at 10 frames per second of it, whatever the wall time was.
  EXPECT_GT(video["frames_written"].get<int>() + video["frames_dropped"].get<int>(), 40) << video.dump();
  cv::Mat first;
  ASSERT_TRUE(capture.read(first));

  ASSERT_EQ(results["snapshot"]["path"], (run / "final.png").string()) << results["snapshot"].dump();
  const cv::Mat picture = cv::imread((run / "final.png").string());
  ASSERT_FALSE(picture.empty());
  EXPECT_EQ(picture.size(), first.size());
  EXPECT_EQ(picture.size(), cv::Size(448, 704));

  // --no-video: no video, still the final picture.
  const fs::path quiet = temp.path() / "quiet";
  const auto command =
      match_command(kBin, config, quiet, {"--team", "blue", "--robots", "1", "--half-secs", "1", "--no-video"});
  auto quiet_launcher = spawn(command, temp.path() / "quiet.txt");
  ASSERT_EQ(exit_code(quiet_launcher.wait(60s)), 0) << read_text(temp.path() / "quiet.txt");
  const json quiet_results = read_json(quiet / "results.json");
  EXPECT_TRUE(quiet_results["video"]["path"].is_null()) << quiet_results["video"].dump();
  EXPECT_FALSE(fs::exists(quiet / "match.avi"));
  EXPECT_FALSE(cv::imread((quiet / "final.png").string()).empty());
}

}  // namespace

namespace {

// DESIGN.md: in lock-step a robot that does not answer is frozen and the run goes on; a robot
// process that dies never stops the simulator.
TEST(WorldSim, ARobotThatDiesNeverStopsTheSimulator) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 2}}\n"
                                   "sim: {frame_timeout_ms: 100}\n");
  const int domain = 100 + static_cast<int>(getpid() % 50);
  const auto common = std::vector<std::string>{"--config", config.string(), "--domain", std::to_string(domain)};
  auto command_of = [&](std::vector<std::string> argv, const std::string& status) {
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), {"--status-file", (temp.path() / status).string()});
    return argv;
  };
  auto sim = spawn(command_of({(kBin / "world_sim").string()}, "sim.json"), temp.path() / "sim.txt");
  auto blue1 = spawn(command_of({(kBin / "robot_agent").string(), "--team", "blue", "--player", "1"}, "b1.json"),
                     temp.path() / "b1.txt");
  auto blue2 = spawn(command_of({(kBin / "robot_agent").string(), "--team", "blue", "--player", "2"}, "b2.json"),
                     temp.path() / "b2.txt");
  auto frame_of_sim = [&] {
    const json status = read_json(temp.path() / "sim.json");
    return status.is_object() ? status["frame"].get<int64_t>() : int64_t{-1};
  };
  for (int i = 0; i < 500 && frame_of_sim() < 30; ++i) std::this_thread::sleep_for(20ms);
  ASSERT_GE(frame_of_sim(), 30) << read_text(temp.path() / "sim.txt");

  kill(blue2.pid, SIGKILL);
  blue2.wait(5s);
  std::this_thread::sleep_for(1500ms);
  const int64_t after_kill = frame_of_sim();
  std::this_thread::sleep_for(1500ms);
  const json status = read_json(temp.path() / "sim.json");
  EXPECT_GT(status["frame"].get<int64_t>(), after_kill + 5) << "the simulator stopped stepping";
  EXPECT_GE(status["frozen_events"].get<int>(), 1);
  EXPECT_EQ(status["frozen_now"], 1);

  kill(blue1.pid, SIGTERM);
  kill(sim.pid, SIGTERM);
  EXPECT_EQ(exit_code(blue1.wait(5s)), 0);
  EXPECT_EQ(exit_code(sim.wait(5s)), 0);
}

}  // namespace

namespace {

// Issue 4: kill -9 the controller mid-game, restart it, and the game goes on from the journal.
TEST(GameController, AKilledControllerResumesTheGameFromItsJournal) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "match: {clock: realtime}\n"
                                   "teams: {blue: {robots: 1}}\n"
                                   "game: {half_duration_s: 60, halves: 2, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const int domain = 60 + static_cast<int>(getpid() % 30);
  auto command_of = [&](std::vector<std::string> argv, const std::string& status) {
    argv.insert(argv.end(), {"--config", config.string(), "--domain", std::to_string(domain), "--status-file",
                             (temp.path() / status).string()});
    return argv;
  };
  const std::string journal = (temp.path() / "gc.journal").string();
  const auto controller_command = command_of({(kBin / "game_controller").string(), "--journal", journal}, "gc.json");
  auto sim = spawn(command_of({(kBin / "world_sim").string()}, "sim.json"), temp.path() / "sim.txt");
  auto controller = spawn(controller_command, temp.path() / "gc1.txt");
  auto gc_status = [&] { return read_json(temp.path() / "gc.json"); };
  auto playing_for = [&](int seconds_played) {
    const json status = gc_status();
    return status.is_object() && status["state"] == "PLAYING" &&
           status["secs_remaining"].get<int>() <= 60 - seconds_played;
  };
  for (int i = 0; i < 500 && !playing_for(3); ++i) std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(playing_for(3)) << read_text(temp.path() / "gc1.txt");

  kill(controller.pid, SIGKILL);
  controller.wait(5s);
  const json before = gc_status();
  fs::remove(temp.path() / "gc.json");
  auto restart_command = controller_command;
  restart_command.emplace_back("--resume");  // as the launcher restarts it
  auto restarted = spawn(restart_command, temp.path() / "gc2.txt");
  for (int i = 0; i < 250 && !gc_status().is_object(); ++i) std::this_thread::sleep_for(20ms);
  const json after = gc_status();
  ASSERT_TRUE(after.is_object()) << read_text(temp.path() / "gc2.txt");
  EXPECT_EQ(after["resumed_from_journal"], true);
  EXPECT_EQ(after["journal_damage"], "");
  EXPECT_EQ(after["state"], "PLAYING");
  EXPECT_EQ(after["first_half"], true);
  EXPECT_EQ(after["score"], before["score"]);
  // The game clock goes on from where it was, not from the start of the half.
  EXPECT_LE(after["secs_remaining"].get<int>(), before["secs_remaining"].get<int>() + 1);
  EXPECT_GE(after["secs_remaining"].get<int>(), before["secs_remaining"].get<int>() - 2);
  EXPECT_GE(after["revision"].get<int>(), before["revision"].get<int>());

  kill(restarted.pid, SIGTERM);
  kill(sim.pid, SIGTERM);
  EXPECT_EQ(exit_code(restarted.wait(5s)), 0);
  EXPECT_EQ(exit_code(sim.wait(5s)), 0);
}

// A restarted controller (--resume) whose journal is gone cannot go on with the game: it fails
// naming the journal instead of starting a new game; --resume without a journal is a bad
// command line.
TEST(GameController, ARestartWithoutItsJournalFailsAndNamesIt) {
  TempDir temp;
  const auto config = write_config(temp.path(), "match: {domain_id: 0}\n");
  const std::string journal = (temp.path() / "gone.journal").string();
  const int domain = 150 + static_cast<int>(getpid() % 60);
  const std::vector<std::string> base{(kBin / "game_controller").string(),
                                      "--config",
                                      config.string(),
                                      "--domain",
                                      std::to_string(domain),
                                      "--status-file",
                                      (temp.path() / "gc.json").string()};
  auto with = [&](std::vector<std::string> extra) {
    auto argv = base;
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
  };
  auto restarted = spawn(with({"--journal", journal, "--resume"}), temp.path() / "out.txt");
  EXPECT_EQ(exit_code(restarted.wait(10s)), 1);
  const std::string said = read_text(temp.path() / "out.txt");
  EXPECT_NE(said.find(journal), std::string::npos) << said;
  EXPECT_NE(said.find("does not exist"), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(journal)) << "no new game was started";
  auto no_journal = spawn(with({"--resume"}), temp.path() / "out2.txt");
  EXPECT_EQ(exit_code(no_journal.wait(10s)), 2) << read_text(temp.path() / "out2.txt");
}

}  // namespace

namespace {

// Issue 4: a scripted game end to end through the launcher; its expects decide the outcome.
TEST(ScriptedMatch, ExpectsThatHoldPassAndTheMatchSucceeds) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 2}, red: {robots: 2}}\n"
                                   "game: {half_duration_s: 20, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const fs::path script = temp.path() / "game.gcs";
  std::ofstream(script) << "# a short scripted game\n"
                           "at 0:02 goal blue\n"
                           "expect \"blue leads\" score is 1-0 within 3s\n"
                           "penalise red 2 ball_holding\n"
                           "expect penalty of red 2 is ball_holding within 2s\n"
                           "after 1s unpenalise red 2\n"
                           "expect penalty of red 2 is none within 2s\n"
                           // The game ends here: a goal from play in the rest of the half would
                           // change the score this test checks.
                           "finish\n";
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--script", script.string(), "--no-video"}, 120s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  const json& results = match.results;
  EXPECT_EQ(results["script"]["finished"], true);
  EXPECT_EQ(results["script"]["failed"], false);
  ASSERT_EQ(results["script"]["results"].size(), 3u) << results["script"].dump();
  EXPECT_EQ(results["final_state"]["score"]["blue"], 1);
  EXPECT_TRUE(fs::exists(run / "script.gcs"));
}

// READY as in 2005: after a goal the robots walk to their kick-off positions by themselves,
// the referee calls SET once they are all there and places by hand only those that are not
// in place at the READY limit, and counts both in results.json.
TEST(ScriptedMatch, AfterAGoalTheRobotsWalkToTheirKickOffPositions) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 4}, red: {robots: 4}}\n"
                                   "game: {half_duration_s: 60, halves: 1, initial_s: 0, set_s: 1}\n");
  const fs::path script = temp.path() / "game.gcs";
  std::ofstream(script) << "at 0:20 goal blue\n"
                           "expect state is ready within 1s\n"
                           "wait until state is set within 50s\n"
                           "finish\n";
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--script", script.string(), "--no-video"}, 240s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  const json& statistics = match.results["controller"]["team_statistics"];
  int robots = 0;
  int placed = 0;
  for (const char* team : {"blue", "red"}) {
    const json& kick_off = statistics[team]["kick_off_positions"];
    ASSERT_TRUE(kick_off.is_object()) << statistics.dump();
    robots += kick_off["robots"].get<int>();
    placed += kick_off["placed"].get<int>();
  }
  // Every robot on the field is judged once; a penalised one is off the field and is not (the
  // baseline's robots are called often: two were off in the sanitizer build's run).
  EXPECT_GE(robots, 4) << statistics.dump();
  EXPECT_LE(robots, 8) << "one READY is judged, once per robot";
  // The target is 90 % (evaluation_bench measures it over whole matches); one READY may lose
  // a mislocalised robot or two.
  EXPECT_LE(placed, 2) << statistics.dump();
  const std::string log = read_text(run / "game_controller.log");
  if (placed == 0) {
    EXPECT_NE(log.find("READY -> SET: every robot is in its kick-off position"), std::string::npos) << log;
  } else {
    EXPECT_NE(log.find("was not in its kick-off position at the READY limit"), std::string::npos) << log;
    EXPECT_NE(log.find("READY -> SET: the READY limit of 45 s is over"), std::string::npos) << log;
  }
}

TEST(ScriptedMatch, AFailedExpectFailsTheMatchAndSaysWhy) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 1}}\n"
                                   "game: {half_duration_s: 10, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const fs::path script = temp.path() / "game.gcs";
  std::ofstream(script) << "at 0:01 goal red\nexpect score red == 5 within 2s\n";
  const auto command = match_command(kBin, config, temp.path() / "run", {"--script", script.string(), "--no-video"});
  auto launcher = spawn(command, temp.path() / "out.txt");
  EXPECT_EQ(exit_code(launcher.wait(120s)), 1);
  const std::string out = read_text(temp.path() / "out.txt");
  EXPECT_NE(out.find("FAIL line 2"), std::string::npos) << out;
  const json results = read_json(temp.path() / "run" / "results.json");
  EXPECT_EQ(results["script"]["failed"], true);
}

TEST(ScriptedMatch, AScriptThatDoesNotParseRunsNothing) {
  TempDir temp;
  const auto config = write_config(temp.path(), "teams: {blue: {robots: 1}}\n");
  const fs::path script = temp.path() / "bad.gcs";
  std::ofstream(script) << "goal green\n";
  const auto command = match_command(kBin, config, temp.path() / "run", {"--script", script.string()});
  auto launcher = spawn(command, temp.path() / "out.txt");
  EXPECT_EQ(exit_code(launcher.wait(20s)), 2);
  EXPECT_NE(read_text(temp.path() / "out.txt").find("bad.gcs:1:6"), std::string::npos)
      << read_text(temp.path() / "out.txt");
  EXPECT_FALSE(fs::exists(temp.path() / "run"));
}

// A kill or restart of a robot the config leaves out would only fail in the middle of the match:
// the launcher names each such line and starts nothing.
TEST(ScriptedMatch, AKillOfARobotNotInTheMatchIsRefusedBeforeAnythingStarts) {
  TempDir temp;
  const auto config = write_config(temp.path(), "teams: {blue: {robots: 2}}\n");
  const fs::path script = temp.path() / "absent.gcs";
  std::ofstream(script) << "play\nat 0:05 kill blue 3\nrestart blue 2\nafter 1s restart red 1\n";
  const auto command = match_command(kBin, config, temp.path() / "run", {"--script", script.string()});
  auto launcher = spawn(command, temp.path() / "out.txt");
  EXPECT_EQ(exit_code(launcher.wait(20s)), 2);
  const std::string said = read_text(temp.path() / "out.txt");
  EXPECT_NE(said.find("absent.gcs:2:1: 'at 0:05 kill blue 3': blue 3 does not take part in this match "
                      "(teams.blue.robots is 2)"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("absent.gcs:4:1: 'after 1s restart red 1': red 1 does not take part in this match (no red team)"),
            std::string::npos)
      << said;
  EXPECT_EQ(said.find("restart blue 2"), std::string::npos) << "blue 2 plays: " << said;
  EXPECT_FALSE(fs::exists(temp.path() / "run"));
}

}  // namespace

namespace {

bool write_all(int fd, const std::string& text) { return write(fd, text.data(), text.size()) == ssize_t(text.size()); }

// Issue 4 item 7: commands typed during a match run at once; a bad line is reported with its
// line and column and counted; end of input ends the console, not the match.
TEST(Console, CommandsTypedIntoARunningMatchTakeEffect) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 1}}\n"
                                   "game: {half_duration_s: 60, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const fs::path run = temp.path() / "run";
  const auto command = match_command(kBin, config, run, {"--console", "--no-video"});
  int console = -1;
  auto launcher = spawn(command, temp.path() / "out.txt", false, &console);
  ASSERT_GE(console, 0);
  auto playing = [&] {
    const json status = read_json(run / "game_controller.status.json");
    return status.is_object() && status["state"] == "PLAYING";
  };
  for (int i = 0; i < 1500 && !playing(); ++i) std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(playing()) << read_text(temp.path() / "out.txt");
  // The last line, a 5 kB comment ending in a command, is refused whole: its tail never runs.
  EXPECT_TRUE(write_all(console, "goal red\n\ngoal grn\n# a comment\nexpect score is 0-1 within 2s\n# " +
                                     std::string(5000, 'a') + " goal blue\n"));
  close(console);  // end of input: the match goes on to its end

  EXPECT_EQ(exit_code(launcher.wait(120s)), 0) << read_text(temp.path() / "out.txt");
  const json results = read_json(run / "results.json");
  ASSERT_TRUE(results.is_object());
  EXPECT_EQ(results["final_state"]["state"], "FINISHED");
  EXPECT_EQ(results["final_state"]["score"]["red"], 1);
  EXPECT_EQ(results["final_state"]["score"]["blue"], 0);
  const json& console_status = results["processes"]["game_controller"]["status"]["console"];
  ASSERT_TRUE(console_status.is_object()) << results["processes"]["game_controller"].dump();
  EXPECT_EQ(console_status["lines"], 6);
  EXPECT_EQ(console_status["commands"], 2);
  EXPECT_EQ(console_status["errors"], 2);
  EXPECT_EQ(console_status["end_of_input"], true);
  EXPECT_EQ(console_status["last_error"].get<std::string>().rfind("console:6:1: the line has 5012 characters", 0), 0u)
      << console_status.dump();
  ASSERT_EQ(console_status["results"].size(), 1u);
  EXPECT_EQ(console_status["results"][0]["text"].get<std::string>().rfind("PASS line 5", 0), 0u)
      << console_status.dump();
  EXPECT_EQ(console_status["results"][0]["verdict"], "pass");
  EXPECT_EQ(console_status["results"][0]["line"], 5);
  const std::string out = read_text(temp.path() / "out.txt");
  EXPECT_NE(out.find("console:3:6"), std::string::npos) << "the launcher shows the error to the user:\n" << out;
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

TEST(Console, AControllerWithAConsoleStillEndsAtOnceOnSigterm) {
  TempDir temp;
  const auto config = write_config(temp.path(), "match: {domain_id: 0}\n");
  const int domain = 210 + static_cast<int>(getpid() % 20);
  int console = -1;
  auto controller = spawn({(kBin / "game_controller").string(), "--console", "--config", config.string(), "--domain",
                           std::to_string(domain), "--status-file", (temp.path() / "status.json").string()},
                          temp.path() / "out.txt", false, &console);
  for (int i = 0; i < 250 && !fs::exists(temp.path() / "status.json"); ++i) std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(fs::exists(temp.path() / "status.json")) << read_text(temp.path() / "out.txt");
  EXPECT_TRUE(write_all(console, "goal bl"));  // half a line, and stdin stays open
  const auto start = std::chrono::steady_clock::now();
  kill(controller.pid, SIGTERM);
  EXPECT_EQ(exit_code(controller.wait(5s)), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 1s);
  close(console);
}

fs::path write_script(const fs::path& dir, const std::string& text) { return write_file(dir, "game.gcs", text); }

// Issue 4 item 6: the launcher carries out the script's kill and restart of a robot; the
// restarted robot learns the game at once and is heard again.
TEST(ScriptedMatch, AKilledRobotIsRestartedByTheLauncher) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 2}}\n"
                                   // Lock-step: the world waits for the restarted process at the
                                   // frame after the restart (docs/determinism.md), so the deadline
                                   // below is game time only.
                                   "game: {half_duration_s: 20, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const auto script = write_script(temp.path(),
                                   "expect \"both up\" alive of blue 2 and alive of blue 1 within 5s\n"
                                   "at 0:02 kill blue 2\n"
                                   "expect \"blue 2 is gone\" not alive of blue 2 within 5s\n"
                                   "expect \"blue 1 plays on\" alive of blue 1 within 1s\n"
                                   "restart blue 2\n"
                                   "expect \"blue 2 is back\" alive of blue 2 within 1s\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--script", script.string(), "--no-video"}, 120s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  const json& results = match.results;
  EXPECT_EQ(results["script"]["failed"], false) << results["script"].dump();
  EXPECT_EQ(results["script"]["results"].size(), 4u) << results["script"].dump();
  EXPECT_TRUE(results["failures"].empty()) << results["failures"].dump();
  const json& robot = results["processes"]["robot_agent/blue/2"];
  EXPECT_EQ(robot["scripted_kills"], 1);
  EXPECT_EQ(robot["restarts"], 1);
  EXPECT_EQ(robot["exit_code"], 0) << "the restarted robot stopped cleanly at the end";
  EXPECT_EQ(robot["status"]["last_game_state"], 4) << "the restarted robot followed the game to its end";
  EXPECT_EQ(results["processes"]["robot_agent/blue/1"]["restarts"], 0);
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

// Fast DDS's lock files in /dev/shm that no living process holds: what a process that died
// left (the match test's own leftovers; another test's living participants hold theirs).
std::vector<std::string> unheld_shared_memory_locks(const std::set<std::string>& before) {
  std::vector<std::string> unheld;
  for (const auto& name : shm_files()) {
    if (before.contains(name) || !name.starts_with("fastrtps_")) continue;
    if (!name.ends_with("_el") && !name.ends_with("_sl")) continue;
    const int fd = ::open(("/dev/shm/" + name).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) unheld.push_back(name);
    ::close(fd);
  }
  return unheld;
}

// Fast DDS's port files that no listener's lock file guards, new since `before`.
std::vector<std::string> orphaned_ports(const std::set<std::string>& before) {
  const auto files = shm_files();
  std::vector<std::string> orphans;
  for (const auto& name : files) {
    if (before.contains(name) || !name.starts_with("fastrtps_port") || name.find('_', 9) != std::string::npos) continue;
    if (!files.contains(name + "_el") && !files.contains(name + "_sl")) orphans.push_back(name);
  }
  return orphans;
}

// match.shared_memory: the processes talk by Fast DDS's shared memory as well, and a robot killed
// with SIGKILL leaves its segment and port in /dev/shm (Fast DDS cannot remove them); the
// launcher removes such leftovers when the match ends and counts them in results.json.
TEST(ScriptedMatch, WithSharedMemoryAKilledRobotLeavesNothingBehind) {
  TempDir temp;
  const auto before = shm_files();
  const auto config = write_config(temp.path(),
                                   "match: {shared_memory: true}\n"
                                   "teams: {blue: {robots: 2}}\n"
                                   "game: {half_duration_s: 12, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const auto script = write_script(temp.path(), "at 0:02 kill blue 2\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--script", script.string(), "--no-video"}, 120s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  const json& results = match.results;
  EXPECT_EQ(results["final_state"]["state"], "FINISHED");
  const json& shared_memory = results["shared_memory"];
  EXPECT_EQ(shared_memory["on"], true) << shared_memory.dump();
  EXPECT_GE(shared_memory["at_end"]["zombie_segments_removed"].get<int>(), 1) << shared_memory.dump();
  EXPECT_EQ(shared_memory["at_end"]["failed_removals"], 0) << shared_memory.dump();
  EXPECT_EQ(results["processes"]["robot_agent/blue/2"]["scripted_kills"], 1);
  EXPECT_GT(results["processes"]["robot_agent/blue/1"]["status"]["frames"].get<int>(), 100)
      << "the match played by shared memory";
  EXPECT_TRUE(unheld_shared_memory_locks(before).empty()) << "a dead process's files are left in /dev/shm";
  EXPECT_TRUE(orphaned_ports(before).empty()) << "ports without a listener are left in /dev/shm";
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

// Network faults from a script go out on net/faults and act beneath DDS (docs/faults.md): a
// robot partitioned from its team stops hearing its teammates and they stop hearing it, as the
// `missing` each announces shows; after `net heal` they hear each other again.
// Real time, a total loss on every link for 3 s: no world frame reaches the referee, whose clock
// stops with them. The heal runs on the script's wall clock all the same, the referee holds the
// game clock while blind (and says so), and the half is 10 s of play, not more.
TEST(ScriptedMatch, ATotalLossHealsOnTimeAndTheBlindRefereeHoldsTheClock) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "match: {clock: realtime, fault_injection: true}\n"
                                   "teams: {blue: {robots: 1}}\n"
                                   "game: {half_duration_s: 10, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const auto script = write_script(temp.path(),
                                   "at 0:02 net loss 1\n"
                                   "after 3s net heal\n"
                                   "expect \"heard again\" alive of blue 1 within 5s\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--script", script.string(), "--no-video"}, 90s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  EXPECT_EQ(match.results["script"]["failed"], false) << match.results["script"].dump();
  EXPECT_EQ(match.results["final_state"]["state"], "FINISHED");
  const json& controller = match.results["controller"];
  EXPECT_GE(controller["blind"]["periods"].get<int>(), 1) << controller.dump();
  EXPECT_GE(controller["blind"]["held_ms"].get<int>(), 1000) << controller.dump();
  const int playing_ms = controller["team_statistics"]["playing_ms"].get<int>();
  EXPECT_GE(playing_ms, 9800) << controller.dump();
  EXPECT_LE(playing_ms, 10200) << controller.dump();
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

// Lock-step: a controller frozen for 2 s (SIGSTOP) slows the match and skips nothing: the world
// waits for its answer, and the referee judges every frame (no freeze of its own).
TEST(Match, InLockStepAStoppedControllerSlowsTheMatchAndSkipsNothing) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 1}}\n"
                                   "game: {half_duration_s: 60, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const fs::path run = temp.path() / "run";
  auto launcher = spawn(match_command(kBin, config, run, {"--no-video"}), temp.path() / "out.txt");
  auto playing = [&] {
    const json status = read_json(run / "game_controller.status.json");
    return status.is_object() && status["state"] == "PLAYING" && status["secs_remaining"].get<int>() < 58;
  };
  for (int i = 0; i < 1000 && !playing(); ++i) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(playing()) << read_text(temp.path() / "out.txt");
  const auto controller = processes_mentioning((run / "game_controller.journal").string());
  ASSERT_EQ(controller.size(), 1u);
  kill(controller[0], SIGSTOP);
  std::this_thread::sleep_for(2s);
  kill(controller[0], SIGCONT);
  EXPECT_EQ(exit_code(launcher.wait(90s)), 0) << read_text(temp.path() / "out.txt");
  const json results = read_json(run / "results.json");
  const json& sim = results["processes"]["world_sim"]["status"];
  EXPECT_GE(sim["controller_waits"].get<int>(), 1) << sim.dump();
  EXPECT_GE(sim["controller_wait_ms"].get<int>(), 1500) << sim.dump();
  EXPECT_EQ(sim["frozen_events"], 0);
  EXPECT_EQ(results["controller"]["freezes"], 0) << "the world never went on without the referee";
  EXPECT_EQ(results["final_state"]["state"], "FINISHED");
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

TEST(ScriptedMatch, APartitionedRobotIsMissedByItsTeamUntilHealed) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "match: {fault_injection: true}\n"
                                   "teams: {blue: {robots: 4}}\n"
                                   "game: {half_duration_s: 60, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const auto script =
      write_script(temp.path(),
                   "expect \"all heard\" missing of blue 3 is none and missing of blue 2 is none within 10s\n"
                   "net partition blue 2 from blue\n"
                   // Lock-step: a teammate is missed 45 frames (1.5 s) after its last message
                   // of the 5-frame cadence, in every run alike; no margin for delivery.
                   "expect \"blue 3 misses blue 2\" missing of blue 3 is blue 2 within 2s\n"
                   "expect \"blue 2 misses its team\" missing of blue 2 is blue 1 3 4 within 2s\n"
                   "net heal\n"
                   "expect \"healed\" missing of blue 3 is none and missing of blue 2 is none within 1s\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--script", script.string(), "--no-video"}, 120s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  const json& results = match.results;
  EXPECT_EQ(results["script"]["failed"], false) << results["script"].dump();
  EXPECT_EQ(results["script"]["results"].size(), 4u) << results["script"].dump();
  const json& faults = results["processes"]["robot_agent/blue/3"]["status"]["faults"];
  EXPECT_EQ(faults["enabled"], true) << faults.dump();
  EXPECT_GT(faults["dropped_partition"].get<int>(), 0) << faults.dump();
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

// Item 6: the simulator is the clock; the launcher restarts it and the game goes on (the
// controller keeps its game time across the new simulator's clock starting at 0).
TEST(ScriptedMatch, AKilledSimulatorIsRestartedAndTheGameGoesOn) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 1}}\n"
                                   "game: {half_duration_s: 20, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const auto script = write_script(temp.path(),
                                   "at 0:02 kill sim\n"
                                   "after 1s restart sim\n"
                                   "expect \"blue 1 answers the new simulator\" alive of blue 1 within 10s\n"
                                   "at 0:06 goal blue\n"
                                   "expect score is 1-0 within 2s\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--script", script.string(), "--no-video"}, 120s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  const json& results = match.results;
  EXPECT_EQ(results["script"]["failed"], false) << results["script"].dump();
  EXPECT_EQ(results["final_state"]["state"], "FINISHED");
  EXPECT_EQ(results["processes"]["world_sim"]["scripted_kills"], 1);
  EXPECT_EQ(results["processes"]["world_sim"]["restarts"], 1);
  const json& sim = results["processes"]["world_sim"]["status"];
  // The new simulator's clock started at 0 and ran the rest of the half (18 s at 30 Hz).
  EXPECT_GT(sim["frame"].get<int>(), 400) << sim.dump();
  EXPECT_EQ(sim["frozen_events"], 0) << "blue 1 answered every frame of the new simulator";
  EXPECT_EQ(results["processes"]["game_controller"]["restarts"], 0);
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

// Item 6: `stall sim D` stops the simulator for D of wall time (sim/control SIM_PAUSE, then
// SIM_RESUME), and the game goes on afterwards.
TEST(ScriptedMatch, AStalledSimulatorStandsStillForTheWallTimeGiven) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 1}}\n"
                                   "game: {half_duration_s: 10, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const auto script = write_script(temp.path(), "at 0:02 stall sim 2s\n");
  const fs::path run = temp.path() / "run";
  const auto command = match_command(kBin, config, run, {"--script", script.string(), "--no-video"});
  auto launcher = spawn(command, temp.path() / "out.txt");
  // Watch the simulator's status while the match runs: paused, and its frame standing still.
  std::optional<std::chrono::steady_clock::time_point> paused_since;
  std::chrono::steady_clock::duration paused_for{};
  int64_t paused_frame = -1;
  bool frame_moved_while_paused = false;
  int status = 0;
  for (int i = 0; i < 6000; ++i) {
    if (waitpid(launcher.pid, &status, WNOHANG) == launcher.pid) break;
    const json sim = read_json(run / "world_sim.status.json");
    if (sim.is_object() && sim.value("paused", false)) {
      if (!paused_since) {
        paused_since = std::chrono::steady_clock::now();
        paused_frame = sim["frame"].get<int64_t>();
      }
      if (sim["frame"].get<int64_t>() != paused_frame) frame_moved_while_paused = true;
      paused_for = std::chrono::steady_clock::now() - *paused_since;
    }
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_TRUE(WIFEXITED(status)) << read_text(temp.path() / "out.txt");
  EXPECT_EQ(exit_code(status), 0) << read_text(temp.path() / "out.txt");
  ASSERT_TRUE(paused_since) << "the simulator never reported a pause";
  // Its status is written every 0.5 s while paused, so the pause seen is at least 2 - 0.5 - 0.5 s.
  EXPECT_GE(paused_for, 1s);
  EXPECT_LE(paused_for, 3s);
  EXPECT_FALSE(frame_moved_while_paused);
  const json results = read_json(run / "results.json");
  EXPECT_EQ(results["final_state"]["state"], "FINISHED");
  EXPECT_EQ(results["processes"]["world_sim"]["status"]["paused"], false);
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

// Items 4 and 6: the script kills the controller mid-game; the launcher restarts it; it resumes
// the game and the script from its journal: no goal counted twice, no result lost.
TEST(ScriptedMatch, AKilledControllerGoesOnWithTheScriptWhereItWas) {
  TempDir temp;
  const auto config = write_config(temp.path(),
                                   "teams: {blue: {robots: 1}}\n"
                                   "game: {half_duration_s: 30, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const auto script = write_script(temp.path(),
                                   "at 0:02 goal blue\n"
                                   "expect \"one goal\" score is 1-0 within 2s\n"
                                   "at 0:03 kill controller\n"
                                   "after 1s restart controller\n"
                                   "expect \"still one goal\" score is 1-0 within 3s\n"
                                   "at 0:08 goal red\n"
                                   "expect score is 1-1 within 3s\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--script", script.string(), "--no-video"}, 120s);
  ASSERT_EQ(match.exit_code, 0) << match.output;
  const json& results = match.results;
  EXPECT_EQ(results["final_state"]["score"]["blue"], 1);
  EXPECT_EQ(results["final_state"]["score"]["red"], 1);
  const json& controller = results["processes"]["game_controller"];
  EXPECT_EQ(controller["scripted_kills"], 1);
  EXPECT_EQ(controller["restarts"], 1);
  EXPECT_EQ(controller["status"]["resumed_from_journal"], true);
  EXPECT_EQ(controller["status"]["script"]["lines_resumed_from_journal"], 4) << controller.dump();
  ASSERT_EQ(results["script"]["results"].size(), 3u) << results["script"].dump();
  EXPECT_EQ(results["script"]["results"][0]["text"].get<std::string>().rfind("PASS line 2 'one goal'", 0), 0u);
  EXPECT_EQ(results["script"]["results"][0]["verdict"], "pass");
  EXPECT_EQ(results["script"]["results"][0]["line"], 2);
  EXPECT_EQ(results["script"]["results"][1]["text"].get<std::string>().rfind("PASS line 5 'still one goal'", 0), 0u);
  EXPECT_EQ(results["script"]["failed"], false);
  // Both instances count: the first wrote its status just before asking for its own kill, at
  // 3 s of play, and the whole half's 30 s of play are in the totals.
  ASSERT_EQ(controller["earlier_instances"].size(), 1u);
  const auto first_ms = controller["earlier_instances"][0]["team_statistics"]["playing_ms"].get<int>();
  EXPECT_GE(first_ms, 2900) << controller["earlier_instances"][0]["team_statistics"].dump();
  EXPECT_LE(first_ms, 3100);
  const json& totals = results["controller"];
  EXPECT_EQ(totals["instances"], 2);
  EXPECT_EQ(totals["team_statistics"]["playing_ms"].get<int>(),
            first_ms + controller["status"]["team_statistics"]["playing_ms"].get<int>());
  EXPECT_GE(totals["team_statistics"]["playing_ms"].get<int>(), 29900) << totals.dump();
  EXPECT_EQ(totals["decisions"].get<int>(),
            controller["earlier_instances"][0]["decisions"].get<int>() + controller["status"]["decisions"].get<int>());
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

}  // namespace
