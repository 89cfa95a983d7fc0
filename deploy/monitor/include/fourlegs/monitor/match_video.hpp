#pragma once
// A match video in game time: the caller offers every sim/world sample it hears, the video
// keeps one per frame period of sim time (so a lock-step match that runs faster than real time
// still plays at game speed) and renders and encodes it on a worker thread of idle priority, so
// the encoder takes only CPU time the match leaves. The caller never waits for the encoder: when
// the bounded queue is full, the frame is dropped and counted.

#include <fourlegs/monitor/top_down.hpp>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <opencv2/videoio.hpp>

namespace fourlegs::monitor {

struct MatchVideoOptions {
  int frames_per_s = 10;      // of game time
  size_t queue_limit = 256;   // frames waiting for the encoder; beyond it new frames are dropped
  bool idle_priority = true;  // the encoder runs only on CPU time nothing else wants (SCHED_IDLE)
  int jpeg_quality = 80;      // quality of the MJPG fallback, 0..100
  double pixels_per_cm = kDefaultPixelsPerCm;
};

struct MatchVideoStats {
  uint64_t frames_written = 0;
  uint64_t frames_dropped = 0;  // the encoder fell behind
  double encode_ms_mean = 0.0;  // render + encode per frame, on the worker
};

class MatchVideo {
 public:
  // Opens an MJPG AVI at `path`. When the writer cannot open, is_open() is false, warning()
  // says why and offer() does nothing; the match goes on without a video.
  explicit MatchVideo(std::filesystem::path path, MatchVideoOptions options = {});
  ~MatchVideo();
  MatchVideo(const MatchVideo&) = delete;
  MatchVideo& operator=(const MatchVideo&) = delete;

  bool is_open() const { return writer_.isOpened(); }  // until close()
  const std::string& warning() const { return warning_; }
  // "XVID", "MJPG", or empty when no writer opened.
  const std::string& codec() const { return codec_; }
  const std::filesystem::path& path() const { return path_; }

  // Queues the sample when its sim time reaches the next frame's time; cheap and non-blocking.
  void offer(const WorldState& world, const GameState* game);
  // Encodes what is queued, stops the worker and closes the file. Idempotent.
  void close();
  MatchVideoStats stats() const;

 private:
  struct Frame {
    WorldState world;
    std::optional<GameState> game;
  };
  void encode_loop();

  std::filesystem::path path_;
  MatchVideoOptions options_;
  TopDownRenderer renderer_;
  cv::VideoWriter writer_;
  std::string warning_;
  std::string codec_;
  std::optional<uint64_t> next_frame_ms_;

  mutable std::mutex mutex_;
  std::condition_variable queued_;
  std::deque<Frame> queue_;
  bool closing_ = false;
  MatchVideoStats stats_;
  double encode_ms_total_ = 0.0;
  std::thread worker_;
};

}  // namespace fourlegs::monitor
