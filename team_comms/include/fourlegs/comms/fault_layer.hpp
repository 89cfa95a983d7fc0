#pragma once
// The network fault layer beneath DDS (docs/faults.md, thesis 7.5: behaviours must live with bad
// wireless). It judges every RTPS message a participant receives by its sender, so loss,
// delay, duplication and partitions meet reliability, heartbeats and liveliness as a real
// bad network would. docs/faults.md describes the design.

#include <fourlegs/idl/net_faults.h>

#include <fastdds/rtps/transport/TransportDescriptorInterface.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <string_view>

namespace fourlegs::comms {

// What a participant is on the field: a robot (team 0 blue, 1 red; player 1..4), the game
// controller, or another process (simulator, launcher, tools).
struct FaultEndpoint {
  bool robot = false;
  uint8_t team = 0;
  uint8_t player = 0;
  bool controller = false;
  // The controller's monitor (team messages in, net/faults out): the test's instrument, never
  // faulted, so what a script measures is not disturbed and a heal always arrives.
  bool instrument = false;
  friend bool operator==(const FaultEndpoint&, const FaultEndpoint&) = default;
};

// "robot_agent/blue/2" -> robot (0, 2); "game_controller" -> the controller;
// "game_controller/monitor" -> the instrument; every other name is a non-robot endpoint. Same
// spelling as runtime's agent_name(), which team_comms must not depend on.
FaultEndpoint endpoint_of(std::string_view participant_name);

// One side of a LinkFault: ANY_TEAM with ANY_PLAYER matches every endpoint (docs/scripts.md:
// "a missing side matches every endpoint"); CONTROLLER_TEAM matches the game controller;
// anything else matches robots only.
bool side_matches(uint8_t team, uint8_t player, const FaultEndpoint& endpoint);

// The combined effect of every LinkFault that matches a directed link. Each matching rule
// acts as one more impaired hop: losses and duplication compose independently, delays and
// jitters add up, one partition cuts the link.
struct LinkEffect {
  bool partitioned = false;
  double loss = 0;
  double duplicate = 0;
  uint32_t delay_ms = 0;
  uint32_t jitter_ms = 0;
};
// nullopt when no rule matches, or `from` and `to` are the same robot: a robot is never cut
// from itself (docs/scripts.md "net partition").
std::optional<LinkEffect> link_effect(const NetFaults& faults, const FaultEndpoint& from, const FaultEndpoint& to);

using RtpsGuidPrefix = std::array<uint8_t, 12>;
// Every RTPS message starts "RTPS", version (2), vendor id (2), then the sender's GuidPrefix.
// nullopt for anything shorter or not RTPS.
inline constexpr size_t kRtpsHeaderBytes = 20;
std::optional<RtpsGuidPrefix> rtps_sender(const uint8_t* data, size_t size);
// The participant name (PID_ENTITY_NAME) an SPDP announcement carries, so a sender can be
// named from its first announcement, before DDS has discovered it. nullopt for any other
// message, and for anything truncated or malformed.
std::optional<std::string> spdp_participant_name(const uint8_t* data, size_t size);

struct FaultCounters {
  uint64_t received = 0;              // messages judged while a rule set is active
  uint64_t passed = 0;                // handed up at once (unknown senders included)
  uint64_t dropped_loss = 0;          // random loss
  uint64_t dropped_partition = 0;     // partitioned links
  uint64_t duplicated = 0;            // extra copies handed up
  uint64_t delayed = 0;               // queued for later delivery
  uint64_t delay_queue_overflow = 0;  // dropped because the delay queue was full
  uint64_t unknown_sender = 0;        // not RTPS, or sender not discovered yet (passed)
  uint32_t revision = 0;              // the net/faults revision in force
  uint64_t ignored_revisions = 0;     // net/faults samples older than the one in force
};

// The decision for one message.
struct FaultVerdict {
  enum class Action { Pass, DropLoss, DropPartition } action = Action::Pass;
  bool duplicate = false;
  std::chrono::milliseconds delay{0};
};

// A rule set as one receiver applies it: immutable rules, plus one seeded random stream per
// link so a link's decisions depend only on NetFaults.seed, the two names and the order of
// that link's messages (never on other links' traffic).
class FaultPlan {
 public:
  FaultPlan(NetFaults faults, std::string receiver_name);
  bool empty() const { return faults_.links().empty(); }
  uint32_t revision() const { return faults_.revision(); }
  FaultVerdict judge(const std::string& sender_name);

 private:
  struct Link {
    std::optional<LinkEffect> effect;
    std::mt19937_64 random;
  };
  Link& link(const std::string& sender_name);

  NetFaults faults_;
  std::string receiver_name_;
  FaultEndpoint receiver_;
  std::mutex mutex_;  // receive threads of several channels judge concurrently
  std::map<std::string, Link> links_;
};

// The state one participant's fault layer shares between its DDS threads: the plan in force,
// who sent what (GuidPrefix -> participant name, learnt from discovery), and the counters.
class FaultInjector {
 public:
  explicit FaultInjector(std::string own_name);

  const std::string& own_name() const { return own_name_; }
  void learn_peer(const RtpsGuidPrefix& prefix, const std::string& name);
  // Replaces the plan atomically. Returns false (and counts) for a revision older than the
  // one in force; the first sample is always taken.
  bool apply(const NetFaults& faults);
  // The fast path for "no fault configured": one atomic load.
  bool active() const { return active_.load(std::memory_order_acquire); }
  // Judges one received message and counts it. Called only when active().
  FaultVerdict judge(const uint8_t* data, size_t size);
  FaultCounters counters() const;

  void count_passed(uint64_t n = 1) { passed_.fetch_add(n, std::memory_order_relaxed); }
  void count_duplicated() { duplicated_.fetch_add(1, std::memory_order_relaxed); }
  void count_delayed() { delayed_.fetch_add(1, std::memory_order_relaxed); }
  void count_delay_overflow() { delay_queue_overflow_.fetch_add(1, std::memory_order_relaxed); }

 private:
  std::string own_name_;
  std::atomic<bool> active_{false};
  mutable std::mutex mutex_;  // guards plan_ (the pointer), peers_, applied_
  std::shared_ptr<FaultPlan> plan_;
  bool applied_ = false;
  std::map<RtpsGuidPrefix, std::string> peers_;
  std::atomic<uint64_t> received_{0}, passed_{0}, dropped_loss_{0}, dropped_partition_{0}, duplicated_{0}, delayed_{0},
      delay_queue_overflow_{0}, unknown_sender_{0}, ignored_revisions_{0};
  std::atomic<uint32_t> revision_{0};
};

// The delay queue's bounds: beyond them a message is dropped and counted, never buffered
// without limit (a delayed camera stream is 66 kB a frame per robot).
inline constexpr size_t kDelayQueueMaxMessages = 8192;
inline constexpr size_t kDelayQueueMaxBytes = 32u << 20;

// The ChainingTransport descriptor that puts the fault layer over `low_level` (UDPv4).
std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> make_fault_transport(
    std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> low_level,
    std::shared_ptr<FaultInjector> injector);
// True when `descriptor` is the fault layer's.
bool is_fault_transport(const eprosima::fastdds::rtps::TransportDescriptorInterface& descriptor);

}  // namespace fourlegs::comms
