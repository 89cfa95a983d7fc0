// world_sim: the robots' world. It owns the clock (lock-step or real time), steps the ODE
// world of simulation.hpp, publishes one sensor frame per robot per frame (with its rendered
// camera image) and the ground truth, carries out the referee's requests and waits for the
// robots' commands. With --fingerprint it writes the world's hash chain, one line per frame
// (fingerprint.hpp), for `fourlegs compare`.

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/fingerprint/fingerprint.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/runtime/shutdown.hpp>
#include <fourlegs/world_sim/frame_barrier.hpp>
#include <fourlegs/world_sim/sim_idl.hpp>
#include <fourlegs/world_sim/simulation.hpp>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

namespace {

using namespace fourlegs;
using Clock = std::chrono::steady_clock;
using world_sim::kRobotSlots;

constexpr auto kStatusPeriod = std::chrono::milliseconds(500);
constexpr auto kPausedPeriod = std::chrono::milliseconds(33);

std::vector<int> match_slots(const runtime::MatchConfig& config) {
  std::vector<int> slots;
  for (const auto& team : config.teams) {
    const int colour = static_cast<int>(team.colour);
    for (int player = 1; player <= team.robots; ++player) slots.push_back(world_sim::slot_of(colour, player));
  }
  std::sort(slots.begin(), slots.end());
  return slots;
}

class WorldSim {
 public:
  WorldSim(const runtime::MatchConfig& config, std::string status_file, const std::string& trace_path)
      : config_(config),
        clock_(config.clock),
        status_file_(std::move(status_file)),
        sim_(config.seed, match_slots(config)),
        participant_(runtime::participant_options(config, runtime::kWorldSimName)),
        world_(participant_, {.clock = clock_}),
        commands_(participant_, {.clock = clock_}, [this](const ActuatorCommand& c) { on_command(c); }),
        control_(participant_, {.clock = clock_}) {
    for (int slot : sim_.slots()) {
      barrier_.set_active(slot, true);
      sensors_[static_cast<size_t>(slot)] = std::make_unique<comms::Writer<SensorFrame>>(
          participant_,
          comms::EndpointOptions{
              .clock = clock_, .team = world_sim::team_of_slot(slot), .player = world_sim::player_of_slot(slot)});
    }
    runtime::watch_peers(participant_, status_dirty_);
    if (!trace_path.empty()) {
      trace_path_ = trace_path;
      trace_.open(trace_path, std::ios::trunc);
      if (!trace_)
        throw std::runtime_error("--fingerprint " + trace_path + ": cannot be written; give a writable file");
      trace_ << fingerprint::trace_header() << '\n';
    }
  }

  void run() {
    if (clock_ == comms::ClockMode::Lockstep) wait_for_robots();
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / config_.realtime_hz));
    auto next_tick = Clock::now();
    last_status_ = Clock::now();
    // The first frame is waited for as long as the start: a connected robot may still be
    // loading (its colour table, its first image), and frozen at frame 0 it would not be waited
    // for while the simulator ran on alone at full speed.
    auto frame_timeout = std::chrono::milliseconds(std::max(config_.frame_timeout_ms, config_.startup_timeout_ms));
    while (!runtime::shutdown_requested()) {
      apply_control();
      if (sim_.paused()) {
        publish_world();
        runtime::wait_for_shutdown(kPausedPeriod);
        next_tick = Clock::now();
        maybe_write_status();
        continue;
      }
      publish_frame();
      if (clock_ == comms::ClockMode::Lockstep) {
        for (int slot : barrier_.wait(frame_, frame_timeout, [] { return runtime::shutdown_requested(); })) {
          spdlog::warn("robot slot {} did not answer frame {} within {} ms: marked frozen", slot, frame_,
                       frame_timeout.count());
          ++frozen_events_;
        }
        frame_timeout = std::chrono::milliseconds(config_.frame_timeout_ms);
      } else {
        next_tick += period;
        std::this_thread::sleep_until(next_tick);
      }
      apply_commands();
      sim_.step();
      ++frame_;
      maybe_write_status();
    }
    write_status(true);
  }

 private:
  // Lock-step waits until every robot is connected (or the startup timeout), so the first
  // frames are not spent freezing robots that are still starting.
  void wait_for_robots() {
    const auto deadline = Clock::now() + std::chrono::milliseconds(config_.startup_timeout_ms);
    while (!runtime::shutdown_requested() && Clock::now() < deadline) {
      const bool all_readers = std::all_of(sim_.slots().begin(), sim_.slots().end(), [this](int slot) {
        return sensors_[static_cast<size_t>(slot)]->matched_readers() > 0;
      });
      if (all_readers && commands_.matched_writers() >= sim_.slots().size()) return;
      maybe_write_status();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!runtime::shutdown_requested()) {
      spdlog::warn("starting with {} of {} robots connected", commands_.matched_writers(), sim_.slots().size());
    }
  }

  // DDS thread: keep the newest command per robot; the main thread applies it before a step.
  void on_command(const ActuatorCommand& command) {
    const std::optional<int> slot = world_sim::slot_of_robot(command.team(), command.player());
    if (!slot || !sim_.takes_part(*slot)) {
      ++commands_from_strangers_;
      return;
    }
    {
      std::lock_guard lock(commands_mutex_);
      pending_commands_[static_cast<size_t>(*slot)] = command;
    }
    barrier_.answered(*slot, command.answers_frame());
  }

  void apply_commands() {
    std::array<std::optional<ActuatorCommand>, kRobotSlots> pending;
    {
      std::lock_guard lock(commands_mutex_);
      pending.swap(pending_commands_);
    }
    for (int slot : sim_.slots()) {
      if (const auto& command = pending[static_cast<size_t>(slot)])
        sim_.command(slot, world_sim::robot_command_from(*command));
    }
  }

  void apply_control() {
    for (const auto& control : control_.take_all()) {
      last_control_revision_ = control.revision();
      const auto request = world_sim::control_request_from(control);
      std::optional<std::string> error =
          request ? sim_.control(*request) : std::optional<std::string>("unknown sim/control command");
      last_control_error_ = error.value_or("");
      if (error) {
        ++control_rejected_;
        spdlog::warn("sim/control request {} refused: {}", control.revision(), *error);
      }
    }
  }

  // The state every robot sees in this frame, chained onto the frames before.
  void record_fingerprint() {
    const fingerprint::FrameDigest digest = fingerprint_.add(sim_.digest(frame_));
    if (trace_.is_open()) trace_ << fingerprint::trace_line(digest) << '\n';
  }

  void publish_frame() {
    record_fingerprint();
    SensorFrame sensor;
    for (int slot : sim_.slots()) {
      sim_.render_camera(slot, image_);
      world_sim::fill_sensor_frame(world_sim::sim_header(frame_), sim_.physics().sim_time_ms(), slot, sim_.robot(slot),
                                   image_, sensor);
      sensors_[static_cast<size_t>(slot)]->write(sensor);
    }
    publish_world();
  }

  void publish_world() {
    world_.write(
        world_sim::world_state_from(sim_, world_sim::sim_header(frame_), last_control_revision_, last_control_error_));
  }

  void maybe_write_status() {
    if (!status_dirty_ && Clock::now() - last_status_ < kStatusPeriod) return;
    write_status();
  }

  nlohmann::json fingerprint_status() const {
    nlohmann::json checkpoints = nlohmann::json::array();
    for (const auto& checkpoint : fingerprint_.checkpoints()) {
      checkpoints.push_back({{"frame", checkpoint.frame}, {"chain", fingerprint::hash_text(checkpoint.chain)}});
    }
    return {{"frame", fingerprint_.last_frame() ? nlohmann::json(*fingerprint_.last_frame()) : nlohmann::json()},
            {"chain", fingerprint::hash_text(fingerprint_.chain())},
            {"every_30_s", checkpoints},
            {"trace_error", trace_error_}};
  }

  // The trace is written per frame and flushed with each status: a write that failed (a full
  // disk) leaves a short trace, which the status and the log say rather than `compare` alone.
  void check_trace() {
    if (!trace_.is_open() || !trace_error_.empty()) return;
    trace_.flush();
    if (trace_) return;
    trace_error_ = "cannot write " + trace_path_ + " after frame " + std::to_string(frame_) +
                   ": the trace ends there (free disk space?)";
    spdlog::error("{}", trace_error_);
  }

  void write_status(bool last = false) {
    check_trace();
    status_dirty_ = false;
    last_status_ = Clock::now();
    uint64_t sensors_sent = 0;
    for (int slot : sim_.slots()) sensors_sent += sensors_[static_cast<size_t>(slot)]->counters().sent.load();
    const auto command_counts = comms::snapshot(commands_.counters());
    const auto clamped = sim_.physics().command_counters();
    status_file_.write(
        {
            {"process", runtime::kWorldSimName},
            {"clock", comms::clock_mode_name(config_.clock)},
            {"frame", frame_},
            {"sim_time_ms", sim_.physics().sim_time_ms()},
            {"paused", sim_.paused()},
            {"peers_alive", participant_.alive_peers()},
            {"peers_missing", participant_.missing_peers(expected_peers_)},
            {"peers_lost", participant_.lost_peers()},
            {"memory", runtime::memory_usage()},
            {"faults", runtime::fault_status(participant_)},
            {"frozen_events", frozen_events_},
            {"ball_speed_clamps", sim_.physics().ball_speed_clamps()},
            {"ball_escapes", sim_.physics().ball_escapes()},
            {"frozen_now", barrier_.frozen_count()},
            {"sensors", {{"sent", sensors_sent}}},
            {"commands",
             {{"received", command_counts.received},
              {"rejected", command_counts.rejected},
              {"from_robots_not_in_match", commands_from_strangers_.load()},
              {"walk_rejected", clamped.walk_rejected},
              {"walk_clamped", clamped.walk_clamped},
              {"head_rejected", clamped.head_rejected},
              {"head_clamped", clamped.head_clamped},
              {"kicks_rejected", sim_.kicks_rejected()}}},
            {"control", {{"rejected", control_rejected_}, {"last_error", last_control_error_}}},
            {"fingerprint", fingerprint_status()},
        },
        last);
  }

  runtime::MatchConfig config_;
  comms::ClockMode clock_;
  runtime::StatusFile status_file_;
  world_sim::Simulation sim_;
  // Declared before the DDS entities: their callbacks use these, so these must outlive them.
  world_sim::FrameBarrier barrier_{kRobotSlots};
  std::atomic<bool> status_dirty_{true};
  std::mutex commands_mutex_;
  std::array<std::optional<ActuatorCommand>, kRobotSlots> pending_commands_;
  std::atomic<uint64_t> commands_from_strangers_{0};
  comms::Participant participant_;
  comms::Writer<WorldState> world_;
  comms::Reader<ActuatorCommand> commands_;
  comms::Reader<SimControl> control_;
  std::array<std::unique_ptr<comms::Writer<SensorFrame>>, kRobotSlots> sensors_;
  std::vector<std::string> expected_peers_ = runtime::peers_of(config_, runtime::kWorldSimName);
  std::vector<uint8_t> image_;
  uint32_t frame_ = 0;
  uint64_t frozen_events_ = 0;
  uint32_t last_control_revision_ = 0;
  std::string last_control_error_;
  uint64_t control_rejected_ = 0;
  Clock::time_point last_status_;
  fingerprint::Fingerprint fingerprint_;
  std::string trace_path_;
  std::ofstream trace_;
  std::string trace_error_;
};

}  // namespace

// Only CLI11 setup errors and allocation can escape here; std::terminate with its message is
// the right end for both. NOLINTNEXTLINE(bugprone-exception-escape)
int main(int argc, char** argv) {
  CLI::App app{"world_sim: the fourlegs field, ball and robots; owns the match clock"};
  runtime::ShellOptions options;
  runtime::add_shell_options(app, options);
  std::string trace_path;
  app.add_option("--fingerprint", trace_path, "write the world's hash chain, one line per frame, to this file");
  return runtime::run_shell(
      app, options, argc, argv, [] { return std::string(runtime::kWorldSimName); },
      [&](const runtime::MatchConfig& config) { WorldSim(config, options.status_file, trace_path).run(); });
}
