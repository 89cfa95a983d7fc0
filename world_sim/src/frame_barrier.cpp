#include <fourlegs/world_sim/frame_barrier.hpp>

#include <algorithm>

namespace fourlegs::world_sim {

FrameBarrier::FrameBarrier(int slot_count) : slots_(static_cast<size_t>(slot_count)) {}

void FrameBarrier::set_active(int slot, bool active) {
  std::lock_guard lock(mutex_);
  slots_.at(static_cast<size_t>(slot)).active = active;
  changed_.notify_all();
}

void FrameBarrier::rejoin(int slot) {
  std::lock_guard lock(mutex_);
  Slot& s = slots_.at(static_cast<size_t>(slot));
  s = Slot{.active = true};
  changed_.notify_all();
}

bool FrameBarrier::has_answered(int slot, uint32_t frame) const {
  std::lock_guard lock(mutex_);
  const Slot& s = slots_.at(static_cast<size_t>(slot));
  return s.last_answer && *s.last_answer >= frame;
}

void FrameBarrier::answered(int slot, uint32_t frame) {
  if (slot < 0 || slot >= static_cast<int>(slots_.size())) return;
  {
    std::lock_guard lock(mutex_);
    Slot& s = slots_[static_cast<size_t>(slot)];
    if (!s.last_answer || frame > *s.last_answer) s.last_answer = frame;
    // A frozen robot rejoins as soon as it answers a frame at or after the one it missed.
    if (s.frozen && frame >= s.frozen_at) s.frozen = false;
  }
  changed_.notify_all();
}

bool FrameBarrier::all_answered(uint32_t frame) const {
  return std::all_of(slots_.begin(), slots_.end(), [frame](const Slot& s) {
    return !s.active || s.frozen || (s.last_answer && *s.last_answer >= frame);
  });
}

std::vector<int> FrameBarrier::wait(uint32_t frame, std::chrono::milliseconds timeout,
                                    const std::function<bool()>& stop) {
  constexpr auto kStopPollPeriod = std::chrono::milliseconds(10);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock lock(mutex_);
  while (!all_answered(frame)) {
    if (stop()) return {};
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) break;
    changed_.wait_for(lock, std::min<std::chrono::steady_clock::duration>(kStopPollPeriod, deadline - now));
  }
  if (all_answered(frame)) return {};
  std::vector<int> newly_frozen;
  for (size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    if (s.active && !s.frozen && !(s.last_answer && *s.last_answer >= frame)) {
      s.frozen = true;
      s.frozen_at = frame;
      newly_frozen.push_back(static_cast<int>(i));
    }
  }
  return newly_frozen;
}

bool FrameBarrier::wait_for_slot(int slot, uint32_t frame, std::chrono::milliseconds timeout,
                                 const std::function<bool()>& stop) {
  constexpr auto kStopPollPeriod = std::chrono::milliseconds(10);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock lock(mutex_);
  const Slot& s = slots_.at(static_cast<size_t>(slot));
  while (!(s.last_answer && *s.last_answer >= frame)) {
    const auto now = std::chrono::steady_clock::now();
    if (stop() || now >= deadline) return false;
    changed_.wait_for(lock, std::min<std::chrono::steady_clock::duration>(kStopPollPeriod, deadline - now));
  }
  return true;
}

bool FrameBarrier::frozen(int slot) const {
  std::lock_guard lock(mutex_);
  return slots_.at(static_cast<size_t>(slot)).frozen;
}

int FrameBarrier::frozen_count() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(std::count_if(slots_.begin(), slots_.end(), [](const Slot& s) { return s.frozen; }));
}

}  // namespace fourlegs::world_sim
