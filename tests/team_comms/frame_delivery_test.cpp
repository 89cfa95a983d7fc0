// Frame-stamped delivery in lock-step (frame_delivery.hpp): which samples a step uses, how the
// net/faults plan decides per frame, and the waits that make arrival order not matter.

#include <fourlegs/comms/frame_delivery.hpp>

#include <gtest/gtest.h>

#include <thread>

namespace fourlegs::comms {
namespace {

using namespace std::chrono_literals;

constexpr int kBlue1 = 0;
constexpr int kBlue2 = 1;
constexpr int kBlue3 = 2;
constexpr int kRed1 = 4;

LinkFault link(uint8_t from_team, uint8_t from_player, uint8_t to_team, uint8_t to_player) {
  LinkFault fault;
  fault.from_team(from_team);
  fault.from_player(from_player);
  fault.to_team(to_team);
  fault.to_player(to_player);
  return fault;
}

NetFaults plan_of(std::vector<LinkFault> links, uint32_t revision = 7, uint32_t seed = 11) {
  NetFaults plan;
  plan.revision(revision);
  plan.seed(seed);
  plan.links(std::move(links));
  return plan;
}

const auto kNoPlan = [](uint32_t) { return std::shared_ptr<const NetFaults>(); };
const auto kAnySender = [](uint32_t) { return std::optional<SenderMask>(); };

TEST(FrameDice, IsAFunctionOfSeedFrameSenderAndReceiverOnly) {
  EXPECT_EQ(frame_dice(3, 100, kBlue1, kBlue2, 1), frame_dice(3, 100, kBlue1, kBlue2, 1));
  EXPECT_NE(frame_dice(3, 100, kBlue1, kBlue2, 1), frame_dice(4, 100, kBlue1, kBlue2, 1));
  EXPECT_NE(frame_dice(3, 100, kBlue1, kBlue2, 1), frame_dice(3, 101, kBlue1, kBlue2, 1));
  EXPECT_NE(frame_dice(3, 100, kBlue1, kBlue2, 1), frame_dice(3, 100, kBlue2, kBlue1, 1));
  EXPECT_NE(frame_dice(3, 100, kBlue1, kBlue2, 1), frame_dice(3, 100, kBlue1, kBlue2, 2));
  double sum = 0;
  for (uint32_t frame = 0; frame < 10000; ++frame) {
    const double u = frame_dice(5, frame, kBlue1, kBlue3, 1);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 10000, 0.5, 0.02) << "uniform";
}

TEST(JudgeAtFrame, LossDropsTheShareItNamesAndTheSameFramesEveryTime) {
  const NetFaults plan = plan_of({[] {
    auto fault = link(TEAM_BLUE, ANY_PLAYER, TEAM_BLUE, ANY_PLAYER);
    fault.loss(0.3F);
    return fault;
  }()});
  int dropped = 0;
  std::vector<uint32_t> dropped_frames;
  for (uint32_t frame = 0; frame < 3000; ++frame) {
    const auto verdict = judge_at_frame(&plan, frame, kBlue1, kBlue2, 1);
    if (verdict.fate == FrameVerdict::Fate::DropLoss) {
      ++dropped;
      dropped_frames.push_back(frame);
    } else {
      EXPECT_EQ(verdict.due_frame, frame + 1);
    }
  }
  EXPECT_NEAR(dropped / 3000.0, 0.3, 0.03);
  std::vector<uint32_t> again;
  for (uint32_t frame = 0; frame < 3000; ++frame) {
    if (judge_at_frame(&plan, frame, kBlue1, kBlue2, 1).fate == FrameVerdict::Fate::DropLoss) again.push_back(frame);
  }
  EXPECT_EQ(again, dropped_frames);
  EXPECT_EQ(judge_at_frame(&plan, 5, kRed1, kBlue2, 1).fate, FrameVerdict::Fate::Deliver) << "red is not in the rule";
}

TEST(JudgeAtFrame, PartitionCutsAndDelayPostponesByWholeFrames) {
  auto cut = link(TEAM_BLUE, 2, TEAM_BLUE, ANY_PLAYER);
  cut.partitioned(true);
  const NetFaults partition = plan_of({cut});
  EXPECT_EQ(judge_at_frame(&partition, 9, kBlue2, kBlue1, 1).fate, FrameVerdict::Fate::DropPartition);
  EXPECT_EQ(judge_at_frame(&partition, 9, kBlue1, kBlue2, 1).fate, FrameVerdict::Fate::Deliver);

  auto slow = link(ANY_TEAM, ANY_PLAYER, ANY_TEAM, ANY_PLAYER);
  slow.delay_ms(100);  // 3 frames of 33.3 ms
  const NetFaults delay = plan_of({slow});
  const auto verdict = judge_at_frame(&delay, 20, kControllerSender, kBlue3, 1);
  EXPECT_EQ(verdict.fate, FrameVerdict::Fate::Deliver);
  EXPECT_TRUE(verdict.delayed);
  EXPECT_EQ(verdict.due_frame, 20u + 1 + 3);
  EXPECT_EQ(judge_at_frame(nullptr, 20, kBlue1, kBlue2, 2).due_frame, 22u) << "no plan: the radio delay only";
}

TEST(MembersLog, KeepsRecentFramesAndForgetsAnotherWorldsFuture) {
  MembersLog log;
  for (uint32_t frame = 0; frame < 100; ++frame) {
    FrameMembers members;
    members.known(true);
    members.frame(frame);
    members.commands(static_cast<uint8_t>(frame));
    log.record(members);
  }
  ASSERT_NE(log.find(99), nullptr);
  EXPECT_EQ(log.find(99)->commands(), 99);
  EXPECT_EQ(log.find(10), nullptr) << "only the last frames are kept";
  FrameMembers restarted;
  restarted.known(true);
  restarted.frame(3);
  log.record(restarted);
  EXPECT_EQ(log.find(99), nullptr) << "a new simulator's frame 3 ends the old world's later frames";
  FrameMembers unknown;
  unknown.frame(50);
  log.record(unknown);
  EXPECT_EQ(log.find(50), nullptr) << "real time: nothing to record";
}

TEST(PlanBook, FindsPlansByRevisionAndZeroIsNoFaults) {
  PlanBook book;
  EXPECT_TRUE(book.has(0));
  EXPECT_FALSE(book.has(7));
  book.add(plan_of({}, 7));
  EXPECT_TRUE(book.has(7));
  EXPECT_EQ(book.find(7)->revision(), 7u);
  EXPECT_FALSE(book.find(0));
}

TEST(FrameDelivery, AStepTakesExactlyTheFramesUpToNMinusDInFrameAndSenderOrder) {
  FrameDelivery<int> delivery(kBlue1, 1, false);
  // Arrival order is not the order of use: blue 3's frame 4, then blue 2's frames 4 and 5.
  delivery.add(4, kBlue3, 43);
  delivery.add(5, kBlue2, 52);
  delivery.add(4, kBlue2, 42);
  const auto step5 = delivery.take_for_step(5, kNoPlan, kAnySender);
  ASSERT_EQ(step5.size(), 2u);
  EXPECT_EQ(step5[0].sample, 42);
  EXPECT_EQ(step5[1].sample, 43);
  const auto step6 = delivery.take_for_step(6, kNoPlan, kAnySender);
  ASSERT_EQ(step6.size(), 1u);
  EXPECT_EQ(step6[0].sample, 52);
  delivery.add(3, kBlue2, 32);
  EXPECT_TRUE(delivery.take_for_step(7, kNoPlan, kAnySender).empty()) << "a frame already taken is stale";
  EXPECT_EQ(delivery.counters().stale, 1u);
  delivery.add(40, kBlue2, 1);
  EXPECT_TRUE(delivery.take_for_step(8, kNoPlan, kAnySender).empty()) << "frames beyond N + 1: another simulator's";
  EXPECT_EQ(delivery.counters().stale, 2u);
}

TEST(FrameDelivery, WaitsForTheExpectedSendersOnlyAndCountsTheLate) {
  FrameDelivery<int> delivery(kBlue1, 1, false);
  std::thread late_sender([&] {
    std::this_thread::sleep_for(30ms);
    delivery.add(9, kBlue2, 92);
  });
  const auto missing = delivery.wait_for(9, sender_bit(kBlue2), 5s, [] { return false; });
  late_sender.join();
  EXPECT_EQ(missing, 0);
  const auto still = delivery.wait_for(9, sender_bit(kBlue2) | sender_bit(kBlue3), 20ms, [] { return false; });
  EXPECT_EQ(still, sender_bit(kBlue3));
  EXPECT_EQ(delivery.counters().late, 1u);
  EXPECT_EQ(delivery.wait_for(9, 0, 5s, [] { return false; }), 0) << "nobody expected: no wait";
}

TEST(FrameDelivery, FaultsActByThePlanOfTheSamplesFrame) {
  auto cut = link(TEAM_BLUE, 2, TEAM_BLUE, ANY_PLAYER);
  cut.partitioned(true);
  const auto partition = std::make_shared<const NetFaults>(plan_of({cut}));
  FrameDelivery<int> delivery(kBlue1, 1, true);
  const auto plan = [&](uint32_t frame) { return frame >= 10 ? partition : nullptr; };
  delivery.add(9, kBlue2, 9);
  delivery.add(10, kBlue2, 10);
  delivery.add(10, kBlue3, 11);
  const auto taken = delivery.take_for_step(11, plan, kAnySender);
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_EQ(taken[0].sample, 9) << "sent before the partition";
  EXPECT_EQ(taken[1].sample, 11) << "blue 3 is not cut";
  EXPECT_EQ(delivery.counters().dropped_partition, 1u);
}

TEST(FrameDelivery, ADelayedSampleWaitsForItsDueStep) {
  auto slow = link(ANY_TEAM, ANY_PLAYER, ANY_TEAM, ANY_PLAYER);
  slow.delay_ms(60);  // 2 frames
  const auto delay = std::make_shared<const NetFaults>(plan_of({slow}));
  FrameDelivery<int> delivery(kBlue1, 1, true);
  delivery.add(4, kBlue2, 4);
  EXPECT_TRUE(delivery
                  .take_for_step(
                      5, [&](uint32_t) { return delay; }, kAnySender)
                  .empty());
  EXPECT_TRUE(delivery
                  .take_for_step(
                      6, [&](uint32_t) { return delay; }, kAnySender)
                  .empty());
  const auto taken = delivery.take_for_step(
      7, [&](uint32_t) { return delay; }, kAnySender);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].frame, 4u);
  EXPECT_EQ(delivery.counters().delayed, 1u);
}

// A robot killed at frame 9 is out of the exchange from then on: what it still sent is not used.
TEST(FrameDelivery, ASampleFromASenderTheSimulatorDidNotCountInIsDropped) {
  FrameDelivery<int> delivery(kBlue1, 1, false);
  delivery.add(9, kBlue2, 92);
  delivery.add(9, kBlue3, 93);
  const auto sent = [](uint32_t) { return std::optional<SenderMask>(sender_bit(kBlue3)); };
  const auto taken = delivery.take_for_step(10, kNoPlan, sent);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].sample, 93);
  EXPECT_EQ(delivery.counters().unannounced, 1u);
}

// A restarted robot's first frame is 50: it could not have heard frame 49, and does not wait for it.
TEST(FrameDelivery, AProcessStartingLateUsesNothingSentBeforeItsFirstFrame) {
  FrameDelivery<int> delivery(kBlue1, 1, false);
  delivery.add(49, kBlue2, 49);
  delivery.start_at(50);
  EXPECT_EQ(delivery.wait_for(49, sender_bit(kBlue2) | sender_bit(kBlue3), 5s, [] { return false; }), 0);
  EXPECT_TRUE(delivery.take_for_step(50, kNoPlan, kAnySender).empty());
  delivery.add(50, kBlue2, 50);
  const auto taken = delivery.take_for_step(51, kNoPlan, kAnySender);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].sample, 50);
}

TEST(FrameDelivery, ANewSimulatorStartsANewWorld) {
  FrameDelivery<int> delivery(kBlue1, 1, false);
  delivery.add(100, kBlue2, 1);
  EXPECT_EQ(delivery.take_for_step(101, kNoPlan, kAnySender).size(), 1u);
  delivery.add(101, kBlue2, 9);  // the old simulator's last words
  delivery.new_simulator(0);
  delivery.add(0, kBlue2, 2);
  const auto taken = delivery.take_for_step(1, kNoPlan, kAnySender);
  ASSERT_EQ(taken.size(), 1u) << "frame 0 of the new world is not stale";
  EXPECT_EQ(taken[0].sample, 2);
  EXPECT_EQ(delivery.counters().stale, 1u);
}

// A teammate that saw the new simulator's frame 0 first sends its frame-0 message before this
// process sees that frame: the message is the new world's, not a stale one of the old.
TEST(FrameDelivery, ASampleOfTheNewSimulatorBeforeItsFirstFrameIsKept) {
  FrameDelivery<int> delivery(kBlue1, 1, false);
  delivery.add(98, kBlue2, 1);
  EXPECT_EQ(delivery.take_for_step(99, kNoPlan, kAnySender).size(), 1u);
  delivery.add(0, kBlue2, 2);  // the new world's frame 0, before this process knows of it
  delivery.new_simulator(0);
  EXPECT_EQ(delivery.wait_for(0, sender_bit(kBlue2), 0ms, [] { return false; }), 0) << "nothing to wait for";
  const auto taken = delivery.take_for_step(1, kNoPlan, kAnySender);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].sample, 2);
  delivery.add(0, kBlue2, 3);  // a stale duplicate now that frame 0 was taken
  EXPECT_TRUE(delivery.take_for_step(2, kNoPlan, kAnySender).empty());
  EXPECT_EQ(delivery.counters().stale, 1u);
}

}  // namespace
}  // namespace fourlegs::comms
