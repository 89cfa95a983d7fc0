// game_controller: the referee's process shell. The game itself (rules, script, console, net
// plan, journal, statistics) is the Controller (controller.hpp); this shell hears sim/world and
// team/message on DDS, feeds them to Controller::step with the console's lines, and sends what
// comes out: gc/event, sim/control, net/faults, gc/state (2 Hz and on every change) and the 2005
// RGme packet on UDP 127.0.0.1:3838. It writes the status file (every 500 ms and on news).
//
// The console (--console, or stdin is a terminal): one command per line on stdin, run at once by
// the Controller; a bad line is reported on stderr (console:LINE:COLUMN: message) and as
// gc/event EVENT_CONSOLE; end of input ends the console, never the match.

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/game_controller/bridge.hpp>
#include <fourlegs/game_controller/controller.hpp>
#include <fourlegs/game_controller/controller_idl.hpp>
#include <fourlegs/runtime/input_reader.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/runtime/shutdown.hpp>

#include <spdlog/spdlog.h>

#include <unistd.h>

#include <iostream>
#include <map>
#include <mutex>

namespace {

using namespace fourlegs;
using namespace fourlegs::game_controller;
using Clock = std::chrono::steady_clock;

constexpr auto kBroadcastPeriod = std::chrono::milliseconds(500);  // gc/state at 2 Hz
constexpr auto kLoopPeriod = std::chrono::milliseconds(10);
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
        participant_(runtime::participant_options(config, runtime::kGameControllerName)),
        monitor_participant_(runtime::participant_options(config, runtime::kGameControllerMonitorName)),
        state_writer_(participant_),
        event_writer_(participant_),
        world_(participant_, {.clock = config.clock}, [this](const WorldState& w) { on_world(w); }),
        team_messages_(monitor_participant_),
        faults_writer_(monitor_participant_),
        control_writer_(participant_) {
    runtime::watch_peers(participant_, status_dirty_);
  }

  void start_console() { console_.emplace(STDIN_FILENO); }

  void run() {
    publish_state();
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
    controller_.finish();
    write_status(true);
  }

 private:
  ControllerInput input() {
    ControllerInput in;
    in.now = Clock::now();
    for (const auto& message : team_messages_.take_all()) {
      ++heard_[runtime::agent_name(message.team() == 0 ? league::Team::Blue : league::Team::Red, message.player())];
      if (auto heard = to_heard_message(message)) in.team_messages.push_back(std::move(*heard));
    }
    if (auto world = take_world()) in.world = to_world_view(*world);
    if (console_) {
      for (auto& line : console_->take_lines()) in.console_lines.push_back({std::move(line.text), line.overlong});
      in.console_ended = console_->ended();
    }
    return in;
  }

  void send(const ControllerOutput& out) {
    for (const auto& event : out.events) event_writer_.write(to_game_event(event, header()));
    for (const auto& request : out.sim_requests) {
      control_writer_.write(to_sim_control(request, ++control_revision_, header()));
    }
    for (const auto& plan : out.net_faults) faults_writer_.write(plan);
    for (const auto& answer : out.console_answers) std::cout << answer << std::endl;
    for (const auto& error : out.console_errors) std::cerr << error << std::endl;
  }

  // DDS thread: keep the newest ground truth; the main loop judges it.
  void on_world(const WorldState& world) {
    frame_ = world.header().frame();
    std::lock_guard lock(world_mutex_);
    latest_world_ = world;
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
    fields["team_messages_heard"] = heard_;
    fields["team_messages_rejected"] = team_messages_.counters().rejected.load();
    status_file_.write(fields, last);
  }

  runtime::MatchConfig config_;
  runtime::StatusFile status_file_;
  Controller controller_;
  GcBroadcaster broadcaster_;
  // Declared before the DDS entities: their callbacks use these, so these must outlive them.
  std::mutex world_mutex_;
  std::optional<WorldState> latest_world_;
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
  std::map<std::string, uint64_t> heard_;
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
  app.add_option("--journal", journal_path,
                 "append every change of the game here; on start, replay it and go on with that game");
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
        controller.console = console || ::isatty(STDIN_FILENO) == 1;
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
