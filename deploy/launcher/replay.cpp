#include "replay.hpp"

#include <fourlegs/monitor/live_server.hpp>
#include <fourlegs/monitor/live_state.hpp>
#include <fourlegs/monitor/match_video.hpp>
#include <fourlegs/monitor/summary.hpp>
#include <fourlegs/record/cdr.hpp>
#include <fourlegs/record/mcap_reader.hpp>
#include <fourlegs/runtime/shutdown.hpp>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <ostream>
#include <thread>

namespace fourlegs::launcher {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr auto kTick = 20ms;
constexpr auto kFramePeriod = 100ms;  // of wall time, as the live monitor
constexpr double kMaxSpeed = 64.0;

// The messages a replay shows, in log-time order; robot/command and the rest stay in the file.
enum class Kind { World, Game, Team, Event };

struct Sample {
  uint64_t time_ns;
  Kind kind;
  std::string data;
};

struct Loaded {
  record::McapContents contents;
  std::vector<Sample> samples;
};

Loaded load(const std::filesystem::path& log) {
  Loaded loaded;
  loaded.contents = record::read_mcap(log, [&](const record::Channel& channel, const record::Message& message) {
    std::optional<Kind> kind;
    if (channel.topic == "sim/world") kind = Kind::World;
    if (channel.topic == "gc/state") kind = Kind::Game;
    if (channel.topic == "team/message") kind = Kind::Team;
    if (channel.topic == "gc/event") kind = Kind::Event;
    if (kind) loaded.samples.push_back({message.log_time_ns, *kind, message.data});
    return true;
  });
  std::stable_sort(loaded.samples.begin(), loaded.samples.end(),
                   [](const Sample& a, const Sample& b) { return a.time_ns < b.time_ns; });
  return loaded;
}

nlohmann::json describe(const record::McapContents& contents) {
  nlohmann::json topics = nlohmann::json::object();
  for (const auto& [id, channel] : contents.channels) {
    const auto count = contents.message_counts.find(id);
    topics[channel.topic] = count == contents.message_counts.end() ? 0 : count->second;
  }
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& problem : contents.problems) {
    problems.push_back({{"offset", problem.offset}, {"record", problem.record}, {"what", problem.what}});
  }
  nlohmann::json metadata = nlohmann::json::object();
  for (const auto& record : contents.metadata) {
    nlohmann::json values = record.values;
    values.erase("config");  // the whole match config: in the file, too long for a summary
    metadata[record.name] = values;
  }
  return {{"file_bytes", contents.file_bytes},
          {"library", contents.library},
          {"messages", contents.messages},
          {"chunks", contents.chunks},
          {"topics", topics},
          {"start_s", static_cast<double>(contents.message_start_time_ns) / 1e9},
          {"end_s", static_cast<double>(contents.message_end_time_ns) / 1e9},
          {"metadata", metadata},
          {"intact", contents.intact()},
          {"problems", problems}};
}

void print_info(const std::filesystem::path& log, const record::McapContents& contents, bool json, std::ostream& out) {
  const auto summary = describe(contents);
  if (json) {
    out << summary.dump() << "\n";
    return;
  }
  out << log.string() << ": " << contents.messages << " messages in " << contents.chunks << " chunks, "
      << contents.file_bytes << " bytes, game time " << summary["start_s"].get<double>() << " s to "
      << summary["end_s"].get<double>() << " s\n";
  for (const auto& [topic, count] : summary["topics"].items()) out << "  " << topic << ": " << count << "\n";
}

// Decodes a sample and hands it to `sink` (a LiveState, a MatchSummary): its on_world, on_game,
// on_team and, when it has one, on_event. A sample that does not decode is skipped.
template <class Sink>
void feed(const Sample& sample, Sink& sink) {
  switch (sample.kind) {
    case Kind::World:
      if (auto world = record::decode_cdr<WorldState>(sample.data)) sink.on_world(*world);
      break;
    case Kind::Game:
      if (auto game = record::decode_cdr<GameState>(sample.data)) sink.on_game(*game);
      break;
    case Kind::Team:
      if (auto message = record::decode_cdr<TeamMessage>(sample.data)) sink.on_team(*message);
      break;
    case Kind::Event:
      if constexpr (requires(const GameEvent& event) { sink.on_event(event); }) {
        if (auto event = record::decode_cdr<GameEvent>(sample.data)) sink.on_event(*event);
      }
      break;
  }
}

// The top-down video again: every sim/world sample, with the game state in force at its time.
bool render_video(const Loaded& loaded, const std::filesystem::path& path, std::ostream& out, std::ostream& err) {
  // Not a live match: nothing to leave CPU to, and no frame may be dropped.
  monitor::MatchVideo video(path, {.queue_limit = size_t{1} << 20, .idle_priority = false});
  if (!video.is_open()) {
    err << "fourlegs replay: " << video.warning() << "\n";
    return false;
  }
  std::optional<GameState> game;
  for (const auto& sample : loaded.samples) {
    if (sample.kind == Kind::Game) {
      if (auto state = record::decode_cdr<GameState>(sample.data)) game = std::move(state);
    } else if (sample.kind == Kind::World) {
      if (auto world = record::decode_cdr<WorldState>(sample.data)) video.offer(*world, game ? &*game : nullptr);
    }
  }
  video.close();
  const auto stats = video.stats();
  out << "video: " << path.string() << " (" << stats.frames_written << " frames, " << video.codec() << ")\n";
  return stats.frames_written > 0;
}

nlohmann::json localisation_json(const monitor::MatchSummary& summary) {
  nlohmann::json out = {{"lost_cm", monitor::MatchSummary::kLostCm}, {"long_s", monitor::MatchSummary::kLostLongS}};
  for (int team = 0; team < 2; ++team) {
    const auto figures = summary.localisation(team);
    out[team == 0 ? "blue" : "red"] = {{"samples", figures.samples},
                                       {"median_cm", figures.median_cm},
                                       {"p95_cm", figures.p95_cm},
                                       {"max_cm", figures.max_cm},
                                       {"longest_lost_s", figures.longest_lost_s},
                                       {"long_lost_runs", figures.long_lost_runs}};
  }
  return out;
}

std::optional<std::string> summary_of(const Loaded& loaded, const std::filesystem::path& png,
                                      nlohmann::json* localisation = nullptr) {
  monitor::MatchSummary summary;
  for (const auto& sample : loaded.samples) feed(sample, summary);
  summary.finish();
  if (localisation) *localisation = localisation_json(summary);
  try {
    if (!cv::imwrite(png.string(), summary.render())) return "OpenCV could not write " + png.string();
  } catch (const cv::Exception& e) {
    return "OpenCV could not write " + png.string() + ": " + e.what();
  }
  return std::nullopt;
}

// Plays the samples into a LiveState at `speed` times game time; the page's controls change it.
class Player {
 public:
  Player(const std::vector<Sample>& samples, double speed)
      : samples_(samples), end_ns_(samples.empty() ? 0 : samples.back().time_ns), speed_(speed) {}

  std::optional<std::string> control(const nlohmann::json& request) {
    const std::string action = request["action"].get<std::string>();
    std::lock_guard lock(mutex_);
    if (action == "play") {
      if (position_ns_ >= end_ns_) seek_to_ = 0;  // at the end, play starts again
      playing_ = true;
      return std::nullopt;
    }
    if (action == "pause") {
      playing_ = false;
      return std::nullopt;
    }
    const auto& value = request.contains("value") ? request["value"] : nlohmann::json();
    if (action == "speed") {
      if (!value.is_number() || value.get<double>() <= 0 || value.get<double>() > kMaxSpeed) {
        return "speed takes a number above 0 and at most " + std::to_string(static_cast<int>(kMaxSpeed));
      }
      speed_ = value.get<double>();
      return std::nullopt;
    }
    if (action == "seek") {
      const double end_s = static_cast<double>(end_ns_) / 1e9;
      if (!value.is_number() || value.get<double>() < 0 || value.get<double>() > end_s) {
        return "seek takes a game time in seconds from 0 to " + std::to_string(end_s);
      }
      seek_to_ = static_cast<uint64_t>(value.get<double>() * 1e9);
      return std::nullopt;
    }
    return "unknown action '" + action + "': play, pause, speed or seek";
  }

  // Advances by `wall` of wall time; returns the replay's position for the page.
  nlohmann::json advance(Clock::duration wall, monitor::LiveState& live) {
    std::lock_guard lock(mutex_);
    if (seek_to_) {
      // Back to the start and forward again: the state at a time is everything before it.
      live.clear();
      next_ = 0;
      position_ns_ = *seek_to_;
      seek_to_.reset();
    } else if (playing_) {
      const double step_ns = std::chrono::duration<double, std::nano>(wall).count() * speed_;
      position_ns_ = std::min<uint64_t>(end_ns_, position_ns_ + static_cast<uint64_t>(step_ns));
      if (position_ns_ >= end_ns_) playing_ = false;
    }
    while (next_ < samples_.size() && samples_[next_].time_ns <= position_ns_) feed(samples_[next_++], live);
    return {{"playing", playing_},
            {"speed", speed_},
            {"position_s", static_cast<double>(position_ns_) / 1e9},
            {"end_s", static_cast<double>(end_ns_) / 1e9}};
  }

 private:
  const std::vector<Sample>& samples_;
  const uint64_t end_ns_;
  std::mutex mutex_;
  size_t next_ = 0;
  uint64_t position_ns_ = 0;
  std::optional<uint64_t> seek_to_;
  bool playing_ = true;
  double speed_;
};

int serve_replay(const Loaded& loaded, const ReplayOptions& options, std::ostream& out, std::ostream& err) {
  Player player(loaded.samples, options.speed);
  monitor::LiveState live;
  std::optional<monitor::LiveServer> server;
  try {
    server.emplace(monitor::LiveServerOptions{
        .port = *options.monitor_port, .on_console = {}, .on_control = [&](const nlohmann::json& control) {
          return player.control(control);
        }});
  } catch (const std::exception& e) {
    err << "fourlegs replay: " << e.what() << "\n";
    return 2;
  }
  out << "monitor: " << server->url() << " (Ctrl-C ends the replay)" << std::endl;
  auto last = Clock::now();
  auto last_frame = last - kFramePeriod;
  while (!runtime::shutdown_requested()) {
    std::this_thread::sleep_for(kTick);
    const auto now = Clock::now();
    const auto position = player.advance(now - last, live);
    last = now;
    if (now - last_frame >= kFramePeriod) {
      last_frame = now;
      server->publish(live.frame({{"replay", position}}));
    }
  }
  return 0;
}

}  // namespace

int replay(const ReplayOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.info && options.video.empty() && options.summary.empty() && !options.monitor_port) {
    err << "fourlegs replay: say what to do with " << options.log.string()
        << ": --info, --video FILE, --summary FILE or --monitor [PORT]\n";
    return 2;
  }
  if (options.speed <= 0 || options.speed > kMaxSpeed) {
    err << "fourlegs replay: --speed takes a number above 0 and at most " << kMaxSpeed << "\n";
    return 2;
  }
  Loaded loaded;
  try {
    loaded = load(options.log);
  } catch (const record::McapError& e) {
    err << "fourlegs replay: " << e.what() << "\n";
    return 2;
  }
  const auto& contents = loaded.contents;
  if (options.info) print_info(options.log, contents, options.json, out);
  for (const auto& problem : contents.problems) err << options.log.string() << ": " << problem.to_string() << "\n";
  bool ok = contents.intact();
  if (!options.video.empty()) ok = render_video(loaded, options.video, out, err) && ok;
  if (!options.summary.empty()) {
    if (const auto error = summary_of(loaded, options.summary)) {
      err << "fourlegs replay: " << *error << "\n";
      ok = false;
    } else {
      out << "summary: " << options.summary.string() << "\n";
    }
  }
  if (options.monitor_port) {
    if (const int code = serve_replay(loaded, options, out, err); code != 0) return code;
  }
  return ok ? 0 : 1;
}

std::optional<std::string> write_summary(const std::filesystem::path& log, const std::filesystem::path& png,
                                         nlohmann::json* localisation) {
  try {
    return summary_of(load(log), png, localisation);
  } catch (const record::McapError& e) {
    return e.what();
  }
}

}  // namespace fourlegs::launcher
