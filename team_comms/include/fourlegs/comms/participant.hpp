#pragma once
// RAII DDS participant bound to loopback by default, with peer discovery and loss
// callbacks driven by the participant lease (a killed process is reported lost).

#include <fourlegs/comms/fault_layer.hpp>
#include <fourlegs/comms/identity.hpp>
#include <fourlegs/comms/security.hpp>
#include <fourlegs/comms/validation.hpp>

#include <fastdds/rtps/transport/TransportDescriptorInterface.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace fourlegs::comms {

// Fast DDS computes ports from the domain id: 7400 + 250 * domain must stay below 65535.
inline constexpr int kMaxDomainId = 232;
// Unicast discovery probes this many participant slots on every peer host. A match has
// 11 participants (simulator, controller, 8 agents, launcher) plus tools and tests.
inline constexpr uint32_t kMaxParticipantsPerHost = 32;

// The seam for the fault layer: it receives the plain UDP transport and returns the
// transport to use (for example a ChainingTransport that drops and delays packets).
using TransportDecorator = std::function<std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface>(
    std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface>)>;

struct ParticipantOptions {
  int domain_id = 0;
  std::string name;                       // identity, e.g. "robot_agent/blue/2"
  bool loopback_only = true;              // DESIGN.md: bound to 127.0.0.1 unless configured
  std::vector<std::string> peer_hosts;    // unicast discovery peers when not loopback-only
  std::chrono::milliseconds lease{1000};  // a silent peer is lost after this long
  TransportDecorator transport_decorator;
  // The fault layer (fault_layer.hpp, docs/faults.md): off by default, and then the transport
  // is plain UDP. On, the participant follows net/faults itself and intraprocess delivery is
  // turned off for the whole process, so every sample crosses the layer.
  bool fault_injection = false;
  // The match this participant belongs to (the launcher's random id), announced in its user data.
  // With an id, a participant of another match (another id, or none) on the same domain is no
  // peer, and every sample its writers send is dropped and counted (Participant::other_match).
  // Empty: a process run by hand, which hears everyone.
  std::string match_id;
  // The launcher's processes.json (identity.hpp): with a match id, a sample claiming process X is
  // taken only from X's pid there. Empty: from the first participant named X (identity.hpp).
  std::string process_table;
  // DDS Security (security.hpp, docs/security.md): this participant's files, or none (plain DDS).
  std::optional<SecurityFiles> security;
  // Fast DDS's shared-memory transport beside UDP (docs/performance.md): every reader listens on
  // both, and a writer of this host sends by shared memory (no system call, no kernel copy), one
  // of another host (or one without it) by UDP. Discovery stays on UDP. Never with the fault
  // layer, which sits in UDP and must see every sample: fault_injection turns it off.
  bool shared_memory = false;
};

// Whether a participant of these options uses shared memory: asked for, and no fault layer.
inline bool uses_shared_memory(const ParticipantOptions& options) {
  return options.shared_memory && !options.fault_injection;
}

// What a participant of a match heard from participants of other matches on its domain.
struct OtherMatchCounters {
  std::uint64_t participants = 0;  // discovered, announcing another match id (or none)
  std::uint64_t samples = 0;       // sent by their writers, dropped
};

// Fast DDS hands samples between participants of one process without any transport unless told
// not to. Turns that off for the whole process, so every sample crosses UDP: needed with the
// fault layer (everything must cross it; the Participant does it itself), and in a process with
// two participants, where Fast DDS 2.9's intraprocess liveliness deadlocks (each participant's
// WLP listener holding its own lock while delivering into the other's). Call it before the
// first participant is created.
void route_intraprocess_through_transport();

// Domain id: explicit value if given, else FOURLEGS_DOMAIN_ID, else 0. Throws
// std::invalid_argument naming the source when the value is not an integer in 0..232.
int resolve_domain_id(std::optional<int> configured);
// A domain id in 1..232 whose first discovery port on loopback is free (no participant is
// there), so parallel matches and tests never share a domain. Throws when none is found.
int pick_free_domain(uint32_t seed);
// Whether a DDS participant is on `domain` on this host (its first discovery port on loopback is
// taken): a launcher given an explicit domain refuses one in use by another match.
bool domain_in_use(int domain);

class Participant {
 public:
  using PeerCallback = std::function<void(const std::string& peer_name)>;

  explicit Participant(ParticipantOptions options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  const std::string& name() const { return options_.name; }
  int domain_id() const { return options_.domain_id; }
  eprosima::fastdds::dds::DomainParticipant* raw() const { return participant_; }

  // Called from a DDS thread. Set them before peers can appear (right after construction).
  void on_peer_discovered(PeerCallback callback);
  void on_peer_lost(PeerCallback callback);

  std::vector<std::string> alive_peers() const;
  std::vector<std::string> lost_peers() const;
  // The names in `expected` that are not alive now.
  std::vector<std::string> missing_peers(const std::vector<std::string>& expected) const;
  // Blocks until every name in `expected` is alive, or the timeout passes.
  bool wait_for_peers(const std::vector<std::string>& expected, std::chrono::milliseconds timeout) const;

  bool fault_injection() const { return options_.fault_injection; }
  // What the fault layer did so far; all zero when fault injection is off.
  FaultCounters fault_counters() const;
  const std::string& match_id() const { return options_.match_id; }
  // Whether a sample from this writer comes from a participant of another match: if so it is
  // counted, and the reader drops it. Called from DDS threads.
  bool drop_if_other_match(const eprosima::fastrtps::rtps::GUID_t& writer);
  OtherMatchCounters other_match() const;
  // Identity check (identity.hpp): why the sample of `writer`, which claims `claim`, is not
  // taken; nullopt when it is, and always for a participant of no match. Called from DDS threads.
  Invalid check_sender(const SenderClaim& claim, const eprosima::fastrtps::rtps::GUID_t& writer);
  // Applies a fault plan at once, as a net/faults sample would (tests, tools).
  bool apply_faults(const NetFaults& faults);

  // One topic object per name, created on first use with its registered type.
  eprosima::fastdds::dds::Topic* topic(const std::string& topic_name, const eprosima::fastdds::dds::TypeSupport& type);

 private:
  class Listener;
  class FaultFollower;
  void peer_event(const std::string& peer, bool alive);
  // Discovery of `prefix`: whether it is a participant of another match (then remembered).
  bool of_other_match(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix, const std::string& name,
                      const std::string& announced, bool discovered);

  // Discovery of `prefix` (`alive`) or its loss: the names the identity check knows.
  void track_peer(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix, const std::string& name, bool alive);
  // Whether the participant `prefix` is the process the launcher started as `name`: nullopt when
  // no table names it (or the prefix carries no process id).
  std::optional<bool> launcher_started(const std::string& name, const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);
  // Secure: whether `prefix` is of a participant authenticated as `name` (its certificate in the
  // match's security folder); nullopt when that certificate is not there (another host's).
  std::optional<bool> authenticated_as(const std::string& name, const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);

  struct PeerRecord {
    std::string name;
    bool alive = true;
  };

  ParticipantOptions options_;
  std::shared_ptr<FaultInjector> fault_injector_;  // null when fault injection is off
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;

  mutable std::mutex mutex_;
  mutable std::condition_variable peers_changed_;
  std::multiset<std::string> alive_;
  std::set<std::string> lost_;
  PeerCallback discovered_callback_;
  PeerCallback lost_callback_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> other_match_;  // prefixes of other matches' participants
  OtherMatchCounters other_match_counters_;
  std::atomic<bool> any_other_match_{false};  // other_match_ is not empty
  std::mutex identity_mutex_;                 // guards the five below
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, PeerRecord> peers_;
  std::map<std::string, eprosima::fastrtps::rtps::GuidPrefix_t> bound_;  // name -> the participant it is
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> refused_;             // logged once each
  std::unique_ptr<ProcessTable> process_table_;                          // null without one
  std::map<std::string, std::optional<CertifiedPrefix>> certified_;      // secure: name -> its certificate's prefix
  std::unique_ptr<FaultFollower> fault_follower_;                        // the net/faults reader
};

}  // namespace fourlegs::comms
