// world_sim: the robots' world. It owns the clock (lock-step or real time), steps the ODE
// world of simulation.hpp, publishes one sensor frame per robot per frame (with its rendered
// camera image) and the ground truth, carries out the referee's requests and waits for the
// robots' commands. In lock-step it waits for the game controller's answer to each frame too
// (with --with-controller, as the launcher starts it) and carries out the requests of that answer
// before stepping, and it tells every process who was in for the frame before
// (FrameMembers: frame_delivery.hpp reads them). With --fingerprint it writes the world's hash chain, one line per
// frame (fingerprint.hpp), for `fourlegs compare`.

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/comms/frame_delivery.hpp>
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
#include <condition_variable>
#include <fstream>
#include <map>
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
constexpr auto kControllerWaitPoll = std::chrono::milliseconds(100);  // the frame is shown again this often
constexpr auto kControllerWaitReport = std::chrono::seconds(5);
constexpr auto kJoinResend = std::chrono::milliseconds(100);

std::vector<int> match_slots(const runtime::MatchConfig& config) {
  std::vector<int> slots;
  for (const auto& team : config.teams) {
    const int colour = static_cast<int>(team.colour);
    for (int player = 1; player <= team.robots; ++player) slots.push_back(world_sim::slot_of(colour, player));
  }
  std::sort(slots.begin(), slots.end());
  return slots;
}

// The barrier's slot for the game controller's answer, after the eight robot slots.
constexpr int kControllerSlot = kRobotSlots;

class WorldSim {
 public:
  WorldSim(const runtime::MatchConfig& config, std::string status_file, const std::string& trace_path,
           bool with_controller)
      : config_(config),
        clock_(config.clock),
        with_controller_(with_controller && config.clock == comms::ClockMode::Lockstep),
        status_file_(std::move(status_file)),
        sim_(config.seed, match_slots(config), config.reality_gap),
        participant_(runtime::participant_options(config, runtime::kWorldSimName)),
        world_(participant_, {.clock = clock_}),
        commands_(participant_, {.clock = clock_}, [this](const ActuatorCommand& c) { on_command(c); }),
        control_(participant_, {.clock = clock_}, [this](const SimControl& c) { on_control(c); }),
        states_in_(participant_, {.clock = clock_}, [this](const GameState& s) { on_state(s); }) {
    barrier_.set_active(kControllerSlot, with_controller_);
    previous_.with_controller(with_controller_);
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
        wait_for_joiners();
        for (int slot : barrier_.wait(frame_, frame_timeout, [] { return runtime::shutdown_requested(); })) {
          if (slot == kControllerSlot) {
            wait_for_controller(frame_timeout);
            continue;
          }
          spdlog::warn("robot slot {} did not answer frame {} within {} ms: marked frozen", slot, frame_,
                       frame_timeout.count());
          ++frozen_events_;
        }
        frame_timeout = std::chrono::milliseconds(config_.frame_timeout_ms);
        apply_control(false);  // the requests of the controller's answer to this frame are all in
      } else {
        next_tick += period;
        std::this_thread::sleep_until(next_tick);
      }
      const auto commands = take_commands();
      if (clock_ == comms::ClockMode::Lockstep) previous_ = members_of(frame_, commands);
      if (last_frame_of_game_ && frame_ >= *last_frame_of_game_) {
        game_over_ = true;
        break;
      }
      apply_commands(commands);
      sim_.step();
      ++frame_;
      maybe_write_status();
    }
    wait_after_the_game();
    write_status(true);
  }

  uint32_t radio_delay_frames() const { return static_cast<uint32_t>(config_.radio_delay_frames); }

  // Lock-step: the controller answered a frame with FINISHED, and every robot has answered the
  // frame in which it read so. The world stops there, so every run of a seed ends at the same
  // frame; the processes stay until the launcher stops them.
  void wait_after_the_game() {
    if (!game_over_) return;
    spdlog::info("the game is over at frame {}: the world stops", frame_);
    write_status();
    while (!runtime::wait_for_shutdown(kStatusPeriod)) maybe_write_status();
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
      const bool controller = !with_controller_ || (states_in_.matched_writers() > 0 &&
                                                    control_.matched_writers() > 0 && world_.matched_readers() > 0);
      if (all_readers && controller && commands_.matched_writers() >= sim_.slots().size()) return;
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
    // Lock-step: a killed robot's process no longer counts, and a restarted robot counts from the
    // first command of its new process (the old one may still answer until the kill lands).
    auto& leaving = retired_[static_cast<size_t>(*slot)];
    auto& joining = joining_[static_cast<size_t>(*slot)];
    if (leaving || (joining && !command.first_of_process())) {
      ++commands_from_old_processes_;
      return;
    }
    joining = false;
    {
      std::lock_guard lock(commands_mutex_);
      pending_commands_[static_cast<size_t>(*slot)] = command;
    }
    barrier_.answered(*slot, command.answers_frame());
  }

  using Commands = std::array<std::optional<ActuatorCommand>, kRobotSlots>;

  Commands take_commands() {
    Commands pending;
    std::lock_guard lock(commands_mutex_);
    pending.swap(pending_commands_);
    return pending;
  }

  void apply_commands(const Commands& pending) {
    for (int slot : sim_.slots()) {
      if (retired_[static_cast<size_t>(slot)]) {
        sim_.command(slot, {});  // a robot without its process stands
      } else if (const auto& command = pending[static_cast<size_t>(slot)]) {
        sim_.command(slot, world_sim::robot_command_from(*command));
      }
    }
  }

  // Lock-step: the robots whose new process joins at this frame are waited for as long as the
  // start of a match; their sensor frame is sent again every kJoinResend, since the process may
  // subscribe after the frame went out.
  void wait_for_joiners() {
    const auto deadline = Clock::now() + std::chrono::milliseconds(config_.startup_timeout_ms);
    for (int slot : sim_.slots()) {
      if (!joining_[static_cast<size_t>(slot)]) continue;
      spdlog::info("waiting for the new process of robot slot {} at frame {}", slot, frame_);
      while (!barrier_.has_answered(slot, frame_) && Clock::now() < deadline && !runtime::shutdown_requested()) {
        sensors_[static_cast<size_t>(slot)]->write(last_sensor_[static_cast<size_t>(slot)]);
        const auto resend = Clock::now() + kJoinResend;
        while (!barrier_.has_answered(slot, frame_) && Clock::now() < resend) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
      }
    }
  }

  // sim/control requests that concern the frame exchange, not the world: handled here.
  bool handle_membership(const SimControl& control) {
    const bool leaves = control.command() == SIM_ROBOT_LEAVES;
    if (!leaves && control.command() != SIM_ROBOT_JOINS) return false;
    const std::optional<int> slot = world_sim::slot_of_robot(control.team(), control.player());
    if (clock_ != comms::ClockMode::Lockstep || !slot || !sim_.takes_part(*slot)) return true;
    if (leaves) {
      retire(*slot);
    } else {
      retired_[static_cast<size_t>(*slot)] = false;
      joining_[static_cast<size_t>(*slot)] = true;
      barrier_.rejoin(*slot);
    }
    return true;
  }

  void retire(int slot) {
    if (retired_[static_cast<size_t>(slot)].exchange(true)) return;
    joining_[static_cast<size_t>(slot)] = false;
    barrier_.set_active(slot, false);
  }

  // Who was in for `frame`: the robots whose command for it is applied now (and which of them had
  // sent a team message first), and the controller if its answer came; with the net/faults plan
  // that answer put in force.
  FrameMembers members_of(uint32_t frame, const Commands& commands) {
    FrameMembers members;
    members.known(true);
    members.frame(frame);
    members.with_controller(with_controller_);
    uint8_t answered = 0;
    uint8_t messages = 0;
    for (int slot : sim_.slots()) {
      const auto& command = commands[static_cast<size_t>(slot)];
      if (!command || command->answers_frame() != frame || retired_[static_cast<size_t>(slot)]) continue;
      answered = static_cast<uint8_t>(answered | (1u << slot));
      if (command->team_message_sent()) messages = static_cast<uint8_t>(messages | (1u << slot));
    }
    members.commands(answered);
    members.team_messages(messages);
    std::unique_lock lock(control_mutex_);
    const auto answer = controller_answers_.find(frame);
    const bool in = answer != controller_answers_.end();
    if (in) {
      net_revision_ = answer->second.net_revision;
      state_frame_ = answer->second.state_frame;
    }
    members.controller(in);
    members.state_frame(state_frame_);
    members.net_revision(net_revision_);
    controller_answers_.erase(controller_answers_.begin(), controller_answers_.upper_bound(frame));
    if (in) follow_game(lock);
    return members;
  }

  // The game state the answer names, for the fingerprint and the end of the game. It was sent
  // before the answer, on another topic: waited for (briefly) if it is not in yet.
  void follow_game(std::unique_lock<std::mutex>& lock) {
    const auto timeout = std::chrono::milliseconds(config_.frame_timeout_ms);
    if (!state_arrived_.wait_for(lock, timeout, [&] { return states_.contains(state_frame_); })) {
      spdlog::warn("gc/state of frame {} named by the controller not in within {} ms", state_frame_, timeout.count());
      return;
    }
    const SentState& state = states_.at(state_frame_);
    game_hash_ = state.game_hash;
    // The robots read FINISHED d frames later: the world goes on until they have.
    if (state.finished && !last_frame_of_game_) last_frame_of_game_ = frame_ + radio_delay_frames();
    states_.erase(states_.begin(), states_.find(state_frame_));
  }

  // DDS thread: a game state the controller sent in lock-step, by its frame stamp.
  void on_state(const GameState& state) {
    if (!state.frame_answer()) return;
    {
      const std::lock_guard lock(control_mutex_);
      states_[state.header().frame()] = {game_hash(state), state.state() == STATE_FINISHED};
      while (states_.size() > 64) states_.erase(states_.begin());
    }
    state_arrived_.notify_all();
  }

  // DDS thread. The controller's answer to a frame comes after that frame's requests (one reliable
  // writer, in order), so they are all in with it. A robot the answer takes out is no longer
  // waited for in this very frame: its process may be killed before it answers.
  void on_control(const SimControl& control) {
    if (control.command() != SIM_FRAME_DONE) {
      const std::lock_guard lock(control_mutex_);
      pending_controls_.push_back(control);
      return;
    }
    const uint32_t frame = control.header().frame();
    {
      const std::lock_guard lock(control_mutex_);
      controller_answers_[frame] = {control.state_frame(), control.net_revision()};
      for (const auto& request : pending_controls_) {
        if (request.header().frame() != frame || request.command() != SIM_ROBOT_LEAVES) continue;
        if (const auto slot = world_sim::slot_of_robot(request.team(), request.player());
            slot && sim_.takes_part(*slot))
          retire(*slot);
      }
    }
    barrier_.answered(kControllerSlot, frame);
  }

  std::vector<SimControl> take_controls() {
    std::vector<SimControl> controls;
    const std::lock_guard lock(control_mutex_);
    controls.swap(pending_controls_);
    return controls;
  }

  // `between_frames`: at the top of the loop, where a pause may stop the world. After the
  // barrier (lock-step) only the requests of the frame: a pause or resume (the launcher's, in wall
  // time) waits for the top, so the frame that has been answered is always stepped.
  void apply_control(bool between_frames = true) {
    std::vector<SimControl> held;
    for (auto& control : take_controls()) {
      const bool pause = control.command() == SIM_PAUSE || control.command() == SIM_RESUME;
      if (pause && !between_frames) {
        held.push_back(std::move(control));
        continue;
      }
      if (handle_membership(control)) continue;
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
    if (held.empty()) return;
    const std::lock_guard lock(control_mutex_);
    pending_controls_.insert(pending_controls_.begin(), held.begin(), held.end());
  }

  // The game as the controller answered a frame: everything of gc/state a robot reads, not the
  // revision counter and the frame stamp.
  static uint64_t game_hash(const GameState& state) {
    fingerprint::Hasher hasher;
    hasher.add(static_cast<int>(state.state()))
        .add(state.first_half())
        .add(static_cast<int>(state.kick_off_team()))
        .add(static_cast<uint64_t>(state.secs_remaining()))
        .add(static_cast<int>(state.drop_in_team()))
        .add(static_cast<uint64_t>(state.drop_in_time()))
        .add(static_cast<uint64_t>(state.game_time_ms()));
    for (const auto& team : state.teams()) {
      hasher.add(static_cast<int>(team.score())).add(static_cast<int>(team.formation()));
      for (const auto& player : team.players()) {
        hasher.add(static_cast<int>(player.penalty())).add(static_cast<int>(player.secs_till_unpenalised()));
      }
    }
    return hasher.value();
  }

  // Who was in for the frame before (not the net plan's revision, which counts from the clock).
  static uint64_t delivery_hash(const FrameMembers& members) {
    if (!members.known()) return 0;
    return fingerprint::Hasher()
        .add(static_cast<uint64_t>(members.frame()))
        .add(static_cast<int>(members.commands()))
        .add(static_cast<int>(members.team_messages()))
        .add(members.controller())
        .value();
  }

  // The state every robot sees in this frame, chained onto the frames before.
  void record_fingerprint() {
    fingerprint::FrameDigest frame_digest = sim_.digest(frame_);
    frame_digest.game = game_hash_;
    frame_digest.delivery = delivery_hash(previous_);
    const fingerprint::FrameDigest digest = fingerprint_.add(frame_digest);
    if (trace_.is_open()) trace_ << fingerprint::trace_line(digest) << '\n';
  }

  void publish_frame() {
    record_fingerprint();
    SensorFrame sensor;
    for (int slot : sim_.slots()) {
      sim_.render_camera(slot, image_);
      world_sim::fill_sensor_frame(world_sim::sim_header(frame_), sim_.physics().sim_time_ms(), slot, sim_.robot(slot),
                                   image_, sensor);
      sensor.previous(previous_);
      sensors_[static_cast<size_t>(slot)]->write(sensor);
      if (joining_[static_cast<size_t>(slot)]) last_sensor_[static_cast<size_t>(slot)] = sensor;
    }
    publish_world();
  }

  // Lock-step: the referee's clock is the frame, so the world never goes on without the game
  // controller: a slow, stopped or restarting controller slows the match and never skips game
  // time. Meanwhile the frame is shown again, so a restarted controller learns which frame it
  // must answer. (A controller that died for good ends the match: the launcher stops us.)
  void wait_for_controller(std::chrono::milliseconds timeout) {
    spdlog::warn("the game controller did not answer frame {} within {} ms: the world waits for it", frame_,
                 timeout.count());
    ++controller_waits_;
    const auto started = Clock::now();
    auto next_report = started + kControllerWaitReport;
    const auto stop = [] { return runtime::shutdown_requested(); };
    while (!barrier_.has_answered(kControllerSlot, frame_) && !runtime::shutdown_requested()) {
      publish_world();
      if (barrier_.wait_for_slot(kControllerSlot, frame_, kControllerWaitPoll, stop)) break;
      if (Clock::now() >= next_report) {
        spdlog::warn("still waiting for the game controller's answer to frame {} ({} s)", frame_,
                     std::chrono::duration_cast<std::chrono::seconds>(Clock::now() - started).count());
        next_report += kControllerWaitReport;
      }
      maybe_write_status();
    }
    controller_wait_ms_ +=
        static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - started).count());
    status_dirty_ = true;
  }

  void publish_world() {
    WorldState world =
        world_sim::world_state_from(sim_, world_sim::sim_header(frame_), last_control_revision_, last_control_error_);
    world.previous(previous_);
    world_.write(world);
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
            {"game_over", game_over_},
            {"peers_alive", participant_.alive_peers()},
            {"peers_missing", participant_.missing_peers(expected_peers_)},
            {"peers_lost", participant_.lost_peers()},
            {"memory", runtime::memory_usage()},
            {"faults", runtime::fault_status(participant_)},
            {"match", runtime::match_status(participant_)},
            {"rejected", runtime::rejected_status({{commands_.topic(), &commands_.counters()},
                                                   {control_.topic(), &control_.counters()},
                                                   {states_in_.topic(), &states_in_.counters()}})},
            {"frozen_events", frozen_events_},
            {"controller_waits", controller_waits_},
            {"controller_wait_ms", controller_wait_ms_},
            {"ball_speed_clamps", sim_.physics().ball_speed_clamps()},
            {"ball_escapes", sim_.physics().ball_escapes()},
            {"robot_speed_clamps", sim_.physics().robot_speed_clamps()},
            {"robot_escapes", sim_.physics().robot_escapes()},
            {"frozen_now", barrier_.frozen_count()},
            {"controller", {{"waited_for", with_controller_}, {"frozen", barrier_.frozen(kControllerSlot)}}},
            {"sensors", {{"sent", sensors_sent}}},
            {"commands",
             {{"received", command_counts.received},
              {"rejected", command_counts.rejected},
              {"from_robots_not_in_match", commands_from_strangers_.load()},
              {"from_old_processes", commands_from_old_processes_.load()},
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

  struct ControllerAnswer {
    uint32_t state_frame = 0;
    uint32_t net_revision = 0;
  };
  struct SentState {
    uint64_t game_hash = 0;
    bool finished = false;
  };

  runtime::MatchConfig config_;
  comms::ClockMode clock_;
  bool with_controller_;
  runtime::StatusFile status_file_;
  world_sim::Simulation sim_;
  // Declared before the DDS entities: their callbacks use these, so these must outlive them.
  world_sim::FrameBarrier barrier_{kRobotSlots + 1};
  std::mutex control_mutex_;  // guards the five below, filled on DDS threads
  std::condition_variable state_arrived_;
  std::vector<SimControl> pending_controls_;
  std::map<uint32_t, ControllerAnswer> controller_answers_;  // lock-step: by the frame answered
  std::map<uint32_t, SentState> states_;                     // lock-step: the controller's, by frame stamp
  uint32_t state_frame_ = 0;
  uint32_t net_revision_ = 0;
  uint64_t game_hash_ = 0;                      // of the controller's last answer
  std::optional<uint32_t> last_frame_of_game_;  // d frames after the controller answered FINISHED
  bool game_over_ = false;                      // that frame is answered: the world has stopped
  FrameMembers previous_;                       // who was in for the frame before the one being published
  std::atomic<bool> status_dirty_{true};
  std::mutex commands_mutex_;
  std::array<std::optional<ActuatorCommand>, kRobotSlots> pending_commands_;
  std::atomic<uint64_t> commands_from_strangers_{0};
  std::atomic<uint64_t> commands_from_old_processes_{0};
  // Lock-step, by slot: taken out of the frame exchange (killed), or waiting for a new process.
  std::array<std::atomic<bool>, kRobotSlots> retired_{};
  std::array<std::atomic<bool>, kRobotSlots> joining_{};
  std::array<SensorFrame, kRobotSlots> last_sensor_;  // of joining robots, to send again
  comms::Participant participant_;
  comms::Writer<WorldState> world_;
  comms::Reader<ActuatorCommand> commands_;
  comms::Reader<SimControl> control_;
  comms::Reader<GameState> states_in_;  // the controller's game states (lock-step)
  std::array<std::unique_ptr<comms::Writer<SensorFrame>>, kRobotSlots> sensors_;
  std::vector<std::string> expected_peers_ = runtime::peers_of(config_, runtime::kWorldSimName);
  std::vector<uint8_t> image_;
  uint32_t frame_ = 0;
  uint64_t frozen_events_ = 0;
  uint64_t controller_waits_ = 0;    // frames at which the world waited for the controller past the timeout
  uint64_t controller_wait_ms_ = 0;  // wall time it waited in all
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
  bool with_controller = false;
  app.add_flag("--with-controller", with_controller,
               "lock-step: a game controller takes part; wait for its answer to every frame (the launcher's way)");
  return runtime::run_shell(
      app, options, argc, argv, [] { return std::string(runtime::kWorldSimName); },
      [&](const runtime::MatchConfig& config) {
        WorldSim(config, options.status_file, trace_path, with_controller).run();
      });
}
