#include <fourlegs/runtime/shell.hpp>

#include <fourlegs/runtime/logging.hpp>
#include <fourlegs/runtime/shutdown.hpp>

#include <spdlog/spdlog.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fourlegs::runtime {

void add_shell_options(CLI::App& app, ShellOptions& options) {
  app.add_option("--config", options.config_path, "match config (YAML); defaults apply without it")
      ->check(CLI::ExistingFile);
  app.add_option("--domain", options.domain_id, "DDS domain id of the match (0-232)")->check(CLI::Range(0, 232));
  app.add_option("--clock", options.clock, "lockstep or realtime")->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--seed", options.seed, "random seed of the match");
  app.add_option("--status-file", options.status_file, "write a JSON status here (for the launcher)");
}

MatchConfig load_config(const ShellOptions& options) {
  MatchConfig config;
  if (!options.config_path.empty()) config = load_match_config(options.config_path);
  if (options.domain_id) config.domain_id = options.domain_id;
  if (options.clock) config.clock = comms::parse_clock_mode(*options.clock).value_or(config.clock);
  if (options.seed) config.seed = *options.seed;
  check_match_config(config, options.config_path.empty() ? "command line" : options.config_path);
  return config;
}

std::string agent_name(league::Team team, int player) {
  return comms::robot_agent_name(static_cast<unsigned>(team), static_cast<unsigned>(player));
}

std::string file_stem(const std::string& process_name) { return comms::identity_file_stem(process_name); }

std::vector<std::string> match_processes(const MatchConfig& config) {
  std::vector<std::string> names{kWorldSimName, kGameControllerName};
  for (const auto& team : config.teams) {
    for (int player = 1; player <= team.robots; ++player) names.push_back(agent_name(team.colour, player));
  }
  return names;
}

std::vector<std::string> peers_of(const MatchConfig& config, const std::string& self) {
  std::vector<std::string> peers;
  for (auto& name : match_processes(config)) {
    if (name != self) peers.push_back(std::move(name));
  }
  return peers;
}

comms::ParticipantOptions participant_options(const MatchConfig& config, const std::string& name) {
  return {.domain_id = comms::resolve_domain_id(config.domain_id),
          .name = name,
          .loopback_only = config.loopback_only,
          .peer_hosts = config.peer_hosts,
          // In lock-step the plan acts per frame on the frame-stamped samples (frame_delivery.hpp),
          // not per packet beneath reliable topics, where a loss would only be a retransmission.
          .fault_injection = config.fault_injection && config.clock == comms::ClockMode::Realtime,
          .match_id = config.match_id,
          .process_table = process_table_path(),
          .security =
              security_on(config) ? std::optional(comms::security_files_in(config.security_dir, name)) : std::nullopt,
          .shared_memory = config.shared_memory && config.hosts != HostsMode::Netns};
}

std::string process_table_path() {
  const char* path = std::getenv(kProcessTableVariable);
  return path ? std::string(path) : std::string();
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int printed = app.exit(e);  // CLI11's own codes: 0 for --help, 105 for a failed check, ...
    return printed == 0 ? 0 : 2;
  }
  return std::nullopt;
}

int run_shell(CLI::App& app, ShellOptions& options, int argc, char** argv, const std::function<std::string()>& identity,
              const std::function<void(const MatchConfig&)>& body) {
  if (const auto code = parse_command_line(app, argc, argv)) return *code;
  const std::string name = identity();
  MatchConfig config;
  try {
    config = load_config(options);
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return 2;
  }
  install_shutdown_handlers();
  exit_with_parent();
  init_logging(name, config.log_level);
  try {
    spdlog::info("running on domain {} in {} mode", comms::resolve_domain_id(config.domain_id),
                 comms::clock_mode_name(config.clock));
    body(config);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  spdlog::info("stopped");
  return 0;
}

void watch_peers(comms::Participant& participant, std::atomic<bool>& status_dirty,
                 comms::Participant::PeerCallback on_lost) {
  participant.on_peer_discovered([&status_dirty](const std::string&) { status_dirty = true; });
  participant.on_peer_lost([&status_dirty, on_lost = std::move(on_lost)](const std::string& peer) {
    spdlog::warn("lost peer {}", peer);
    status_dirty = true;
    if (on_lost) on_lost(peer);
  });
}

nlohmann::json rejected_status(const std::vector<ReaderCounts>& readers) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& reader : readers) {
    auto& topic = out[std::string(reader.topic)];
    if (!topic.is_object()) topic = {{"total", 0}, {"by_reason", nlohmann::json::object()}};
    topic["total"] = topic["total"].get<uint64_t>() + reader.counters->rejected.load();
    auto& by_reason = topic["by_reason"];
    for (const auto& [reason, count] : reader.counters->rejected_by.counts()) {
      by_reason[reason] = by_reason.value(reason, uint64_t{0}) + count;
    }
  }
  return out;
}

nlohmann::json match_status(const comms::Participant& participant) {
  const auto other = participant.other_match();
  return {{"id", participant.match_id()},
          {"other_match_participants", other.participants},
          {"other_match_samples_dropped", other.samples}};
}

nlohmann::json fault_status(const comms::Participant& participant) {
  if (!participant.fault_injection()) return {{"enabled", false}};
  const comms::FaultCounters c = participant.fault_counters();
  return {{"enabled", true},
          {"revision", c.revision},
          {"received", c.received},
          {"passed", c.passed},
          {"dropped_loss", c.dropped_loss},
          {"dropped_partition", c.dropped_partition},
          {"duplicated", c.duplicated},
          {"delayed", c.delayed},
          {"delay_queue_overflow", c.delay_queue_overflow},
          {"unknown_sender", c.unknown_sender},
          {"ignored_revisions", c.ignored_revisions}};
}

nlohmann::json memory_usage() {
  std::ifstream status("/proc/self/status");
  nlohmann::json usage = {{"rss_kb", 0}, {"peak_rss_kb", 0}};
  std::string key;
  long value = 0;
  while (status >> key) {
    if (key == "VmRSS:" && status >> value)
      usage["rss_kb"] = value;
    else if (key == "VmHWM:" && status >> value)
      usage["peak_rss_kb"] = value;
  }
  return usage;
}

namespace {

std::string failed(const std::string& path, const char* step, int error) {
  return "cannot write " + path + ": " + step + " failed: " + std::strerror(error);
}

// Writes all of `text` to `fd`, retrying short writes; returns errno, or 0.
int write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace

std::optional<std::string> write_status_file(const std::string& path, const nlohmann::json& status, bool durable) {
  if (path.empty()) return std::nullopt;
  const std::string temp = path + ".tmp";
  const std::string text = status.dump(2) + "\n";
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return failed(path, "creating its temp file", errno);
  std::optional<std::string> error;
  if (const int e = write_all(fd, text)) error = failed(path, "writing its temp file", e);
  if (!error && durable && ::fsync(fd) != 0) error = failed(path, "flushing it to the disk", errno);
  if (::close(fd) != 0 && !error) error = failed(path, "closing its temp file", errno);
  if (!error && std::rename(temp.c_str(), path.c_str()) != 0) error = failed(path, "renaming its temp file", errno);
  if (error) ::unlink(temp.c_str());
  return error;
}

bool StatusFile::write(nlohmann::json status, bool last) {
  status["status_write_failures"] = failures_;
  status["final"] = last;
  const std::optional<std::string> error = write_status_file(path_, status, last);
  if (!error) return true;
  ++failures_;
  if (last) {
    spdlog::error("{} (the last status of this process is lost)", *error);
    std::cerr << *error << "\n";
  } else if (failures_ == 1 || failures_ % 100 == 0) {
    spdlog::warn("{} ({} failed writes so far)", *error, failures_);
  }
  return false;
}

}  // namespace fourlegs::runtime
