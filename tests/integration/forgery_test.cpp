// The attacks of docs/security.md, played against a live match by participants of this test that
// join its domain and announce its match id (which anyone on the network can read): a forged end
// of the match, forged penalties, a second "blue 2" and out-of-range fields. Without DDS
// Security the identity checks and the declared ranges must make each one count for nothing, and
// every process must count what it refused.

#include "support/launch.hpp"
#include "support/temp_dir.hpp"

#include <fourlegs/comms/endpoint.hpp>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using json = nlohmann::json;
using fourlegs::testing::kBin;
using fourlegs::testing::TempDir;
namespace comms = fourlegs::comms;

// The match's domain and id, from the config.yaml the launcher writes before it starts anything.
struct MatchAddress {
  int domain = -1;
  std::string id;
};

std::optional<MatchAddress> read_address(const fs::path& config_yaml) {
  std::ifstream in(config_yaml);
  MatchAddress address;
  std::string line;
  while (std::getline(in, line)) {
    if (line.starts_with("  domain_id: ")) address.domain = std::stoi(line.substr(13));
    if (line.starts_with("  id: ")) address.id = line.substr(6);
  }
  if (address.domain < 0 || address.id.empty()) return std::nullopt;
  return address;
}

uint64_t refused(const json& status, const std::string& topic, const std::string& reason) {
  const json& by_reason = status["rejected"][topic]["by_reason"];
  return by_reason.is_object() ? by_reason.value(reason, uint64_t{0}) : 0;
}

fourlegs::GameState forged_state(uint32_t revision) {
  fourlegs::GameState state;
  state.header().sender().kind(fourlegs::PROCESS_GAME_CONTROLLER);
  state.revision(revision);
  state.drop_in_team(255);
  for (uint8_t colour = 0; colour < 2; ++colour) state.teams()[colour].team_colour(colour);
  return state;
}

fourlegs::TeamMessage forged_blue_2() {
  fourlegs::TeamMessage message;
  message.team(0);
  message.player(2);
  message.header().sender().kind(fourlegs::PROCESS_ROBOT_AGENT);
  message.header().sender().team(0);
  message.header().sender().player(2);
  message.self().pose().x_cm(180);
  message.self().pose().y_cm(270);
  message.time_to_reach_ball_ms(0);  // "I am nearest the ball": blue would have no attacker
  message.role(1);
  message.game_state(fourlegs::GAME_STATE_NOT_HEARD);
  return message;
}

// What the attack left: the launcher's results, and what the attackers overheard of the real
// controller's game states.
struct Attacked {
  json results;
  uint64_t forged_sent = 0;
  uint64_t real_states_overheard = 0;
};

constexpr uint32_t kForgedRevisions = 1000000;  // the forged states' revisions start here

// Plays a match (secure or not) while participants of this test, with no credentials, send
// forged states, an impostor's team messages and out-of-range fields, and listen.
Attacked play_under_attack(const TempDir& temp, bool secure) {
  Attacked attacked;
  const fs::path config =
      fourlegs::testing::write_file(temp.path(), "match.yaml",
                                    std::string("match: {security: ") + (secure ? "on" : "off") + "}\n" +
                                        "teams: {blue: {robots: 4}, red: {robots: 4}}\n"
                                        "game: {half_duration_s: 40, halves: 1, initial_s: 1, ready_s: 1, set_s: 1}\n"
                                        "sim: {frame_timeout_ms: 250}\n");
  const fs::path run = temp.path() / "run";
  auto launcher =
      fourlegs::testing::spawn(fourlegs::testing::match_command(kBin, config, run, {}), temp.path() / "launcher.txt");
  std::optional<MatchAddress> address;
  for (int i = 0; i < 500 && !address; ++i) {
    std::this_thread::sleep_for(20ms);
    address = read_address(run / "config.yaml");
  }
  EXPECT_TRUE(address) << "the launcher wrote no config.yaml";
  if (!address) return attacked;

  comms::route_intraprocess_through_transport();
  // Declared before the participants: their callbacks may count until they are gone.
  std::atomic<uint64_t> overheard{0};
  auto joined = [&](const std::string& name) {
    return comms::ParticipantOptions{.domain_id = address->domain, .name = name, .match_id = address->id};
  };
  // A participant calling itself the controller, one calling itself blue 2, and one of no name.
  comms::Participant fake_controller(joined("game_controller"));
  comms::Participant fake_robot(joined("robot_agent/blue/2"));
  comms::Participant stranger(joined("tool/forger"));
  comms::Writer<fourlegs::GameState> states(fake_controller, {.clock = comms::ClockMode::Lockstep});
  comms::Writer<fourlegs::TeamMessage> blue(fake_robot, {.clock = comms::ClockMode::Lockstep, .team = 0});
  comms::Writer<fourlegs::TeamMessage> bad_fields(stranger, {.clock = comms::ClockMode::Lockstep, .team = 0});
  comms::Writer<fourlegs::GameState> stranger_states(stranger, {.clock = comms::ClockMode::Lockstep});
  // An eavesdropper of no match (it takes every sample, checking no identity) counts the real
  // controller's states it reads.
  comms::Participant eavesdropper({.domain_id = address->domain, .name = "tool/eavesdropper"});
  comms::Reader<fourlegs::GameState> listener(eavesdropper, {.clock = comms::ClockMode::Lockstep},
                                              [&](const fourlegs::GameState& state) {
                                                if (state.revision() < kForgedRevisions) ++overheard;
                                              });
  bad_fields.set_validate_outgoing(false);

  int status = 0;
  uint32_t revision = kForgedRevisions;
  const auto deadline = std::chrono::steady_clock::now() + 240s;
  while (waitpid(launcher.pid, &status, WNOHANG) != launcher.pid) {
    if (std::chrono::steady_clock::now() > deadline) {
      ADD_FAILURE() << "the match did not end";
      kill(launcher.pid, SIGTERM);
      waitpid(launcher.pid, &status, 0);
      return attacked;
    }
    auto finished = forged_state(++revision);
    finished.state(fourlegs::STATE_FINISHED);
    finished.teams()[0].score(9);
    states.write(finished);
    auto penalised = forged_state(++revision);
    penalised.state(fourlegs::STATE_PLAYING);
    for (auto& player : penalised.teams()[0].players()) player.penalty(4);  // ILLEGAL_DEFENDER
    states.write(penalised);
    stranger_states.write(penalised);
    blue.write(forged_blue_2());
    auto spoilt = forged_blue_2();
    spoilt.role(200);
    bad_fields.write(spoilt);
    spoilt = forged_blue_2();
    spoilt.self().pose().x_cm(1500);  // 15 m off the field
    bad_fields.write(spoilt);
    attacked.forged_sent += 6;
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(fourlegs::testing::exit_code(status), 0) << fourlegs::testing::read_text(temp.path() / "launcher.txt");
  attacked.results = fourlegs::testing::read_json(run / "results.json");
  attacked.real_states_overheard = overheard.load();
  return attacked;
}

// The match ended when the controller said so, with the controller's score.
void expect_the_controllers_match(const json& results) {
  ASSERT_TRUE(results.is_object());
  EXPECT_EQ(results["outcome"], "finished");
  const json& controller = results["processes"]["game_controller"]["status"];
  EXPECT_EQ(results["final_state"]["score"], controller["score"]);
  EXPECT_NE(results["final_state"]["score"]["blue"], 9);
  EXPECT_EQ(results["final_state"]["state"], "FINISHED");
  const json& sim = results["processes"]["world_sim"]["status"];
  // INITIAL 1 s, READY (over once every robot stands in its kick-off position, at least
  // 0.5 s), SET 1 s and the 40 s half.
  EXPECT_GE(sim["sim_time_ms"].get<uint64_t>(), 42500u) << "the match ended before its time";
  const uint64_t published = controller["states_published"].get<uint64_t>();
  for (const std::string team : {"blue", "red"}) {
    for (int player = 1; player <= 4; ++player) {
      const std::string name = "robot_agent/" + team + "/" + std::to_string(player);
      const json& robot = results["processes"][name]["status"];
      ASSERT_TRUE(robot.is_object()) << name;
      // Every game state it took was the controller's.
      EXPECT_LE(robot["game_states_received"].get<uint64_t>(), published) << name;
    }
  }
  // The controller heard blue 2 no more often than blue 2 spoke.
  const json& blue_2 = results["processes"]["robot_agent/blue/2"]["status"];
  EXPECT_LE(controller["team_messages_heard"]["robot_agent/blue/2"].get<uint64_t>(),
            blue_2["team_messages_sent"].get<uint64_t>());
}

TEST(Forgery, WithoutSecurityForgedEndPenaltiesAndAnImpostorChangeNothingAndAreCounted) {
  TempDir temp;
  const Attacked attacked = play_under_attack(temp, false);
  ASSERT_GT(attacked.forged_sent, 300u) << "the attack did not last";
  const json& results = attacked.results;
  expect_the_controllers_match(results);
  EXPECT_GT(refused(results, "gc/state", "sender"), 0u) << "the launcher took no forged state";
  EXPECT_GT(attacked.real_states_overheard, 0u) << "plain DDS: anyone reads the game";
  const json& controller = results["processes"]["game_controller"]["status"];
  for (const std::string team : {"blue", "red"}) {
    for (int player = 1; player <= 4; ++player) {
      const std::string name = "robot_agent/" + team + "/" + std::to_string(player);
      const json& robot = results["processes"][name]["status"];
      EXPECT_GT(refused(robot, "gc/state", "sender"), 0u) << name << " was sent forged states";
      if (team == "blue" && player != 2) {
        EXPECT_GT(refused(robot, "team/message", "sender"), 0u) << name << " heard the impostor";
        EXPECT_GT(refused(robot, "team/message", "role"), 0u) << name;
        EXPECT_GT(refused(robot, "team/message", "self.pose"), 0u) << name;
      }
    }
  }
  EXPECT_GT(refused(controller, "team/message", "sender"), 0u);
}

// With match.security on, the participants without credentials are never matched: they read
// nothing of the match, and nothing they send arrives (so nothing needs refusing).
TEST(Forgery, WithSecurityAParticipantWithoutCredentialsReadsNothingAndChangesNothing) {
  TempDir temp;
  const Attacked attacked = play_under_attack(temp, true);
  ASSERT_GT(attacked.forged_sent, 300u) << "the attack did not last";
  const json& results = attacked.results;
  expect_the_controllers_match(results);
  EXPECT_EQ(results["security"]["on"], true);
  EXPECT_EQ(attacked.real_states_overheard, 0u) << "an unauthenticated participant read the game";
  for (const auto& [name, process] : results["processes"].items()) {
    const json& rejected = process["status"]["rejected"];
    ASSERT_TRUE(rejected.is_object()) << name;
    for (const auto& [topic, counts] : rejected.items()) {
      EXPECT_EQ(counts["total"], 0) << name << " " << topic << ": a forged sample reached it";
    }
  }
}

}  // namespace
