// The lock-step barrier: waits for every active robot, freezes the silent, and takes a frozen
// robot back when it answers again.

#include <fourlegs/world_sim/frame_barrier.hpp>

#include <gtest/gtest.h>

#include <thread>

namespace fourlegs::world_sim {
namespace {

using namespace std::chrono_literals;

TEST(FrameBarrier, ReturnsAtOnceWhenEveryActiveRobotAnswered) {
  FrameBarrier barrier(8);
  barrier.set_active(0, true);
  barrier.set_active(5, true);
  barrier.answered(0, 3);
  barrier.answered(5, 3);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(barrier.wait(3, 2000ms).empty());
  EXPECT_LT(std::chrono::steady_clock::now() - start, 500ms);
}

TEST(FrameBarrier, WaitsForALateAnswer) {
  FrameBarrier barrier(2);
  barrier.set_active(1, true);
  std::thread robot([&] {
    std::this_thread::sleep_for(50ms);
    barrier.answered(1, 0);
  });
  EXPECT_TRUE(barrier.wait(0, 5000ms).empty());
  robot.join();
  EXPECT_FALSE(barrier.frozen(1));
}

// The controller's slot is waited for on its own (lock-step never goes on without the referee):
// its answer ends the wait, whatever the robots do, and a stop ends it too.
TEST(FrameBarrier, WaitsForOneSlotAloneUntilItAnswers) {
  FrameBarrier barrier(3);
  barrier.set_active(0, true);
  barrier.set_active(2, true);
  barrier.answered(0, 4);
  EXPECT_FALSE(barrier.wait_for_slot(2, 4, 20ms)) << "no answer yet";
  std::thread controller([&] {
    std::this_thread::sleep_for(50ms);
    barrier.answered(2, 4);
  });
  EXPECT_TRUE(barrier.wait_for_slot(2, 4, 5000ms));
  controller.join();
  EXPECT_TRUE(barrier.wait_for_slot(2, 3, 0ms)) << "an answer to a later frame answers an earlier one";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(barrier.wait_for_slot(2, 9, 5000ms, [] { return true; }));
  EXPECT_LT(std::chrono::steady_clock::now() - start, 500ms);
}

TEST(FrameBarrier, FreezesTheSilentAndStopsWaitingForThem) {
  FrameBarrier barrier(3);
  barrier.set_active(0, true);
  barrier.set_active(2, true);
  barrier.answered(0, 10);
  EXPECT_EQ(barrier.wait(10, 20ms), std::vector<int>{2});
  EXPECT_TRUE(barrier.frozen(2));
  EXPECT_EQ(barrier.frozen_count(), 1);
  barrier.answered(0, 11);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(barrier.wait(11, 2000ms).empty()) << "a frozen robot is not waited for";
  EXPECT_LT(std::chrono::steady_clock::now() - start, 500ms);
}

TEST(FrameBarrier, AFrozenRobotRejoinsWhenItAnswers) {
  FrameBarrier barrier(1);
  barrier.set_active(0, true);
  EXPECT_EQ(barrier.wait(4, 10ms).size(), 1u);
  barrier.answered(0, 3);  // an answer to an older frame does not count
  EXPECT_TRUE(barrier.frozen(0));
  barrier.answered(0, 4);
  EXPECT_FALSE(barrier.frozen(0));
}

TEST(FrameBarrier, InactiveRobotsAndBadSlotsAreIgnored) {
  FrameBarrier barrier(2);
  barrier.answered(7, 1);  // no such slot: ignored, not a crash
  barrier.answered(-1, 1);
  EXPECT_TRUE(barrier.wait(1, 10ms).empty());
}

}  // namespace
}  // namespace fourlegs::world_sim

namespace fourlegs::world_sim {
namespace {

TEST(FrameBarrier, AStopRequestEndsTheWaitAtOnceAndFreezesNobody) {
  FrameBarrier barrier(1);
  barrier.set_active(0, true);
  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(30ms);
    stop = true;
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(barrier.wait(0, 5000ms, [&] { return stop.load(); }).empty());
  EXPECT_LT(std::chrono::steady_clock::now() - start, 1000ms);
  EXPECT_FALSE(barrier.frozen(0));
  stopper.join();
}

// A killed robot's slot is frozen; its restarted process is waited for again from nothing: an
// answer of the old process to an earlier frame no longer counts.
TEST(FrameBarrier, ARejoiningRobotIsWaitedForAgainFromItsNextAnswer) {
  FrameBarrier barrier(2);
  barrier.set_active(0, true);
  barrier.set_active(1, true);
  barrier.answered(0, 10);
  EXPECT_EQ(barrier.wait(10, 20ms), std::vector<int>{1});
  EXPECT_TRUE(barrier.frozen(1));
  barrier.rejoin(1);
  EXPECT_FALSE(barrier.frozen(1));
  EXPECT_FALSE(barrier.has_answered(1, 0));
  barrier.answered(0, 11);
  EXPECT_EQ(barrier.wait(11, 20ms), std::vector<int>{1}) << "the new process had not answered";
  barrier.rejoin(1);
  barrier.answered(1, 12);
  barrier.answered(0, 12);
  EXPECT_TRUE(barrier.has_answered(1, 12));
  EXPECT_TRUE(barrier.wait(12, 20ms).empty());
}

}  // namespace
}  // namespace fourlegs::world_sim
