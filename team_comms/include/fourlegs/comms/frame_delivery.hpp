#pragma once
// Frame-stamped delivery in lock-step (DESIGN.md "Clock modes", docs/determinism.md). In lock-step
// a receiver does not use a team message or a game state when it happens to arrive: its step for
// frame N uses exactly the samples its senders produced for frame N - d (d, the radio delay in
// frames), waiting for the ones the simulator says were sent (FrameMembers), and the network
// faults decide per (seed, frame, sender, receiver) instead of per packet. So the same match
// config and seed give the same inputs to every step, however the processes are scheduled.
//
// The pieces, each with one job:
// - MembersLog: what the simulator said was in for each recent frame;
// - PlanBook: the net/faults plans heard, by revision (a frame names the one in force);
// - judge_at_frame: one sample's fate under a plan (pure);
// - FrameDelivery<T>: the samples of one topic, held by frame until their step takes them.

#include <fourlegs/idl/common.h>
#include <fourlegs/idl/net_faults.h>
#include <fourlegs/comms/fault_layer.hpp>

#include <algorithm>
#include <bit>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

namespace fourlegs::comms {

// Senders of frame-stamped samples: robot slots 0..7 (team * 4 + player - 1) and the controller.
inline constexpr int kControllerSender = 8;
inline constexpr int kFrameSenders = 9;
using SenderMask = std::uint16_t;
inline constexpr SenderMask sender_bit(int sender) { return static_cast<SenderMask>(1u << sender); }

// The fault endpoint a sender id stands for (kControllerSender: the game controller).
FaultEndpoint sender_endpoint(int sender);

// The FrameMembers of recent frames, as the simulator relayed them (a frame's members arrive with
// the next frame's sensors or world). Bounded: only the last kFrames frames are kept.
class MembersLog {
 public:
  static constexpr std::uint32_t kFrames = 64;
  void record(const FrameMembers& members);
  const FrameMembers* find(std::uint32_t frame) const;
  void clear() { by_frame_.clear(); }

 private:
  std::map<std::uint32_t, FrameMembers> by_frame_;
};

// The net/faults plans a process has heard, by revision. Revision 0 is "no faults".
class PlanBook {
 public:
  static constexpr std::size_t kPlans = 32;
  void add(const NetFaults& plan);  // thread-safe
  // The plan of `revision`: none for 0 (no faults) and for one not heard (yet).
  std::optional<NetFaults> find(std::uint32_t revision) const;
  bool has(std::uint32_t revision) const { return revision == 0 || find(revision).has_value(); }

 private:
  mutable std::mutex mutex_;
  std::map<std::uint32_t, NetFaults> by_revision_;
};

// What the network does to one sample of `frame` from `from` to `to` in lock-step.
struct FrameVerdict {
  enum class Fate : std::uint8_t { Deliver, DropLoss, DropPartition } fate = Fate::Deliver;
  std::uint32_t due_frame = 0;  // the step that may use it: frame + d, plus the delay in frames
  bool delayed = false;
};

// The dice of a lock-step link: uniform in [0, 1), a function of (seed, frame, from, to, purpose)
// only, so the same script and seed drop the same messages in every run.
double frame_dice(std::uint32_t seed, std::uint32_t frame, int from, int to, std::uint32_t purpose);

// Loss and partition drop; delay and jitter (whole frames, rounded up) postpone the step that
// uses it. Duplication does nothing: a receiver keeps one sample per sender and frame.
FrameVerdict judge_at_frame(const NetFaults* plan, std::uint32_t frame, int from, int to,
                            std::uint32_t radio_delay_frames);

struct FrameDeliveryCounters {
  std::uint64_t received = 0;           // frame-stamped samples handed over
  std::uint64_t passed = 0;             // used by a step
  std::uint64_t dropped_loss = 0;       // lost by the plan's dice
  std::uint64_t dropped_partition = 0;  // on a partitioned link
  std::uint64_t delayed = 0;            // held for a later step by a delay
  std::uint64_t late = 0;               // waited for, and not in within the timeout (a break of determinism)
  std::uint64_t stale = 0;              // of a frame already taken, or of another simulator's frames
  std::uint64_t unannounced = 0;        // from a sender the simulator did not count in for its frame
};

// The samples of one topic, held by (frame, sender) until a step takes them. add() is called
// from DDS threads; wait_for() and take_for_step() from the process's main loop.
template <class T>
class FrameDelivery {
 public:
  struct Delivered {
    std::uint32_t frame;  // the frame its sender produced it for
    int sender;
    T sample;
  };

  FrameDelivery(int receiver, std::uint32_t radio_delay_frames, bool faults)
      : receiver_(receiver), delay_frames_(radio_delay_frames), faults_(faults) {}

  void add(std::uint32_t frame, int sender, T sample) {
    {
      const std::lock_guard lock(mutex_);
      ++counters_.received;
      // A sample of a frame already taken is stale, unless a new simulator counts from 0 again
      // and this process has not seen its first frame yet: it is kept until the next step
      // (which drops it) so that new_simulator() can still find it.
      arrived_[{frame, sender}] = std::move(sample);
    }
    changed_.notify_all();
  }

  // Waits until a sample of `frame` from every sender in `expected` is in, the timeout passes or
  // `stop` says so; returns the senders still missing (counted late on take).
  SenderMask wait_for(std::uint32_t frame, SenderMask expected, std::chrono::milliseconds timeout,
                      const std::function<bool()>& stop) {
    constexpr auto kStopPollPeriod = std::chrono::milliseconds(10);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::unique_lock lock(mutex_);
    for (;;) {
      const SenderMask missing = missing_locked(frame, expected);
      if (missing == 0 || stop()) return missing;
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) {
        counters_.late += static_cast<std::uint64_t>(std::popcount(static_cast<unsigned>(missing)));
        return missing;
      }
      changed_.wait_for(lock, std::min<std::chrono::steady_clock::duration>(kStopPollPeriod, deadline - now));
    }
  }

  // Step `step_frame`: judges every sample of a frame up to step_frame - d under the plan in force
  // for its frame (`plan_of`), and returns those due at this step or before, by (frame, sender).
  // A sample from a sender the simulator did not count in for its frame (`sent_of`, when it knows
  // the frame: a killed robot's last words) is dropped, and so are samples of frames after
  // step_frame + 1, which belong to another simulator's count.
  using PlanOf = std::function<std::shared_ptr<const NetFaults>(std::uint32_t frame)>;
  using SentOf = std::function<std::optional<SenderMask>(std::uint32_t frame)>;
  std::vector<Delivered> take_for_step(std::uint32_t step_frame, const PlanOf& plan_of, const SentOf& sent_of) {
    std::vector<Delivered> out;
    const std::lock_guard lock(mutex_);
    for (auto it = arrived_.begin(); it != arrived_.end();) {
      const auto [frame, sender] = it->first;
      if (frame > step_frame + 1 || (taken_up_to_ && frame <= *taken_up_to_)) {
        ++counters_.stale;
        it = arrived_.erase(it);
        continue;
      }
      if (frame + delay_frames_ > step_frame) {
        ++it;
        continue;
      }
      if (const std::optional<SenderMask> sent = sent_of(frame); sent && (*sent & sender_bit(sender)) == 0) {
        ++counters_.unannounced;
        it = arrived_.erase(it);
        continue;
      }
      const FrameVerdict verdict = faults_
                                       ? judge_at_frame(plan_of(frame).get(), frame, sender, receiver_, delay_frames_)
                                       : FrameVerdict{.due_frame = frame + delay_frames_};
      if (verdict.fate == FrameVerdict::Fate::DropLoss) ++counters_.dropped_loss;
      if (verdict.fate == FrameVerdict::Fate::DropPartition) ++counters_.dropped_partition;
      if (verdict.fate == FrameVerdict::Fate::Deliver) {
        if (verdict.delayed) ++counters_.delayed;
        held_.emplace(std::pair{verdict.due_frame, std::pair{frame, sender}}, std::move(it->second));
      }
      it = arrived_.erase(it);
    }
    if (step_frame >= delay_frames_) taken_up_to_ = step_frame - delay_frames_;
    for (auto it = held_.begin(); it != held_.end() && it->first.first <= step_frame;) {
      out.push_back({it->first.second.first, it->first.second.second, std::move(it->second)});
      it = held_.erase(it);
    }
    std::sort(out.begin(), out.end(), [](const Delivered& a, const Delivered& b) {
      return std::pair{a.frame, a.sender} < std::pair{b.frame, b.sender};
    });
    counters_.passed += out.size();
    return out;
  }

  // A process that starts at `frame` could not have heard anything sent before it: those samples
  // are never used (a restarted robot's first step uses no team message).
  void start_at(std::uint32_t frame) {
    const std::lock_guard lock(mutex_);
    if (frame == 0 || taken_up_to_) return;
    taken_up_to_ = frame - 1;
    for (auto it = arrived_.begin(); it != arrived_.end();) {
      it = it->first.first < frame ? arrived_.erase(it) : std::next(it);
    }
  }

  // A new simulator counts frames from `first_frame` (0) again: what was held for the old one is
  // dropped. Samples of the new one's first frames (up to first_frame + 1) may already be in,
  // sent by faster processes before this one saw the new simulator's first frame: they are
  // kept, since the old simulator was long past those frames.
  void new_simulator(std::uint32_t first_frame) {
    const std::lock_guard lock(mutex_);
    counters_.stale += held_.size();
    held_.clear();
    for (auto it = arrived_.begin(); it != arrived_.end();) {
      if (it->first.first > first_frame + 1) {
        ++counters_.stale;
        it = arrived_.erase(it);
      } else {
        ++it;
      }
    }
    taken_up_to_.reset();
  }

  FrameDeliveryCounters counters() const {
    const std::lock_guard lock(mutex_);
    return counters_;
  }

 private:
  SenderMask missing_locked(std::uint32_t frame, SenderMask expected) const {
    SenderMask missing = 0;
    for (int sender = 0; sender < kFrameSenders; ++sender) {
      if ((expected & sender_bit(sender)) != 0 && !arrived_.contains({frame, sender}) &&
          !(taken_up_to_ && frame <= *taken_up_to_)) {
        missing = static_cast<SenderMask>(missing | sender_bit(sender));
      }
    }
    return missing;
  }

  int receiver_;
  std::uint32_t delay_frames_;
  bool faults_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::pair<std::uint32_t, int>, T> arrived_;  // (frame, sender)
  // (due frame, (frame, sender)): judged, delivered, waiting for a step at or after the due frame
  std::map<std::pair<std::uint32_t, std::pair<std::uint32_t, int>>, T> held_;
  std::optional<std::uint32_t> taken_up_to_;
  FrameDeliveryCounters counters_;
};

}  // namespace fourlegs::comms
