#pragma once
// Lock-step clock (DESIGN.md "Clock modes"): the simulator publishes frame N and waits until
// every active robot has answered frame N. A robot that misses the timeout is marked frozen
// and no longer waited for, until it answers again.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

namespace fourlegs::world_sim {

class FrameBarrier {
 public:
  // robot_count robots with slot indices 0..robot_count-1 (league::slot_of).
  explicit FrameBarrier(int slot_count);

  void set_active(int slot, bool active);
  // A new process of the robot is coming: active, not frozen, and no answer yet.
  void rejoin(int slot);
  bool has_answered(int slot, uint32_t frame) const;
  // Thread-safe; called when a command answering `frame` arrives.
  void answered(int slot, uint32_t frame);
  // Waits until every active, non-frozen robot answered `frame`, or the timeout. Robots that
  // did not answer are frozen; their slots are returned.
  // `stop` is polled every few milliseconds: when it returns true the wait ends at once and
  // nobody is frozen (the simulator is shutting down).
  std::vector<int> wait(
      uint32_t frame, std::chrono::milliseconds timeout, const std::function<bool()>& stop = [] { return false; });

  // Waits until `slot` answered `frame` (true), the timeout passes or `stop` says so (false),
  // whatever the other slots do.
  bool wait_for_slot(
      int slot, uint32_t frame, std::chrono::milliseconds timeout,
      const std::function<bool()>& stop = [] { return false; });

  bool frozen(int slot) const;
  int frozen_count() const;

 private:
  bool all_answered(uint32_t frame) const;

  struct Slot {
    bool active = false;
    bool frozen = false;
    std::optional<uint32_t> last_answer;
    uint32_t frozen_at = 0;
  };
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Slot> slots_;
};

}  // namespace fourlegs::world_sim
