#pragma once
// The QoS profile of every topic, in this one place (DESIGN.md "QoS, one profile per topic").

#include <fourlegs/comms/topics.hpp>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fourlegs::comms {

// Lock-step: the simulator waits for every robot, so sensors and commands must not be lost.
// Real time: a late sample is worthless, as on a real robot.
enum class ClockMode { Lockstep, Realtime };

std::optional<ClockMode> parse_clock_mode(std::string_view text);
std::string_view clock_mode_name(ClockMode mode);

// How long a silent writer stays alive; a peer that misses it is reported lost.
inline constexpr std::chrono::milliseconds kLivelinessLease{1000};

eprosima::fastrtps::Duration_t to_dds_duration(std::chrono::milliseconds ms);

eprosima::fastdds::dds::DataWriterQos writer_qos(TopicKind kind, ClockMode mode);
eprosima::fastdds::dds::DataReaderQos reader_qos(TopicKind kind, ClockMode mode);
// A reader that only watches (the match log's recorder): the per-frame topics best-effort, so the
// reliable protocol's acknowledgements to it never load the writers of the match, and nothing
// the match waits for depends on it. The decisions (game state and events, control, faults)
// stay reliable, as they are rare and a log must not miss one.
eprosima::fastdds::dds::DataReaderQos watcher_reader_qos(TopicKind kind, ClockMode mode);

// team/message is partitioned per team, so a team hears only itself (the referee and the
// monitor listen to both). sim/sensors is partitioned per robot, so each robot receives only
// its own camera frames (66 kB each) instead of all eight; the simulator writes to each
// robot's partition. Other topics use the default partition.
std::string team_partition(int team_colour);
std::string robot_partition(int team_colour, int player);
std::vector<std::string> default_partitions(TopicKind kind, std::optional<int> team_colour,
                                            std::optional<int> player = std::nullopt);

}  // namespace fourlegs::comms
