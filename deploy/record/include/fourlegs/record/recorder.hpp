#pragma once
// The match recorder (DESIGN.md, "Seeing and running many matches"): a subscriber like any other
// on the participant it is given, which writes every topic of the match to an MCAP file. Each
// topic is a channel with its contract's IDL as an `omgidl` schema and the samples as CDR (the
// RTPS serialised payload, encapsulation header first), so Foxglove decodes them. A message's
// log time is the game's: its frame times 1/30 s, so a replay runs at the match's pace whatever
// speed the match ran at.
//
// Samples are serialised on the DDS thread that delivers them and handed to one writer thread,
// which compresses and writes; the DDS threads never wait for the disk. A queue past its limit
// drops (and counts) the newest samples rather than grow or block the match.

#include <fourlegs/comms/participant.hpp>
#include <fourlegs/comms/qos.hpp>
#include <fourlegs/record/mcap_writer.hpp>

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace fourlegs::record {

struct RecorderOptions {
  std::filesystem::path path;
  comms::ClockMode clock = comms::ClockMode::Lockstep;
  // Camera images (sim/sensors) are big (65 KB a robot a frame): off (0), or every Nth frame.
  int images_every_frames = 0;
  size_t queue_limit_bytes = size_t{256} << 20;
  // Written as the "match" metadata record (id, seed, config, ...).
  std::map<std::string, std::string> match_metadata;
};

struct RecorderStats {
  std::map<std::string, uint64_t> messages;  // per topic, written
  std::map<std::string, uint64_t> lost;      // per topic, samples DDS saw go missing (best-effort gaps)
  uint64_t dropped = 0;                      // the queue was full
  uint64_t serialise_failures = 0;
  uint64_t chunks = 0;
  uint64_t file_bytes = 0;
  uint64_t uncompressed_bytes = 0;
  uint64_t queue_peak_bytes = 0;
  std::string error;  // the file's first write error, empty when none
};

class Recorder {
 public:
  // Creates the file at once; throws McapError when it cannot.
  Recorder(comms::Participant& participant, RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Unsubscribes, writes what is queued, and finishes the file. False when the file is incomplete
  // (stats().error says why). Later calls return the same.
  bool stop();
  RecorderStats stats() const;
  const std::filesystem::path& path() const { return options_.path; }

  // The log time of a frame: frame / 30 s, in nanoseconds.
  static uint64_t log_time_ns(uint32_t frame);

 private:
  struct Item {
    uint16_t channel;
    uint32_t frame;
    std::string data;
  };
  template <class T>
  void subscribe(const char* idl_name, const char* type_name);
  void enqueue(uint16_t channel, uint32_t frame, std::string data);
  void write_loop();

  RecorderOptions options_;
  McapWriter writer_;
  std::map<uint16_t, std::string> topic_of_channel_;
  struct Subscription {
    std::shared_ptr<void> reader;  // the comms::Reader<T> of the topic
    std::string topic;
    std::function<uint64_t()> lost;
  };
  std::vector<Subscription> readers_;     // set up in the constructor, cleared by stop()
  std::map<std::string, uint64_t> lost_;  // the readers' last counts, once they are gone

  mutable std::mutex mutex_;
  std::condition_variable queued_;
  std::deque<Item> queue_;
  size_t queue_bytes_ = 0;
  bool stopping_ = false;
  bool stopped_ = false;
  bool stop_result_ = false;
  std::map<uint16_t, uint32_t> sequence_;    // writer thread only
  std::map<std::string, uint64_t> written_;  // under mutex_
  uint64_t dropped_ = 0;
  uint64_t serialise_failures_ = 0;
  uint64_t queue_peak_bytes_ = 0;
  McapWriterStats file_stats_;  // the writer's, copied under mutex_ after each batch
  std::string file_error_;
  std::thread thread_;
};

}  // namespace fourlegs::record
