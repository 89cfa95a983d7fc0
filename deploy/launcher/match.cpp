#include "match.hpp"

#include "process.hpp"

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/monitor/match_video.hpp>
#include <fourlegs/monitor/top_down.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/runtime/shutdown.hpp>

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include <csignal>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

namespace fourlegs::launcher {

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr auto kPollPeriod = std::chrono::milliseconds(10);
constexpr auto kStopGrace = std::chrono::milliseconds(3000);

const char* kStateNames[] = {"INITIAL", "READY", "SET", "PLAYING", "FINISHED"};

constexpr int kVideoFramesPerS = 10;  // of game time

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

std::string default_run_dir(int domain) {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + std::string(stamp) + "-d" + std::to_string(domain);
}

struct MatchProcess {
  std::string name;
  fs::path status_path;
  std::unique_ptr<ChildProcess> child;
};

class MatchRunner {
 public:
  explicit MatchRunner(MatchOptions options) : options_(std::move(options)) {}

  MatchOutcome run() {
    auto& config = options_.config;
    if (!config.domain_id) config.domain_id = comms::pick_free_domain(config.seed ^ static_cast<uint32_t>(getpid()));
    if (options_.run_dir.empty()) options_.run_dir = default_run_dir(*config.domain_id);
    fs::create_directories(options_.run_dir);
    const fs::path config_path = options_.run_dir / "config.yaml";
    if (!options_.script.empty())
      fs::copy_file(options_.script, options_.run_dir / "script.gcs", fs::copy_options::overwrite_existing);
    std::ofstream(config_path) << runtime::to_yaml(config);

    std::cout << "fourlegs match: domain " << *config.domain_id << ", " << config.clock << " clock, seed "
              << config.seed << ", run folder " << options_.run_dir.string() << std::endl;

    // Our own participant follows the game; it is not one of the match's processes.
    comms::Participant participant(runtime::participant_options(config, runtime::kLauncherName));
    comms::Reader<GameState> game_state(participant);
    comms::Reader<WorldState> world(participant);
    world_ = &world;
    if (options_.video) open_video();

    start_ = Clock::now();
    if (!start_all(config_path)) return finish(MatchOutcome::Failed);
    if (!wait_for_discovery()) return finish(outcome_or(MatchOutcome::Failed));
    if (!follow_game(game_state)) return finish(outcome_or(MatchOutcome::Failed));
    return finish(MatchOutcome::Finished);
  }

 private:
  MatchOutcome outcome_or(MatchOutcome fallback) const {
    return runtime::shutdown_requested() ? MatchOutcome::Interrupted : fallback;
  }

  std::vector<std::string> command_of(const std::string& name, const fs::path& config_path,
                                      const fs::path& status_path) const {
    std::vector<std::string> argv;
    if (name.rfind("robot_agent/", 0) == 0) {
      const auto colour_end = name.find('/', 12);
      argv = {(options_.bin_dir / "robot_agent").string(), "--team", name.substr(12, colour_end - 12), "--player",
              name.substr(colour_end + 1)};
    } else {
      argv = {(options_.bin_dir / name).string()};
    }
    argv.insert(argv.end(), {"--config", config_path.string(), "--status-file", status_path.string()});
    if (name == runtime::kGameControllerName) {
      argv.insert(argv.end(), {"--journal", (options_.run_dir / "game_controller.journal").string()});
      if (!options_.script.empty()) argv.insert(argv.end(), {"--script", (options_.run_dir / "script.gcs").string()});
    }
    return argv;
  }

  bool start_all(const fs::path& config_path) {
    for (const auto& name : runtime::match_processes(options_.config)) {
      const std::string stem = runtime::file_stem(name);
      MatchProcess process{name, options_.run_dir / (stem + ".status.json"), nullptr};
      fs::remove(process.status_path);
      process.child = std::make_unique<ChildProcess>(name, command_of(name, config_path, process.status_path),
                                                     (options_.run_dir / (stem + ".log")).string());
      try {
        process.child->start();
      } catch (const std::exception& e) {
        failures_.push_back(name + " failed to start: " + e.what());
        return false;
      }
      processes_.push_back(std::move(process));
    }
    return true;
  }

  // A process that ends before we stop it has crashed (or failed to start): name it.
  bool check_children() {
    bool all_running = true;
    for (auto& process : processes_) {
      if (process.child->exit_info() || !process.child->poll()) continue;
      failures_.push_back(process.name + " " + process.child->exit_info()->describe() +
                          " (log: " + process.child->log_path() + ")");
      std::cerr << "fourlegs match: " << failures_.back() << std::endl;
      all_running = false;
    }
    return all_running;
  }

  bool everyone_discovered() {
    for (const auto& process : processes_) {
      const auto status = read_json(process.status_path);
      if (!status.is_object() || !status.contains("peers_missing") || !status["peers_missing"].empty()) return false;
    }
    return true;
  }

  bool wait_for_discovery() {
    const auto deadline = start_ + std::chrono::milliseconds(options_.config.discovery_timeout_ms);
    while (!runtime::shutdown_requested()) {
      if (!check_children()) return false;
      record_world();
      if (everyone_discovered()) {
        discovery_s_ = seconds_since(start_);
        std::cout << "all " << processes_.size() << " processes discovered each other in " << discovery_s_ << " s"
                  << std::endl;
        return true;
      }
      if (Clock::now() > deadline) {
        std::string late;
        for (const auto& process : processes_) {
          const auto status = read_json(process.status_path);
          if (!status.is_object())
            late += " " + process.name + " (no status yet)";
          else if (!status["peers_missing"].empty())
            late += " " + process.name + " (misses " + status["peers_missing"].dump() + ")";
        }
        failures_.push_back("discovery did not complete within " +
                            std::to_string(options_.config.discovery_timeout_ms) + " ms:" + late);
        std::cerr << "fourlegs match: " << failures_.back() << std::endl;
        return false;
      }
      std::this_thread::sleep_for(kPollPeriod);
    }
    return false;
  }

  int wall_timeout_s() const {
    const auto& c = options_.config;
    if (c.wall_timeout_s > 0) return c.wall_timeout_s;
    // Lock-step runs at least as fast as real time on this machine; triple it for safety.
    return 60 + 3 * (c.initial_s + c.halves * (c.ready_s + c.set_s + c.half_duration_s));
  }

  bool follow_game(comms::Reader<GameState>& game_state) {
    const auto deadline = Clock::now() + std::chrono::seconds(wall_timeout_s());
    int last_state = -1;
    bool last_half = true;
    while (!runtime::shutdown_requested()) {
      if (!check_children()) return false;
      record_world();
      for (const auto& state : game_state.take_all()) {
        last_state_ = state;
        const int phase = static_cast<int>(state.state());
        if (phase != last_state || state.first_half() != last_half) {
          std::cout << "game: " << kStateNames[phase] << (state.first_half() ? " (first half)" : " (second half)")
                    << ", blue " << state.teams()[0].score() << " - " << state.teams()[1].score() << " red"
                    << std::endl;
          last_state = phase;
          last_half = state.first_half();
        }
        if (state.state() == STATE_FINISHED) {
          record_world();
          return true;
        }
      }
      if (Clock::now() > deadline) {
        failures_.push_back("the game did not finish within " + std::to_string(wall_timeout_s()) + " s of wall time");
        std::cerr << "fourlegs match: " << failures_.back() << std::endl;
        return false;
      }
      std::this_thread::sleep_for(kPollPeriod);
    }
    return false;
  }

  // The video encodes on a worker thread of idle priority (MatchVideo). OpenCV would also spread
  // each frame over every core; one is enough at 10 frames per second of game time and leaves
  // the others to the match.
  void open_video() {
    cv::setNumThreads(0);
    video_ = std::make_unique<monitor::MatchVideo>(options_.run_dir / "match.avi",
                                                   monitor::MatchVideoOptions{.frames_per_s = kVideoFramesPerS});
    if (!video_->is_open()) std::cerr << "fourlegs match: warning: " << video_->warning() << std::endl;
  }

  // Ground truth, best-effort every frame: keeps the latest for the final picture and offers
  // each sample to the video, which keeps one per frame period of sim time.
  void record_world() {
    if (!world_) return;
    for (const auto& world : world_->take_all()) {
      if (video_) video_->offer(world, last_state_ ? &*last_state_ : nullptr);
      last_world_ = world;
    }
  }

  void finish_pictures() {
    if (video_) {
      // The encoder may still hold queued frames; the time to finish them is the video's cost.
      const auto closing = Clock::now();
      video_->close();
      const double close_s = seconds_since(closing);
      const auto stats = video_->stats();
      auto& video = pictures_["video"];
      video["path"] = video_->path().string();
      video["frames_written"] = stats.frames_written;
      video["frames_dropped"] = stats.frames_dropped;
      video["frames_per_s"] = kVideoFramesPerS;
      video["codec"] = video_->codec();
      video["encode_ms_mean"] = stats.encode_ms_mean;
      video["close_s"] = close_s;
      if (!video_->warning().empty()) {
        video["path"] = nullptr;
        video["warning"] = video_->warning();
      } else if (stats.frames_dropped > 0) {
        video["warning"] = "the encoder fell behind and dropped " + std::to_string(stats.frames_dropped) + " frames";
      }
    } else {
      pictures_["video"] = {{"path", nullptr}, {"frames_written", 0}, {"disabled", true}};
    }

    const fs::path snapshot = options_.run_dir / "final.png";
    pictures_["snapshot"] = {{"path", nullptr}};
    if (!last_world_) {
      pictures_["snapshot"]["warning"] = "no sim/world sample was heard, so there is no final picture";
      return;
    }
    try {
      const cv::Mat image = monitor::render_top_down(*last_world_, last_state_ ? &*last_state_ : nullptr);
      if (cv::imwrite(snapshot.string(), image)) {
        pictures_["snapshot"]["path"] = snapshot.string();
      } else {
        pictures_["snapshot"]["warning"] = "OpenCV could not write " + snapshot.string();
      }
    } catch (const cv::Exception& e) {
      pictures_["snapshot"]["warning"] = "OpenCV could not write " + snapshot.string() + ": " + e.what();
    }
    if (pictures_["snapshot"].contains("warning")) {
      std::cerr << "fourlegs match: warning: " << pictures_["snapshot"]["warning"].get<std::string>() << std::endl;
    }
  }

  // A script's expects are a test: the controller reports them in its status; any FAIL, or a
  // script still running when the match ended, fails the match.
  void check_script() {
    if (options_.script.empty()) return;
    const auto status = read_json(options_.run_dir / "game_controller.status.json");
    if (!status.is_object() || !status.contains("script")) {
      failures_.push_back("the controller reported no script results (see game_controller.log)");
      return;
    }
    script_ = status["script"];
    for (const auto& line : script_.value("results", nlohmann::json::array())) {
      std::cout << "script: " << line.get<std::string>() << std::endl;
    }
    if (script_.value("failed", true)) failures_.push_back("the script failed: see the FAIL lines above");
    if (!script_.value("finished", false)) failures_.push_back("the script had not finished when the match ended");
  }

  void stop_process(MatchProcess& process) {
    const bool was_running = process.child->running();
    if (!process.child->stop(kStopGrace) && was_running) {
      failures_.push_back(process.name + " did not stop within " + std::to_string(kStopGrace.count()) +
                          " ms of SIGTERM and was killed");
    }
  }

  MatchOutcome finish(MatchOutcome outcome) {
    if (outcome == MatchOutcome::Interrupted) std::cout << "fourlegs match: interrupted, stopping" << std::endl;
    // The simulator is the clock: stopped first, it sends no frame that a stopping robot
    // could fail to answer. Then everyone else at once.
    for (auto& process : processes_) {
      if (process.name == runtime::kWorldSimName) stop_process(process);
    }
    for (auto& process : processes_) process.child->signal(SIGTERM);
    for (auto& process : processes_) stop_process(process);
    finish_pictures();
    check_script();
    if (outcome == MatchOutcome::Finished && !failures_.empty()) outcome = MatchOutcome::Failed;
    write_results(outcome);
    if (last_state_) {
      std::cout << "final score: blue " << last_state_->teams()[0].score() << " - " << last_state_->teams()[1].score()
                << " red" << std::endl;
    }
    for (const auto& failure : failures_) std::cout << "FAILED: " << failure << std::endl;
    const auto& video = pictures_["video"];
    if (video["path"].is_string()) {
      std::cout << "video: " << video["path"].get<std::string>() << " (" << video["frames_written"] << " frames)"
                << std::endl;
    }
    if (pictures_["snapshot"]["path"].is_string()) {
      std::cout << "final picture: " << pictures_["snapshot"]["path"].get<std::string>() << std::endl;
    }
    std::cout << "results: " << (options_.run_dir / "results.json").string() << std::endl;
    return outcome;
  }

  void write_results(MatchOutcome outcome) const {
    nlohmann::json processes = nlohmann::json::object();
    for (const auto& process : processes_) {
      const auto& exit = process.child->exit_info();
      processes[process.name] = {
          {"pid", process.child->pid()},
          {"exit_code", exit ? exit->code : -1},
          {"signal", exit ? exit->signal : 0},
          {"log", process.child->log_path()},
          {"status", read_json(process.status_path)},
      };
    }
    nlohmann::json result = {
        {"outcome", outcome == MatchOutcome::Finished      ? "finished"
                    : outcome == MatchOutcome::Interrupted ? "interrupted"
                                                           : "failed"},
        {"ok", outcome == MatchOutcome::Finished},
        {"domain_id", *options_.config.domain_id},
        {"clock", options_.config.clock},
        {"seed", options_.config.seed},
        {"discovery_s", discovery_s_},
        {"wall_s", seconds_since(start_)},
        {"failures", failures_},
        {"script", script_},
        {"processes", processes},
        {"video", pictures_.value("video", nlohmann::json())},
        {"snapshot", pictures_.value("snapshot", nlohmann::json())},
    };
    if (last_state_) {
      result["final_state"] = {
          {"state", kStateNames[static_cast<int>(last_state_->state())]},
          {"first_half", last_state_->first_half()},
          {"score", {{"blue", last_state_->teams()[0].score()}, {"red", last_state_->teams()[1].score()}}}};
    }
    runtime::write_status_file((options_.run_dir / "results.json").string(), result);
  }

  MatchOptions options_;
  std::vector<MatchProcess> processes_;
  std::vector<std::string> failures_;
  nlohmann::json script_;
  std::optional<GameState> last_state_;
  comms::Reader<WorldState>* world_ = nullptr;  // lives in run()
  std::optional<WorldState> last_world_;
  std::unique_ptr<monitor::MatchVideo> video_;
  nlohmann::json pictures_ = nlohmann::json::object();
  Clock::time_point start_ = Clock::now();
  double discovery_s_ = -1;
};

}  // namespace

MatchOutcome run_match(MatchOptions options) { return MatchRunner(std::move(options)).run(); }

}  // namespace fourlegs::launcher
