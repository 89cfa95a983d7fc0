#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/comms/participant.hpp>
#include <fourlegs/comms/qos.hpp>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPFinder.h>
#include <fastrtps/utils/md5.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string_view>

namespace fourlegs::comms {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

void route_intraprocess_through_transport() {
  auto settings = eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings();
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
}

namespace {

constexpr const char* kLoopback = "127.0.0.1";

int parse_domain(const std::string& text, const std::string& source) {
  int value = -1;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || value < 0 || value > kMaxDomainId) {
    throw std::invalid_argument(source + " is '" + text + "': give a DDS domain id from 0 to " +
                                std::to_string(kMaxDomainId));
  }
  return value;
}

rtps::Locator_t udp_locator(const std::string& address) {
  rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(locator, address);
  locator.port = 0;  // 0 = every participant slot of that host (maxInitialPeersRange)
  return locator;
}

RtpsGuidPrefix prefix_bytes(const rtps::GuidPrefix_t& prefix) {
  RtpsGuidPrefix bytes;
  std::memcpy(bytes.data(), prefix.value, bytes.size());
  return bytes;
}

// A participant's user data: the match it belongs to.
constexpr std::string_view kMatchUserDataPrefix = "fourlegs-match=";

std::string match_user_data(const std::string& match_id) { return std::string(kMatchUserDataPrefix) + match_id; }

// The match id a discovered participant announces, empty for none.
std::string announced_match(const std::vector<eprosima::fastrtps::rtps::octet>& user_data) {
  const std::string text(user_data.begin(), user_data.end());
  return text.starts_with(kMatchUserDataPrefix) ? text.substr(kMatchUserDataPrefix.size()) : std::string();
}

// Fast DDS 2.9's shared-memory locator of this host (its SHMLocator, which is not public): kind
// SHM, 'U' for unicast, then the host id, the low 16 bits of an MD5 over the host's IPv4
// addresses folded as Fast DDS folds them (127.0.0.1 when it has none). A locator of another
// host id would be taken for a remote host's and never used.
rtps::Locator_t host_shared_memory_locator() {
  eprosima::fastdds::rtps::LocatorList addresses;
  rtps::IPFinder::getIP4Address(&addresses);
  uint16_t host_id = 0;
  if (addresses.size() > 0) {
    MD5 md5;
    for (const auto& address : addresses) md5.update(address.address, sizeof(address.address));
    md5.finalize();
    for (size_t i = 0; i < sizeof(md5.digest); i += 2) {
      host_id ^= static_cast<uint16_t>((static_cast<uint16_t>(md5.digest[i]) << 8) | md5.digest[i + 1]);
    }
  } else {
    reinterpret_cast<uint8_t*>(&host_id)[0] = 127;
    reinterpret_cast<uint8_t*>(&host_id)[1] = 1;
  }
  rtps::Locator_t locator(LOCATOR_KIND_SHM, 0);
  locator.address[0] = 'U';
  locator.address[1] = static_cast<rtps::octet>(host_id);
  locator.address[2] = static_cast<rtps::octet>(host_id >> 8);
  return locator;
}

const rtps::Locator_t& shared_memory_locator() {
  static const rtps::Locator_t locator = host_shared_memory_locator();
  return locator;
}

// Camera images are 66 kB and the simulator writes eight a frame; a buffer is free again once
// every reader has taken it. A segment of 4 MB holds about seven frames of them. (Fast DDS
// writes the whole segment at start, so it is resident in every participant.)
constexpr uint32_t kSharedMemorySegmentBytes = 4u * 1024u * 1024u;

std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> shared_memory_transport() {
  auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
  shm->segment_size(kSharedMemorySegmentBytes);
  return shm;
}

dds::DomainParticipantQos participant_qos(const ParticipantOptions& options,
                                          const std::shared_ptr<FaultInjector>& fault_injector) {
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name(options.name);
  if (!options.match_id.empty()) {
    const std::string announced = match_user_data(options.match_id);
    qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(announced.begin(), announced.end()));
  }

  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->maxInitialPeersRange = kMaxParticipantsPerHost;
  if (options.loopback_only) udp->interfaceWhiteList.emplace_back(kLoopback);
  std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> transport = udp;
  if (fault_injector) transport = make_fault_transport(transport, fault_injector);
  if (options.transport_decorator) transport = options.transport_decorator(transport);
  if (options.security) add_security(qos, *options.security);
  // Our own transports, not the builtin ones: UDP (through the fault layer when it is on), and
  // shared memory when asked for and the fault layer is off (every sample must cross the layer).
  qos.transport().use_builtin_transports = false;
  if (uses_shared_memory(options)) qos.transport().user_transports.push_back(shared_memory_transport());
  qos.transport().user_transports.push_back(transport);

  auto& builtin = qos.wire_protocol().builtin;
  builtin.discovery_config.leaseDuration = to_dds_duration(options.lease);
  builtin.discovery_config.leaseDuration_announcementperiod = to_dds_duration(options.lease / 4);
  builtin.discovery_config.initial_announcements.count = 10;
  builtin.discovery_config.initial_announcements.period = to_dds_duration(std::chrono::milliseconds(50));
  // Unicast discovery only: an explicit metatraffic unicast locator and no multicast, so
  // nothing is ever sent to an address other than the configured peers.
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.initialPeersList.clear();
  if (options.loopback_only) {
    builtin.metatrafficUnicastLocatorList.push_back(udp_locator(kLoopback));
    builtin.initialPeersList.push_back(udp_locator(kLoopback));
    qos.wire_protocol().default_unicast_locator_list.push_back(udp_locator(kLoopback));
    // With shared memory every reader listens on both; a writer on this host then sends by
    // shared memory only (Fast DDS prefers it for a reader of this host), one of another by UDP.
    if (uses_shared_memory(options)) {
      qos.wire_protocol().default_unicast_locator_list.push_back(shared_memory_locator());
    }
  } else {
    // Across hosts: listen on every interface (0.0.0.0 expands to each address), still with
    // no multicast, and discover by unicast the listed hosts and this one.
    builtin.metatrafficUnicastLocatorList.push_back(udp_locator("0.0.0.0"));
    builtin.initialPeersList.push_back(udp_locator(kLoopback));
    for (const auto& host : options.peer_hosts) builtin.initialPeersList.push_back(udp_locator(host));
  }
  return qos;
}

}  // namespace

int resolve_domain_id(std::optional<int> configured) {
  if (configured) return parse_domain(std::to_string(*configured), "the configured domain id");
  if (const char* env = std::getenv("FOURLEGS_DOMAIN_ID"); env && *env) {
    return parse_domain(env, "FOURLEGS_DOMAIN_ID");
  }
  return 0;
}

namespace {

// The RTPS well-known port of a participant slot's discovery traffic: 7400 + 250 d + 10 + 2 slot.
int discovery_port(int domain, uint32_t slot) { return 7400 + 250 * domain + 10 + 2 * static_cast<int>(slot); }

bool loopback_port_free(int port) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool free = bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
  close(fd);
  return free;
}

}  // namespace

bool domain_in_use(int domain) { return !loopback_port_free(discovery_port(domain, 0)); }

int pick_free_domain(uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> domain(1, kMaxDomainId);
  for (int attempt = 0; attempt < 64; ++attempt) {
    const int candidate = domain(random);
    if (loopback_port_free(discovery_port(candidate, 0))) return candidate;
  }
  throw std::runtime_error("no free DDS domain found: are many matches running? Pass --domain explicitly");
}

class Participant::Listener : public dds::DomainParticipantListener {
 public:
  explicit Listener(Participant& owner) : owner_(owner) {}
  void on_participant_discovery(dds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    const std::string peer = info.info.m_participantName.to_string();
    if (owner_.of_other_match(info.info.m_guid.guidPrefix, peer, announced_match(info.info.m_userData.data_vec()),
                              info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT)) {
      return;  // no peer of ours, and its samples are dropped
    }
    switch (info.status) {
      case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
        owner_.track_peer(info.info.m_guid.guidPrefix, peer, true);
        break;
      case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
      case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
        owner_.track_peer(info.info.m_guid.guidPrefix, peer, false);
        break;
      default: break;
    }
    // The mapping outlives the peer's loss: a partitioned peer's announcements must go on
    // being recognised (and dropped), or it would be rediscovered as an unknown sender.
    if (owner_.fault_injector_ && info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) {
      owner_.fault_injector_->learn_peer(prefix_bytes(info.info.m_guid.guidPrefix), peer);
    }
    switch (info.status) {
      case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT: owner_.peer_event(peer, true); break;
      case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
      case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT: owner_.peer_event(peer, false); break;
      default: break;
    }
  }

 private:
  Participant& owner_;
};

// Follows net/faults for the participant that owns it, so no process main has to.
class Participant::FaultFollower {
 public:
  FaultFollower(Participant& owner, std::shared_ptr<FaultInjector> injector)
      : injector_(std::move(injector)),
        reader_(owner, {}, [this](const NetFaults& faults) { injector_->apply(faults); }) {}

 private:
  std::shared_ptr<FaultInjector> injector_;
  Reader<NetFaults> reader_;
};

Participant::Participant(ParticipantOptions options)
    : options_(std::move(options)),
      fault_injector_(options_.fault_injection ? std::make_shared<FaultInjector>(options_.name) : nullptr),
      listener_(std::make_unique<Listener>(*this)),
      process_table_(options_.process_table.empty() ? nullptr
                                                    : std::make_unique<ProcessTable>(options_.process_table)) {
  if (options_.security) {
    if (auto missing = check_security_files(*options_.security)) {
      throw std::runtime_error("the DDS Security files of '" + options_.name + "': " + *missing +
                               " (match.security_dir names the folder the launcher made)");
    }
  }
  if (options_.domain_id < 0 || options_.domain_id > kMaxDomainId) {
    throw std::invalid_argument("domain id " + std::to_string(options_.domain_id) + " is out of range: use 0 to " +
                                std::to_string(kMaxDomainId));
  }
  // The discovery callbacks log from DDS threads: the logger registry is made here first, on
  // this thread, so they never race to make it.
  spdlog::default_logger_raw();
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // Only the discovery callbacks are ours; data callbacks belong to each reader.
  const dds::StatusMask mask = dds::StatusMask::none();
  if (fault_injector_) route_intraprocess_through_transport();
  auto qos = participant_qos(options_, fault_injector_);
  // Fast DDS numbers participants per process and never reuses a number, while unicast
  // discovery only probes slots 0..kMaxParticipantsPerHost-1. So take the lowest slot whose
  // port is free on this host; if another process wins the race for it, try the next.
  for (uint32_t slot = 0; slot < kMaxParticipantsPerHost && !participant_; ++slot) {
    if (!loopback_port_free(discovery_port(options_.domain_id, slot))) continue;
    qos.wire_protocol().participant_id = static_cast<int32_t>(slot);
    participant_ = factory->create_participant(options_.domain_id, qos, listener_.get(), mask);
  }
  if (!participant_) {
    throw std::runtime_error("could not create the DDS participant '" + options_.name + "' on domain " +
                             std::to_string(options_.domain_id) +
                             ": every participant slot is taken or the loopback interface is down");
  }
  // It may read what it writes itself.
  track_peer(participant_->guid().guidPrefix, options_.name, true);
  if (!fault_injector_) return;
  // Its own messages (discovery sent to its own slot) are never faulted, and not unknown.
  fault_injector_->learn_peer(prefix_bytes(participant_->guid().guidPrefix), options_.name);
  try {
    fault_follower_ = std::make_unique<FaultFollower>(*this, fault_injector_);
  } catch (...) {
    participant_->set_listener(nullptr);
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw;
  }
}

Participant::~Participant() {
  if (!participant_) return;
  fault_follower_.reset();
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

FaultCounters Participant::fault_counters() const {
  return fault_injector_ ? fault_injector_->counters() : FaultCounters{};
}

bool Participant::apply_faults(const NetFaults& faults) {
  if (!fault_injector_) return false;
  return fault_injector_->apply(faults);
}

bool Participant::of_other_match(const rtps::GuidPrefix_t& prefix, const std::string& name,
                                 const std::string& announced, bool discovered) {
  if (options_.match_id.empty()) return false;
  std::lock_guard lock(mutex_);
  if (other_match_.contains(prefix)) return true;
  if (announced == options_.match_id || !discovered) return false;
  other_match_.insert(prefix);
  any_other_match_.store(true, std::memory_order_release);
  const auto count = ++other_match_counters_.participants;
  if (count <= 10) {
    spdlog::warn(
        "participant '{}' on domain {} belongs to {} (this is match {}): it is no peer, and its samples "
        "are dropped",
        name, options_.domain_id, announced.empty() ? "no match" : "match " + announced, options_.match_id);
  }
  return true;
}

bool Participant::drop_if_other_match(const rtps::GUID_t& writer) {
  // Called for every sample: no lock until a participant of another match has been seen.
  if (options_.match_id.empty() || !any_other_match_.load(std::memory_order_acquire)) return false;
  std::lock_guard lock(mutex_);
  if (!other_match_.contains(writer.guidPrefix)) return false;
  ++other_match_counters_.samples;
  return true;
}

namespace {

// Fast DDS's GUID prefix: vendor (2 bytes), host (2), the low 16 bits of the process id (2, little
// endian), random (2), participant id (4). Another vendor's prefix says nothing of a process.
std::optional<std::uint16_t> process_id_bits(const rtps::GuidPrefix_t& prefix) {
  if (prefix.value[0] != rtps::c_VendorId_eProsima[0] || prefix.value[1] != rtps::c_VendorId_eProsima[1]) {
    return std::nullopt;
  }
  return static_cast<std::uint16_t>(prefix.value[4] | (prefix.value[5] << 8));
}

}  // namespace

void Participant::track_peer(const rtps::GuidPrefix_t& prefix, const std::string& name, bool alive) {
  std::lock_guard lock(identity_mutex_);
  if (alive) {
    peers_[prefix] = {name, true};
    return;
  }
  if (auto it = peers_.find(prefix); it != peers_.end()) it->second.alive = false;
  // A lost participant's name is free again: its restarted process takes it.
  if (auto it = bound_.find(name); it != bound_.end() && it->second == prefix) bound_.erase(it);
}

std::optional<bool> Participant::launcher_started(const std::string& name, const rtps::GuidPrefix_t& prefix) {
  if (!process_table_) return std::nullopt;
  const auto pid = process_table_->pid_of(name);
  const auto bits = process_id_bits(prefix);
  if (!pid || !bits) return std::nullopt;
  return static_cast<std::uint16_t>(*pid & 0xffffu) == *bits;
}

std::optional<bool> Participant::authenticated_as(const std::string& name, const rtps::GuidPrefix_t& prefix) {
  if (!options_.security) return std::nullopt;
  auto known = certified_.find(name);
  if (known == certified_.end()) {
    const auto folder = options_.security->ca_certificate.parent_path();
    known = certified_.emplace(name, certified_prefix(security_files_in(folder, name).certificate)).first;
  }
  if (!known->second) return std::nullopt;
  return std::equal(known->second->begin(), known->second->end(), prefix.value);
}

Invalid Participant::check_sender(const SenderClaim& claim, const rtps::GUID_t& writer) {
  if (options_.match_id.empty()) return std::nullopt;  // a process run by hand hears everyone
  std::lock_guard lock(identity_mutex_);
  const auto peer = peers_.find(writer.guidPrefix);
  const std::string name = peer == peers_.end() ? std::string() : peer->second.name;
  auto refuse = [&](const std::string& reason) -> Invalid {
    if (refused_.insert(writer.guidPrefix).second) {
      spdlog::warn("refusing the samples of participant '{}' that claims to be '{}': {}", name, claim.writer, reason);
    }
    return "sender " + reason;
  };
  if (!claim.allows(name)) {
    return refuse("is not '" + claim.writer + "': the sample comes from participant '" +
                  (name.empty() ? std::string("(undiscovered)") : name) + "'");
  }
  auto bound = bound_.find(name);
  // The participant the name is bound to passed the checks below when it was bound.
  if (bound != bound_.end() && bound->second == writer.guidPrefix) return std::nullopt;
  if (authenticated_as(name, writer.guidPrefix) == false) {
    return refuse("'" + name + "' has not authenticated as '" + name + "': its GUID is not of that certificate");
  }
  const auto started = launcher_started(name, writer.guidPrefix);
  if (started == false) return refuse("'" + name + "' is not the process the launcher started under that name");
  if (bound == bound_.end()) {
    bound_.emplace(name, writer.guidPrefix);
    return std::nullopt;
  }
  // Another participant of the same name: the launcher's restart of the process (its table says
  // so), or an impostor while the first is alive.
  const auto first = peers_.find(bound->second);
  const bool first_alive = first != peers_.end() && first->second.alive;
  if (started == true || !first_alive) {
    bound->second = writer.guidPrefix;
    refused_.erase(writer.guidPrefix);
    return std::nullopt;
  }
  return refuse("a second participant calls itself '" + name + "' while the first is alive");
}

OtherMatchCounters Participant::other_match() const {
  std::lock_guard lock(mutex_);
  return other_match_counters_;
}

void Participant::on_peer_discovered(PeerCallback callback) {
  std::lock_guard lock(mutex_);
  discovered_callback_ = std::move(callback);
}

void Participant::on_peer_lost(PeerCallback callback) {
  std::lock_guard lock(mutex_);
  lost_callback_ = std::move(callback);
}

void Participant::peer_event(const std::string& peer, bool alive) {
  PeerCallback callback;
  {
    std::lock_guard lock(mutex_);
    if (alive) {
      alive_.insert(peer);
      lost_.erase(peer);
      callback = discovered_callback_;
    } else {
      if (auto it = alive_.find(peer); it != alive_.end()) alive_.erase(it);
      if (!alive_.contains(peer)) lost_.insert(peer);
      callback = lost_callback_;
    }
  }
  peers_changed_.notify_all();
  if (callback) callback(peer);
}

std::vector<std::string> Participant::alive_peers() const {
  std::lock_guard lock(mutex_);
  std::set<std::string> unique(alive_.begin(), alive_.end());
  return {unique.begin(), unique.end()};
}

std::vector<std::string> Participant::lost_peers() const {
  std::lock_guard lock(mutex_);
  return {lost_.begin(), lost_.end()};
}

std::vector<std::string> Participant::missing_peers(const std::vector<std::string>& expected) const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> missing;
  for (const auto& peer : expected) {
    if (!alive_.contains(peer)) missing.push_back(peer);
  }
  return missing;
}

bool Participant::wait_for_peers(const std::vector<std::string>& expected, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return peers_changed_.wait_for(lock, timeout, [&] {
    return std::all_of(expected.begin(), expected.end(),
                       [&](const std::string& peer) { return alive_.contains(peer); });
  });
}

dds::Topic* Participant::topic(const std::string& topic_name, const dds::TypeSupport& type) {
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(topic_name); it != topics_.end()) return it->second;
  if (participant_->register_type(type) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("could not register type " + type.get_type_name());
  }
  auto* created = participant_->create_topic(topic_name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (!created) throw std::runtime_error("could not create topic " + topic_name);
  topics_.emplace(topic_name, created);
  return created;
}

}  // namespace fourlegs::comms
