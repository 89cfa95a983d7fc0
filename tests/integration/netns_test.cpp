// Separate hosts (docs/faults.md "Separate hosts: network namespaces"): the launcher puts every
// robot in its own network namespace behind a bridge, and the controller's net commands become
// nftables rules there, so faults act in a real kernel network stack. These tests need root
// (CAP_NET_ADMIN, CAP_SYS_ADMIN) and the ip and nft commands; without them they skip and say why.
// The launch helpers are tests/support/launch.hpp's.

#include "support/launch.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <linux/capability.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using json = nlohmann::json;

using fourlegs::testing::kBin;
const fs::path kNetnsDir = "/run/netns";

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

// The named namespaces (`ip netns list`) whose name starts with `prefix`.
std::vector<std::string> namespaces_with_prefix(const std::string& prefix) {
  std::vector<std::string> found;
  std::error_code error;
  if (!fs::is_directory(kNetnsDir, error)) return found;
  for (const auto& entry : fs::directory_iterator(kNetnsDir, error)) {
    const std::string name = entry.path().filename();
    if (name.rfind(prefix, 0) == 0) found.push_back(name);
  }
  return found;
}

std::string launcher_prefix(pid_t launcher) { return "fl" + std::to_string(launcher) + "-"; }

uint64_t own_netns_inode() {
  struct stat info {};
  return stat("/proc/thread-self/ns/net", &info) == 0 ? static_cast<uint64_t>(info.st_ino) : 0;
}

int run_quietly(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()); }

// Why the namespace tests cannot run here, or nullopt when they can: they need what the
// launcher needs, and a namespace must really be creatable (a container may forbid it).
std::optional<std::string> why_no_netns() {
  if (geteuid() != 0) return "match.hosts: netns needs root (CAP_NET_ADMIN); run the test as root to include it";
  for (const char* tool : {"ip", "nft"}) {
    if (run_quietly(std::string("command -v ") + tool) != 0) {
      return std::string("the '") + tool + "' command is not installed (deploy/setup.sh installs it)";
    }
  }
  const std::string probe = "fltest" + std::to_string(getpid()) + "probe";
  if (run_quietly("ip netns add " + probe) != 0)
    return "'ip netns add' fails here (no CAP_NET_ADMIN or no netns support)";
  run_quietly("ip netns delete " + probe);
  return std::nullopt;
}

#define SKIP_WITHOUT_NETNS()                                   \
  do {                                                         \
    if (const auto why = why_no_netns()) GTEST_SKIP() << *why; \
  } while (false)

// Nothing of a finished launcher may be left: namespaces (with their veths, bridge and nft
// table) nor processes.
void expect_nothing_left(pid_t launcher, const TempDir& temp) {
  EXPECT_TRUE(namespaces_with_prefix(launcher_prefix(launcher)).empty())
      << "left behind: " << json(namespaces_with_prefix(launcher_prefix(launcher))).dump();
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
}

TEST(NetnsConfig, AnUnknownHostsModeIsRejectedNamingTheKey) {
  TempDir temp;
  const auto config = write_file(temp.path(), "match.yaml", "match: {hosts: bogus}\n");
  auto launcher = spawn(match_command(kBin, config, temp.path() / "run"), temp.path() / "out.txt");
  EXPECT_EQ(exit_code(launcher.wait(10s)), 2);
  const std::string out = read_text(temp.path() / "out.txt");
  EXPECT_NE(out.find("match.hosts"), std::string::npos) << out;
  EXPECT_NE(out.find("loopback"), std::string::npos) << "the fix is named: " << out;
  EXPECT_FALSE(fs::exists(temp.path() / "run"));
}

TEST(NetnsConfig, FaultInjectionAndNetnsAreExclusive) {
  TempDir temp;
  const auto config = write_file(temp.path(), "match.yaml", "match: {hosts: netns, fault_injection: true}\n");
  auto launcher = spawn(match_command(kBin, config, temp.path() / "run"), temp.path() / "out.txt");
  EXPECT_EQ(exit_code(launcher.wait(10s)), 2);
  const std::string out = read_text(temp.path() / "out.txt");
  EXPECT_NE(out.find("match.fault_injection"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(temp.path() / "run"));
}

// Without CAP_NET_ADMIN the launcher refuses at once, says what is needed, and creates nothing.
// As root the test drops the capabilities for the launcher; as a user it simply has none.
TEST(NetnsConfig, WithoutNetworkAdminTheLauncherRefusesAndSaysWhy) {
  TempDir temp;
  const auto config = write_file(temp.path(), "match.yaml", "teams: {blue: {robots: 1}}\n");
  auto command = match_command(kBin, config, temp.path() / "run");
  command.push_back("--netns");
  auto launcher = spawn(command, temp.path() / "out.txt", /*drop_network_admin=*/geteuid() == 0);
  EXPECT_EQ(exit_code(launcher.wait(10s)), 2);
  const std::string out = read_text(temp.path() / "out.txt");
  EXPECT_NE(out.find("match.hosts: netns needs root (CAP_NET_ADMIN) and the ip and nft commands; run as root or use "
                     "match.hosts: loopback"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(temp.path() / "run"));
  expect_nothing_left(launcher.pid, temp);
}

// Issue 8 item 2: a partition across namespaces, carried out by nftables on the bridge. The
// DDS fault layer is off, so only the kernel can have cut blue 2 off.
TEST(NetnsMatch, APartitionBetweenNamespacesIsCarriedOutByNftablesAndHealed) {
  SKIP_WITHOUT_NETNS();
  TempDir temp;
  const auto config = write_file(temp.path(), "match.yaml",
                                 "match: {hosts: netns}\n"
                                 "teams: {blue: {robots: 4}}\n"
                                 "game: {half_duration_s: 40, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const auto script =
      write_file(temp.path(), "game.gcs",
                 "expect \"all heard\" missing of blue 3 is none and missing of blue 2 is none within 10s\n"
                 "net partition blue 2 from blue\n"
                 "expect \"blue 3 misses blue 2\" missing of blue 3 is blue 2 within 5s\n"
                 "net heal\n"
                 "expect \"healed\" missing of blue 3 is none and missing of blue 2 is none within 10s\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--script", script.string(), "--no-video"}, 150s);
  ASSERT_EQ(match.exit_code, 0) << match.output;

  const json& results = match.results;
  EXPECT_EQ(results["hosts"], "netns");
  EXPECT_EQ(results["script"]["failed"], false) << results["script"].dump();
  EXPECT_EQ(results["script"]["results"].size(), 3u) << results["script"].dump();
  EXPECT_TRUE(results["failures"].empty()) << results["failures"].dump();

  const json& netns = results["netns"];
  ::testing::Test::RecordProperty("nft_dropped_packets", netns["nft_dropped_packets"].dump());
  EXPECT_GT(netns["nft_dropped_packets"].get<int64_t>(), 0) << netns.dump();
  EXPECT_GT(netns["nft_counters"]["dropped_partition"].get<int64_t>(), 0) << netns.dump();
  EXPECT_GE(netns["revisions_applied"].get<int>(), 2) << "the partition and the heal: " << netns.dump();
  EXPECT_TRUE(netns["nft_rules"].empty()) << "healed at the end: " << netns.dump();

  // Every process ran in the namespace the launcher made for it: robots each in their own, the
  // controller, the simulator and the launcher's participant in the field's; none in ours.
  uint64_t field_inode = 0;
  for (const auto& ns : netns["namespaces"]) {
    if (ns["role"] == "field") field_inode = ns["inode"];
  }
  ASSERT_NE(field_inode, 0u) << netns.dump();
  EXPECT_EQ(netns["launcher_inode_seen"], field_inode) << netns.dump();
  std::set<uint64_t> robot_inodes;
  for (const auto& [name, process] : results["processes"].items()) {
    const uint64_t seen = process["netns"]["inode_seen"];
    EXPECT_NE(seen, 0u) << name;
    EXPECT_EQ(seen, process["netns"]["inode"].get<uint64_t>()) << name << " ran outside its namespace";
    EXPECT_NE(seen, own_netns_inode()) << name << " ran in the test's own namespace";
    if (name.rfind("robot_agent/", 0) == 0) {
      EXPECT_TRUE(robot_inodes.insert(seen).second) << name << " shares a namespace";
      EXPECT_NE(seen, field_inode) << name;
      EXPECT_EQ(process["status"]["faults"]["enabled"], false) << "the DDS fault layer must be off: " << name;
    } else {
      EXPECT_EQ(seen, field_inode) << name;
    }
  }
  EXPECT_EQ(robot_inodes.size(), 4u);
  expect_nothing_left(match.pid, temp);
}

// net loss becomes a random drop per link on the bridge; net delay cannot be done by nftables
// and is reported, not silently ignored; the match goes on and heals.
TEST(NetnsMatch, LossIsDroppedByNftablesAndDelayIsReportedUnsupported) {
  SKIP_WITHOUT_NETNS();
  TempDir temp;
  const auto config = write_file(temp.path(), "match.yaml",
                                 "match: {hosts: netns}\n"
                                 "teams: {blue: {robots: 4}}\n"
                                 "game: {half_duration_s: 30, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const auto script =
      write_file(temp.path(), "game.gcs",
                 "expect \"all heard\" missing of blue 1 is none and missing of blue 2 is none within 10s\n"
                 "net loss 0.5 team blue\n"
                 "net delay 50ms team blue\n"
                 "after 10s net heal\n"
                 "net partition blue 2 from controller\n"
                 "net heal\n"
                 "expect \"healed\" missing of blue 1 is none and missing of blue 2 is none within 10s\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--script", script.string(), "--no-video"}, 150s);
  ASSERT_EQ(match.exit_code, 0) << match.output;

  const json& results = match.results;
  EXPECT_EQ(results["script"]["failed"], false) << results["script"].dump();
  const json& netns = results["netns"];
  // numgen random is the kernel's, not seeded: a loose band around 0.5 over enough packets.
  const auto seen = netns["nft_counters"]["lossy_seen"].get<int64_t>();
  const auto dropped = netns["nft_counters"]["dropped_loss"].get<int64_t>();
  ::testing::Test::RecordProperty("lossy_seen", std::to_string(seen));
  ::testing::Test::RecordProperty("dropped_loss", std::to_string(dropped));
  ASSERT_GT(seen, 200) << netns.dump();
  EXPECT_NEAR(static_cast<double>(dropped) / static_cast<double>(seen), 0.5, 0.1) << netns.dump();
  EXPECT_EQ(netns["nft_dropped_packets"].get<int64_t>(), dropped) << netns.dump();
  EXPECT_EQ(netns["nft_counters"]["dropped_partition"].get<int64_t>(), 0) << netns.dump();
  ASSERT_EQ(netns["unsupported"].size(), 2u) << "the delay's and the controller's revisions: " << netns.dump();
  EXPECT_NE(netns["unsupported"][0].get<std::string>().find("net delay"), std::string::npos) << netns.dump();
  EXPECT_NE(netns["unsupported"][1].get<std::string>().find("naming the controller"), std::string::npos)
      << netns.dump();
  EXPECT_TRUE(netns["nft_rules"].empty()) << "healed at the end: " << netns.dump();
  expect_nothing_left(match.pid, temp);
}

// A robot killed by the script is restarted by the launcher in the same namespace, and is heard
// again across the bridge.
TEST(NetnsMatch, AKilledRobotIsRestartedInItsOwnNamespace) {
  SKIP_WITHOUT_NETNS();
  TempDir temp;
  const auto config = write_file(temp.path(), "match.yaml",
                                 "match: {hosts: netns}\n"
                                 "teams: {blue: {robots: 2}}\n"
                                 "game: {half_duration_s: 60, halves: 1, initial_s: 0, ready_s: 1, set_s: 0}\n");
  const auto script = write_file(temp.path(), "game.gcs",
                                 "expect \"both up\" alive of blue 2 and alive of blue 1 within 5s\n"
                                 "at 0:02 kill blue 2\n"
                                 "expect \"blue 2 is gone\" not alive of blue 2 within 5s\n"
                                 "restart blue 2\n"
                                 "expect \"blue 2 is back\" alive of blue 2 within 40s\n");
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, config, run, {"--script", script.string(), "--no-video"}, 150s);
  ASSERT_EQ(match.exit_code, 0) << match.output;

  const json& results = match.results;
  EXPECT_EQ(results["script"]["failed"], false) << results["script"].dump();
  const json& robot = results["processes"]["robot_agent/blue/2"];
  EXPECT_EQ(robot["restarts"], 1);
  EXPECT_EQ(robot["status"]["last_game_state"], 4) << "the restarted robot followed the game to its end";
  EXPECT_EQ(robot["netns"]["inode_at_end"], robot["netns"]["inode"]) << "restarted elsewhere: " << robot.dump();
  EXPECT_NE(robot["netns"]["inode"], results["processes"]["robot_agent/blue/1"]["netns"]["inode"]);
  expect_nothing_left(match.pid, temp);
}

// SIGINT in the middle of a match removes every namespace; a later launcher removes what a
// launcher that died (kill -9: no cleanup at all) left behind.
TEST(NetnsMatch, InterruptedOrDeadLaunchersLeaveNoNamespaces) {
  SKIP_WITHOUT_NETNS();
  TempDir temp;
  const auto config = write_file(temp.path(), "match.yaml",
                                 "match: {hosts: netns}\n"
                                 "teams: {blue: {robots: 2}}\n"
                                 "game: {half_duration_s: 600, halves: 1}\n");

  const fs::path first_run = temp.path() / "first";
  auto killed = spawn(match_command(kBin, config, first_run), temp.path() / "first.txt");
  for (int i = 0; i < 500 && !fs::exists(first_run / "world_sim.status.json"); ++i) std::this_thread::sleep_for(20ms);
  ASSERT_FALSE(namespaces_with_prefix(launcher_prefix(killed.pid)).empty()) << read_text(temp.path() / "first.txt");
  kill(killed.pid, SIGKILL);
  killed.wait(5s);
  // Its children die with it (they are tied to the launcher); its namespaces stay until the next.
  for (int i = 0; i < 250 && !processes_mentioning(temp.path().string()).empty(); ++i)
    std::this_thread::sleep_for(20ms);
  ASSERT_FALSE(namespaces_with_prefix(launcher_prefix(killed.pid)).empty());

  const fs::path run = temp.path() / "run";
  auto launcher = spawn(match_command(kBin, config, run), temp.path() / "out.txt");
  for (int i = 0; i < 500 && !fs::exists(run / "world_sim.status.json"); ++i) std::this_thread::sleep_for(20ms);
  EXPECT_TRUE(namespaces_with_prefix(launcher_prefix(killed.pid)).empty()) << "the dead launcher's leftovers";
  EXPECT_FALSE(namespaces_with_prefix(launcher_prefix(launcher.pid)).empty());
  std::this_thread::sleep_for(1s);
  kill(launcher.pid, SIGINT);
  EXPECT_EQ(exit_code(launcher.wait(20s)), 130) << read_text(temp.path() / "out.txt");
  EXPECT_EQ(read_json(run / "results.json")["outcome"], "interrupted");
  expect_nothing_left(launcher.pid, temp);
  expect_nothing_left(killed.pid, temp);
}

}  // namespace
