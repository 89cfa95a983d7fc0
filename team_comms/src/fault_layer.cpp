#include <fourlegs/comms/fault_layer.hpp>
#include <fourlegs/comms/identity.hpp>
#include <fourlegs/league/hash.hpp>
#include <fourlegs/league/robot_id.hpp>

#include <algorithm>
#include <charconv>
#include <cstring>

namespace fourlegs::comms {

namespace {

uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Uniform in [0, 1) from the top 53 bits, the same on every standard library (the
// distributions of <random> are not specified bit for bit).
double unit_draw(std::mt19937_64& random) { return static_cast<double>(random() >> 11) * 0x1.0p-53; }

}  // namespace

FaultEndpoint endpoint_of(std::string_view name) {
  if (name == kGameControllerName) return {.controller = true};
  if (name == kGameControllerMonitorName) return {.instrument = true};
  if (!name.starts_with(kRobotAgentPrefix)) return {};
  name.remove_prefix(kRobotAgentPrefix.size());
  const auto slash = name.find('/');
  if (slash == std::string_view::npos) return {};
  const auto colour = name.substr(0, slash);
  const auto number = name.substr(slash + 1);
  uint8_t team = 0;
  if (colour == "blue") {
    team = 0;
  } else if (colour == "red") {
    team = 1;
  } else {
    return {};
  }
  int player = 0;
  const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), player);
  if (ec != std::errc() || ptr != number.data() + number.size() || !league::is_player(player)) return {};
  return {.robot = true, .team = team, .player = static_cast<uint8_t>(player)};
}

bool side_matches(uint8_t team, uint8_t player, const FaultEndpoint& endpoint) {
  if (team == ANY_TEAM && player == ANY_PLAYER) return true;
  if (team == CONTROLLER_TEAM) return endpoint.controller;
  if (!endpoint.robot) return false;
  return (team == ANY_TEAM || team == endpoint.team) && (player == ANY_PLAYER || player == endpoint.player);
}

std::optional<LinkEffect> link_effect(const NetFaults& faults, const FaultEndpoint& from, const FaultEndpoint& to) {
  if (from.robot && from == to) return std::nullopt;
  if (from.instrument || to.instrument) return std::nullopt;
  std::optional<LinkEffect> effect;
  double delivered = 1;  // probability that every matching hop lets the message through
  double single = 1;     // probability that no matching hop duplicates it
  for (const auto& rule : faults.links()) {
    if (!side_matches(rule.from_team(), rule.from_player(), from) ||
        !side_matches(rule.to_team(), rule.to_player(), to))
      continue;
    if (!effect) effect.emplace();
    effect->partitioned = effect->partitioned || rule.partitioned();
    delivered *= 1.0 - std::clamp(static_cast<double>(rule.loss()), 0.0, 1.0);
    single *= 1.0 - std::clamp(static_cast<double>(rule.duplicate()), 0.0, 1.0);
    effect->delay_ms += rule.delay_ms();
    effect->jitter_ms += rule.jitter_ms();
  }
  if (effect) {
    effect->loss = 1.0 - delivered;
    effect->duplicate = 1.0 - single;
  }
  return effect;
}

std::optional<RtpsGuidPrefix> rtps_sender(const uint8_t* data, size_t size) {
  if (data == nullptr || size < kRtpsHeaderBytes || std::memcmp(data, "RTPS", 4) != 0) return std::nullopt;
  RtpsGuidPrefix prefix;
  std::memcpy(prefix.data(), data + 8, prefix.size());
  return prefix;
}

namespace {

// RTPS 2.x wire constants (OMG DDSI-RTPS 2.3, 8.3 and 9.4-9.6).
constexpr uint8_t kSubmessageData = 0x15;
constexpr uint8_t kFlagLittleEndian = 0x01;
constexpr uint8_t kFlagInlineQos = 0x02;
constexpr uint8_t kFlagData = 0x04;
constexpr uint8_t kSpdpWriter[4] = {0x00, 0x01, 0x00, 0xc2};  // ENTITYID_SPDP_BUILTIN_PARTICIPANT_WRITER
constexpr uint16_t kPidSentinel = 0x0001;
constexpr uint16_t kPidEntityName = 0x0062;
constexpr uint16_t kEncapsulationPlCdrBe = 0x0002;
constexpr uint16_t kEncapsulationPlCdrLe = 0x0003;
constexpr size_t kDataHeaderBytes = 20;  // extraFlags, octetsToInlineQos, readerId, writerId, writerSN

// Bounds-checked reads: every offset is checked against the end before use.
struct Bytes {
  const uint8_t* data;
  size_t size;
  std::optional<uint16_t> u16(size_t at, bool little) const {
    if (at + 2 > size) return std::nullopt;
    return little ? static_cast<uint16_t>(data[at] | data[at + 1] << 8)
                  : static_cast<uint16_t>(data[at] << 8 | data[at + 1]);
  }
  std::optional<uint32_t> u32(size_t at, bool little) const {
    if (at + 4 > size) return std::nullopt;
    uint32_t value = 0;
    for (size_t i = 0; i < 4; ++i) value |= static_cast<uint32_t>(data[at + i]) << (little ? 8 * i : 8 * (3 - i));
    return value;
  }
};

// Skips a parameter list from `at`; the offset after its sentinel, or nullopt.
std::optional<size_t> skip_parameters(const Bytes& bytes, size_t at, bool little) {
  while (true) {
    const auto pid = bytes.u16(at, little);
    const auto length = bytes.u16(at + 2, little);
    if (!pid || !length) return std::nullopt;
    at += 4;
    if (*pid == kPidSentinel) return at;
    at += *length;
  }
}

std::optional<std::string> entity_name(const Bytes& bytes, size_t at, bool little) {
  while (true) {
    const auto pid = bytes.u16(at, little);
    const auto length = bytes.u16(at + 2, little);
    if (!pid || !length || *pid == kPidSentinel) return std::nullopt;
    at += 4;
    if (at + *length > bytes.size) return std::nullopt;
    if (*pid == kPidEntityName) {
      const auto chars = bytes.u32(at, little);
      if (*length < 4 || !chars || *chars == 0 || *chars > *length - 4u) return std::nullopt;
      // The CDR string's length counts its terminating NUL.
      return std::string(reinterpret_cast<const char*>(bytes.data + at + 4), *chars - 1);
    }
    at += *length;
  }
}

}  // namespace

std::optional<std::string> spdp_participant_name(const uint8_t* data, size_t size) {
  if (!rtps_sender(data, size)) return std::nullopt;
  const Bytes bytes{data, size};
  size_t at = kRtpsHeaderBytes;
  while (at + 4 <= size) {
    const uint8_t id = data[at];
    const uint8_t flags = data[at + 1];
    const bool little = flags & kFlagLittleEndian;
    const uint16_t length = *bytes.u16(at + 2, little);
    const size_t body = at + 4;
    // A length of 0 means "up to the end of the message" for the last submessage.
    const size_t end = length == 0 ? size : body + length;
    if (end > size) return std::nullopt;
    if (id == kSubmessageData && (flags & kFlagData) && end >= body + kDataHeaderBytes &&
        std::memcmp(data + body + 8, kSpdpWriter, sizeof(kSpdpWriter)) == 0) {
      const Bytes submessage{data, end};
      size_t payload = body + 4 + *submessage.u16(body + 2, little);
      if (flags & kFlagInlineQos) {
        const auto after = skip_parameters(submessage, payload, little);
        if (!after) return std::nullopt;
        payload = *after;
      }
      const auto encapsulation = submessage.u16(payload, false);
      if (encapsulation != kEncapsulationPlCdrBe && encapsulation != kEncapsulationPlCdrLe) return std::nullopt;
      return entity_name(submessage, payload + 4, encapsulation == kEncapsulationPlCdrLe);
    }
    at = end;
  }
  return std::nullopt;
}

FaultPlan::FaultPlan(NetFaults faults, std::string receiver_name)
    : faults_(std::move(faults)), receiver_name_(std::move(receiver_name)), receiver_(endpoint_of(receiver_name_)) {}

FaultPlan::Link& FaultPlan::link(const std::string& sender_name) {
  auto it = links_.find(sender_name);
  if (it != links_.end()) return it->second;
  const uint64_t seed =
      splitmix64(faults_.seed() ^ splitmix64(league::fnv1a(receiver_name_) ^ (league::fnv1a(sender_name) << 1)));
  Link created{link_effect(faults_, endpoint_of(sender_name), receiver_), std::mt19937_64(seed)};
  if (sender_name == receiver_name_) created.effect.reset();
  return links_.emplace(sender_name, created).first->second;
}

FaultVerdict FaultPlan::judge(const std::string& sender_name) {
  std::lock_guard lock(mutex_);
  Link& chosen = link(sender_name);
  FaultVerdict verdict;
  if (!chosen.effect) return verdict;
  const LinkEffect& effect = *chosen.effect;
  if (effect.partitioned) {
    verdict.action = FaultVerdict::Action::DropPartition;
    return verdict;
  }
  if (effect.loss > 0 && unit_draw(chosen.random) < effect.loss) {
    verdict.action = FaultVerdict::Action::DropLoss;
    return verdict;
  }
  if (effect.duplicate > 0) verdict.duplicate = unit_draw(chosen.random) < effect.duplicate;
  int64_t delay_ms = effect.delay_ms;
  if (effect.jitter_ms > 0) {
    // Uniform in delay +- jitter, as netem does; never earlier than now.
    const auto span = 2 * static_cast<int64_t>(effect.jitter_ms) + 1;
    delay_ms += static_cast<int64_t>(chosen.random() % static_cast<uint64_t>(span)) - effect.jitter_ms;
  }
  verdict.delay = std::chrono::milliseconds(std::max<int64_t>(delay_ms, 0));
  return verdict;
}

FaultInjector::FaultInjector(std::string own_name) : own_name_(std::move(own_name)) {}

void FaultInjector::learn_peer(const RtpsGuidPrefix& prefix, const std::string& name) {
  std::lock_guard lock(mutex_);
  peers_[prefix] = name;
}

bool FaultInjector::apply(const NetFaults& faults) {
  auto plan = std::make_shared<FaultPlan>(faults, own_name_);
  std::lock_guard lock(mutex_);
  // A replay of the plan in force (transient-local on rematch) or an older one is ignored, so
  // a late duplicate can never undo a newer heal.
  if (applied_ && faults.revision() <= revision_.load()) {
    ignored_revisions_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  applied_ = true;
  revision_.store(faults.revision());
  const bool any_rule = !plan->empty();
  plan_ = any_rule ? std::move(plan) : nullptr;
  active_.store(any_rule, std::memory_order_release);
  return true;
}

FaultVerdict FaultInjector::judge(const uint8_t* data, size_t size) {
  received_.fetch_add(1, std::memory_order_relaxed);
  std::shared_ptr<FaultPlan> plan;
  std::string sender;
  {
    const auto prefix = rtps_sender(data, size);
    std::lock_guard lock(mutex_);
    plan = plan_;
    if (prefix) {
      if (auto it = peers_.find(*prefix); it != peers_.end()) {
        sender = it->second;
      } else if (auto name = spdp_participant_name(data, size)) {
        // Named by its own announcement: a participant that appears while a partition is in
        // force is never discovered across it, not even once.
        sender = *name;
        peers_.emplace(*prefix, std::move(*name));
      }
    }
  }
  // Unknown senders pass: discovery must be able to happen before anyone has a name.
  if (sender.empty()) {
    unknown_sender_.fetch_add(1, std::memory_order_relaxed);
    return {};
  }
  if (!plan) return {};
  const FaultVerdict verdict = plan->judge(sender);
  if (verdict.action == FaultVerdict::Action::DropLoss) dropped_loss_.fetch_add(1, std::memory_order_relaxed);
  if (verdict.action == FaultVerdict::Action::DropPartition) {
    dropped_partition_.fetch_add(1, std::memory_order_relaxed);
  }
  return verdict;
}

FaultCounters FaultInjector::counters() const {
  return {.received = received_.load(),
          .passed = passed_.load(),
          .dropped_loss = dropped_loss_.load(),
          .dropped_partition = dropped_partition_.load(),
          .duplicated = duplicated_.load(),
          .delayed = delayed_.load(),
          .delay_queue_overflow = delay_queue_overflow_.load(),
          .unknown_sender = unknown_sender_.load(),
          .revision = revision_.load(),
          .ignored_revisions = ignored_revisions_.load()};
}

}  // namespace fourlegs::comms
