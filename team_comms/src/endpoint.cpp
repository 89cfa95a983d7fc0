#include <fourlegs/comms/endpoint.hpp>

#include <spdlog/spdlog.h>

namespace fourlegs::comms {

namespace dds = eprosima::fastdds::dds;

CounterSnapshot snapshot(const EndpointCounters& counters) {
  return {counters.sent.load(), counters.received.load(), counters.rejected.load(), counters.lost.load(),
          counters.overflowed.load()};
}

void RejectionTally::add(std::string_view reason) {
  const std::string_view field = rejection_field(reason);
  std::lock_guard lock(mutex_);
  if (auto it = counts_.find(field); it != counts_.end()) {
    ++it->second;
  } else {
    counts_.emplace(std::string(field), 1);
  }
}

std::map<std::string, uint64_t> RejectionTally::counts() const {
  std::lock_guard lock(mutex_);
  return {counts_.begin(), counts_.end()};
}

std::string_view rejection_field(std::string_view reason) {
  constexpr std::string_view kRefused = "refused to send: ";
  if (reason.starts_with(kRefused)) reason.remove_prefix(kRefused.size());
  return reason.substr(0, reason.find(' '));
}

void EndpointCounters::reject(std::string_view topic, const std::string& reason) {
  const auto so_far = ++rejected;
  rejected_by.add(reason);
  detail::report_rejected(topic, reason, so_far);
}

namespace detail {

dds::PublisherQos publisher_qos(const std::vector<std::string>& partitions) {
  dds::PublisherQos qos = dds::PUBLISHER_QOS_DEFAULT;
  for (const auto& name : partitions) qos.partition().push_back(name.c_str());
  return qos;
}

dds::SubscriberQos subscriber_qos(const std::vector<std::string>& partitions) {
  dds::SubscriberQos qos = dds::SUBSCRIBER_QOS_DEFAULT;
  for (const auto& name : partitions) qos.partition().push_back(name.c_str());
  return qos;
}

std::vector<std::string> partitions_for(TopicKind kind, const EndpointOptions& options) {
  if (options.partitions) return *options.partitions;
  return default_partitions(kind, options.team, options.player);
}

void report_rejected(std::string_view topic, const std::string& reason, uint64_t rejected_so_far) {
  // The first ten, then every thousandth: enough to diagnose, never a flood.
  if (rejected_so_far <= 10 || rejected_so_far % 1000 == 0) {
    spdlog::warn("{}: dropped a sample ({} so far): {}", topic, rejected_so_far, reason);
  }
}

}  // namespace detail
}  // namespace fourlegs::comms
