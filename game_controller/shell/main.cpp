// game_controller: the referee's process shell. The game itself (rules, script, console, net
// plan, journal, statistics) is the Controller (controller.hpp); this shell hears sim/world and
// team/message on DDS, feeds them to Controller::step with the console's lines, and sends what
// comes out: gc/event, sim/control, net/faults, gc/state (2 Hz and on every change) and the 2005
// RGme packet on UDP 127.0.0.1:3838. It writes the status file (every 500 ms and on news).
//
// In lock-step (DESIGN.md "Clock modes") it steps once per sim/world frame, in order, with the
// team messages of frame N - d (frame_delivery.hpp; the simulator's FrameMembers say which to wait
// for), sends gc/state stamped with the frame on every change and every 15 frames (2 Hz of game
// time), and answers every frame on sim/control after that frame's requests (SIM_FRAME_DONE,
// naming the newest gc/state): the simulator carries them out before it steps on. In real time
// it steps every 10 ms on the newest frame.
//
// The console (--console, or stdin is a terminal): one command per line on stdin, run at once by
// the Controller; a bad line is reported on stderr (console:LINE:COLUMN: message) and as
// gc/event EVENT_CONSOLE; end of input ends the console, never the match.

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/comms/frame_delivery.hpp>
#include <fourlegs/game_controller/bridge.hpp>
#include <fourlegs/game_controller/controller.hpp>
#include <fourlegs/game_controller/controller_idl.hpp>
#include <fourlegs/runtime/input_reader.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/runtime/shutdown.hpp>

#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

namespace {

using namespace fourlegs;
using namespace fourlegs::game_controller;
using Clock = std::chrono::steady_clock;

constexpr auto kBroadcastPeriod = std::chrono::milliseconds(500);  // gc/state at 2 Hz
constexpr auto kLoopPeriod = std::chrono::milliseconds(10);
constexpr uint32_t kStateEveryFrames = 15;  // lock-step: gc/state at 2 Hz of game time
constexpr auto kStatusPeriod = std::chrono::milliseconds(500);

RulesConfig rules_config(const runtime::MatchConfig& config) {
  RulesConfig rules;
  rules.half_duration_s = config.half_duration_s;
  rules.halves = config.halves;
  rules.initial_s = config.initial_s;
  rules.ready_limit_s = config.ready_s;
  rules.set_s = config.set_s;
  rules.auto_advance = true;
  return rules;
}

class GameControllerShell {
 public:
  GameControllerShell(const runtime::MatchConfig& config, std::string status_file, ControllerOptions options)
      : config_(config),
        status_file_(std::move(status_file)),
        controller_(std::move(options)),
        lockstep_(config.clock == comms::ClockMode::Lockstep),
        delivery_(comms::kControllerSender, static_cast<uint32_t>(config.radio_delay_frames), false),
        participant_(runtime::participant_options(config, runtime::kGameControllerName)),
        monitor_participant_(runtime::participant_options(config, runtime::kGameControllerMonitorName)),
        state_writer_(participant_, {.clock = config.clock}),
        event_writer_(participant_),
        world_(participant_, {.clock = config.clock}, [this](const WorldState& w) { on_world(w); }),
        team_messages_(monitor_participant_, {.clock = config.clock},
                       [this](const TeamMessage& m) { on_team_message(m); }),
        faults_writer_(monitor_participant_),
        control_writer_(participant_) {
    runtime::watch_peers(participant_, status_dirty_);
  }

  void start_console() { console_.emplace(STDIN_FILENO); }

  void run() {
    publish_state();
    if (lockstep_) {
      run_lockstep();
    } else {
      run_realtime();
    }
    controller_.finish();
    write_status(true);
  }

 private:
  void run_realtime() {
    auto last_broadcast = Clock::now();
    while (!runtime::wait_for_shutdown(kLoopPeriod)) {
      const ControllerOutput out = controller_.step(input());
      send(out);
      if (out.state_changed || Clock::now() - last_broadcast >= kBroadcastPeriod) {
        publish_state();
        last_broadcast = Clock::now();
      }
      if (out.status_changed) status_dirty_ = true;
      if (status_dirty_ || Clock::now() - last_status_ >= kStatusPeriod) write_status();
    }
  }

  // One step per world frame, in order; between frames only the console is heard.
  void run_lockstep() {
    auto last_broadcast = Clock::now();
    while (!runtime::shutdown_requested()) {
      if (auto world = next_world(kLoopPeriod)) {
        answer(*world);
      } else if (ControllerInput in = console_input();
                 !in.console_lines.empty() || in.console_ended != console_ended_) {
        console_ended_ = in.console_ended;
        in.now = Clock::now();
        const ControllerOutput out = controller_.step(in);
        send(out);
        if (out.state_changed) publish_state();
        if (out.status_changed) status_dirty_ = true;
      }
      if (Clock::now() - last_broadcast >= kBroadcastPeriod) {
        broadcaster_.send(to_gc_packet(controller_.status()));
        last_broadcast = Clock::now();
      }
      if (status_dirty_ || Clock::now() - last_status_ >= kStatusPeriod) write_status();
    }
  }

  // Lock-step: judges world frame n with the team messages of frame n - d and answers it.
  void answer(const WorldState& world) {
    const uint32_t n = world.header().frame();
    if (answered_ && n <= *answered_) {
      if (n == *answered_) return;  // a paused simulator shows the same frame again
      spdlog::warn("world frame {} after {}: a new simulator; frame-stamped inputs start again", n, *answered_);
      members_.clear();
      delivery_.new_simulator(n);
      state_frame_.reset();
    }
    if (!answered_) wait_until_connected();
    const FrameMembers* before = n >= 2 ? members_.find(n - 2) : nullptr;
    const std::optional<FrameMembers> was = before ? std::optional<FrameMembers>(*before) : std::nullopt;
    members_.record(world.previous());
    frame_ = n;
    ControllerInput in = console_input();
    in.dropouts = dropouts(was, world.previous());
    console_ended_ = in.console_ended;
    in.now = Clock::now();
    in.world = to_world_view(world);
    const auto d = static_cast<uint32_t>(config_.radio_delay_frames);
    if (n >= d && !behind()) {
      if (const FrameMembers* members = members_.find(n - d)) {
        comms::SenderMask senders = members->team_messages();
        const auto missing = delivery_.wait_for(n - d, senders, std::chrono::milliseconds(config_.frame_timeout_ms),
                                                [] { return runtime::shutdown_requested(); });
        if (missing != 0) {
          spdlog::warn("frame {}: team messages of frame {} from sender mask {:#x} not in within {} ms", n, n - d,
                       missing, config_.frame_timeout_ms);
        }
      }
    }
    const auto senders_of = [this](uint32_t frame) -> std::optional<comms::SenderMask> {
      const FrameMembers* members = members_.find(frame);
      if (!members) return std::nullopt;
      return members->team_messages();
    };
    for (const auto& heard : delivery_.take_for_step(
             n, [](uint32_t) { return nullptr; }, senders_of)) {
      if (auto message = to_heard_message(heard.sample)) in.team_messages.push_back(std::move(*message));
    }
    const ControllerOutput out = controller_.step(in);
    send(out);
    if (out.state_changed || !state_frame_ || n >= *state_frame_ + kStateEveryFrames) {
      if (state_writer_.write(to_game_state(controller_.status(), header(), true))) state_frame_ = n;
      ++states_published_;
    }
    control_writer_.write(frame_done(++control_revision_, header(), state_frame_.value_or(0), net_revision_));
    answered_ = n;
    if (out.status_changed) status_dirty_ = true;
  }

  // Who the simulator went on without in the frame `now` describes, against the frame before.
  static std::optional<FrameDropouts> dropouts(const std::optional<FrameMembers>& before, const FrameMembers& now) {
    if (!before || !now.known()) return std::nullopt;
    FrameDropouts out;
    out.frame = now.frame();
    out.answered = now.commands();
    for (int slot = 0; slot < kRobotSlots; ++slot) {
      const unsigned bit = 1u << slot;
      if ((before->commands() & bit) != 0 && (now.commands() & bit) == 0) out.robots.push_back(slot);
    }
    out.controller = before->controller() && !now.controller();
    return out;
  }

  // Lock-step, before the first answer: every robot's team messages, the simulator and every
  // reader of gc/state are matched, so nothing of the first frames is sent before it is heard.
  void wait_until_connected() {
    size_t robots = 0;
    for (const auto& team : config_.teams) robots += static_cast<size_t>(team.robots);
    const auto deadline = Clock::now() + std::chrono::milliseconds(config_.startup_timeout_ms);
    auto connected = [&] {
      return team_messages_.matched_writers() >= robots && state_writer_.matched_readers() >= robots + 1 &&
             control_writer_.matched_readers() > 0;
    };
    while (!connected() && Clock::now() < deadline && !runtime::shutdown_requested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (!connected()) {
      spdlog::warn(
          "answering the first frame before every robot and the simulator are matched: team writers {} of "
          "{}, game state readers {} of {}, sim/control readers {}",
          team_messages_.matched_writers(), robots, state_writer_.matched_readers(), robots + 1,
          control_writer_.matched_readers());
    }
  }

  ControllerInput console_input() {
    ControllerInput in;
    if (console_) {
      for (auto& line : console_->take_lines()) {
        in.console_lines.push_back({std::move(line.text), line.overlong, runtime::LineReader::kLineLimit});
      }
      in.console_ended = console_->ended();
    }
    return in;
  }

  ControllerInput input() {
    ControllerInput in = console_input();
    in.now = Clock::now();
    std::vector<TeamMessage> messages;
    {
      const std::lock_guard lock(inbox_mutex_);
      messages.swap(messages_in_);
    }
    for (const auto& message : messages) {
      if (auto heard = to_heard_message(message)) in.team_messages.push_back(std::move(*heard));
    }
    if (auto world = take_world()) in.world = to_world_view(*world);
    return in;
  }

  void send(const ControllerOutput& out) {
    // The launcher keeps the last status of a controller it kills, and results.json adds up every
    // instance of the match: so it is written, whole, before this controller asks for its own kill.
    const bool own_kill = std::any_of(out.events.begin(), out.events.end(), [](const ControllerEvent& event) {
      return event.process && event.process->target.kind == script::ProcessTarget::Kind::Controller &&
             event.process->kind != game_controller::ProcessRequest::Kind::Stall;
    });
    if (own_kill) write_status();
    for (const auto& event : out.events) event_writer_.write(to_game_event(event, header()));
    for (const auto& request : out.sim_requests) {
      control_writer_.write(to_sim_control(request, ++control_revision_, header()));
    }
    for (const auto& plan : out.net_faults) {
      if (faults_writer_.write(plan)) net_revision_ = plan.revision();
    }
    for (const auto& answer : out.console_answers) std::cout << answer << std::endl;
    for (const auto& error : out.console_errors) std::cerr << error << std::endl;
  }

  // DDS threads. Lock-step: every world frame in order, and team messages by their frame. Real
  // time: the newest ground truth, and the team messages since the last step.
  void on_world(const WorldState& world) {
    if (lockstep_) {
      {
        const std::lock_guard lock(world_mutex_);
        worlds_.push_back(world);
      }
      world_arrived_.notify_one();
      return;
    }
    frame_ = world.header().frame();
    std::lock_guard lock(world_mutex_);
    latest_world_ = world;
  }

  void on_team_message(const TeamMessage& message) {
    {
      const std::lock_guard lock(inbox_mutex_);
      ++heard_[runtime::agent_name(message.team() == 0 ? league::Team::Blue : league::Team::Red, message.player())];
      if (!lockstep_) messages_in_.push_back(message);
    }
    if (lockstep_ && league::is_player(message.player()) && message.team() < 2) {
      delivery_.add(message.header().frame(), league::slot_of(message.team(), message.player()), message);
    }
  }

  // Frames queued behind the one being judged: the controller is behind the simulator (it was
  // not waited for) and takes what is there rather than wait on every old frame.
  bool behind() {
    const std::lock_guard lock(world_mutex_);
    return !worlds_.empty();
  }

  std::optional<WorldState> next_world(std::chrono::milliseconds timeout) {
    std::unique_lock lock(world_mutex_);
    if (!world_arrived_.wait_for(lock, timeout, [&] { return !worlds_.empty(); })) return std::nullopt;
    WorldState world = std::move(worlds_.front());
    worlds_.pop_front();
    return world;
  }

  std::optional<WorldState> take_world() {
    std::lock_guard lock(world_mutex_);
    std::optional<WorldState> world;
    world.swap(latest_world_);
    return world;
  }

  Header header() const {
    Header h;
    h.frame(frame_.load());
    h.sender().kind(PROCESS_GAME_CONTROLLER);
    return h;
  }

  void publish_state() {
    state_writer_.write(to_game_state(controller_.status(), header()));
    ++states_published_;
    broadcaster_.send(to_gc_packet(controller_.status()));
  }

  void write_status(bool last = false) {
    status_dirty_ = false;
    last_status_ = Clock::now();
    nlohmann::json fields = controller_.status_json();
    fields["process"] = runtime::kGameControllerName;
    fields["states_published"] = states_published_;
    fields["rgme_packets_sent"] = broadcaster_.packets_sent();
    fields["peers_alive"] = participant_.alive_peers();
    fields["peers_missing"] = participant_.missing_peers(expected_peers_);
    fields["peers_lost"] = participant_.lost_peers();
    fields["memory"] = runtime::memory_usage();
    fields["faults"] = runtime::fault_status(participant_);
    fields["match"] = runtime::match_status(participant_);
    fields["rejected"] = runtime::rejected_status(
        {{world_.topic(), &world_.counters()}, {team_messages_.topic(), &team_messages_.counters()}});
    {
      const std::lock_guard lock(inbox_mutex_);
      fields["team_messages_heard"] = heard_;
    }
    if (lockstep_) {
      const auto counters = delivery_.counters();
      fields["frame_delivery"] = {{"answered", answered_ ? nlohmann::json(*answered_) : nlohmann::json()},
                                  {"team_messages_used", counters.passed},
                                  {"late", counters.late},
                                  {"stale", counters.stale}};
    }
    fields["team_messages_rejected"] = team_messages_.counters().rejected.load();
    status_file_.write(fields, last);
  }

  runtime::MatchConfig config_;
  runtime::StatusFile status_file_;
  Controller controller_;
  GcBroadcaster broadcaster_;
  // Declared before the DDS entities: their callbacks use these, so these must outlive them.
  bool lockstep_;
  std::mutex world_mutex_;  // guards the two below
  std::optional<WorldState> latest_world_;
  std::deque<WorldState> worlds_;  // lock-step: every frame, in order
  std::condition_variable world_arrived_;
  std::mutex inbox_mutex_;  // guards the two below
  std::vector<TeamMessage> messages_in_;
  std::map<std::string, uint64_t> heard_;
  comms::FrameDelivery<TeamMessage> delivery_;  // lock-step
  std::atomic<uint32_t> frame_{0};
  std::atomic<bool> status_dirty_{true};
  comms::Participant participant_;
  comms::Participant monitor_participant_;  // team messages only (kGameControllerMonitorName)
  comms::Writer<GameState> state_writer_;
  comms::Writer<GameEvent> event_writer_;
  comms::Reader<WorldState> world_;
  comms::Reader<TeamMessage> team_messages_;  // on monitor_participant_, both partitions
  comms::Writer<NetFaults> faults_writer_;
  comms::Writer<SimControl> control_writer_;
  std::optional<runtime::LineReader> console_;
  uint64_t states_published_ = 0;
  uint32_t control_revision_ = 0;
  uint32_t net_revision_ = 0;  // of the last net/faults plan sent
  comms::MembersLog members_;
  std::optional<uint32_t> answered_;     // lock-step: the last world frame answered
  std::optional<uint32_t> state_frame_;  // lock-step: the frame stamp of the last gc/state sent
  bool console_ended_ = false;
  std::vector<std::string> expected_peers_ = runtime::peers_of(config_, runtime::kGameControllerName);
  Clock::time_point last_status_;
};

}  // namespace

// Only CLI11 setup errors and allocation can escape here; std::terminate with its message is
// the right end for both. NOLINTNEXTLINE(bugprone-exception-escape)
int main(int argc, char** argv) {
  CLI::App app{"game_controller: the 2005 referee of a fourlegs match"};
  runtime::ShellOptions options;
  runtime::add_shell_options(app, options);
  std::string journal_path;
  auto* journal_option = app.add_option(
      "--journal", journal_path, "append every change of the game here; on start, replay it and go on with that game");
  bool resume = false;
  app.add_flag("--resume", resume,
               "this is a restart: go on with the game in the journal, and fail if it holds none (the launcher "
               "gives this on every restart)")
      ->needs(journal_option);
  std::string script_path;
  app.add_option("--script", script_path,
                 "run this script (docs/scripts.md); a script that does not parse is reported and nothing runs");
  bool console = false;
  app.add_flag("--console", console,
               "read script commands from stdin during the match (on anyway when stdin is a terminal)");
  int script_exit = 0;
  const int code = runtime::run_shell(
      app, options, argc, argv, [] { return std::string(runtime::kGameControllerName); },
      [&](const runtime::MatchConfig& config) {
        ControllerOptions controller;
        controller.rules = rules_config(config);
        controller.seed = config.seed;
        controller.first_net_revision = first_revision_from_clock();
        controller.journal_path = journal_path;
        controller.resume = resume;
        controller.console = console || ::isatty(STDIN_FILENO) == 1;
        controller.realtime = config.clock == comms::ClockMode::Realtime;
        if (!script_path.empty()) {
          auto loaded = load_script(script_path);
          if (auto* errors = std::get_if<std::vector<std::string>>(&loaded)) {
            for (const auto& error : *errors) std::cerr << "game_controller: " << error << "\n";
            script_exit = 2;
            return;
          }
          controller.script = std::get<LoadedScript>(std::move(loaded));
        }
        // Two participants (referee and monitor) in one process: no intraprocess delivery between
        // them (comms::route_intraprocess_through_transport says why).
        comms::route_intraprocess_through_transport();
        const bool with_console = controller.console;
        GameControllerShell shell(config, options.status_file, std::move(controller));
        if (with_console) shell.start_console();
        shell.run();
      });
  return code != 0 ? code : script_exit;
}
