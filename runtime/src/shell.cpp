#include <fourlegs/runtime/shell.hpp>

#include <fourlegs/runtime/logging.hpp>
#include <fourlegs/runtime/shutdown.hpp>

#include <spdlog/spdlog.h>

#include <iostream>

#include <filesystem>
#include <fstream>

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
  return "robot_agent/" + std::string(league::team_name(team)) + "/" + std::to_string(player);
}

std::string file_stem(const std::string& process_name) {
  std::string stem = process_name;
  for (char& c : stem) {
    if (c == '/') c = '_';
  }
  return stem;
}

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
          .fault_injection = config.fault_injection};
}

int run_shell(CLI::App& app, ShellOptions& options, int argc, char** argv, const std::function<std::string()>& identity,
              const std::function<void(const MatchConfig&)>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every bad argument exits 2, as a bad config does.
    const int printed = app.exit(e);
    return printed == 0 ? 0 : 2;
  }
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

void write_status_file(const std::string& path, const nlohmann::json& status) {
  if (path.empty()) return;
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::trunc);
    out << status.dump(2) << "\n";
  }
  std::filesystem::rename(temp, path);
}

}  // namespace fourlegs::runtime
