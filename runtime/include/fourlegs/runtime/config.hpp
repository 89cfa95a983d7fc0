#pragma once
// The match config: one YAML file read by the launcher and by every process of a match.
// Defaults live here in code; the file overrides what it names. Unknown keys are errors,
// so a typo never silently falls back to a default.

#include <fourlegs/comms/qos.hpp>
#include <fourlegs/league/behaviour.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/kickoff.hpp>
#include <fourlegs/world_sim/reality_gap.hpp>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fourlegs::runtime {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where the processes run (docs/faults.md "Separate hosts"): all in this network namespace, or
// each robot in its own network namespace behind a bridge, with the net commands carried out by
// nftables (needs root; the launcher then sets loopback_only and peer_hosts itself).
enum class HostsMode : std::uint8_t { Loopback, Netns };
std::string_view hosts_mode_name(HostsMode mode);  // "loopback", "netns"

// Config values are parsed into these once, when the file is read; nothing re-parses them.
struct TeamConfig {
  league::Team colour = league::Team::Blue;
  int robots = 4;  // players 1..robots take part
  league::Behaviour behaviour = league::Behaviour::Thesis;
};

struct MatchConfig;
// Whether the match runs with DDS Security: match.security, or its default.
bool security_on(const MatchConfig& config);

struct MatchConfig {
  std::optional<int> domain_id;  // none: the launcher picks a free one
  // The match's identity (match.id, 1-64 of A-Z a-z 0-9 _ -): every participant announces it,
  // and samples from participants of another match on the same domain are dropped and counted.
  // The launcher makes a random one when none is given; empty: processes run by hand hear all.
  std::string match_id;
  comms::ClockMode clock = comms::ClockMode::Lockstep;
  uint32_t seed = 1;
  // DESIGN.md: loopback only by default. A robot on another host: loopback_only false and
  // the other hosts' addresses in peer_hosts, on every host of the match.
  bool loopback_only = true;
  std::vector<std::string> peer_hosts;
  // The fault layer beneath DDS (docs/faults.md): every participant follows net/faults. Off by
  // default, so the normal transport path is untouched.
  bool fault_injection = false;
  // Fast DDS's shared-memory transport between the processes of this host, beside UDP. Off by
  // default: on this 2-core machine it makes a match no faster (docs/performance.md). Never with
  // the fault layer beneath DDS (real time with fault_injection: every sample must cross UDP,
  // where it acts) nor with match.hosts: netns (each namespace is a host of its own).
  bool shared_memory = false;
  // Lock-step: a step for frame N reads the team messages and game state of frame N - d
  // (DESIGN.md "Clock modes"). 1, a 2005 robot's next vision frame: the 802.11b radio and the
  // game controller's UDP broadcast took a few milliseconds, well inside the 33 ms of a frame, so
  // what a teammate sent while processing one camera image was there for the robot's next one.
  // 0 is not possible: a frame's messages are made while the frame is stepped.
  int radio_delay_frames = 1;
  HostsMode hosts = HostsMode::Loopback;
  // DDS Security (docs/security.md): every participant authenticates with the match's CA,
  // discovery is encrypted and each process may write only its own topics. security_dir: the
  // match's security folder (the launcher makes it in the run folder and sets this for its
  // processes); security_ca_*: the user's own CA, for a match across hosts. Unset: on for a
  // match across hosts (loopback_only false), off on one host, where it costs a third of the
  // frame rate and guards against nobody but the host's own users (docs/security.md).
  std::optional<bool> security;
  std::string security_dir;
  std::string security_ca_certificate;
  std::string security_ca_key;
  std::vector<TeamConfig> teams{{league::Team::Blue, 4, league::Behaviour::Thesis},
                                {league::Team::Red, 4, league::Behaviour::Baseline}};

  // game controller
  int half_duration_s = 600;
  int halves = 2;
  int initial_s = 1;                   // time in INITIAL before READY
  int ready_s = league::kReadyLimitS;  // READY time limit: robots walk to their kick-off positions
  int set_s = 1;                       // SET before PLAYING

  // simulator
  int frame_timeout_ms = 250;      // lock-step: a robot silent this long is marked frozen
  int startup_timeout_ms = 15000;  // lock-step: how long to wait for every robot to connect
  double realtime_hz = 30.0;
  // The simulator's reality gap (`reality_gap:`, docs/simulator.md): its models' parameters,
  // or `ideal: true` for every model off.
  world_sim::RealityGap reality_gap;

  // launcher
  int discovery_timeout_ms = 15000;
  int wall_timeout_s = 0;  // 0: derived from the game length

  std::string log_level = "info";
};

// Throws ConfigError naming the file, the key and what is expected.
MatchConfig load_match_config(const std::string& path);
MatchConfig parse_match_config(const std::string& yaml_text, const std::string& source_name);
// Checks cross-field rules (team colours, robot counts, clock); throws ConfigError.
void check_match_config(const MatchConfig& config, const std::string& source_name);
std::string to_yaml(const MatchConfig& config);

const TeamConfig* find_team(const MatchConfig& config, league::Team colour);

}  // namespace fourlegs::runtime
