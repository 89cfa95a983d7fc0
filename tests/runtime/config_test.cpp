// The match config: defaults, overrides, and errors that name the file, the key and the fix.

#include <fourlegs/runtime/config.hpp>
#include <fourlegs/runtime/shell.hpp>

#include <gtest/gtest.h>

namespace fourlegs::runtime {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_match_config(yaml, "match.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MatchConfig, WithoutSettingsItIsTheDefault4v4Match) {
  const MatchConfig config;
  EXPECT_EQ(config.clock, comms::ClockMode::Lockstep);
  ASSERT_EQ(config.teams.size(), 2u);
  EXPECT_EQ(config.teams[0].robots, 4);
  EXPECT_EQ(config.half_duration_s, 600);
  EXPECT_EQ(config.halves, 2);
  EXPECT_FALSE(config.domain_id);
}

// An empty file, a key given twice and a key that is not a word are errors with the file, the
// key and the line, where YAML alone would play the default match or let the last key win.
TEST(MatchConfig, EmptyFilesTwiceGivenKeysAndNonWordKeysAreErrors) {
  for (const std::string empty : {"", "\n\n", "# only a comment\n"}) {
    const auto error = error_of(empty);
    EXPECT_NE(error.find("match.yaml: is empty"), std::string::npos) << error;
    EXPECT_NE(error.find("no config file for the default match"), std::string::npos) << error;
  }
  const auto twice = error_of("game:\n  halves: 1\n  half_duration_s: 60\n  halves: 2\n");
  EXPECT_NE(twice.find("'game.halves' is given twice, at lines 2 and 4; keep one"), std::string::npos) << twice;
  const auto section_twice = error_of("game: {halves: 1}\nteams: {blue: {robots: 2}}\ngame: {halves: 2}\n");
  EXPECT_NE(section_twice.find("'game' is given twice, at lines 1 and 3"), std::string::npos) << section_twice;
  const auto robots_twice = error_of("teams: {blue: {robots: 2, robots: 3}}\n");
  EXPECT_NE(robots_twice.find("'teams.blue.robots' is given twice"), std::string::npos) << robots_twice;
  const auto not_a_word = error_of("game:\n  [halves]: 1\n");
  EXPECT_NE(not_a_word.find("'game' has a key at line 2 that is not a plain word"), std::string::npos) << not_a_word;
  // Under teams: the keys are colours; yaml-cpp alone said "bad conversion" with no file or key.
  const auto not_a_colour = error_of("teams:\n  [blue]: {robots: 2}\n");
  EXPECT_NE(not_a_colour.find("match.yaml: 'teams' has a key at line 2 that is not a team colour"), std::string::npos)
      << not_a_colour;
  const auto team_twice = error_of("teams:\n  blue: {robots: 1}\n  blue: {robots: 2}\n");
  EXPECT_NE(team_twice.find("'teams.blue' is given twice, at lines 2 and 3; keep one"), std::string::npos)
      << team_twice;
  const auto not_a_scalar = error_of("game: {halves: [1, 2]}\n");
  EXPECT_NE(not_a_scalar.find("'game.halves'"), std::string::npos) << not_a_scalar;
}

TEST(MatchConfig, FileOverridesWhatItNames) {
  const auto config = parse_match_config(
      "match: {domain_id: 12, clock: realtime, seed: 9}\n"
      "teams:\n  red: {robots: 2}\n"
      "game: {half_duration_s: 30, halves: 1}\n"
      "sim: {frame_timeout_ms: 500}\n",
      "match.yaml");
  EXPECT_EQ(config.domain_id, 12);
  EXPECT_EQ(config.clock, comms::ClockMode::Realtime);
  EXPECT_EQ(config.seed, 9u);
  ASSERT_EQ(config.teams.size(), 1u);
  EXPECT_EQ(config.teams[0].colour, league::Team::Red);
  EXPECT_EQ(config.teams[0].robots, 2);
  EXPECT_EQ(config.teams[0].behaviour, league::Behaviour::Baseline);
  EXPECT_EQ(config.half_duration_s, 30);
  EXPECT_EQ(config.frame_timeout_ms, 500);
}

TEST(MatchConfig, UnknownKeyIsAnErrorNamingTheKnownOnes) {
  const auto error = error_of("game: {half_duration: 30}\n");
  EXPECT_NE(error.find("match.yaml"), std::string::npos) << error;
  EXPECT_NE(error.find("game.half_duration"), std::string::npos) << error;
  EXPECT_NE(error.find("half_duration_s"), std::string::npos) << error;
}

TEST(MatchConfig, BadValuesNameTheKeyAndTheRange) {
  EXPECT_NE(error_of("teams: {blue: {robots: 7}}").find("teams.blue.robots"), std::string::npos);
  EXPECT_NE(error_of("teams: {green: {robots: 2}}").find("blue or red"), std::string::npos);
  EXPECT_NE(error_of("match: {clock: fast}").find("lockstep or realtime"), std::string::npos);
  EXPECT_NE(error_of("match: {domain_id: 500}").find("0 to 232"), std::string::npos);
  EXPECT_NE(error_of("game: {halves: many}").find("expected an integer"), std::string::npos);
}

TEST(MatchConfig, BrokenYamlReportsLineAndColumn) {
  const auto error = error_of("game:\n  halves: [1,\n");
  EXPECT_NE(error.find("line"), std::string::npos) << error;
}

// Config words are parsed into enums once, with the key and the choices in the error.
TEST(MatchConfig, WordsBecomeEnumsWhenTheFileIsRead) {
  const auto config = parse_match_config(
      "match: {hosts: netns, clock: realtime}\nteams: {red: {behaviour: thesis}, blue: {behaviour: baseline}}\n",
      "m.yaml");
  EXPECT_EQ(config.hosts, HostsMode::Netns);
  EXPECT_EQ(config.clock, comms::ClockMode::Realtime);
  ASSERT_EQ(config.teams.size(), 2u);
  EXPECT_EQ(config.teams[0].colour, league::Team::Red);
  EXPECT_EQ(config.teams[0].behaviour, league::Behaviour::Thesis);
  EXPECT_EQ(config.teams[1].behaviour, league::Behaviour::Baseline);
  ASSERT_NE(find_team(config, league::Team::Blue), nullptr);
  EXPECT_EQ(find_team(config, league::Team::Blue)->behaviour, league::Behaviour::Baseline);
  const auto again = parse_match_config(to_yaml(config), "again.yaml");
  EXPECT_EQ(again.hosts, HostsMode::Netns);
  EXPECT_EQ(again.clock, comms::ClockMode::Realtime);
  EXPECT_EQ(again.teams[0].behaviour, league::Behaviour::Thesis);
  EXPECT_EQ(MatchConfig{}.hosts, HostsMode::Loopback);
  const auto hosts = error_of("match: {hosts: cloud}");
  EXPECT_NE(hosts.find("match.hosts"), std::string::npos) << hosts;
  EXPECT_NE(hosts.find("'cloud'"), std::string::npos) << hosts;
  EXPECT_NE(hosts.find("loopback"), std::string::npos) << hosts;
  // The strong opponent (league/behaviour.hpp) by its word, and back through YAML.
  const auto strong = parse_match_config("teams: {red: {behaviour: strong}}\n", "s.yaml");
  ASSERT_EQ(strong.teams.size(), 1u);
  EXPECT_EQ(strong.teams[0].behaviour, league::Behaviour::Strong);
  EXPECT_EQ(parse_match_config(to_yaml(strong), "again.yaml").teams[0].behaviour, league::Behaviour::Strong);
  const auto behaviour = error_of("teams: {blue: {behaviour: clever}}");
  EXPECT_NE(behaviour.find("teams.blue.behaviour"), std::string::npos) << behaviour;
  EXPECT_NE(behaviour.find("thesis, strong or baseline"), std::string::npos) << behaviour;
  EXPECT_NE(error_of("teams: {Blue: {robots: 2}}").find("blue or red"), std::string::npos)
      << "colours are lower case, as everywhere in the config";
}

TEST(MatchConfig, RoundTripsThroughYaml) {
  auto config = parse_match_config("match: {domain_id: 3, seed: 4}\nteams: {blue: {robots: 3}}\n", "a.yaml");
  const auto again = parse_match_config(to_yaml(config), "b.yaml");
  EXPECT_EQ(again.domain_id, 3);
  EXPECT_EQ(again.seed, 4u);
  ASSERT_EQ(again.teams.size(), 1u);
  EXPECT_EQ(again.teams[0].robots, 3);
}

// The simulator's reality gap (world_sim/reality_gap.hpp): off by default, the calibrated set or
// single models by key, checked, and carried to the processes through the written config.
TEST(MatchConfig, RealityGapIsReadCheckedAndWrittenBack) {
  EXPECT_EQ(MatchConfig{}.reality_gap.camera.exposure_ms, 0.0);
  const auto calibrated = parse_match_config("reality_gap: {head_gain_per_s: 10, calibrated: true}\n", "g.yaml");
  EXPECT_EQ(calibrated.reality_gap.camera.exposure_ms, world_sim::calibrated_gap().camera.exposure_ms);
  EXPECT_EQ(calibrated.reality_gap.head.command_latency_ms, 32.0);
  EXPECT_EQ(calibrated.reality_gap.head.position_gain_per_s, 10.0) << "a single key applies after the set";
  const auto again = parse_match_config(to_yaml(calibrated), "again.yaml");
  EXPECT_EQ(again.reality_gap.camera.exposure_ms, 7.0);
  EXPECT_EQ(again.reality_gap.head.max_accel_deg_s2, 4000.0);
  EXPECT_EQ(again.reality_gap.head.position_gain_per_s, 10.0);
  const auto one = parse_match_config("reality_gap: {camera_exposure_ms: 5}\n", "g.yaml");
  EXPECT_EQ(one.reality_gap.camera.exposure_ms, 5.0);
  EXPECT_EQ(one.reality_gap.head.command_latency_ms, 0.0);
  const auto negative = error_of("reality_gap: {camera_exposure_ms: -1}\n");
  EXPECT_NE(negative.find("match.yaml"), std::string::npos) << negative;
  EXPECT_NE(negative.find("reality_gap.camera_exposure_ms"), std::string::npos) << negative;
  EXPECT_NE(error_of("reality_gap: {ideal: true, calibrated: true}\n").find("keep one"), std::string::npos);
  EXPECT_NE(error_of("reality_gap: {head_latency: 3}\n").find("head_latency_ms"), std::string::npos);
  EXPECT_NE(error_of("reality_gap: {head_accel_deg_s2: fast}\n").find("reality_gap.head_accel_deg_s2"),
            std::string::npos);
  // The kick variability: calibrated with the rest, a key of its own, written back, checked.
  EXPECT_EQ(calibrated.reality_gap.kick.direction_sd_deg, 8.0);
  EXPECT_EQ(again.reality_gap.kick.speed_sd_fraction, 0.15);
  const auto kick = parse_match_config("reality_gap: {kick_direction_sd_deg: 12}\n", "g.yaml");
  EXPECT_EQ(kick.reality_gap.kick.direction_sd_deg, 12.0);
  EXPECT_EQ(kick.reality_gap.kick.speed_sd_fraction, 0.0);
  EXPECT_EQ(parse_match_config(to_yaml(kick), "again.yaml").reality_gap.kick.direction_sd_deg, 12.0);
  const auto wide = error_of("reality_gap: {kick_speed_sd_fraction: 0.9}\n");
  EXPECT_NE(wide.find("reality_gap.kick_speed_sd_fraction must be between 0 and 0.5"), std::string::npos) << wide;
}

TEST(MatchProcesses, NamesEveryProcessOfTheMatch) {
  auto config = parse_match_config("teams: {blue: {robots: 2}, red: {robots: 1}}", "m.yaml");
  const std::vector<std::string> expected{"world_sim", "game_controller", "robot_agent/blue/1", "robot_agent/blue/2",
                                          "robot_agent/red/1"};
  EXPECT_EQ(match_processes(config), expected);
  EXPECT_EQ(peers_of(config, "robot_agent/blue/2").size(), 4u);
  EXPECT_EQ(file_stem("robot_agent/red/1"), "robot_agent_red_1");
}

}  // namespace
}  // namespace fourlegs::runtime

namespace fourlegs::runtime {
namespace {

TEST(MatchConfig, FaultInjectionIsOffUnlessAsked) {
  EXPECT_FALSE(MatchConfig{}.fault_injection);
  const auto config = parse_match_config("match: {fault_injection: true}", "m.yaml");
  EXPECT_TRUE(config.fault_injection);
  EXPECT_TRUE(parse_match_config(to_yaml(config), "again.yaml").fault_injection);
  EXPECT_NE(error_of("match: {fault_injection: maybe}").find("match.fault_injection"), std::string::npos);
}

// Shared memory is off unless asked, and never reaches a participant with the fault layer or in
// separate network namespaces (participant_options).
TEST(MatchConfig, SharedMemoryIsOffUnlessAskedAndNeverWithFaultsOrNamespaces) {
  EXPECT_FALSE(MatchConfig{}.shared_memory);
  EXPECT_FALSE(comms::uses_shared_memory(participant_options(MatchConfig{}, "world_sim")));
  const auto config = parse_match_config("match: {shared_memory: true}", "m.yaml");
  EXPECT_TRUE(config.shared_memory);
  EXPECT_TRUE(parse_match_config(to_yaml(config), "again.yaml").shared_memory);
  EXPECT_TRUE(comms::uses_shared_memory(participant_options(config, "world_sim")));
  const auto realtime_faults =
      parse_match_config("match: {shared_memory: true, clock: realtime, fault_injection: true}", "m.yaml");
  EXPECT_FALSE(comms::uses_shared_memory(participant_options(realtime_faults, "world_sim")));
  auto namespaces = config;
  namespaces.hosts = HostsMode::Netns;
  EXPECT_FALSE(comms::uses_shared_memory(participant_options(namespaces, "world_sim")));
  EXPECT_NE(error_of("match: {shared_memory: often}").find("match.shared_memory"), std::string::npos);
}

TEST(MatchConfig, PeerHostsNeedLoopbackOffAndValidAddresses) {
  const auto config = parse_match_config("match: {loopback_only: false, peer_hosts: [192.0.2.7, 127.0.0.1]}", "m.yaml");
  EXPECT_FALSE(config.loopback_only);
  EXPECT_EQ(config.peer_hosts.size(), 2u);
  EXPECT_NE(error_of("match: {peer_hosts: [192.0.2.7]}").find("loopback_only"), std::string::npos);
  EXPECT_NE(error_of("match: {loopback_only: false, peer_hosts: [robot7]}").find("not an IPv4 address"),
            std::string::npos);
  EXPECT_NE(error_of("match: {loopback_only: false, peer_hosts: 192.0.2.7}").find("list"), std::string::npos);
  const auto again = parse_match_config(to_yaml(config), "again.yaml");
  EXPECT_EQ(again.peer_hosts, config.peer_hosts);
}

}  // namespace
}  // namespace fourlegs::runtime

namespace fourlegs::runtime {
namespace {

TEST(MatchConfig, SecurityIsOnAcrossHostsUnlessSaidAndRoundTrips) {
  EXPECT_FALSE(security_on(MatchConfig{})) << "one host: off by default";
  const auto across = parse_match_config("match: {loopback_only: false, peer_hosts: [192.0.2.7]}\n", "m.yaml");
  EXPECT_TRUE(security_on(across)) << "across hosts: on by default";
  const auto on = parse_match_config("match: {security: on, security_dir: /tmp/x}\n", "m.yaml");
  EXPECT_TRUE(security_on(on));
  const auto again = parse_match_config(to_yaml(on), "again.yaml");
  EXPECT_TRUE(security_on(again));
  EXPECT_EQ(again.security_dir, "/tmp/x");
  EXPECT_FALSE(security_on(parse_match_config("match: {security: off, loopback_only: false}\n", "m.yaml")));
}

TEST(MatchConfig, AUserCaNeedsItsCertificateAndItsKey) {
  try {
    parse_match_config("match: {security_ca_certificate: ca.pem}\n", "m.yaml");
    FAIL() << "a CA without its key was taken";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("match.security_ca_key"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_match_config("match: {security: perhaps}\n", "m.yaml"), ConfigError);
}

}  // namespace
}  // namespace fourlegs::runtime
