// team_comms over real Fast DDS on loopback: QoS in effect, partitions, validation drops and
// counts, peer discovery and loss, domain id resolution.

#include "dds_fixture.hpp"

#include <fourlegs/comms/qos.hpp>

#include <cstdlib>
#include <limits>

namespace fourlegs::comms {
namespace {

using namespace std::chrono_literals;
using testing::eventually;
using testing::game_state;
using testing::sensor_frame;
using testing::team_message;
using testing::test_domain;

namespace dds = eprosima::fastdds::dds;

ParticipantOptions options(const std::string& name) { return {.domain_id = test_domain(), .name = name}; }

TEST(Qos, EveryTopicHasItsProfile) {
  EXPECT_EQ(writer_qos(TopicKind::GameState, ClockMode::Lockstep).durability().kind,
            dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(writer_qos(TopicKind::GameState, ClockMode::Realtime).history().depth, 1);
  EXPECT_EQ(writer_qos(TopicKind::TeamMessage, ClockMode::Realtime).reliability().kind,
            dds::BEST_EFFORT_RELIABILITY_QOS);
  // Lock-step: the frame-stamped topics lose nothing a step will wait for (frame_delivery.hpp).
  EXPECT_EQ(writer_qos(TopicKind::GameState, ClockMode::Lockstep).history().depth, 8);
  EXPECT_EQ(writer_qos(TopicKind::TeamMessage, ClockMode::Lockstep).reliability().kind,
            dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(reader_qos(TopicKind::TeamMessage, ClockMode::Lockstep).history().depth, 8);
  EXPECT_EQ(writer_qos(TopicKind::World, ClockMode::Lockstep).reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(writer_qos(TopicKind::Sensors, ClockMode::Lockstep).reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(writer_qos(TopicKind::Sensors, ClockMode::Realtime).reliability().kind, dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(reader_qos(TopicKind::Command, ClockMode::Realtime).reliability().kind, dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(writer_qos(TopicKind::World, ClockMode::Realtime).reliability().kind, dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(writer_qos(TopicKind::TeamMessage, ClockMode::Lockstep).liveliness().kind, dds::AUTOMATIC_LIVELINESS_QOS);
  // A watcher (the recorder) takes the per-frame topics best-effort, the decisions reliably.
  EXPECT_EQ(watcher_reader_qos(TopicKind::World, ClockMode::Lockstep).reliability().kind,
            dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(watcher_reader_qos(TopicKind::Command, ClockMode::Lockstep).reliability().kind,
            dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(watcher_reader_qos(TopicKind::GameState, ClockMode::Lockstep).durability().kind,
            dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(watcher_reader_qos(TopicKind::GameEvent, ClockMode::Lockstep).reliability().kind,
            dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(watcher_reader_qos(TopicKind::World, ClockMode::Lockstep).history().depth,
            reader_qos(TopicKind::World, ClockMode::Lockstep).history().depth);
}

TEST(Qos, TheWriterCarriesTheProfile) {
  Participant participant(options("qos"));
  Writer<GameState> writer(participant, {.clock = ClockMode::Realtime});
  const auto qos = writer.raw()->get_qos();
  EXPECT_EQ(qos.reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(qos.durability().kind, dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(qos.history().depth, 1);
}

// Transient-local keep-last 1 in real time: a robot that starts late learns the current game at
// once, and only the current game.
TEST(Qos, LateGameStateReaderGetsTheLastStateOnly) {
  Participant controller(options("controller"));
  Writer<GameState> writer(controller, {.clock = ClockMode::Realtime});
  for (uint32_t revision = 1; revision <= 3; ++revision) ASSERT_TRUE(writer.write(game_state(revision)));

  Participant robot(options("late robot"));
  Reader<GameState> reader(robot, {.clock = ClockMode::Realtime});
  const auto first = reader.wait(5000ms);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->revision(), 3u);
  EXPECT_FALSE(reader.wait(300ms)) << "keep-last 1 must not replay older states";
}

// In lock-step a late robot gets the answers of the last 8 frames, oldest first: its first step
// takes the one of frame N - d among them (frame_delivery.hpp).
TEST(Qos, LateLockstepReaderGetsTheLastFramesAnswersInOrder) {
  Participant controller(options("controller"));
  Writer<GameState> writer(controller, {.clock = ClockMode::Lockstep});
  for (uint32_t revision = 1; revision <= 12; ++revision) ASSERT_TRUE(writer.write(game_state(revision)));

  Participant robot(options("late robot"));
  Reader<GameState> reader(robot, {.clock = ClockMode::Lockstep});
  for (uint32_t revision = 5; revision <= 12; ++revision) {
    const auto state = reader.wait(5000ms);
    ASSERT_TRUE(state) << revision;
    EXPECT_EQ(state->revision(), revision);
  }
  EXPECT_FALSE(reader.wait(300ms)) << "no more than the history's depth";
}

TEST(Qos, TeamMessagesStayInTheirTeamsPartition) {
  Participant blue_robot(options("blue"));
  Participant red_robot(options("red"));
  Participant referee(options("referee"));
  Writer<TeamMessage> blue_out(blue_robot, {.team = 0});
  Reader<TeamMessage> blue_in(blue_robot, {.team = 0});
  Reader<TeamMessage> red_in(red_robot, {.team = 1});
  Reader<TeamMessage> both(referee);  // no team: both partitions
  // Best-effort: a sample sent before both ends have matched is simply lost, so wait for both.
  ASSERT_TRUE(eventually([&] {
    return blue_out.matched_readers() == 2 && blue_in.matched_writers() == 1 && both.matched_writers() == 1;
  }));

  ASSERT_TRUE(blue_out.write(team_message(0, 2)));
  const auto heard = blue_in.wait(3000ms);
  ASSERT_TRUE(heard);
  EXPECT_EQ(heard->player(), 2);
  EXPECT_TRUE(both.wait(3000ms));
  EXPECT_FALSE(red_in.wait(300ms)) << "red must never hear blue's team messages";
  EXPECT_EQ(red_in.matched_writers(), 0u);
}

TEST(Qos, EachRobotReceivesOnlyItsOwnSensorFrames) {
  Participant sim(options("sim"));
  Participant robot(options("blue 2"));
  Writer<SensorFrame> to_blue_1(sim, {.team = 0, .player = 1});
  Writer<SensorFrame> to_blue_2(sim, {.team = 0, .player = 2});
  Reader<SensorFrame> blue_2(robot, {.team = 0, .player = 2});
  ASSERT_TRUE(eventually([&] { return blue_2.matched_writers() == 1 && to_blue_2.matched_readers() == 1; }));
  EXPECT_EQ(to_blue_1.matched_readers(), 0u);
  ASSERT_TRUE(to_blue_2.write(sensor_frame(0, 2)));
  const auto frame = blue_2.wait(3000ms);
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->player(), 2);
  EXPECT_EQ(frame->image_yuv422().size(), CAMERA_IMAGE_BYTES);
}

TEST(Validation, ReaderDropsAndCountsInvalidSamples) {
  Participant broken_peer(options("broken"));
  Participant robot(options("robot"));
  Writer<TeamMessage> out(broken_peer, {.team = 0});
  out.set_validate_outgoing(false);  // act like a peer that sends garbage
  Reader<TeamMessage> in(robot, {.team = 0});
  ASSERT_TRUE(eventually([&] { return out.matched_readers() == 1 && in.matched_writers() == 1; }));

  auto nan_pose = team_message(0, 2);
  nan_pose.self().pose().heading_deg(std::numeric_limits<float>::quiet_NaN());
  ASSERT_TRUE(out.write(nan_pose));
  ASSERT_TRUE(eventually([&] { return in.counters().rejected.load() == 1; }));
  // Keyed per player, so each bad sample is a separate instance and cannot replace another.
  ASSERT_TRUE(out.write(team_message(0, 9)));
  ASSERT_TRUE(eventually([&] { return in.counters().rejected.load() == 2; }));
  EXPECT_FALSE(in.wait(200ms)) << "an invalid sample reached the process";

  ASSERT_TRUE(out.write(team_message(0, 3)));
  const auto valid = in.wait(3000ms);
  ASSERT_TRUE(valid);
  EXPECT_EQ(valid->player(), 3);
  EXPECT_EQ(in.counters().received.load(), 1u);
  EXPECT_EQ(in.counters().rejected.load(), 2u);
}

TEST(Validation, ReaderDropsWrongSizedImages) {
  Participant sim(options("sim"));
  Participant robot(options("robot"));
  Writer<SensorFrame> out(sim, {.team = 1, .player = 4});
  out.set_validate_outgoing(false);
  Reader<SensorFrame> in(robot, {.team = 1, .player = 4});
  ASSERT_TRUE(eventually([&] { return out.matched_readers() == 1 && in.matched_writers() == 1; }));
  auto frame = sensor_frame(1, 4);
  frame.image_yuv422().resize(1000);
  ASSERT_TRUE(out.write(frame));
  ASSERT_TRUE(eventually([&] { return in.counters().rejected.load() == 1; }));
  EXPECT_EQ(in.counters().received.load(), 0u);
}

TEST(Validation, WriterRefusesToSendInvalidSamples) {
  Participant participant(options("careful"));
  Writer<TeamMessage> out(participant, {.team = 1});
  EXPECT_FALSE(out.write(team_message(1, 0)));
  EXPECT_EQ(out.counters().rejected.load(), 1u);
  EXPECT_EQ(out.counters().sent.load(), 0u);
  EXPECT_TRUE(out.write(team_message(1, 1)));
  EXPECT_EQ(out.counters().sent.load(), 1u);
}

TEST(Peers, DiscoveryAndLossAreReportedByName) {
  Participant watcher(options("watcher"));
  std::atomic<int> lost_calls{0};
  watcher.on_peer_lost([&](const std::string& peer) {
    if (peer == "robot_agent/red/3") ++lost_calls;
  });
  {
    Participant robot(options("robot_agent/red/3"));
    ASSERT_TRUE(watcher.wait_for_peers({"robot_agent/red/3"}, 5000ms));
    EXPECT_TRUE(watcher.missing_peers({"robot_agent/red/3", "world_sim"}) == std::vector<std::string>{"world_sim"});
  }
  ASSERT_TRUE(eventually([&] { return lost_calls.load() == 1; }, 3000ms));
  EXPECT_EQ(watcher.lost_peers(), std::vector<std::string>{"robot_agent/red/3"});
  EXPECT_TRUE(watcher.alive_peers().empty());
}

// Two matches on one domain: each participant announces its match id, and a participant of
// another match is no peer and everything its writers send is dropped and counted.
TEST(Match, ParticipantsOfAnotherMatchAreNoPeersAndTheirSamplesAreDropped) {
  // Four participants in one process: without this, Fast DDS 2.9's intraprocess liveliness can
  // deadlock between them (participant.hpp), which it did under ASan.
  route_intraprocess_through_transport();
  auto of_match = [](const std::string& name, const std::string& id) {
    ParticipantOptions with = options(name);
    with.match_id = id;
    return with;
  };
  Participant referee(of_match("robot_agent/blue/2", "match-a"));
  Reader<GameState> states(referee, {.clock = ClockMode::Realtime});
  Participant own_controller(of_match("game_controller", "match-a"));
  Participant other_controller(of_match("game_controller", "match-b"));
  Participant by_hand(options("game_controller"));  // no match id at all
  Writer<GameState> other_writer(other_controller, {.clock = ClockMode::Realtime});
  Writer<GameState> hand_writer(by_hand, {.clock = ClockMode::Realtime});
  Writer<GameState> own_writer(own_controller, {.clock = ClockMode::Realtime});
  ASSERT_TRUE(eventually([&] { return states.matched_writers() >= 3; }));
  ASSERT_TRUE(eventually([&] { return referee.other_match().participants >= 2; }));
  EXPECT_EQ(referee.alive_peers(), std::vector<std::string>{"game_controller"}) << "only its own match's controller";
  ASSERT_TRUE(other_writer.write(game_state(7)));
  ASSERT_TRUE(hand_writer.write(game_state(8)));
  ASSERT_TRUE(eventually([&] { return referee.other_match().samples >= 2; }));
  ASSERT_TRUE(own_writer.write(game_state(9)));
  const auto heard = states.wait(5000ms);
  ASSERT_TRUE(heard);
  EXPECT_EQ(heard->revision(), 9u) << "the other matches' states are dropped";
  EXPECT_FALSE(states.wait(200ms));
  EXPECT_EQ(referee.other_match().participants, 2u);
  // A participant without a match id hears everyone, as a process run by hand does.
  Reader<GameState> hand_reader(by_hand, {.clock = ClockMode::Realtime});
  ASSERT_TRUE(eventually([&] { return hand_reader.matched_writers() >= 3; }));
  EXPECT_EQ(by_hand.other_match().participants, 0u);
}

TEST(Domain, AnOccupiedDomainIsInUse) {
  const int domain = pick_free_domain(11);
  EXPECT_FALSE(domain_in_use(domain));
  Participant occupant({.domain_id = domain, .name = "occupant"});
  EXPECT_TRUE(domain_in_use(domain));
}

TEST(Domain, ResolvedFromConfigThenEnvironment) {
  ::unsetenv("FOURLEGS_DOMAIN_ID");
  EXPECT_EQ(resolve_domain_id(std::nullopt), 0);
  EXPECT_EQ(resolve_domain_id(17), 17);
  ::setenv("FOURLEGS_DOMAIN_ID", "42", 1);
  EXPECT_EQ(resolve_domain_id(std::nullopt), 42);
  EXPECT_EQ(resolve_domain_id(17), 17);
  ::setenv("FOURLEGS_DOMAIN_ID", "forty", 1);
  EXPECT_THROW(resolve_domain_id(std::nullopt), std::invalid_argument);
  ::setenv("FOURLEGS_DOMAIN_ID", "233", 1);
  EXPECT_THROW(resolve_domain_id(std::nullopt), std::invalid_argument);
  ::unsetenv("FOURLEGS_DOMAIN_ID");
  EXPECT_THROW(resolve_domain_id(-1), std::invalid_argument);
}

TEST(Domain, PickedDomainIsFreeAndInRange) {
  const int domain = pick_free_domain(7);
  EXPECT_GE(domain, 1);
  EXPECT_LE(domain, kMaxDomainId);
  Participant occupant({.domain_id = domain, .name = "occupant"});
  // The same seed would pick the same domain first; it is now taken, so another comes back.
  EXPECT_NE(pick_free_domain(7), domain);
}

}  // namespace
}  // namespace fourlegs::comms

namespace fourlegs::comms {
namespace {

// The multi-host configuration (every interface, unicast peers) still finds a loopback-only
// participant on this host: the code path a robot on another host takes.
TEST(Peers, MultiHostParticipantDiscoversALoopbackOne) {
  Participant local({.domain_id = testing::test_domain(), .name = "local"});
  Participant remote_style(
      {.domain_id = testing::test_domain(), .name = "remote", .loopback_only = false, .peer_hosts = {"127.0.0.1"}});
  EXPECT_TRUE(remote_style.wait_for_peers({"local"}, 5000ms));
  EXPECT_TRUE(local.wait_for_peers({"remote"}, 5000ms));
}

}  // namespace
}  // namespace fourlegs::comms
