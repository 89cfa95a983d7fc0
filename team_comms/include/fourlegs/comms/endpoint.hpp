#pragma once
// Typed DDS writers and readers with the topic's QoS, partition, validation and counters.

#include <fourlegs/comms/participant.hpp>
#include <fourlegs/comms/qos.hpp>
#include <fourlegs/comms/topics.hpp>
#include <fourlegs/comms/validation.hpp>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fourlegs::comms {

// Rejected samples by reason: the field a validation rule named ("role", "self.pose"), or
// "sender" for the identity check. Thread-safe.
class RejectionTally {
 public:
  void add(std::string_view reason);
  std::map<std::string, uint64_t> counts() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, uint64_t, std::less<>> counts_;
};
// The reason's first word, the field it names (validation.hpp).
std::string_view rejection_field(std::string_view reason);

// Per-endpoint counters; readable from any thread while the endpoint runs.
struct EndpointCounters {
  std::atomic<uint64_t> sent{0};
  std::atomic<uint64_t> received{0};    // valid samples handed to the process
  std::atomic<uint64_t> rejected{0};    // dropped by the validation hook (or refused on write)
  std::atomic<uint64_t> lost{0};        // reported lost by DDS (best-effort gaps)
  std::atomic<uint64_t> overflowed{0};  // dropped because the wait queue was full
  RejectionTally rejected_by;           // `rejected`, by reason
  // Counts and reports (rate-limited) one rejected sample of `topic`.
  void reject(std::string_view topic, const std::string& reason);
};

struct CounterSnapshot {
  uint64_t sent, received, rejected, lost, overflowed;
};
CounterSnapshot snapshot(const EndpointCounters& counters);

struct EndpointOptions {
  ClockMode clock = ClockMode::Lockstep;
  std::optional<int> team;                             // team/message: only this team's partition
  std::optional<int> player;                           // sim/sensors, with team: only this robot's partition
  std::optional<std::vector<std::string>> partitions;  // overrides the default partitions
  bool watcher = false;                                // a reader that only watches: watcher_reader_qos
};

namespace detail {
eprosima::fastdds::dds::PublisherQos publisher_qos(const std::vector<std::string>& partitions);
eprosima::fastdds::dds::SubscriberQos subscriber_qos(const std::vector<std::string>& partitions);
std::vector<std::string> partitions_for(TopicKind kind, const EndpointOptions& options);
// Rate-limited report of a rejected sample, so a flood of bad input cannot flood the log.
void report_rejected(std::string_view topic, const std::string& reason, uint64_t rejected_so_far);
}  // namespace detail

template <class T>
class Writer {
 public:
  Writer(Participant& participant, const EndpointOptions& options = {})
      : participant_(participant), type_(new typename TopicTraits<T>::PubSubType()) {
    constexpr TopicKind kind = TopicTraits<T>::kind;
    auto* dp = participant_.raw();
    auto* topic = participant_.topic(std::string(topic_name(kind)), type_);
    publisher_ = dp->create_publisher(detail::publisher_qos(detail::partitions_for(kind, options)));
    if (!publisher_) throw std::runtime_error("could not create a publisher for " + std::string(topic_name(kind)));
    writer_ = publisher_->create_datawriter(topic, writer_qos(kind, options.clock));
    if (!writer_) throw std::runtime_error("could not create a writer for " + std::string(topic_name(kind)));
  }
  ~Writer() {
    publisher_->delete_datawriter(writer_);
    participant_.raw()->delete_publisher(publisher_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Refuses (and counts) a sample that fails validation: a process never sends bad data.
  bool write(const T& sample) {
    if (validate_outgoing_) {
      if (auto reason = validate(sample)) {
        counters_.reject(topic_name(TopicTraits<T>::kind), "refused to send: " + *reason);
        return false;
      }
    }
    if (!writer_->write(const_cast<T*>(&sample))) return false;
    ++counters_.sent;
    return true;
  }

  // Tests of the receiving side's validation need to send what a broken peer would.
  void set_validate_outgoing(bool on) { validate_outgoing_ = on; }
  size_t matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return static_cast<size_t>(status.current_count);
  }
  const EndpointCounters& counters() const { return counters_; }
  eprosima::fastdds::dds::DataWriter* raw() const { return writer_; }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::TypeSupport type_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  EndpointCounters counters_;
  bool validate_outgoing_ = true;
};

// Delivers valid samples either to a callback (on a DDS thread) or to a bounded queue that
// wait() and take_all() drain. Invalid samples never reach either; they are counted.
template <class T>
class Reader {
 public:
  using Callback = std::function<void(const T&)>;
  static constexpr size_t kQueueLimit = 256;

  Reader(Participant& participant, const EndpointOptions& options = {}, Callback callback = {})
      : participant_(participant),
        type_(new typename TopicTraits<T>::PubSubType()),
        callback_(std::move(callback)),
        listener_(*this) {
    constexpr TopicKind kind = TopicTraits<T>::kind;
    auto* dp = participant_.raw();
    auto* topic = participant_.topic(std::string(topic_name(kind)), type_);
    subscriber_ = dp->create_subscriber(detail::subscriber_qos(detail::partitions_for(kind, options)));
    if (!subscriber_) throw std::runtime_error("could not create a subscriber for " + std::string(topic_name(kind)));
    const auto qos = options.watcher ? watcher_reader_qos(kind, options.clock) : reader_qos(kind, options.clock);
    reader_ = subscriber_->create_datareader(topic, qos, &listener_, eprosima::fastdds::dds::StatusMask::all());
    if (!reader_) throw std::runtime_error("could not create a reader for " + std::string(topic_name(kind)));
  }
  ~Reader() {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
    participant_.raw()->delete_subscriber(subscriber_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // The next valid sample, or nullopt after the timeout (queue mode only).
  std::optional<T> wait(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!arrived_.wait_for(lock, timeout, [&] { return !queue_.empty(); })) return std::nullopt;
    T sample = std::move(queue_.front());
    queue_.pop_front();
    return sample;
  }
  // Whether a sample waiting in the queue satisfies `test` (queue mode).
  template <class Test>
  bool any_queued(Test test) const {
    std::lock_guard lock(mutex_);
    return std::any_of(queue_.begin(), queue_.end(), test);
  }
  std::vector<T> take_all() {
    std::lock_guard lock(mutex_);
    std::vector<T> samples(std::make_move_iterator(queue_.begin()), std::make_move_iterator(queue_.end()));
    queue_.clear();
    return samples;
  }
  size_t matched_writers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return static_cast<size_t>(status.current_count);
  }
  const EndpointCounters& counters() const { return counters_; }
  static std::string_view topic() { return topic_name(TopicTraits<T>::kind); }
  eprosima::fastdds::dds::DataReader* raw() const { return reader_; }

 private:
  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(Reader& owner) : owner_(owner) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override { owner_.drain(reader); }
    void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                        const eprosima::fastdds::dds::SampleLostStatus& status) override {
      owner_.counters_.lost += static_cast<uint64_t>(status.total_count_change);
    }

   private:
    Reader& owner_;
  };

  void drain(eprosima::fastdds::dds::DataReader* reader) {
    eprosima::fastdds::dds::SampleInfo info;
    T sample;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (participant_.drop_if_other_match(info.sample_identity.writer_guid())) continue;
      auto reason = validate(sample);
      if (!reason) reason = participant_.check_sender(sender_claim(sample), info.sample_identity.writer_guid());
      if (reason) {
        counters_.reject(topic_name(TopicTraits<T>::kind), *reason);
        continue;
      }
      ++counters_.received;
      deliver(std::move(sample));
      sample = T();
    }
  }

  void deliver(T&& sample) {
    if (callback_) {
      callback_(sample);
      return;
    }
    {
      std::lock_guard lock(mutex_);
      if (queue_.size() >= kQueueLimit) {
        queue_.pop_front();
        ++counters_.overflowed;
      }
      queue_.push_back(std::move(sample));
    }
    arrived_.notify_one();
  }

  Participant& participant_;
  eprosima::fastdds::dds::TypeSupport type_;
  Callback callback_;
  Listener listener_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  EndpointCounters counters_;
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<T> queue_;
};

}  // namespace fourlegs::comms
