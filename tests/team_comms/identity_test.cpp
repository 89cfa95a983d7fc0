// The identity checks of identity.hpp over real Fast DDS on loopback: a sample is taken only
// from the participant its claim names, the first of that name (or the launcher's process of
// it), and a process run by hand, of no match, hears everyone.

#include "dds_fixture.hpp"

#include <fourlegs/comms/identity.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fourlegs::comms {
namespace {

using namespace std::chrono_literals;
using testing::eventually;
using testing::game_state;
using testing::team_message;
using testing::test_domain;

constexpr const char* kMatch = "identity-test";

ParticipantOptions of_match(const std::string& name, const std::string& process_table = {}) {
  return {.domain_id = test_domain(), .name = name, .match_id = kMatch, .process_table = process_table};
}

uint64_t refused_as(const EndpointCounters& counters, const std::string& reason) {
  const auto counts = counters.rejected_by.counts();
  const auto it = counts.find(reason);
  return it == counts.end() ? 0 : it->second;
}

// Several participants in one process: route them through the transport (participant.hpp).
class Identity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { route_intraprocess_through_transport(); }
};

TEST_F(Identity, ASecondParticipantCallingItselfBlue2IsRefusedUntilTheFirstIsGone) {
  Participant teammate(of_match("robot_agent/blue/1"));
  Reader<TeamMessage> inbox(teammate, {.team = 0});
  auto real = std::make_unique<Participant>(of_match("robot_agent/blue/2"));
  auto real_out = std::make_unique<Writer<TeamMessage>>(*real, EndpointOptions{.team = 0});
  ASSERT_TRUE(eventually([&] { return inbox.matched_writers() == 1 && real_out->matched_readers() == 1; }));
  ASSERT_TRUE(real_out->write(team_message(0, 2)));
  ASSERT_TRUE(inbox.wait(5000ms)) << "the first blue 2 is heard";

  Participant impostor(of_match("robot_agent/blue/2"));
  Writer<TeamMessage> forged(impostor, {.team = 0});
  ASSERT_TRUE(eventually([&] { return inbox.matched_writers() == 2 && forged.matched_readers() == 1; }));
  auto claim = team_message(0, 2);
  claim.time_to_reach_ball_ms(0);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(forged.write(claim));
  ASSERT_TRUE(eventually([&] { return refused_as(inbox.counters(), "sender") == 5; }));
  EXPECT_FALSE(inbox.wait(200ms)) << "the impostor's messages reached the robot";
  // It cannot speak for another robot either: its name is not blue 3's.
  ASSERT_TRUE(forged.write(team_message(0, 3)));
  ASSERT_TRUE(eventually([&] { return refused_as(inbox.counters(), "sender") == 6; }));

  // The first blue 2 goes (a robot stopped by hand, then started again): the name is free.
  real_out.reset();
  real.reset();
  ASSERT_TRUE(eventually([&] {
    forged.write(claim);
    return inbox.wait(50ms).has_value();
  }));
  EXPECT_EQ(inbox.counters().rejected.load(), inbox.counters().rejected_by.counts().at("sender"));
}

TEST_F(Identity, GameStatesAreTakenFromTheControllerOnly) {
  Participant robot(of_match("robot_agent/red/3"));
  Reader<GameState> states(robot, {.clock = ClockMode::Realtime});
  Participant controller(of_match("game_controller"));
  Participant sim(of_match("world_sim"));
  Writer<GameState> real(controller, {.clock = ClockMode::Realtime});
  Writer<GameState> forged(sim, {.clock = ClockMode::Realtime});
  ASSERT_TRUE(eventually(
      [&] { return states.matched_writers() == 2 && real.matched_readers() == 1 && forged.matched_readers() == 1; }));
  auto finished = game_state(99);
  finished.state(STATE_FINISHED);
  finished.teams()[0].score(9);
  ASSERT_TRUE(forged.write(finished));
  ASSERT_TRUE(eventually([&] { return refused_as(states.counters(), "sender") == 1; }));
  ASSERT_TRUE(real.write(game_state(5)));
  const auto heard = states.wait(5000ms);
  ASSERT_TRUE(heard);
  EXPECT_EQ(heard->revision(), 5u);
  EXPECT_EQ(heard->state(), STATE_PLAYING);
}

// The launcher's processes.json names the pid of each process it started: a participant of the
// right name in another process is refused, and the table's process is taken at once.
TEST_F(Identity, TheLaunchersProcessTableNamesWhoIsWho) {
  const std::filesystem::path table =
      std::filesystem::temp_directory_path() / ("identity_test_" + std::to_string(::getpid()) + ".json");
  const auto other_pid = static_cast<std::uint32_t>(::getpid()) + 1;
  ASSERT_FALSE(write_process_table(table, {{"robot_agent/blue/2", other_pid}}));
  Participant teammate(of_match("robot_agent/blue/1", table.string()));
  Reader<TeamMessage> inbox(teammate, {.team = 0});
  Participant here(of_match("robot_agent/blue/2"));
  Writer<TeamMessage> out(here, {.team = 0});
  ASSERT_TRUE(eventually([&] { return inbox.matched_writers() == 1 && out.matched_readers() == 1; }));
  ASSERT_TRUE(out.write(team_message(0, 2)));
  ASSERT_TRUE(eventually([&] { return refused_as(inbox.counters(), "sender") == 1; }))
      << "the first participant of the name is not the launcher's process";

  ASSERT_FALSE(write_process_table(table, {{"robot_agent/blue/2", static_cast<std::uint32_t>(::getpid())}}));
  std::this_thread::sleep_for(ProcessTable::kRereadPeriod * 2);
  ASSERT_TRUE(out.write(team_message(0, 2)));
  EXPECT_TRUE(inbox.wait(5000ms)) << "the launcher's process is heard once the table names it";
  std::filesystem::remove(table);
}

TEST_F(Identity, AProcessOfNoMatchHearsEveryone) {
  Participant by_hand({.domain_id = test_domain(), .name = "tool"});
  Reader<TeamMessage> inbox(by_hand, {.team = 1});
  Participant somebody({.domain_id = test_domain(), .name = "somebody"});
  Writer<TeamMessage> out(somebody, {.team = 1});
  ASSERT_TRUE(eventually([&] { return inbox.matched_writers() == 1 && out.matched_readers() == 1; }));
  ASSERT_TRUE(out.write(team_message(1, 4)));
  EXPECT_TRUE(inbox.wait(5000ms));
}

TEST(ProcessTable, WrittenAndReadBack) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("process_table_" + std::to_string(::getpid()) + ".json");
  const std::map<std::string, std::uint32_t> pids{{"world_sim", 10}, {"robot_agent/red/4", 70000}};
  ASSERT_FALSE(write_process_table(path, pids));
  ProcessTable table(path);
  EXPECT_EQ(table.pid_of("world_sim"), 10u);
  EXPECT_EQ(table.pid_of("robot_agent/red/4"), 70000u);
  EXPECT_FALSE(table.pid_of("game_controller"));
  std::filesystem::remove(path);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
}

TEST(ProcessTable, BadTextIsNoTable) {
  EXPECT_FALSE(parse_process_table("not json"));
  EXPECT_FALSE(parse_process_table("[1, 2]"));
  EXPECT_FALSE(parse_process_table(R"({"world_sim": -1})"));
  EXPECT_FALSE(parse_process_table(R"({"world_sim": "12"})"));
  EXPECT_TRUE(parse_process_table(R"({"world_sim": 12})"));
}

TEST(SenderClaim, EachTopicNamesItsWriter) {
  EXPECT_EQ(sender_claim(team_message(1, 3)).writer, "robot_agent/red/3");
  EXPECT_EQ(sender_claim(game_state(1)).writer, "game_controller");
  EXPECT_TRUE(sender_claim(SimControl()).allows("fourlegs"));
  EXPECT_TRUE(sender_claim(SimControl()).allows("game_controller"));
  EXPECT_FALSE(sender_claim(SimControl()).allows("world_sim"));
  EXPECT_EQ(sender_claim(NetFaults()).writer, "game_controller/monitor");
  EXPECT_FALSE(sender_claim(WorldState()).allows(""));
}

}  // namespace
}  // namespace fourlegs::comms
