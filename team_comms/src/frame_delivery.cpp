#include <fourlegs/comms/frame_delivery.hpp>
#include <fourlegs/league/frame_clock.hpp>

#include <cmath>

namespace fourlegs::comms {

namespace {

uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// The dice's purposes: one stream of decisions each, so a loss draw never decides a delay.
constexpr std::uint32_t kLossDice = 1;
constexpr std::uint32_t kJitterDice = 2;

std::uint32_t frames_of(double ms) {
  return ms <= 0 ? 0u : static_cast<std::uint32_t>(std::ceil(ms / league::kFrameMs - 1e-9));
}

}  // namespace

FaultEndpoint sender_endpoint(int sender) {
  if (sender == kControllerSender) return {.controller = true};
  if (sender < 0 || sender >= kControllerSender) return {};
  return {.robot = true, .team = static_cast<uint8_t>(sender / 4), .player = static_cast<uint8_t>(sender % 4 + 1)};
}

void MembersLog::record(const FrameMembers& members) {
  if (!members.known()) return;
  by_frame_[members.frame()] = members;
  while (!by_frame_.empty() && by_frame_.begin()->first + kFrames < members.frame()) by_frame_.erase(by_frame_.begin());
  // A restarted simulator counts from 0 again: frames after this one are another world's.
  by_frame_.erase(by_frame_.upper_bound(members.frame()), by_frame_.end());
}

const FrameMembers* MembersLog::find(std::uint32_t frame) const {
  const auto it = by_frame_.find(frame);
  return it == by_frame_.end() ? nullptr : &it->second;
}

void PlanBook::add(const NetFaults& plan) {
  const std::lock_guard lock(mutex_);
  by_revision_[plan.revision()] = plan;
  while (by_revision_.size() > kPlans) by_revision_.erase(by_revision_.begin());
}

std::optional<NetFaults> PlanBook::find(std::uint32_t revision) const {
  if (revision == 0) return std::nullopt;
  const std::lock_guard lock(mutex_);
  const auto it = by_revision_.find(revision);
  if (it == by_revision_.end()) return std::nullopt;
  return it->second;
}

double frame_dice(std::uint32_t seed, std::uint32_t frame, int from, int to, std::uint32_t purpose) {
  uint64_t h = mix(seed);
  h = mix(h ^ frame);
  h = mix(h ^ (static_cast<uint64_t>(static_cast<uint32_t>(from)) << 8 | static_cast<uint32_t>(to)));
  h = mix(h ^ purpose);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

FrameVerdict judge_at_frame(const NetFaults* plan, std::uint32_t frame, int from, int to,
                            std::uint32_t radio_delay_frames) {
  FrameVerdict verdict{.due_frame = frame + radio_delay_frames};
  if (plan == nullptr) return verdict;
  const std::optional<LinkEffect> effect = link_effect(*plan, sender_endpoint(from), sender_endpoint(to));
  if (!effect) return verdict;
  if (effect->partitioned) return {.fate = FrameVerdict::Fate::DropPartition};
  if (effect->loss > 0 && frame_dice(plan->seed(), frame, from, to, kLossDice) < effect->loss) {
    return {.fate = FrameVerdict::Fate::DropLoss};
  }
  const double jitter_ms = effect->jitter_ms * frame_dice(plan->seed(), frame, from, to, kJitterDice);
  const std::uint32_t late_frames = frames_of(effect->delay_ms + jitter_ms);
  verdict.due_frame += late_frames;
  verdict.delayed = late_frames > 0;
  return verdict;
}

}  // namespace fourlegs::comms
