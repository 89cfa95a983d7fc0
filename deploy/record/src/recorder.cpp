#include <fourlegs/record/recorder.hpp>

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/idl/schemas.hpp>
#include <fourlegs/league/frame_clock.hpp>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace fourlegs::record {

namespace {

// Below the match's processes: the writer thread only compresses and writes, and its queue
// absorbs a moment without CPU.
constexpr int kWriterNice = 10;
// A chunk holds at most 5 s of game time: a replay seeks to within 5 s, and the launcher dying
// mid-match loses at most the last 5 s of the log. Zstd still compresses such a chunk (about
// 200 KB of samples) to 40 % (a full match: 48 MB of samples in a 19 MB file).
constexpr uint64_t kChunkSpanNs = 5'000'000'000ULL;
// The writer thread takes what has queued this often, not at every sample: a match delivers
// thousands a second, and waking a thread for each cost more than writing them.
constexpr auto kWritePeriod = std::chrono::milliseconds(50);

}  // namespace

uint64_t Recorder::log_time_ns(uint32_t frame) {
  return static_cast<uint64_t>(frame) * 1'000'000'000ULL / static_cast<uint64_t>(league::kFramesPerSecond);
}

Recorder::Recorder(comms::Participant& participant, RecorderOptions options)
    : options_(std::move(options)), writer_(options_.path, {.chunk_span_ns = kChunkSpanNs}) {
  if (!options_.match_metadata.empty()) writer_.add_metadata({"match", options_.match_metadata});
  // Every topic of DESIGN.md; the camera only when asked for.
  auto make = [&]<class T>(const char* idl_name, const char* type_name, T*) {
    const std::string topic(comms::topic_name(comms::TopicTraits<T>::kind));
    const std::string schema_text(idl::schema_text(idl_name));
    const uint16_t schema = writer_.add_schema(type_name, "omgidl", schema_text);
    const uint16_t channel = writer_.add_channel(schema, topic, "cdr", {{"dds_type", type_name}});
    topic_of_channel_[channel] = topic;
    written_[topic] = 0;
    auto callback = [this, channel](const T& sample) {
      const uint32_t frame = sample.header().frame();
      if constexpr (std::is_same_v<T, SensorFrame>) {
        const int every = options_.images_every_frames;
        if (every <= 0 || frame % static_cast<uint32_t>(every) != 0) return;
      }
      typename comms::TopicTraits<T>::PubSubType type;
      auto* data = const_cast<T*>(&sample);
      eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
      if (!type.serialize(data, &payload)) {
        std::lock_guard lock(mutex_);
        ++serialise_failures_;
        return;
      }
      enqueue(channel, frame, std::string(reinterpret_cast<const char*>(payload.data), payload.length));
    };
    auto reader = std::make_shared<comms::Reader<T>>(
        participant, comms::EndpointOptions{.clock = options_.clock, .watcher = true}, std::move(callback));
    readers_.push_back({reader, topic, [reader] { return reader->counters().lost.load(); }});
  };
  make("world_state", "fourlegs::WorldState", static_cast<WorldState*>(nullptr));
  make("game_state", "fourlegs::GameState", static_cast<GameState*>(nullptr));
  make("game_event", "fourlegs::GameEvent", static_cast<GameEvent*>(nullptr));
  make("team_message", "fourlegs::TeamMessage", static_cast<TeamMessage*>(nullptr));
  make("actuator_command", "fourlegs::ActuatorCommand", static_cast<ActuatorCommand*>(nullptr));
  make("sim_control", "fourlegs::SimControl", static_cast<SimControl*>(nullptr));
  make("net_faults", "fourlegs::NetFaults", static_cast<NetFaults*>(nullptr));
  if (options_.images_every_frames > 0) make("sensors", "fourlegs::SensorFrame", static_cast<SensorFrame*>(nullptr));
  // Only now: the writer's channels are all added before its thread writes to it.
  thread_ = std::thread([this] { write_loop(); });
}

Recorder::~Recorder() { stop(); }

void Recorder::enqueue(uint16_t channel, uint32_t frame, std::string data) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    if (queue_bytes_ + data.size() > options_.queue_limit_bytes) {
      ++dropped_;
      return;
    }
    queue_bytes_ += data.size();
    queue_peak_bytes_ = std::max<uint64_t>(queue_peak_bytes_, queue_bytes_);
    queue_.push_back({channel, frame, std::move(data)});
  }
}

void Recorder::write_loop() {
  ::setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), kWriterNice);
  std::deque<Item> batch;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      queued_.wait_for(lock, kWritePeriod, [&] { return stopping_; });
      if (queue_.empty()) {
        if (stopping_) return;  // and everything is written
        continue;
      }
      batch.swap(queue_);
      queue_bytes_ = 0;
    }
    for (auto& item : batch) {
      const uint64_t time = log_time_ns(item.frame);
      writer_.write(item.channel, sequence_[item.channel]++, time, time, item.data);
    }
    {
      std::lock_guard lock(mutex_);
      for (const auto& item : batch) ++written_[topic_of_channel_[item.channel]];
      file_stats_ = writer_.stats();
      file_error_ = writer_.error();
    }
    batch.clear();
  }
}

bool Recorder::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopped_) return stop_result_;
  }
  std::vector<Subscription> readers;
  {
    std::lock_guard lock(mutex_);
    for (const auto& reader : readers_) lost_[reader.topic] = reader.lost();
    readers.swap(readers_);
  }
  // Destroyed outside the lock: a reader's end waits for its callbacks, which take the lock.
  readers.clear();  // no sample arrives after this
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  queued_.notify_one();
  if (thread_.joinable()) thread_.join();
  const bool closed = writer_.close();
  std::lock_guard lock(mutex_);
  file_stats_ = writer_.stats();
  file_error_ = writer_.error();
  stopped_ = true;
  stop_result_ = closed;
  return stop_result_;
}

RecorderStats Recorder::stats() const {
  std::lock_guard lock(mutex_);
  RecorderStats stats;
  stats.messages = written_;
  stats.lost = lost_;
  for (const auto& reader : readers_) stats.lost[reader.topic] = reader.lost();
  stats.dropped = dropped_;
  stats.serialise_failures = serialise_failures_;
  stats.queue_peak_bytes = queue_peak_bytes_;
  stats.chunks = file_stats_.chunks;
  stats.file_bytes = file_stats_.file_bytes;
  stats.uncompressed_bytes = file_stats_.uncompressed_bytes;
  stats.error = file_error_;
  return stats;
}

}  // namespace fourlegs::record
