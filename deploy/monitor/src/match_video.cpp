#include <fourlegs/monitor/match_video.hpp>

#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <stdexcept>

namespace fourlegs::monitor {

MatchVideo::MatchVideo(std::filesystem::path path, MatchVideoOptions options)
    : path_(std::move(path)), options_(options), renderer_(options.pixels_per_cm) {
  if (options_.frames_per_s < 1 || options_.frames_per_s > 1000) {
    throw std::invalid_argument("video frame rate must be 1..1000 frames per second of game time, got " +
                                std::to_string(options_.frames_per_s));
  }
  // MPEG-4 Part 2 (XVID) through FFmpeg: about 7 kB and 0.9 ms per frame, so a full match stays
  // near 80 MB. OpenCV's built-in MJPEG writer needs no codec library and is the fallback, at
  // about 40 kB and 2 ms per frame.
  try {
    writer_.open(path_.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('X', 'V', 'I', 'D'), options_.frames_per_s,
                 renderer_.size());
    if (writer_.isOpened()) {
      codec_ = "XVID";
    } else {
      writer_.open(path_.string(), cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                   options_.frames_per_s, renderer_.size());
      // This backend takes its quality from set(), not from the open parameters.
      if (writer_.isOpened()) {
        writer_.set(cv::VIDEOWRITER_PROP_QUALITY, options_.jpeg_quality);
        codec_ = "MJPG";
      }
    }
  } catch (const cv::Exception& e) {
    warning_ = std::string("the video writer threw: ") + e.what();
  }
  if (!writer_.isOpened()) {
    if (warning_.empty()) {
      warning_ =
          "OpenCV could not open a video writer (XVID or MJPG) for " + path_.string() + "; the match has no video";
    }
    return;
  }
  worker_ = std::thread([this] { encode_loop(); });
}

MatchVideo::~MatchVideo() { close(); }

void MatchVideo::offer(const WorldState& world, const GameState* game) {
  if (!worker_.joinable()) return;
  const uint64_t period_ms = 1000 / static_cast<uint64_t>(options_.frames_per_s);
  const uint64_t sim_ms = world.sim_time_ms();
  // A restarted simulator starts its clock again: follow it rather than wait for the old time.
  if (next_frame_ms_ && sim_ms + period_ms < *next_frame_ms_) next_frame_ms_.reset();
  if (next_frame_ms_ && sim_ms < *next_frame_ms_) return;
  next_frame_ms_ = (sim_ms / period_ms + 1) * period_ms;
  {
    std::lock_guard lock(mutex_);
    if (closing_) return;
    if (queue_.size() >= options_.queue_limit) {
      ++stats_.frames_dropped;
      return;
    }
    queue_.push_back({world, game ? std::optional<GameState>(*game) : std::nullopt});
  }
  queued_.notify_one();
}

void MatchVideo::encode_loop() {
  // A lock-step match is a chain of wake-ups across its processes; an encoder at normal (or even
  // nice 19) priority delays them. SCHED_IDLE yields at once. Failing to set it is harmless.
  if (options_.idle_priority) {
    const sched_param param{.sched_priority = 0};
    pthread_setschedparam(pthread_self(), SCHED_IDLE, &param);
  }
  cv::Mat image;
  while (true) {
    Frame frame;
    {
      std::unique_lock lock(mutex_);
      queued_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    const auto start = std::chrono::steady_clock::now();
    renderer_.render_into(frame.world, frame.game ? &*frame.game : nullptr, image);
    writer_.write(image);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard lock(mutex_);
    ++stats_.frames_written;
    encode_ms_total_ += ms;
  }
}

void MatchVideo::close() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  queued_.notify_one();
  if (worker_.joinable()) worker_.join();
  if (writer_.isOpened()) writer_.release();
}

MatchVideoStats MatchVideo::stats() const {
  std::lock_guard lock(mutex_);
  MatchVideoStats stats = stats_;
  if (stats.frames_written > 0) stats.encode_ms_mean = encode_ms_total_ / static_cast<double>(stats.frames_written);
  return stats;
}

}  // namespace fourlegs::monitor
