#include <fourlegs/comms/qos.hpp>

namespace fourlegs::comms {

namespace dds = eprosima::fastdds::dds;

namespace {

struct Profile {
  dds::ReliabilityQosPolicyKind reliability;
  dds::DurabilityQosPolicyKind durability;
  int history_depth;
};

// DESIGN.md: gc/state reliable + transient-local + keep-last 1 (a restarted robot learns the
// game at once); team/message best-effort keep-last 1 per key (2005 wireless may lose it);
// sensors and commands reliable in lock-step, best-effort in real time; sim/world
// best-effort every frame. Events, control and faults are decisions: reliable, never lost.
//
// In lock-step a step uses exactly the samples of frame N - d (frame_delivery.hpp), so the
// frame-stamped topics keep kLockstepDepth samples per key: none is overwritten before it is
// taken. gc/state and sim/world are reliable (the controller judges every frame). team/message
// stays best-effort: reliability cost 5 % of the lock-step frame rate (its acknowledgements are
// a third of a match's packets), and over loopback a datagram is lost only when a socket's
// buffer overflows, which a step that waits for it would show (`late`, counted and logged) as a
// run that is no longer reproducible. The radio's losses are the plan's, decided per frame.
constexpr int kLockstepDepth = 8;

Profile profile_of(TopicKind kind, ClockMode mode) {
  const bool lockstep = mode == ClockMode::Lockstep;
  const auto per_frame = lockstep ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  const int frame_depth = lockstep ? kLockstepDepth : 1;
  switch (kind) {
    case TopicKind::GameState: return {dds::RELIABLE_RELIABILITY_QOS, dds::TRANSIENT_LOCAL_DURABILITY_QOS, frame_depth};
    case TopicKind::GameEvent: return {dds::RELIABLE_RELIABILITY_QOS, dds::TRANSIENT_LOCAL_DURABILITY_QOS, 64};
    case TopicKind::TeamMessage: return {dds::BEST_EFFORT_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, frame_depth};
    case TopicKind::Sensors:
    case TopicKind::Command: return {per_frame, dds::VOLATILE_DURABILITY_QOS, 1};
    case TopicKind::World: return {per_frame, dds::VOLATILE_DURABILITY_QOS, frame_depth};
    case TopicKind::SimControl: return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 32};
    case TopicKind::NetFaults: return {dds::RELIABLE_RELIABILITY_QOS, dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1};
  }
  return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 1};
}

template <class Qos>
void apply(const Profile& profile, Qos& qos) {
  qos.reliability().kind = profile.reliability;
  qos.durability().kind = profile.durability;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = profile.history_depth;
  qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = to_dds_duration(kLivelinessLease);
  // Data sharing stays off: every sample crosses a transport, UDP (where the fault layer can act
  // on it) or, with match.shared_memory and no fault layer, Fast DDS's shared memory.
  qos.data_sharing().off();
}

}  // namespace

eprosima::fastrtps::Duration_t to_dds_duration(std::chrono::milliseconds ms) {
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(ms.count() / 1000),
                                        static_cast<uint32_t>((ms.count() % 1000) * 1000000));
}

std::optional<ClockMode> parse_clock_mode(std::string_view text) {
  if (text == "lockstep") return ClockMode::Lockstep;
  if (text == "realtime") return ClockMode::Realtime;
  return std::nullopt;
}

std::string_view clock_mode_name(ClockMode mode) { return mode == ClockMode::Lockstep ? "lockstep" : "realtime"; }

dds::DataWriterQos writer_qos(TopicKind kind, ClockMode mode) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  apply(profile_of(kind, mode), qos);
  qos.liveliness().announcement_period = to_dds_duration(kLivelinessLease / 4);
  // Every writer publishes synchronously, camera frames too (Fast DDS fragments them on the
  // caller's thread). The asynchronous mode's flow-controller thread deadlocks in Fast DDS 2.9
  // against a matched reader being removed (a robot killed mid-match: the simulator hung in
  // WorldSim.ARobotThatDiesNeverStopsTheSimulator about one run in six; eProsima/Fast-DDS#3468).
  qos.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
  return qos;
}

dds::DataReaderQos reader_qos(TopicKind kind, ClockMode mode) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  apply(profile_of(kind, mode), qos);
  return qos;
}

dds::DataReaderQos watcher_reader_qos(TopicKind kind, ClockMode mode) {
  dds::DataReaderQos qos = reader_qos(kind, mode);
  switch (kind) {
    case TopicKind::World:
    case TopicKind::Command:
    case TopicKind::Sensors:
    case TopicKind::TeamMessage: qos.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS; break;
    case TopicKind::GameState:
    case TopicKind::GameEvent:
    case TopicKind::SimControl:
    case TopicKind::NetFaults: break;
  }
  return qos;
}

std::string team_partition(int team_colour) { return team_colour == 0 ? "team_blue" : "team_red"; }

std::string robot_partition(int team_colour, int player) {
  return "robot_" + std::string(team_colour == 0 ? "blue" : "red") + "_" + std::to_string(player);
}

std::vector<std::string> default_partitions(TopicKind kind, std::optional<int> team_colour, std::optional<int> player) {
  if (kind == TopicKind::Sensors) {
    if (team_colour && player) return {robot_partition(*team_colour, *player)};
    return {"robot_*"};  // a monitor: every robot's frames
  }
  if (kind != TopicKind::TeamMessage) return {};
  if (team_colour) return {team_partition(*team_colour)};
  return {team_partition(0), team_partition(1)};
}

}  // namespace fourlegs::comms
