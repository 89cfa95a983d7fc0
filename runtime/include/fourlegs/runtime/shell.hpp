#pragma once
// What every process shell shares: its command line, config overrides, the names of the
// processes of a match, and the status file the launcher reads.

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/comms/participant.hpp>
#include <fourlegs/runtime/config.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fourlegs::runtime {

struct ShellOptions {
  std::string config_path;       // empty: defaults only
  std::optional<int> domain_id;  // overrides match.domain_id and FOURLEGS_DOMAIN_ID
  std::optional<std::string> clock;
  std::optional<uint32_t> seed;
  std::string status_file;  // empty: no status file
};

void add_shell_options(CLI::App& app, ShellOptions& options);
// Parses a program's command line. On --help or --version it prints and returns 0; on a bad
// argument (a missing file, a folder for a file, a value out of range) it prints CLI11's message
// and returns 2, the exit code of every bad input (README); otherwise it returns nothing.
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv);
// Loads the config file (if any) and applies the command-line overrides; throws ConfigError.
MatchConfig load_config(const ShellOptions& options);

// Participant names, which are also the identities in logs: "world_sim", "game_controller",
// "robot_agent/blue/2".
inline constexpr const char* kWorldSimName = comms::kWorldSimName.data();
inline constexpr const char* kGameControllerName = comms::kGameControllerName.data();
// The controller's second participant, its instrument: it reads team messages (for script
// conditions and statistics) and publishes net/faults. It is not the referee, and the fault
// layer never faults it: a net command naming `controller` cuts the referee's data (gc/state,
// thesis 7.5's "game controller data") but not this tap, so a script can still watch a robot
// it has cut off, and every robot hears the fault plan change (a heal always arrives).
inline constexpr const char* kGameControllerMonitorName = comms::kGameControllerMonitorName.data();
inline constexpr const char* kLauncherName = comms::kLauncherName.data();
std::string agent_name(league::Team team, int player);
// File-system friendly form: "robot_agent_blue_2".
std::string file_stem(const std::string& process_name);
// Every process a match with this config runs, in start order.
std::vector<std::string> match_processes(const MatchConfig& config);
// The processes of the match other than `self`: whom `self` must discover.
std::vector<std::string> peers_of(const MatchConfig& config, const std::string& self);

// The DDS participant of process `name` in this match: domain and network from the config, and
// the launcher's process table (identity.hpp) from the environment.
comms::ParticipantOptions participant_options(const MatchConfig& config, const std::string& name);
// The launcher sets this for the processes it starts: the path of its processes.json.
inline constexpr const char* kProcessTableVariable = "FOURLEGS_PROCESS_TABLE";
std::string process_table_path();

// Runs a process shell around `body`: parses the command line, loads the config (exit 2 with
// a message naming the problem), installs the SIGINT/SIGTERM handlers, ties the process to
// its parent, logs with `identity()` and runs `body`. An exception from `body` is logged and
// gives exit code 1; a clean return gives 0.
int run_shell(CLI::App& app, ShellOptions& options, int argc, char** argv, const std::function<std::string()>& identity,
              const std::function<void(const MatchConfig&)>& body);

// Logs lost peers and marks the process's status for rewriting on every discovery change;
// `on_lost`, if given, is also called with each lost peer's name (on a DDS thread).
void watch_peers(comms::Participant& participant, std::atomic<bool>& status_dirty,
                 comms::Participant::PeerCallback on_lost = {});

// Resident memory of this process (VmRSS and its peak VmHWM from /proc/self/status), in kB,
// as a JSON object for status files.
nlohmann::json memory_usage();
// What the participant's fault layer did (docs/faults.md), for status files; {"enabled":
// false} when the match runs without fault injection.
nlohmann::json fault_status(const comms::Participant& participant);
// The match the participant belongs to and what it dropped from participants of other matches on
// its domain (comms::OtherMatchCounters), for status files.
nlohmann::json match_status(const comms::Participant& participant);
// The samples a process's readers dropped, per topic and reason (comms::RejectionTally), for
// status files: {"team/message": {"total": 3, "by_reason": {"role": 1, "sender": 2}}, ...}.
struct ReaderCounts {
  std::string_view topic;
  const comms::EndpointCounters* counters;
};
nlohmann::json rejected_status(const std::vector<ReaderCounts>& readers);

// Writes `status` to `path` atomically, so the launcher never reads half a file: into a temp
// file beside it, flushed to the disk when `durable`, then renamed over `path`. Every write, the
// flush, the close and the rename are checked; on a failure the temp file is removed and the
// result says what failed, naming the file and the system's reason. An empty path writes nothing.
std::optional<std::string> write_status_file(const std::string& path, const nlohmann::json& status,
                                             bool durable = false);

// A process's status file, written every half second and once at the end (durable). A failed
// write is logged (the first, then every 100th; a failed last write always, on stderr too) and
// counted in the file's own "status_write_failures", which the next good write carries. The
// last write says "final": true, so a reader knows a lost last write from a good one.
class StatusFile {
 public:
  explicit StatusFile(std::string path) : path_(std::move(path)) {}
  // Returns false when the write failed.
  bool write(nlohmann::json status, bool last = false);
  std::uint64_t failures() const { return failures_; }

 private:
  std::string path_;
  std::uint64_t failures_ = 0;
};

}  // namespace fourlegs::runtime
