#include "netns.hpp"

#include <fourlegs/runtime/shell.hpp>

#include <fcntl.h>
#include <sched.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace fourlegs::launcher {

namespace {

namespace fs = std::filesystem;

constexpr const char* kNetnsDir = "/run/netns";  // where `ip netns add` binds a namespace
constexpr const char* kSubnet = "10.250.0.";     // private: every match has its own namespaces
constexpr int kPrefixLength = 24;
constexpr int kFieldHostByte = 1;
constexpr int kBlueHostByte = 10;  // blue player p: .10+p; red: .20+p
constexpr int kRedHostByte = 20;
constexpr const char* kBridge = "br0";
constexpr const char* kTable = "fourlegs";
constexpr int kLossScale = 1000;  // loss p: drop when `numgen random mod 1000` < p * 1000
constexpr int kCapNetAdmin = 12;  // linux/capability.h
constexpr int kCapSysAdmin = 21;

const char* const kUnavailable =
    "match.hosts: netns needs root (CAP_NET_ADMIN) and the ip and nft commands; run as root or use match.hosts: "
    "loopback";

// The full path of a command, from PATH and the sbin folders (root's tools live there even when
// PATH lacks them), or "" when it is not installed.
std::string find_tool(const std::string& name) {
  std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  path += ":/usr/sbin:/sbin:/usr/bin:/bin";
  std::stringstream folders(path);
  for (std::string folder; std::getline(folders, folder, ':');) {
    if (folder.empty()) continue;
    std::string candidate = folder + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

bool has_capabilities() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("CapEff:", 0) != 0) continue;
    const uint64_t effective = std::strtoull(line.c_str() + 7, nullptr, 16);
    return (effective >> kCapNetAdmin & 1) && (effective >> kCapSysAdmin & 1);
  }
  return false;
}

struct ToolResult {
  int code = -1;
  std::string output;  // stdout and stderr
};

// Runs a command without a shell, optionally inside a namespace (setns in the child before exec)
// and with `input` on its stdin; waits for it and returns its exit code and output.
ToolResult run_tool(const std::vector<std::string>& argv, int netns_fd = -1, const std::string& input = "") {
  int in_pipe[2];
  int out_pipe[2];
  if (::pipe2(in_pipe, O_CLOEXEC) != 0) return {-1, std::string("pipe: ") + std::strerror(errno)};
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) {
    ::close(in_pipe[0]);
    ::close(in_pipe[1]);
    return {-1, std::string("pipe: ") + std::strerror(errno)};
  }
  std::vector<std::string> copy = argv;
  std::vector<char*> args;
  args.reserve(copy.size() + 1);
  for (auto& arg : copy) args.push_back(arg.data());
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(in_pipe[0], STDIN_FILENO);
    dup2(out_pipe[1], STDOUT_FILENO);
    dup2(out_pipe[1], STDERR_FILENO);
    if (netns_fd >= 0 && setns(netns_fd, CLONE_NEWNET) != 0) _exit(126);
    execv(args[0], args.data());
    _exit(127);
  }
  ::close(in_pipe[0]);
  ::close(out_pipe[1]);
  if (pid < 0) {
    ::close(in_pipe[1]);
    ::close(out_pipe[0]);
    return {-1, std::string("fork: ") + std::strerror(errno)};
  }
  // Small inputs (a ruleset of at most a few hundred lines) fit the pipe: write, then read.
  size_t written = 0;
  while (written < input.size()) {
    const ssize_t n = ::write(in_pipe[1], input.data() + written, input.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    written += static_cast<size_t>(n);
  }
  ::close(in_pipe[1]);
  ToolResult result;
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(out_pipe[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    result.output.append(chunk, static_cast<size_t>(n));
  }
  ::close(out_pipe[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

std::string describe(const std::vector<std::string>& argv) {
  std::string text;
  for (const auto& arg : argv) text += (text.empty() ? "" : " ") + arg;
  return text;
}

// Runs `ip` with these arguments; throws naming the command and what ip said.
void ip(const std::vector<std::string>& args, const std::string& batch = "") {
  std::vector<std::string> argv{find_tool("ip")};
  argv.insert(argv.end(), args.begin(), args.end());
  const auto result = run_tool(argv, -1, batch);
  if (result.code != 0) {
    throw std::runtime_error("match.hosts: netns: '" + describe(argv) + "' failed (exit " +
                             std::to_string(result.code) + "): " + result.output + batch);
  }
}

int open_netns(const std::string& name) {
  const std::string path = std::string(kNetnsDir) + "/" + name;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("match.hosts: netns: cannot open " + path + ": " + std::strerror(errno));
  return fd;
}

uint64_t inode_of_fd(int fd) {
  struct stat info {};
  return fstat(fd, &info) == 0 ? static_cast<uint64_t>(info.st_ino) : 0;
}

// Namespaces of launcher `pid` are leftovers when it is gone (or its pid now belongs to
// something else). Our own pid's are too: we have not made any yet, so an earlier launcher with
// the same pid left them, and they would block our names.
bool left_behind(int pid) {
  if (pid == getpid()) return true;
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  return !(comm && std::getline(comm, name) && name == runtime::kLauncherName);
}

void remove_leftovers() {
  std::error_code error;
  if (!fs::is_directory(kNetnsDir, error)) return;
  static const std::regex ours("^fl([0-9]{1,9})-.*$");  // a pid, never out of int range
  for (const auto& entry : fs::directory_iterator(kNetnsDir, error)) {
    const std::string name = entry.path().filename();
    std::smatch match;
    if (!std::regex_match(name, match, ours)) continue;
    if (!left_behind(std::stoi(match[1]))) continue;
    std::cerr << "fourlegs match: removing network namespace " << name << ", left behind by a launcher that died"
              << std::endl;
    const auto result = run_tool({find_tool("ip"), "netns", "delete", name});
    if (result.code != 0) std::cerr << "fourlegs match: warning: could not remove " << name << ": " << result.output;
  }
}

std::string short_name(league::Team team, int player) {
  return std::string(league::team_name(team).substr(0, 1)) + std::to_string(player);
}

// The rules of one directed link. A lossy link first counts every packet it carries
// (lossy_seen, no verdict), so dropped_loss / lossy_seen is the loss actually applied.
std::vector<std::string> rules_of(const NetnsHost& from, const NetnsHost& to, const comms::LinkEffect& effect) {
  const std::string match = "ip saddr " + from.address + " ip daddr " + to.address;
  const std::string link = from.role + " -> " + to.role;
  if (effect.partitioned || effect.loss >= 1.0) {
    return {match + " counter name dropped_partition drop comment \"" + link + ": cut\""};
  }
  const std::string threshold = std::to_string(std::lround(effect.loss * kLossScale));
  const std::string scale = std::to_string(kLossScale);
  const std::string drop = " numgen random mod " + scale + " < " + threshold + " counter name dropped_loss drop";
  return {match + " counter name lossy_seen",
          match + drop + " comment \"" + link + ": loss " + threshold + "/" + scale + "\""};
}

}  // namespace

std::optional<std::string> netns_unavailable() {
  if (!has_capabilities()) return std::string(kUnavailable) + " (this process lacks CAP_NET_ADMIN or CAP_SYS_ADMIN)";
  for (const char* tool : {"ip", "nft"}) {
    if (find_tool(tool).empty()) {
      return std::string(kUnavailable) + " (the '" + tool + "' command is not installed: deploy/setup.sh installs it)";
    }
  }
  return std::nullopt;
}

std::string netns_prefix(int launcher_pid) { return "fl" + std::to_string(launcher_pid) + "-"; }

NetnsHosts::NetnsHosts(const runtime::MatchConfig& config) : prefix_(netns_prefix(getpid())) {
  remove_leftovers();
  try {
    create(config);
  } catch (...) {
    destroy();
    throw;
  }
}

NetnsHosts::~NetnsHosts() { destroy(); }

void NetnsHosts::create(const runtime::MatchConfig& config) {
  original_fd_ = ::open("/proc/thread-self/ns/net", O_RDONLY | O_CLOEXEC);
  if (original_fd_ < 0)
    throw std::runtime_error(std::string("cannot open /proc/thread-self/ns/net: ") + strerror(errno));
  hosts_.push_back({"field", prefix_ + "field", kSubnet + std::to_string(kFieldHostByte), {}});
  for (const auto& team : config.teams) {
    const auto team_index = static_cast<uint8_t>(team.colour);
    const int base = team_index == 0 ? kBlueHostByte : kRedHostByte;
    for (int player = 1; player <= team.robots; ++player) {
      hosts_.push_back({runtime::agent_name(team.colour, player),
                        prefix_ + short_name(team.colour, player),
                        kSubnet + std::to_string(base + player),
                        {.robot = true, .team = team_index, .player = static_cast<uint8_t>(player)}});
    }
  }
  switch_netns_ = prefix_ + "sw";
  ip({"netns", "add", switch_netns_});
  created_.push_back(switch_netns_);
  for (const auto& host : hosts_) {
    ip({"netns", "add", host.netns});
    created_.push_back(host.netns);
  }
  // The switch: one bridge, a veth port per namespace (the other end is that namespace's eth0).
  std::string switch_batch = "link add " + std::string(kBridge) + " type bridge\nlink set " + kBridge + " up\n";
  for (size_t i = 0; i < hosts_.size(); ++i) {
    const std::string port = "p" + std::to_string(i);
    switch_batch += "link add " + port + " type veth peer name eth0 netns " + hosts_[i].netns + "\n";
    switch_batch += "link set " + port + " master " + kBridge + "\nlink set " + port + " up\n";
  }
  ip({"-n", switch_netns_, "-batch", "-"}, switch_batch);
  for (auto& host : hosts_) {
    ip({"-n", host.netns, "-batch", "-"}, "link set lo up\naddr add " + host.address + "/" +
                                              std::to_string(kPrefixLength) + " dev eth0\nlink set eth0 up\n");
    host.fd = open_netns(host.netns);
    host.inode = inode_of_fd(host.fd);
  }
  switch_fd_ = open_netns(switch_netns_);
  // An empty forward chain and the named counters, made once: a plan only refills the chain, so
  // the counters add up over the whole match.
  const std::string table =
      "table bridge " + std::string(kTable) +
      " {\n  counter dropped_partition {\n  }\n  counter dropped_loss {\n  }\n  counter lossy_seen {\n  }\n"
      "  chain forward {\n    type filter hook forward priority 0; policy accept;\n  }\n}\n";
  const auto result = run_tool({find_tool("nft"), "-f", "-"}, switch_fd_, table);
  if (result.code != 0) {
    throw std::runtime_error("match.hosts: netns: nft could not create the table in " + switch_netns_ + ": " +
                             result.output);
  }
}

void NetnsHosts::destroy() {
  if (original_fd_ >= 0) {
    // Back home first: the launcher's thread would otherwise keep the field namespace alive.
    if (setns(original_fd_, CLONE_NEWNET) != 0) {
      std::cerr << "fourlegs match: warning: cannot return to the first network namespace: " << strerror(errno)
                << std::endl;
    }
    ::close(original_fd_);
    original_fd_ = -1;
  }
  for (auto& host : hosts_) {
    if (host.fd >= 0) ::close(host.fd);
    host.fd = -1;
  }
  if (switch_fd_ >= 0) ::close(switch_fd_);
  switch_fd_ = -1;
  // Deleted in the reverse order of their creation.
  for (std::size_t i = created_.size(); i-- > 0;) {
    const std::string& name = created_[i];
    const auto result = run_tool({find_tool("ip"), "netns", "delete", name});
    if (result.code != 0) std::cerr << "fourlegs match: warning: could not delete " << name << ": " << result.output;
  }
  created_.clear();
}

std::vector<std::string> NetnsHosts::addresses() const {
  std::vector<std::string> out;
  for (const auto& host : hosts_) out.push_back(host.address);
  return out;
}

const NetnsHost& NetnsHosts::host_of(const std::string& process_name) const {
  for (const auto& host : hosts_) {
    if (host.role == process_name) return host;
  }
  return hosts_.front();  // the field: controller, simulator, launcher
}

void NetnsHosts::enter_field() {
  if (setns(hosts_.front().fd, CLONE_NEWNET) != 0) {
    throw std::runtime_error("match.hosts: netns: cannot enter " + hosts_.front().netns + ": " + strerror(errno));
  }
}

// Every directed pair of namespaces gets the combined effect of the plan's LinkFaults on it,
// by the fault layer's own matching rules (comms::link_effect), so a net command means the same
// in both modes. Traffic between the field processes never crosses the bridge.
std::string NetnsHosts::ruleset_for(const NetFaults& faults) {
  rules_.clear();
  bool unsupported = false;
  for (const auto& from : hosts_) {
    for (const auto& to : hosts_) {
      if (&from == &to) continue;
      const auto effect = comms::link_effect(faults, from.endpoint, to.endpoint);
      if (!effect) continue;
      if (effect->delay_ms > 0 || effect->jitter_ms > 0 || effect->duplicate > 0) unsupported = true;
      if (!effect->partitioned && effect->loss <= 0) continue;
      for (auto& rule : rules_of(from, to, *effect)) rules_.push_back(std::move(rule));
    }
  }
  // The controller shares the field's address with the simulator and the monitor: a rule naming
  // it alone cannot be carried out by address.
  const bool names_controller = std::any_of(faults.links().begin(), faults.links().end(), [](const LinkFault& link) {
    return link.from_team() == CONTROLLER_TEAM || link.to_team() == CONTROLLER_TEAM;
  });
  if (names_controller) {
    const std::string what = "net/faults revision " + std::to_string(faults.revision()) +
                             ": rules naming the controller are not supported with match.hosts: netns (it shares "
                             "the field namespace with the simulator); use match.fault_injection on loopback";
    std::cerr << "fourlegs match: warning: " << what << std::endl;
    unsupported_.push_back(what);
  }
  if (unsupported) {
    const std::string what = "net/faults revision " + std::to_string(faults.revision()) +
                             ": net delay and net duplicate are not supported with match.hosts: netns (use "
                             "match.fault_injection on loopback); only loss and partitions act";
    std::cerr << "fourlegs match: warning: " << what << std::endl;
    unsupported_.push_back(what);
  }
  // One transaction: the chain is emptied and refilled at once; the named counters stay.
  std::string text = "flush chain bridge " + std::string(kTable) + " forward\n";
  for (const auto& rule : rules_) text += "add rule bridge " + std::string(kTable) + " forward " + rule + "\n";
  return text;
}

bool NetnsHosts::apply(const NetFaults& faults) {
  if (revision_ && faults.revision() <= *revision_) return true;
  const std::string ruleset = ruleset_for(faults);
  const auto result = run_tool({find_tool("nft"), "-f", "-"}, switch_fd_, ruleset);
  if (result.code != 0) {
    std::cerr << "fourlegs match: nft refused the rules of net/faults revision " << faults.revision() << ": "
              << result.output << ruleset << std::endl;
    return false;
  }
  revision_ = faults.revision();
  ++revisions_applied_;
  return true;
}

nlohmann::json NetnsHosts::counters() const {
  if (switch_fd_ < 0) return nullptr;
  const auto result = run_tool({find_tool("nft"), "-j", "list", "counters", "table", "bridge", kTable}, switch_fd_);
  if (result.code != 0) return nullptr;
  const auto listing = nlohmann::json::parse(result.output, nullptr, false);
  if (!listing.is_object() || !listing.contains("nftables")) return nullptr;
  nlohmann::json packets = nlohmann::json::object();
  for (const auto& item : listing["nftables"]) {
    if (item.contains("counter")) packets[item["counter"].value("name", "?")] = item["counter"].value("packets", 0);
  }
  return packets;
}

int64_t NetnsHosts::dropped_packets() const {
  const auto packets = counters();
  if (!packets.is_object()) return -1;
  int64_t total = 0;
  for (const auto& [name, count] : packets.items()) {
    if (name.rfind("dropped_", 0) == 0) total += count.get<int64_t>();
  }
  return total;
}

nlohmann::json NetnsHosts::summary() const {
  nlohmann::json namespaces = nlohmann::json::array();
  namespaces.push_back({{"role", "switch"}, {"name", switch_netns_}, {"bridge", kBridge}});
  for (const auto& host : hosts_) {
    namespaces.push_back({{"role", host.role}, {"name", host.netns}, {"address", host.address}, {"inode", host.inode}});
  }
  return {{"namespaces", namespaces},
          {"nft_table", std::string("bridge ") + kTable},
          {"nft_dropped_packets", dropped_packets()},
          {"nft_counters", counters()},
          {"nft_rules", rules_},
          {"revision", revision_ ? nlohmann::json(*revision_) : nlohmann::json()},
          {"revisions_applied", revisions_applied_},
          {"unsupported", unsupported_}};
}

}  // namespace fourlegs::launcher
