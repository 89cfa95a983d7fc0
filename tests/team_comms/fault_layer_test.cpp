// The fault layer beneath DDS: rule matching, the RTPS header parse and seeded loss as pure
// functions; then loss, partition, delay and the untouched normal path over real Fast DDS on
// loopback, with several participants in this process.

#include "dds_fixture.hpp"

#include <fourlegs/comms/fault_layer.hpp>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <vector>

namespace fourlegs::comms {
namespace {

using namespace std::chrono_literals;
using testing::eventually;
using testing::team_message;
using testing::test_domain;
using Clock = std::chrono::steady_clock;

constexpr uint8_t kBlue = 0;
constexpr uint8_t kRed = 1;
const FaultEndpoint kController{};
const FaultEndpoint kBlue1{.robot = true, .team = kBlue, .player = 1};
const FaultEndpoint kBlue2{.robot = true, .team = kBlue, .player = 2};
const FaultEndpoint kBlue3{.robot = true, .team = kBlue, .player = 3};
const FaultEndpoint kRed2{.robot = true, .team = kRed, .player = 2};

LinkFault link(uint8_t from_team, uint8_t from_player, uint8_t to_team, uint8_t to_player) {
  LinkFault fault;
  fault.from_team(from_team);
  fault.from_player(from_player);
  fault.to_team(to_team);
  fault.to_player(to_player);
  return fault;
}

LinkFault lossy(LinkFault fault, float loss) {
  fault.loss(loss);
  return fault;
}

LinkFault cut(LinkFault fault) {
  fault.partitioned(true);
  return fault;
}

LinkFault delayed(LinkFault fault, uint32_t delay_ms, uint32_t jitter_ms = 0) {
  fault.delay_ms(delay_ms);
  fault.jitter_ms(jitter_ms);
  return fault;
}

NetFaults net_faults(uint32_t revision, std::vector<LinkFault> links, uint32_t seed = 1) {
  NetFaults faults;
  faults.header().sender().kind(PROCESS_GAME_CONTROLLER);
  faults.revision(revision);
  faults.seed(seed);
  faults.links(std::move(links));
  return faults;
}

std::vector<uint8_t> rtps_message(const RtpsGuidPrefix& sender, size_t payload_bytes = 16) {
  // "RTPS", version 2.3, vendor 1.15 (eProsima), the sender's prefix, then the submessages.
  std::vector<uint8_t> message(kRtpsHeaderBytes + payload_bytes, 0);
  const uint8_t start[] = {'R', 'T', 'P', 'S', 2, 3, 1, 15};
  std::memcpy(message.data(), start, sizeof(start));
  std::memcpy(message.data() + sizeof(start), sender.data(), sender.size());
  return message;
}

TEST(FaultRules, ParticipantNamesNameRobots) {
  EXPECT_EQ(endpoint_of("robot_agent/blue/2"), kBlue2);
  EXPECT_EQ(endpoint_of("robot_agent/red/2"), kRed2);
  EXPECT_EQ(endpoint_of("robot_agent/red/4"), (FaultEndpoint{.robot = true, .team = kRed, .player = 4}));
  EXPECT_TRUE(endpoint_of("game_controller").controller);
  EXPECT_FALSE(endpoint_of("world_sim").controller);
  EXPECT_FALSE(endpoint_of("robot_agent/blue/2").controller);
  for (const char* other : {"game_controller", "world_sim", "fourlegs", "robot_agent/green/2", "robot_agent/blue/5",
                            "robot_agent/blue/0", "robot_agent/blue/", "robot_agent/blue/2x", "robot_agent/blue", ""}) {
    EXPECT_FALSE(endpoint_of(other).robot) << other;
  }
}

TEST(FaultRules, WildcardsMatchSetsOfEndpoints) {
  EXPECT_TRUE(side_matches(ANY_TEAM, ANY_PLAYER, kController)) << "a missing side matches every endpoint";
  EXPECT_TRUE(side_matches(ANY_TEAM, ANY_PLAYER, kRed2));
  EXPECT_TRUE(side_matches(kBlue, ANY_PLAYER, kBlue3));
  EXPECT_FALSE(side_matches(kBlue, ANY_PLAYER, kRed2));
  EXPECT_FALSE(side_matches(kBlue, ANY_PLAYER, kController));
  EXPECT_TRUE(side_matches(ANY_TEAM, 2, kRed2));
  EXPECT_TRUE(side_matches(ANY_TEAM, 2, kBlue2));
  EXPECT_FALSE(side_matches(ANY_TEAM, 2, kBlue3));
  EXPECT_FALSE(side_matches(ANY_TEAM, 2, kController));
  EXPECT_TRUE(side_matches(kBlue, 2, kBlue2));
  EXPECT_FALSE(side_matches(kBlue, 2, kRed2));
  // `controller` in a script's robot set: the game controller and nothing else.
  const FaultEndpoint controller = endpoint_of("game_controller");
  const FaultEndpoint simulator = endpoint_of("world_sim");
  EXPECT_TRUE(side_matches(CONTROLLER_TEAM, ANY_PLAYER, controller));
  EXPECT_FALSE(side_matches(CONTROLLER_TEAM, ANY_PLAYER, simulator));
  EXPECT_FALSE(side_matches(CONTROLLER_TEAM, ANY_PLAYER, kBlue2));
  EXPECT_FALSE(side_matches(kBlue, ANY_PLAYER, controller));
}

// "net partition blue 2 from blue" is two directed rules; blue 2 keeps hearing itself.
TEST(FaultRules, PartitionCutsBothWaysButNeverARobotFromItself) {
  const auto faults = net_faults(1, {cut(link(kBlue, 2, kBlue, ANY_PLAYER)), cut(link(kBlue, ANY_PLAYER, kBlue, 2))});
  ASSERT_TRUE(link_effect(faults, kBlue2, kBlue1));
  EXPECT_TRUE(link_effect(faults, kBlue2, kBlue1)->partitioned);
  ASSERT_TRUE(link_effect(faults, kBlue1, kBlue2));
  EXPECT_TRUE(link_effect(faults, kBlue1, kBlue2)->partitioned);
  EXPECT_FALSE(link_effect(faults, kBlue2, kBlue2));
  EXPECT_FALSE(link_effect(faults, kBlue1, kBlue3)) << "teammates other than blue 2 still talk";
  EXPECT_FALSE(link_effect(faults, kController, kBlue2)) << "the controller is not in the partition";
  EXPECT_FALSE(link_effect(faults, kRed2, kBlue2));
}

// The controller's monitor reads team messages and sends net/faults: no rule ever touches it,
// not even one on every link, so the script's measurements are undisturbed and a heal arrives.
TEST(FaultRules, TheMonitorIsNeverFaulted) {
  const FaultEndpoint monitor = endpoint_of("game_controller/monitor");
  EXPECT_TRUE(monitor.instrument);
  EXPECT_FALSE(monitor.robot);
  EXPECT_FALSE(monitor.controller);
  const auto faults = net_faults(1, {cut(link(ANY_TEAM, ANY_PLAYER, ANY_TEAM, ANY_PLAYER))});
  EXPECT_FALSE(link_effect(faults, monitor, kBlue2));
  EXPECT_FALSE(link_effect(faults, kBlue2, monitor));
  ASSERT_TRUE(link_effect(faults, endpoint_of("game_controller"), kBlue2));
  EXPECT_TRUE(link_effect(faults, endpoint_of("game_controller"), kBlue2)->partitioned);
}

TEST(FaultRules, EveryMatchingRuleIsOneMoreImpairedHop) {
  const auto faults = net_faults(1, {lossy(link(ANY_TEAM, ANY_PLAYER, ANY_TEAM, ANY_PLAYER), 0.5f),
                                     delayed(lossy(link(kRed, ANY_PLAYER, kBlue, 1), 0.5f), 50, 10),
                                     delayed(link(ANY_TEAM, ANY_PLAYER, kBlue, ANY_PLAYER), 20, 5)});
  const auto red_to_blue_1 = link_effect(faults, kRed2, kBlue1);
  ASSERT_TRUE(red_to_blue_1);
  EXPECT_FALSE(red_to_blue_1->partitioned);
  EXPECT_DOUBLE_EQ(red_to_blue_1->loss, 0.75);
  EXPECT_EQ(red_to_blue_1->delay_ms, 70u);
  EXPECT_EQ(red_to_blue_1->jitter_ms, 15u);
  const auto controller_to_red = link_effect(faults, kController, kRed2);
  ASSERT_TRUE(controller_to_red);
  EXPECT_DOUBLE_EQ(controller_to_red->loss, 0.5);
  EXPECT_EQ(controller_to_red->delay_ms, 0u);
  EXPECT_FALSE(link_effect(net_faults(1, {}), kRed2, kBlue1)) << "no rules, no effect";
}

TEST(FaultRules, RtpsHeaderNamesTheSender) {
  const RtpsGuidPrefix sender{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  const auto message = rtps_message(sender, 0);
  ASSERT_EQ(message.size(), kRtpsHeaderBytes);
  EXPECT_EQ(rtps_sender(message.data(), message.size()), sender);
  EXPECT_FALSE(rtps_sender(message.data(), message.size() - 1)) << "one byte short";
  EXPECT_FALSE(rtps_sender(nullptr, 100));
  EXPECT_FALSE(rtps_sender(message.data(), 0));
  auto not_rtps = message;
  not_rtps[0] = 'X';
  EXPECT_FALSE(rtps_sender(not_rtps.data(), not_rtps.size()));
}

void put16(std::vector<uint8_t>& out, uint16_t value) {
  out.push_back(static_cast<uint8_t>(value));
  out.push_back(static_cast<uint8_t>(value >> 8));
}

// An SPDP announcement as Fast DDS lays it out (little endian): INFO_TS, then DATA from the
// SPDP writer with a PL_CDR_LE parameter list holding a protocol version and the name.
std::vector<uint8_t> spdp_announcement(const RtpsGuidPrefix& sender, const std::string& name,
                                       const uint8_t writer_id[4] = nullptr) {
  static constexpr uint8_t kSpdp[4] = {0x00, 0x01, 0x00, 0xc2};
  auto message = rtps_message(sender, 0);
  const uint8_t info_ts[] = {0x09, 0x01, 8, 0, 1, 2, 3, 4, 5, 6, 7, 8};
  message.insert(message.end(), std::begin(info_ts), std::end(info_ts));

  std::vector<uint8_t> params;
  put16(params, 0x0015);  // PID_PROTOCOL_VERSION
  put16(params, 4);
  params.insert(params.end(), {2, 3, 0, 0});
  const auto padded = (4 + name.size() + 1 + 3) / 4 * 4;
  put16(params, 0x0062);  // PID_ENTITY_NAME
  put16(params, static_cast<uint16_t>(padded));
  const auto chars = static_cast<uint32_t>(name.size() + 1);
  for (int i = 0; i < 4; ++i) params.push_back(static_cast<uint8_t>(chars >> (8 * i)));
  params.insert(params.end(), name.begin(), name.end());
  params.resize(params.size() + (padded - 4 - name.size()), 0);
  put16(params, 0x0001);  // PID_SENTINEL
  put16(params, 0);

  std::vector<uint8_t> data{0, 0};  // extraFlags
  put16(data, 16);                  // octetsToInlineQos
  data.insert(data.end(), {0, 0, 0, 0});
  const uint8_t* writer = writer_id ? writer_id : kSpdp;
  data.insert(data.end(), writer, writer + 4);
  data.insert(data.end(), {0, 0, 0, 0, 1, 0, 0, 0});  // sequence number 1
  data.insert(data.end(), {0x00, 0x03, 0x00, 0x00});  // PL_CDR_LE, options
  data.insert(data.end(), params.begin(), params.end());

  message.push_back(0x15);  // DATA
  message.push_back(0x05);  // little endian, data present
  put16(message, static_cast<uint16_t>(data.size()));
  message.insert(message.end(), data.begin(), data.end());
  return message;
}

TEST(FaultRules, SpdpAnnouncementNamesItsParticipant) {
  const RtpsGuidPrefix sender{7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7};
  const auto announcement = spdp_announcement(sender, "robot_agent/blue/2");
  EXPECT_EQ(spdp_participant_name(announcement.data(), announcement.size()), "robot_agent/blue/2");
  const uint8_t other_writer[4] = {0x00, 0x00, 0x01, 0x02};
  const auto user_data = spdp_announcement(sender, "robot_agent/blue/2", other_writer);
  EXPECT_FALSE(spdp_participant_name(user_data.data(), user_data.size())) << "only the SPDP writer names";
  const auto plain = rtps_message(sender);
  EXPECT_FALSE(spdp_participant_name(plain.data(), plain.size()));
  // Every truncation, and every corrupted byte, is answered without reading out of bounds.
  for (size_t size = 0; size < announcement.size(); ++size) {
    const auto name = spdp_participant_name(announcement.data(), size);
    if (name) {
      EXPECT_EQ(*name, "robot_agent/blue/2") << size;
    }
  }
  for (size_t at = kRtpsHeaderBytes; at < announcement.size(); ++at) {
    auto corrupted = announcement;
    corrupted[at] = 0xff;
    spdp_participant_name(corrupted.data(), corrupted.size());
  }
}

TEST(FaultInjectorTest, MalformedAndUnknownMessagesPassAndAreCounted) {
  FaultInjector injector("robot_agent/blue/1");
  const RtpsGuidPrefix blue_2{2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2};
  const RtpsGuidPrefix stranger{9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9};
  injector.learn_peer(blue_2, "robot_agent/blue/2");
  EXPECT_FALSE(injector.active());
  ASSERT_TRUE(injector.apply(net_faults(1, {cut(link(ANY_TEAM, ANY_PLAYER, ANY_TEAM, ANY_PLAYER))})));
  EXPECT_TRUE(injector.active());

  const uint8_t garbage[] = {'R', 'T', 'P'};
  EXPECT_EQ(injector.judge(garbage, sizeof(garbage)).action, FaultVerdict::Action::Pass);
  EXPECT_EQ(injector.judge(nullptr, 0).action, FaultVerdict::Action::Pass);
  const auto unknown = rtps_message(stranger);
  EXPECT_EQ(injector.judge(unknown.data(), unknown.size()).action, FaultVerdict::Action::Pass)
      << "an undiscovered sender passes, so discovery can happen";
  const auto known = rtps_message(blue_2);
  EXPECT_EQ(injector.judge(known.data(), known.size()).action, FaultVerdict::Action::DropPartition);

  const auto counters = injector.counters();
  EXPECT_EQ(counters.received, 4u);
  EXPECT_EQ(counters.unknown_sender, 3u);
  EXPECT_EQ(counters.dropped_partition, 1u);
  EXPECT_EQ(counters.dropped_loss, 0u);
}

TEST(FaultInjectorTest, OlderRevisionsAreIgnoredAndAnEmptyPlanIsInactive) {
  FaultInjector injector("robot_agent/red/3");
  EXPECT_TRUE(injector.apply(net_faults(5, {lossy(link(ANY_TEAM, ANY_PLAYER, ANY_TEAM, ANY_PLAYER), 0.3f)})));
  EXPECT_TRUE(injector.active());
  EXPECT_FALSE(injector.apply(net_faults(4, {})));
  EXPECT_FALSE(injector.apply(net_faults(5, {}))) << "a replay of the revision in force";
  EXPECT_TRUE(injector.active());
  EXPECT_TRUE(injector.apply(net_faults(6, {})));
  EXPECT_FALSE(injector.active());
  EXPECT_EQ(injector.counters().revision, 6u);
  EXPECT_EQ(injector.counters().ignored_revisions, 2u);
}

std::vector<FaultVerdict::Action> decisions(FaultPlan& plan, const std::string& sender, int count) {
  std::vector<FaultVerdict::Action> actions;
  for (int i = 0; i < count; ++i) actions.push_back(plan.judge(sender).action);
  return actions;
}

TEST(FaultPlanTest, SeededLossIsReproduciblePerLink) {
  const auto faults = net_faults(1, {lossy(link(ANY_TEAM, ANY_PLAYER, kBlue, 1), 0.5f)}, 42);
  constexpr int kMessages = 2000;
  FaultPlan first(faults, "robot_agent/blue/1");
  const auto reference = decisions(first, "robot_agent/blue/2", kMessages);
  const auto lost = std::count(reference.begin(), reference.end(), FaultVerdict::Action::DropLoss);
  EXPECT_GT(lost, kMessages * 45 / 100);
  EXPECT_LT(lost, kMessages * 55 / 100);

  // Same seed, with another link's traffic interleaved: the same decisions for blue 2.
  FaultPlan again(faults, "robot_agent/blue/1");
  std::vector<FaultVerdict::Action> replay;
  for (int i = 0; i < kMessages; ++i) {
    again.judge("robot_agent/red/3");
    replay.push_back(again.judge("robot_agent/blue/2").action);
  }
  EXPECT_EQ(replay, reference);

  auto reseeded = faults;
  reseeded.seed(43);
  FaultPlan other_seed(reseeded, "robot_agent/blue/1");
  EXPECT_NE(decisions(other_seed, "robot_agent/blue/2", kMessages), reference);
  FaultPlan other_receiver(net_faults(1, {lossy(link(ANY_TEAM, ANY_PLAYER, ANY_TEAM, ANY_PLAYER), 0.5f)}, 42),
                           "robot_agent/blue/3");
  EXPECT_NE(decisions(other_receiver, "robot_agent/blue/2", kMessages), reference)
      << "the receiver's identity is part of the seed";
}

TEST(FaultPlanTest, JitterSpreadsDelaysAroundTheMean) {
  FaultPlan plan(net_faults(1, {delayed(link(ANY_TEAM, ANY_PLAYER, ANY_TEAM, ANY_PLAYER), 100, 20)}),
                 "robot_agent/blue/1");
  auto low = 1000ms, high = 0ms;
  for (int i = 0; i < 1000; ++i) {
    const auto verdict = plan.judge("world_sim");
    ASSERT_EQ(verdict.action, FaultVerdict::Action::Pass);
    low = std::min(low, verdict.delay);
    high = std::max(high, verdict.delay);
  }
  EXPECT_GE(low, 80ms);
  EXPECT_LE(high, 120ms);
  EXPECT_LT(low, 85ms);
  EXPECT_GT(high, 115ms);
}

// The DDS tests: robots with the fault layer on, and a controller that publishes net/faults.
ParticipantOptions robot(const std::string& name, std::chrono::milliseconds lease = 1000ms) {
  return {.domain_id = test_domain(), .name = name, .lease = lease, .fault_injection = true};
}

class FaultLayerDds : public ::testing::Test {
 protected:
  void publish(const NetFaults& faults, std::initializer_list<Participant*> robots) {
    ASSERT_TRUE(faults_out_.write(faults));
    ASSERT_TRUE(eventually([&] {
      return std::all_of(robots.begin(), robots.end(),
                         [&](Participant* p) { return p->fault_counters().revision == faults.revision(); });
    })) << "net/faults revision "
        << faults.revision() << " did not reach every robot";
  }

  Participant controller_{{.domain_id = test_domain(), .name = "game_controller"}};
  Writer<NetFaults> faults_out_{controller_};
};

uint64_t accounted(const FaultCounters& c) {
  return c.passed + c.delayed + c.dropped_loss + c.dropped_partition + c.delay_queue_overflow;
}

TEST_F(FaultLayerDds, LossDropsAboutThatShareOfALinksSamples) {
  // A long lease, so that losing half of the announcements does not also lose the peer.
  Participant blue_1(robot("robot_agent/blue/1", 4000ms));
  Participant blue_2(robot("robot_agent/blue/2", 4000ms));
  std::atomic<int> heard{0};
  Reader<TeamMessage> in(blue_1, {.clock = ClockMode::Realtime, .team = 0}, [&](const TeamMessage&) { ++heard; });
  Writer<TeamMessage> out(blue_2, {.clock = ClockMode::Realtime, .team = 0});
  ASSERT_TRUE(eventually([&] { return out.matched_readers() == 1 && in.matched_writers() == 1; }));
  publish(net_faults(1, {lossy(link(kBlue, 2, kBlue, 1), 0.5f)}, 7), {&blue_1, &blue_2});

  const auto before = blue_1.fault_counters();
  constexpr int kSamples = 400;
  for (int i = 0; i < kSamples; ++i) {
    ASSERT_TRUE(out.write(team_message(0, 2)));
    std::this_thread::sleep_for(2ms);
  }
  std::this_thread::sleep_for(300ms);
  const auto after = blue_1.fault_counters();

  const int lost = kSamples - heard.load();
  RecordProperty("heard_of_400", heard.load());
  EXPECT_GT(heard.load(), kSamples * 30 / 100);
  EXPECT_LT(heard.load(), kSamples * 70 / 100);
  const auto dropped = after.dropped_loss - before.dropped_loss;
  // Every lost sample is a dropped message; the rest of the drops are blue 2's discovery and
  // liveliness traffic, a few dozen messages in this second.
  EXPECT_GE(dropped, static_cast<uint64_t>(lost));
  EXPECT_LE(dropped, static_cast<uint64_t>(lost) + 100);
  EXPECT_EQ(after.dropped_partition, 0u);
  EXPECT_EQ(accounted(after), after.received) << "every message judged is passed, delayed or dropped";
  EXPECT_EQ(blue_2.fault_counters().dropped_loss, 0u) << "the rule is directed: blue 1 -> blue 2 is clean";
}

TEST_F(FaultLayerDds, PartitionLosesThePeerAndHealingFindsItAgain) {
  Participant blue_1(robot("robot_agent/blue/1"));
  Participant blue_2(robot("robot_agent/blue/2"));
  std::atomic<int> lost_calls{0}, found_calls{0};
  blue_1.on_peer_lost([&](const std::string& peer) {
    if (peer == "robot_agent/blue/2") ++lost_calls;
  });
  blue_1.on_peer_discovered([&](const std::string& peer) {
    if (peer == "robot_agent/blue/2") ++found_calls;
  });
  Reader<TeamMessage> in(blue_1, {.clock = ClockMode::Realtime, .team = 0});
  Writer<TeamMessage> out(blue_2, {.clock = ClockMode::Realtime, .team = 0});
  ASSERT_TRUE(blue_1.wait_for_peers({"robot_agent/blue/2"}, 5000ms));
  ASSERT_TRUE(eventually([&] { return out.matched_readers() == 1 && in.matched_writers() == 1; }));
  ASSERT_TRUE(out.write(team_message(0, 2)));
  ASSERT_TRUE(in.wait(3000ms));

  const int found_before = found_calls.load();
  publish(net_faults(1, {cut(link(kBlue, 2, kBlue, ANY_PLAYER)), cut(link(kBlue, ANY_PLAYER, kBlue, 2))}),
          {&blue_1, &blue_2});
  const auto cut_at = Clock::now();
  ASSERT_TRUE(eventually([&] { return lost_calls.load() >= 1; }, 3000ms)) << "the lease (1 s) never expired";
  const auto noticed = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - cut_at);
  RecordProperty("lost_after_ms", static_cast<int>(noticed.count()));
  EXPECT_LE(noticed, 2000ms) << "lease 1 s + margin";
  EXPECT_GE(noticed, 500ms) << "lost before the lease could have expired";
  EXPECT_TRUE(blue_1.missing_peers({"robot_agent/blue/2"}) == std::vector<std::string>{"robot_agent/blue/2"});

  in.take_all();
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(out.write(team_message(0, 2)));
  EXPECT_FALSE(in.wait(300ms)) << "a sample crossed the partition";
  EXPECT_GT(blue_1.fault_counters().dropped_partition, 0u);
  EXPECT_GT(blue_2.fault_counters().dropped_partition, 0u);

  publish(net_faults(2, {}), {&blue_1, &blue_2});
  const auto healed_at = Clock::now();
  ASSERT_TRUE(blue_1.wait_for_peers({"robot_agent/blue/2"}, 3000ms)) << "no rediscovery after the heal";
  RecordProperty(
      "rediscovered_after_ms",
      static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - healed_at).count()));
  // The participant marks the peer alive before it calls the callback, outside its lock.
  EXPECT_TRUE(eventually([&] { return found_calls.load() > found_before; }, 1000ms));
  ASSERT_TRUE(eventually([&] { return out.matched_readers() == 1 && in.matched_writers() == 1; }));
  ASSERT_TRUE(out.write(team_message(0, 2)));
  EXPECT_TRUE(in.wait(3000ms)) << "samples did not resume after the heal";
}

TEST_F(FaultLayerDds, DelayHoldsSamplesBackByAboutThatLong) {
  Participant blue_1(robot("robot_agent/blue/1"));
  Participant blue_2(robot("robot_agent/blue/2"));
  Reader<TeamMessage> in(blue_1, {.clock = ClockMode::Realtime, .team = 0});
  Writer<TeamMessage> out(blue_2, {.clock = ClockMode::Realtime, .team = 0});
  ASSERT_TRUE(eventually([&] { return out.matched_readers() == 1 && in.matched_writers() == 1; }));

  auto latency = [&] {
    in.take_all();
    const auto sent_at = Clock::now();
    EXPECT_TRUE(out.write(team_message(0, 2)));
    const auto sample = in.wait(3000ms);
    EXPECT_TRUE(sample);
    return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - sent_at);
  };
  const auto undelayed = latency();
  EXPECT_LT(undelayed, 100ms);

  publish(net_faults(1, {delayed(link(kBlue, 2, kBlue, 1), 200)}), {&blue_1, &blue_2});
  std::this_thread::sleep_for(300ms);  // let messages judged before the change arrive
  const auto before = blue_1.fault_counters();
  for (int i = 0; i < 5; ++i) {
    const auto late = latency();
    RecordProperty("latency_ms_" + std::to_string(i), static_cast<int>(late.count()));
    EXPECT_GE(late, 200ms);
    EXPECT_LE(late, 500ms);
  }
  EXPECT_GE(blue_1.fault_counters().delayed - before.delayed, 5u);
  EXPECT_EQ(blue_1.fault_counters().delay_queue_overflow, 0u);
  EXPECT_TRUE(blue_1.missing_peers({"robot_agent/blue/2"}).empty()) << "200 ms must not lose a 1 s lease";
}

// A robot that starts while a partition is in force is named by its first announcement, so it
// is never discovered across the partition, not even for one lease.
TEST_F(FaultLayerDds, ARobotAppearingInsideAPartitionIsNeverDiscoveredAcrossIt) {
  Participant blue_1(robot("robot_agent/blue/1"));
  Participant blue_3(robot("robot_agent/blue/3"));
  publish(net_faults(1, {cut(link(kBlue, 2, kBlue, ANY_PLAYER)), cut(link(kBlue, ANY_PLAYER, kBlue, 2))}),
          {&blue_1, &blue_3});
  std::atomic<int> found_calls{0};
  blue_1.on_peer_discovered([&](const std::string& peer) {
    if (peer == "robot_agent/blue/2") ++found_calls;
  });
  Participant blue_2(robot("robot_agent/blue/2"));
  ASSERT_TRUE(eventually([&] { return blue_2.fault_counters().revision == 1; }))
      << "the late robot got net/faults from the controller (transient-local)";
  EXPECT_TRUE(blue_1.wait_for_peers({"robot_agent/blue/3", "game_controller"}, 3000ms));
  std::this_thread::sleep_for(1500ms);
  EXPECT_EQ(found_calls.load(), 0) << "blue 2 was discovered across the partition";
  EXPECT_GT(blue_1.fault_counters().dropped_partition, 0u);
  EXPECT_TRUE(blue_2.wait_for_peers({"game_controller"}, 3000ms)) << "the partition cut more than blue";
  // blue 2 may have heard its teammates before its own plan arrived; then it loses them.
  EXPECT_TRUE(eventually(
      [&] {
        return blue_2.missing_peers({"robot_agent/blue/1", "robot_agent/blue/3"}).size() == 2;
      },
      2500ms));
}

// A flood into a long delay fills the queue: the excess is dropped and counted, and a
// participant destroyed with a full queue stops cleanly (no delivery to a closed channel).
TEST_F(FaultLayerDds, DelayQueueIsBoundedAndTeardownIsSafe) {
  auto blue_1 = std::make_unique<Participant>(robot("robot_agent/blue/1", 10000ms));
  Participant blue_2(robot("robot_agent/blue/2", 10000ms));
  auto in = std::make_unique<Reader<TeamMessage>>(*blue_1, EndpointOptions{.clock = ClockMode::Realtime, .team = 0});
  Writer<TeamMessage> out(blue_2, {.clock = ClockMode::Realtime, .team = 0});
  ASSERT_TRUE(eventually([&] { return out.matched_readers() == 1 && in->matched_writers() == 1; }));
  publish(net_faults(1, {delayed(link(kBlue, 2, kBlue, 1), 5000)}), {blue_1.get(), &blue_2});

  const auto flood = static_cast<int>(kDelayQueueMaxMessages) + 1000;
  // In bursts, so the kernel's socket buffer does not drop what the layer should see.
  for (int i = 0; i < flood; ++i) {
    ASSERT_TRUE(out.write(team_message(0, 2)));
    if (i % 20 == 0) std::this_thread::sleep_for(1ms);
  }
  ASSERT_TRUE(eventually([&] { return blue_1->fault_counters().delay_queue_overflow > 0; }, 3000ms));
  const auto counters = blue_1->fault_counters();
  EXPECT_LE(counters.delayed, kDelayQueueMaxMessages);
  EXPECT_FALSE(in->wait(100ms)) << "a sample arrived before its 5 s delay";
  RecordProperty("delayed", static_cast<int>(counters.delayed));
  RecordProperty("overflow", static_cast<int>(counters.delay_queue_overflow));

  const auto destroying_at = Clock::now();
  in.reset();
  blue_1.reset();
  EXPECT_LT(Clock::now() - destroying_at, 3000ms) << "teardown waited for the delayed messages";
}

// DDS discards a duplicated message by its sequence number: the process sees each sample once.
TEST_F(FaultLayerDds, DuplicatesAreCountedAndDiscardedByDds) {
  Participant blue_1(robot("robot_agent/blue/1"));
  Participant blue_2(robot("robot_agent/blue/2"));
  std::atomic<int> heard{0};
  Reader<TeamMessage> in(blue_1, {.clock = ClockMode::Realtime, .team = 0}, [&](const TeamMessage&) { ++heard; });
  Writer<TeamMessage> out(blue_2, {.clock = ClockMode::Realtime, .team = 0});
  ASSERT_TRUE(eventually([&] { return out.matched_readers() == 1 && in.matched_writers() == 1; }));
  auto duplicating = link(kBlue, 2, kBlue, 1);
  duplicating.duplicate(0.5f);
  publish(net_faults(1, {duplicating}), {&blue_1, &blue_2});

  const auto before = blue_1.fault_counters();
  constexpr int kSamples = 200;
  for (int i = 0; i < kSamples; ++i) {
    ASSERT_TRUE(out.write(team_message(0, 2)));
    std::this_thread::sleep_for(2ms);
  }
  ASSERT_TRUE(eventually([&] { return heard.load() >= kSamples; }, 2000ms));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(heard.load(), kSamples) << "a duplicate reached the process";
  const auto duplicated = blue_1.fault_counters().duplicated - before.duplicated;
  RecordProperty("duplicated_of_200", static_cast<int>(duplicated));
  EXPECT_GT(duplicated, static_cast<uint64_t>(kSamples * 30 / 100));
  EXPECT_LT(duplicated, static_cast<uint64_t>(kSamples * 70 / 100) + 50);
}

TEST(FaultLayerOff, NothingIsDecoratedAndNothingCounted) {
  Participant plain_1({.domain_id = test_domain(), .name = "robot_agent/red/1"});
  Participant plain_2({.domain_id = test_domain(), .name = "robot_agent/red/2"});
  for (Participant* p : {&plain_1, &plain_2}) {
    const auto transports = p->raw()->get_qos().transport().user_transports;
    ASSERT_EQ(transports.size(), 1u);
    EXPECT_FALSE(is_fault_transport(*transports.front()));
    EXPECT_FALSE(p->fault_injection());
  }
  Reader<TeamMessage> in(plain_1, {.team = 1});
  Writer<TeamMessage> out(plain_2, {.team = 1});
  ASSERT_TRUE(eventually([&] { return out.matched_readers() == 1 && in.matched_writers() == 1; }));
  ASSERT_TRUE(out.write(team_message(1, 2)));
  ASSERT_TRUE(in.wait(3000ms));
  const auto counters = plain_1.fault_counters();
  EXPECT_EQ(counters.received + counters.passed + counters.dropped_loss + counters.unknown_sender, 0u);
  EXPECT_FALSE(plain_1.apply_faults(net_faults(1, {cut(link(ANY_TEAM, ANY_PLAYER, ANY_TEAM, ANY_PLAYER))})));
}

// On but with no fault configured, the layer is one atomic check: nothing judged or counted.
TEST(FaultLayerOn, WithoutAPlanMessagesGoStraightThrough) {
  Participant blue_3(robot("robot_agent/blue/3"));
  Participant blue_4(robot("robot_agent/blue/4"));
  const auto transports = blue_3.raw()->get_qos().transport().user_transports;
  ASSERT_EQ(transports.size(), 1u);
  EXPECT_TRUE(is_fault_transport(*transports.front()));
  Reader<TeamMessage> in(blue_3, {.clock = ClockMode::Realtime, .team = 0});
  Writer<TeamMessage> out(blue_4, {.clock = ClockMode::Realtime, .team = 0});
  ASSERT_TRUE(eventually([&] { return out.matched_readers() == 1 && in.matched_writers() == 1; }));
  ASSERT_TRUE(out.write(team_message(0, 4)));
  ASSERT_TRUE(in.wait(3000ms));
  const auto counters = blue_3.fault_counters();
  EXPECT_EQ(counters.received, 0u);
  EXPECT_EQ(counters.passed, 0u);
  EXPECT_EQ(counters.unknown_sender, 0u);
}

}  // namespace
}  // namespace fourlegs::comms
