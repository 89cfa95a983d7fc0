#include <fourlegs/league/robot_id.hpp>
#include <fourlegs/runtime/config.hpp>
#include <fourlegs/runtime/yaml_mapping.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace fourlegs::runtime {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw ConfigError(source + ": '" + key + "' " + what);
}

template <class T>
T read_scalar(const YAML::Node& node, const std::string& source, const std::string& key, const std::string& expected) {
  if (!node.IsScalar()) fail(source, key, "must be " + expected);
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    fail(source, key, "is '" + node.Scalar() + "', expected " + expected);
  }
}

int read_int(const YAML::Node& node, const std::string& source, const std::string& key, int low, int high) {
  const int value = read_scalar<int>(node, source, key, "an integer");
  if (value < low || value > high) {
    fail(source, key,
         "is " + std::to_string(value) + ", expected " + std::to_string(low) + " to " + std::to_string(high));
  }
  return value;
}

using Handler = KeyHandler;

void read_section(const YAML::Node& section, const std::string& source, const std::string& prefix,
                  const std::map<std::string, Handler>& handlers) {
  read_mapping(
      section, prefix, handlers,
      [&source](const YAML::Node&, const std::string& key, const std::string& what) { fail(source, key, what); });
}

// A scalar that must be one of a few words, parsed into its enum by `parse`.
template <class T, class Parse>
T read_word(const YAML::Node& node, const std::string& source, const std::string& key, const std::string& expected,
            Parse parse) {
  const std::string word = read_scalar<std::string>(node, source, key, expected);
  const std::optional<T> value = parse(word);
  if (!value) fail(source, key, "is '" + word + "', expected " + expected);
  return *value;
}

std::vector<TeamConfig> read_teams(const YAML::Node& node, const std::string& source) {
  if (!node.IsMap()) fail(source, "teams", "must map a colour (blue, red) to its settings");
  std::vector<TeamConfig> teams;
  std::map<league::Team, int> seen_at_line;
  for (const auto& entry : node) {
    const int line = entry.first.Mark().line + 1;
    if (!entry.first.IsScalar()) {
      fail(source, "teams",
           "has a key at line " + std::to_string(line) + " that is not a team colour; write blue: or red:");
    }
    const std::string colour = entry.first.as<std::string>();
    const std::string prefix = "teams." + colour;
    const auto team_colour = league::parse_team(colour);
    if (!team_colour || colour != league::team_name(*team_colour)) {
      fail(source, prefix, "is not a team colour: use blue or red");
    }
    if (const auto first = seen_at_line.find(*team_colour); first != seen_at_line.end()) {
      fail(source, prefix,
           "is given twice, at lines " + std::to_string(first->second) + " and " + std::to_string(line) + "; keep one");
    }
    seen_at_line.emplace(*team_colour, line);
    TeamConfig team;
    team.colour = *team_colour;
    team.behaviour = team.colour == league::Team::Blue ? league::Behaviour::Thesis : league::Behaviour::Baseline;
    read_section(
        entry.second, source, prefix,
        {{"robots", [&](const YAML::Node& n, const std::string& k) { team.robots = read_int(n, source, k, 1, 4); }},
         {"behaviour", [&](const YAML::Node& n, const std::string& k) {
            team.behaviour =
                read_word<league::Behaviour>(n, source, k, std::string(league::kBehaviourNames),
                                             [](std::string_view w) { return league::behaviour_from_name(w); });
          }}});
    teams.push_back(team);
  }
  return teams;
}

std::optional<HostsMode> hosts_mode_from_name(std::string_view name) {
  if (name == "loopback") return HostsMode::Loopback;
  if (name == "netns") return HostsMode::Netns;
  return std::nullopt;
}

// match.hosts: netns gives every robot its own network namespace and the net commands act in
// nftables there; the DDS-level fault layer would act on them a second time, so the two are
// exclusive. (peer_hosts is the launcher's to fill in then; it checks that itself, since the
// config it writes for the processes has them.)
void check_hosts(const MatchConfig& config, const std::string& source) {
  if (config.hosts != HostsMode::Netns) return;
  if (config.fault_injection) {
    fail(source, "match.fault_injection",
         "cannot be true with match.hosts: netns (the net commands then act in nftables between the namespaces); "
         "remove one of the two");
  }
}

}  // namespace

MatchConfig parse_match_config(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML at line " + std::to_string(e.mark.line + 1) + ", column " +
                      std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  MatchConfig config;
  // An empty file (or one of comments only) is most likely a mistake, such as a config written
  // by a tool that failed; no config file at all is how to ask for the defaults.
  if (root.IsNull()) {
    throw ConfigError(source +
                      ": is empty; give the settings to change (README, \"Config files\"), or no "
                      "config file for the default match");
  }
  auto integer = [&](int& field, int low, int high) {
    return [&field, low, high, &source](const YAML::Node& n, const std::string& k) {
      field = read_int(n, source, k, low, high);
    };
  };
  read_section(
      root, source, "",
      {{"match",
        [&](const YAML::Node& section, const std::string& prefix) {
          read_section(
              section, source, prefix,
              {{"domain_id",
                [&](const YAML::Node& n, const std::string& k) { config.domain_id = read_int(n, source, k, 0, 232); }},
               {"id",
                [&](const YAML::Node& n, const std::string& k) {
                  config.match_id = read_scalar<std::string>(n, source, k, "a match id");
                  const bool word = !config.match_id.empty() && config.match_id.size() <= 64 &&
                                    std::all_of(config.match_id.begin(), config.match_id.end(), [](char c) {
                                      return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
                                    });
                  if (!word) fail(source, k, "is '" + config.match_id + "', expected 1 to 64 of A-Z a-z 0-9 _ -");
                }},
               {"clock",
                [&](const YAML::Node& n, const std::string& k) {
                  config.clock =
                      read_word<comms::ClockMode>(n, source, k, "lockstep or realtime",
                                                  [](std::string_view w) { return comms::parse_clock_mode(w); });
                }},
               {"seed",
                [&](const YAML::Node& n, const std::string& k) {
                  config.seed = read_scalar<uint32_t>(n, source, k, "a non-negative integer");
                }},
               {"log_level",
                [&](const YAML::Node& n, const std::string& k) {
                  config.log_level = read_scalar<std::string>(n, source, k, "trace, debug, info, warn or error");
                }},
               {"loopback_only",
                [&](const YAML::Node& n, const std::string& k) {
                  config.loopback_only = read_scalar<bool>(n, source, k, "true or false");
                }},
               {"fault_injection",
                [&](const YAML::Node& n, const std::string& k) {
                  config.fault_injection = read_scalar<bool>(n, source, k, "true or false");
                }},
               {"shared_memory",
                [&](const YAML::Node& n, const std::string& k) {
                  config.shared_memory = read_scalar<bool>(n, source, k, "true or false");
                }},
               {"radio_delay_frames", integer(config.radio_delay_frames, 1, 30)},
               {"hosts",
                [&](const YAML::Node& n, const std::string& k) {
                  config.hosts = read_word<HostsMode>(
                      n, source, k,
                      "loopback (every process on this host's loopback, the default) or netns (every robot in its "
                      "own network namespace; needs root)",
                      hosts_mode_from_name);
                }},
               {"peer_hosts",
                [&](const YAML::Node& n, const std::string& k) {
                  if (!n.IsSequence()) fail(source, k, "must be a list of host addresses, e.g. [192.0.2.7]");
                  config.peer_hosts.clear();
                  for (const auto& host : n)
                    config.peer_hosts.push_back(read_scalar<std::string>(host, source, k, "an IPv4 address"));
                }},
               {"security",
                [&](const YAML::Node& n, const std::string& k) {
                  config.security = read_scalar<bool>(n, source, k, "on or off");
                }},
               {"security_dir",
                [&](const YAML::Node& n, const std::string& k) {
                  config.security_dir = read_scalar<std::string>(n, source, k, "a folder");
                }},
               {"security_ca_certificate",
                [&](const YAML::Node& n, const std::string& k) {
                  config.security_ca_certificate = read_scalar<std::string>(n, source, k, "a PEM file");
                }},
               {"security_ca_key",
                [&](const YAML::Node& n, const std::string& k) {
                  config.security_ca_key = read_scalar<std::string>(n, source, k, "a PEM file");
                }},
               {"discovery_timeout_ms", integer(config.discovery_timeout_ms, 100, 600000)},
               {"wall_timeout_s", integer(config.wall_timeout_s, 0, 86400)}});
        }},
       {"teams", [&](const YAML::Node& section, const std::string&) { config.teams = read_teams(section, source); }},
       {"game",
        [&](const YAML::Node& section, const std::string& prefix) {
          read_section(section, source, prefix,
                       {{"half_duration_s", integer(config.half_duration_s, 1, 3600)},
                        {"halves", integer(config.halves, 1, 2)},
                        {"initial_s", integer(config.initial_s, 0, 600)},
                        {"ready_s", integer(config.ready_s, 0, 600)},
                        {"set_s", integer(config.set_s, 0, 600)}});
        }},
       {"reality_gap",
        [&](const YAML::Node& section, const std::string& prefix) {
          auto& gap = config.reality_gap;
          const auto number = [&](double& field) {
            return [&](const YAML::Node& n, const std::string& k) {
              field = read_scalar<double>(n, source, k, "a number (0 turns the model off)");
            };
          };
          // `ideal: true` (every model off) or `calibrated: true` (every model at its calibrated
          // value) applies first, whatever its place; the other keys then set single models.
          const auto flag = [&](const YAML::Node& n, const std::string& k) {
            return read_scalar<bool>(n, source, k, "true or false");
          };
          if (section.IsMap()) {
            const bool ideal = section["ideal"] && flag(section["ideal"], prefix + ".ideal");
            const bool calibrated = section["calibrated"] && flag(section["calibrated"], prefix + ".calibrated");
            if (ideal && calibrated) fail(source, prefix, "cannot be both ideal and calibrated; keep one");
            if (ideal) gap = world_sim::ideal_world();
            if (calibrated) gap = world_sim::calibrated_gap();
          }
          read_section(section, source, prefix,
                       {{"ideal", [&](const YAML::Node& n, const std::string& k) { flag(n, k); }},
                        {"calibrated", [&](const YAML::Node& n, const std::string& k) { flag(n, k); }},
                        {"camera_exposure_ms", number(gap.camera.exposure_ms)},
                        {"head_latency_ms", number(gap.head.command_latency_ms)},
                        {"head_accel_deg_s2", number(gap.head.max_accel_deg_s2)},
                        {"head_gain_per_s", number(gap.head.position_gain_per_s)},
                        {"kick_direction_sd_deg", number(gap.kick.direction_sd_deg)},
                        {"kick_speed_sd_fraction", number(gap.kick.speed_sd_fraction)}});
        }},
       {"sim", [&](const YAML::Node& section, const std::string& prefix) {
          read_section(section, source, prefix,
                       {{"frame_timeout_ms", integer(config.frame_timeout_ms, 1, 60000)},
                        {"startup_timeout_ms", integer(config.startup_timeout_ms, 0, 600000)},
                        {"realtime_hz", [&](const YAML::Node& n, const std::string& k) {
                           config.realtime_hz = read_scalar<double>(n, source, k, "a frame rate in Hz");
                         }}});
        }}});
  check_match_config(config, source);
  return config;
}

bool security_on(const MatchConfig& config) { return config.security.value_or(!config.loopback_only); }

void check_match_config(const MatchConfig& config, const std::string& source) {
  static const std::set<std::string> levels{"trace", "debug", "info", "warn", "error"};
  if (!levels.contains(config.log_level)) {
    fail(source, "match.log_level", "is '" + config.log_level + "', expected trace, debug, info, warn or error");
  }
  if (!(config.realtime_hz >= 1.0 && config.realtime_hz <= 1000.0)) {
    fail(source, "sim.realtime_hz", "must be between 1 and 1000");
  }
  if (config.teams.empty()) fail(source, "teams", "must name at least one team");
  if (const auto why = world_sim::check_reality_gap(config.reality_gap)) throw ConfigError(source + ": " + *why);
  check_hosts(config, source);
  if (config.security_ca_certificate.empty() != config.security_ca_key.empty()) {
    fail(source, config.security_ca_key.empty() ? "match.security_ca_key" : "match.security_ca_certificate",
         "is missing: a CA of your own needs both its certificate and its key");
  }
  for (const auto& host : config.peer_hosts) {
    int a = 0, b = 0, c = 0, d = 0;
    char rest = 0;
    if (std::sscanf(host.c_str(), "%d.%d.%d.%d%c", &a, &b, &c, &d, &rest) != 4 || a > 255 || b > 255 || c > 255 ||
        d > 255 || a < 0 || b < 0 || c < 0 || d < 0) {
      fail(source, "match.peer_hosts", "has '" + host + "', which is not an IPv4 address");
    }
  }
  if (config.loopback_only && !config.peer_hosts.empty()) {
    fail(source, "match.peer_hosts",
         "needs match.loopback_only: false (peers on other hosts are unreachable over loopback)");
  }
  std::set<league::Team> seen;
  for (const auto& team : config.teams) {
    const std::string prefix = "teams." + std::string(league::team_name(team.colour));
    if (!seen.insert(team.colour).second) fail(source, prefix, "appears twice");
    if (team.robots < 1 || team.robots > league::kPlayersPerTeam) fail(source, prefix + ".robots", "must be 1 to 4");
  }
}

MatchConfig load_match_config(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ConfigError(path + ": cannot open the match config (check the path)");
  std::stringstream text;
  text << file.rdbuf();
  return parse_match_config(text.str(), path);
}

std::string to_yaml(const MatchConfig& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "match" << YAML::Value << YAML::BeginMap;
  if (config.domain_id) out << YAML::Key << "domain_id" << YAML::Value << *config.domain_id;
  if (!config.match_id.empty()) out << YAML::Key << "id" << YAML::Value << config.match_id;
  out << YAML::Key << "clock" << YAML::Value << std::string(comms::clock_mode_name(config.clock));
  out << YAML::Key << "seed" << YAML::Value << config.seed;
  out << YAML::Key << "log_level" << YAML::Value << config.log_level;
  out << YAML::Key << "loopback_only" << YAML::Value << config.loopback_only;
  out << YAML::Key << "fault_injection" << YAML::Value << config.fault_injection;
  out << YAML::Key << "shared_memory" << YAML::Value << config.shared_memory;
  out << YAML::Key << "radio_delay_frames" << YAML::Value << config.radio_delay_frames;
  out << YAML::Key << "hosts" << YAML::Value << std::string(hosts_mode_name(config.hosts));
  if (config.security) out << YAML::Key << "security" << YAML::Value << *config.security;
  if (!config.security_dir.empty()) out << YAML::Key << "security_dir" << YAML::Value << config.security_dir;
  if (!config.security_ca_certificate.empty()) {
    out << YAML::Key << "security_ca_certificate" << YAML::Value << config.security_ca_certificate;
  }
  if (!config.security_ca_key.empty()) out << YAML::Key << "security_ca_key" << YAML::Value << config.security_ca_key;
  if (!config.peer_hosts.empty()) out << YAML::Key << "peer_hosts" << YAML::Value << YAML::Flow << config.peer_hosts;
  out << YAML::Key << "discovery_timeout_ms" << YAML::Value << config.discovery_timeout_ms;
  out << YAML::Key << "wall_timeout_s" << YAML::Value << config.wall_timeout_s;
  out << YAML::EndMap;
  out << YAML::Key << "teams" << YAML::Value << YAML::BeginMap;
  for (const auto& team : config.teams) {
    out << YAML::Key << std::string(league::team_name(team.colour)) << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "robots" << YAML::Value << team.robots;
    out << YAML::Key << "behaviour" << YAML::Value << std::string(league::behaviour_name(team.behaviour));
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "game" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "half_duration_s" << YAML::Value << config.half_duration_s;
  out << YAML::Key << "halves" << YAML::Value << config.halves;
  out << YAML::Key << "initial_s" << YAML::Value << config.initial_s;
  out << YAML::Key << "ready_s" << YAML::Value << config.ready_s;
  out << YAML::Key << "set_s" << YAML::Value << config.set_s;
  out << YAML::EndMap;
  out << YAML::Key << "sim" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "frame_timeout_ms" << YAML::Value << config.frame_timeout_ms;
  out << YAML::Key << "startup_timeout_ms" << YAML::Value << config.startup_timeout_ms;
  out << YAML::Key << "realtime_hz" << YAML::Value << config.realtime_hz;
  out << YAML::EndMap;
  const auto& gap = config.reality_gap;
  out << YAML::Key << "reality_gap" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "camera_exposure_ms" << YAML::Value << gap.camera.exposure_ms;
  out << YAML::Key << "head_latency_ms" << YAML::Value << gap.head.command_latency_ms;
  out << YAML::Key << "head_accel_deg_s2" << YAML::Value << gap.head.max_accel_deg_s2;
  out << YAML::Key << "head_gain_per_s" << YAML::Value << gap.head.position_gain_per_s;
  out << YAML::Key << "kick_direction_sd_deg" << YAML::Value << gap.kick.direction_sd_deg;
  out << YAML::Key << "kick_speed_sd_fraction" << YAML::Value << gap.kick.speed_sd_fraction;
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string_view hosts_mode_name(HostsMode mode) { return mode == HostsMode::Netns ? "netns" : "loopback"; }

const TeamConfig* find_team(const MatchConfig& config, league::Team colour) {
  for (const auto& team : config.teams) {
    if (team.colour == colour) return &team;
  }
  return nullptr;
}

}  // namespace fourlegs::runtime
