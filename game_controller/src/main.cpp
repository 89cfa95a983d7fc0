// game_controller: the referee. It runs the 2005 rules of rules.hpp on the simulator's ground
// truth, publishes gc/state (2 Hz and on every change) and gc/event (every decision), sends
// the referee's hands to the simulator on sim/control, journals every change so that a
// restarted controller goes on with the same game, and broadcasts the 2005 RGme packet on
// UDP 127.0.0.1:3838. With --script FILE it runs a script (script_runner.hpp): referee
// commands on the referee, checks against the game state and the team messages; results go out
// as gc/event EVENT_SCRIPT and into the status file. Every script line that is done is
// journaled with the state it left, so a restarted controller skips what already ran.
//
// The commands it cannot carry out itself are announced for the launcher, whose text is the
// command in script syntax (parse_timed_command reads it back): kill and restart as
// EVENT_ROBOT_KILL / EVENT_ROBOT_RESTART (team and player set for a robot, team 255 for the
// controller and the simulator), `stall sim D` as EVENT_SCRIPT. Net faults change the plan in
// force (net_plan.hpp), published on net/faults, and are announced as EVENT_SCRIPT "net: ...".
//
// The console (--console, or stdin is a terminal): one command per line on stdin, parsed with
// parse_command and run at once by a second ScriptRunner, the same executor as the script. A
// bad line is reported (console:LINE:COLUMN: message, on stderr and as EVENT_SCRIPT) and counted;
// end of input ends the console, never the match. stdin is read with poll() in short slices,
// so SIGINT/SIGTERM end the process as fast as without a console.

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/game_controller/bridge.hpp>
#include <fourlegs/game_controller/net_plan.hpp>
#include <fourlegs/game_controller/script_runner.hpp>
#include <fourlegs/game_controller/stall_watch.hpp>
#include <fourlegs/game_controller/team_statistics.hpp>
#include <fourlegs/league/roles.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/runtime/shutdown.hpp>

#include <spdlog/spdlog.h>

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <type_traits>
#include <variant>

namespace {

using namespace fourlegs;
using namespace fourlegs::game_controller;
using Clock = std::chrono::steady_clock;

constexpr auto kBroadcastPeriod = std::chrono::milliseconds(500);  // gc/state at 2 Hz
constexpr auto kLoopPeriod = std::chrono::milliseconds(10);
constexpr auto kStatusPeriod = std::chrono::milliseconds(500);
constexpr uint8_t kNobody = 255;
constexpr size_t kReasonLimit = 256;          // string<256> in game_event.idl
constexpr int kConsolePollMs = 50;            // how long the console thread waits on stdin per slice
constexpr size_t kConsoleLineLimit = 4096;    // a longer line is cut and reported, not buffered forever
constexpr uint64_t kSimRestartJumpMs = 1000;  // simulator time this far back is a restarted simulator
constexpr uint64_t kSimFramePeriodMs = 33;    // what a restarted simulator's first frame counts for
constexpr double kStallNearRobotCm = 100.0;   // a stall's log line names the robots this near the ball
// After announcing `kill controller` the script waits this long for the launcher's kill -9; a
// controller run without a launcher then goes on with the script.
constexpr auto kOwnKillWait = std::chrono::seconds(5);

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

std::optional<int> slot_of(uint8_t team, uint8_t player) {
  if (team > 1 || !league::is_player(player)) return std::nullopt;
  return league::slot_of(team, player);
}

WorldView to_world_view(const WorldState& world) {
  WorldView view;
  view.sim_time_ms = world.sim_time_ms();
  view.ball_cm = {world.ball().x_cm(), world.ball().y_cm()};
  view.ball_z_cm = world.ball().z_cm();
  for (size_t slot = 0; slot < view.robots.size(); ++slot) {
    const auto& truth = world.robots()[slot];
    view.robots[slot].active = truth.active();
    view.robots[slot].pose = {truth.pose().x_cm(), truth.pose().y_cm(), truth.pose().heading_deg()};
  }
  view.last_touch_slot = slot_of(world.last_touch_team(), world.last_touch_player());
  view.holder_slot = slot_of(world.holder_team(), world.holder_player());
  view.holding_ms = world.holding_ms();
  return view;
}

GameEventKind event_kind(Decision::Kind kind) {
  switch (kind) {
    case Decision::StateChange: return EVENT_STATE_CHANGE;
    case Decision::Goal: return EVENT_GOAL;
    case Decision::BallOut: return EVENT_BALL_OUT;
    case Decision::Penalty: return EVENT_PENALTY;
    case Decision::Unpenalise: return EVENT_UNPENALISE;
    case Decision::Formation: return EVENT_FORMATION;
    case Decision::KickOff: return EVENT_KICK_OFF;
    case Decision::BallPlaced: return EVENT_BALL_PLACED;
  }
  return EVENT_SCRIPT;
}

struct LoadedScript {
  script::Script script;
  std::string id;  // CRC-32 of the text: which script the journal's script records belong to
};

std::string hex_id(uint32_t value) {
  char text[9];
  std::snprintf(text, sizeof text, "%08x", value);
  return text;
}

// Reads and parses a script; on failure prints every error on stderr and returns nothing.
std::optional<LoadedScript> load_script(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    std::cerr << "game_controller: cannot read script " << path << "\n";
    return std::nullopt;
  }
  std::ostringstream text;
  text << file.rdbuf();
  auto parsed = script::parse_script(text.str(), path);
  if (auto* errors = std::get_if<std::vector<script::ParseError>>(&parsed)) {
    for (const auto& error : *errors) std::cerr << error.to_string() << "\n";
    return std::nullopt;
  }
  return LoadedScript{std::get<script::Script>(std::move(parsed)), hex_id(crc32(text.str()))};
}

// Reads stdin on its own thread, in slices of kConsolePollMs so that it never holds up a
// shutdown, and hands whole lines to the main loop.
class ConsoleReader {
 public:
  // A console that is on because stdin is a terminal must not stop the process when it runs in
  // the background: reading then fails (EIO) instead of raising SIGTTIN, and the console ends.
  ConsoleReader() {
    std::signal(SIGTTIN, SIG_IGN);
    thread_ = std::thread([this] { read_loop(); });
  }
  ~ConsoleReader() {
    stop_ = true;
    thread_.join();
  }
  ConsoleReader(const ConsoleReader&) = delete;
  ConsoleReader& operator=(const ConsoleReader&) = delete;

  std::vector<std::string> take_lines() {
    std::lock_guard lock(mutex_);
    std::vector<std::string> lines(lines_.begin(), lines_.end());
    lines_.clear();
    return lines;
  }
  bool ended() const { return ended_; }

 private:
  void read_loop() {
    std::string partial;
    char chunk[1024];
    while (!stop_ && !runtime::shutdown_requested()) {
      pollfd fd{STDIN_FILENO, POLLIN, 0};
      const int ready = ::poll(&fd, 1, kConsolePollMs);
      if (ready < 0 && errno == EINTR) continue;
      if (ready < 0) break;
      if (ready == 0) continue;
      const ssize_t n = ::read(STDIN_FILENO, chunk, sizeof chunk);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n <= 0) break;  // end of input (or an unreadable stdin): the console ends, the match goes on
      partial.append(chunk, static_cast<size_t>(n));
      size_t newline;
      while ((newline = partial.find('\n')) != std::string::npos) {
        push(partial.substr(0, newline));
        partial.erase(0, newline + 1);
      }
      if (partial.size() > kConsoleLineLimit) {
        push(std::move(partial));
        partial.clear();
      }
    }
    if (!partial.empty()) push(std::move(partial));
    ended_ = true;
  }

  void push(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::lock_guard lock(mutex_);
    lines_.push_back(std::move(line));
  }

  std::mutex mutex_;
  std::deque<std::string> lines_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> ended_{false};
  std::thread thread_;
};

bool blank_or_comment(const std::string& line) {
  const size_t first = line.find_first_not_of(" \t");
  return first == std::string::npos || line[first] == '#';
}

static_assert(kGameStateNotHeard == GAME_STATE_NOT_HEARD, "the executor and the IDL agree on 'not heard'");

class GameController {
 public:
  GameController(const runtime::MatchConfig& config, const std::string& status_file, const std::string& journal_path,
                 std::optional<LoadedScript> script, bool console)
      : config_(config),
        status_file_(status_file),
        referee_(rules_config(config)),
        participant_(runtime::participant_options(config, runtime::kGameControllerName)),
        monitor_participant_(runtime::participant_options(config, runtime::kGameControllerMonitorName)),
        state_writer_(participant_),
        event_writer_(participant_),
        world_(participant_, {.clock = *comms::parse_clock_mode(config.clock)},
               [this](const WorldState& w) { on_world(w); }),
        team_messages_(monitor_participant_),
        faults_writer_(monitor_participant_),
        control_writer_(participant_) {
    if (script) {
      spdlog::info("running script {} ({} commands)", script->script.file, script->script.commands.size());
      script_id_ = script->id;
      runner_.emplace(std::move(script->script));
    }
    if (!journal_path.empty()) open_journal(journal_path);
    if (console) {
      console_runner_.emplace(script::Script{"console", {}});
      console_.emplace();
      spdlog::info("console: type script commands on stdin (docs/scripts.md)");
    }
    runtime::watch_peers(participant_, status_dirty_);
  }

  void run() {
    publish_state();
    auto last_broadcast = Clock::now();
    while (!runtime::wait_for_shutdown(kLoopPeriod)) {
      for (const auto& message : team_messages_.take_all()) {
        ++heard_[runtime::agent_name(message.team() == 0 ? "blue" : "red", message.player())];
        if (auto slot = slot_of(message.team(), message.player())) {
          const TeamMessageView view{.role = message.role(),
                                     .has_lost_ball = message.has_lost_ball(),
                                     .wireless_down = message.wireless_down(),
                                     .missing_players = message.missing_players(),
                                     .game_state = message.game_state()};
          const auto& shared = message.self().pose();
          const league::Pose believed{shared.x_cm(), shared.y_cm(), shared.heading_deg()};
          newest_messages_[static_cast<size_t>(*slot)] = HeardMessage{
              view, sim_time_ms_.value_or(0),
              league::team_to_world(believed, message.team() == 0 ? league::Team::Blue : league::Team::Red),
              message.activity().to_string()};
        }
      }
      const uint32_t revision_before = referee_.status().revision;
      const uint32_t secs_before = referee_.status().secs_remaining;
      if (auto world = take_world()) {
        const std::optional<uint64_t> previous_sim_ms = sim_time_ms_;
        sim_time_ms_ = monotonic_sim_time(world->sim_time_ms());
        WorldView view = to_world_view(*world);
        view.sim_time_ms = *sim_time_ms_;
        const Phase phase_before = referee_.status().phase;
        for (const auto& decision : referee_.update(view)) announce(decision);
        if (previous_sim_ms && *sim_time_ms_ > *previous_sim_ms) {
          const uint64_t dt_ms = *sim_time_ms_ - *previous_sim_ms;
          team_statistics_.add_play(observe(), phase_before, dt_ms);
          watch_stalls(view, phase_before, dt_ms);
        }
        send_sim_requests();
      }
      read_console();
      step_script();
      step_console();
      const auto& status = referee_.status();
      const bool changed = status.revision != revision_before;
      const bool second_passed = status.secs_remaining != secs_before;
      // Every decision and every second of game time: a restart loses at most a second.
      if (changed || second_passed) journal_state();
      if (changed || second_passed || Clock::now() - last_broadcast >= kBroadcastPeriod) {
        publish_state();
        last_broadcast = Clock::now();
      }
      if (status_dirty_ || Clock::now() - last_status_ >= kStatusPeriod) write_status();
    }
    journal_state();
    write_status();
  }

 private:
  // A restarted simulator starts its clock at 0 again; the game, the script and the ages of team
  // messages go on from where they were.
  uint64_t monotonic_sim_time(uint64_t raw_ms) {
    if (last_raw_sim_ms_ && raw_ms + kSimRestartJumpMs < *last_raw_sim_ms_) {
      sim_offset_ms_ += *last_raw_sim_ms_ - raw_ms + kSimFramePeriodMs;
      spdlog::warn("simulator time went back from {} ms to {} ms: a restarted simulator; game time goes on",
                   *last_raw_sim_ms_, raw_ms);
    }
    last_raw_sim_ms_ = raw_ms;
    return raw_ms + sim_offset_ms_;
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

  // A restarted controller replays its journal and goes on with the same game; a damaged
  // tail is reported (log, gc/event, status) and moved aside by Journal::open.
  void open_journal(const std::string& path) {
    journal_.emplace(Journal::open(path));
    const auto& replayed = journal_->replayed();
    if (replayed.damage) {
      journal_damage_ = *replayed.damage;
      spdlog::error("journal {} is damaged ({} lines): {}; the damaged file was moved to {}", path,
                    replayed.damaged_lines, *replayed.damage,
                    journal_->moved_aside() ? journal_->moved_aside()->string() : std::string("(nowhere)"));
    }
    if (runner_) {
      std::vector<DoneLine> done;
      size_t other_script = 0;
      for (const auto& record : replayed.script_lines) {
        if (record.script == script_id_) {
          done.push_back(DoneLine{record.line, record.results});
        } else {
          ++other_script;
        }
      }
      if (other_script > 0) {
        spdlog::warn("journal {} holds {} lines of another script; they are not skipped in this one", path,
                     other_script);
      }
      if (!done.empty()) {
        spdlog::info("script: {} lines already ran before the restart; going on after them", done.size());
        script_lines_resumed_ = done.size();
        runner_->resume(done);
      }
    }
    if (replayed.state) {
      referee_.restore(to_referee_snapshot(*replayed.state, referee_.config()));
      resumed_ = true;
      const auto& status = referee_.status();
      spdlog::info("resumed from journal {}: {} {} half, blue {} - {} red, {} s remaining", path,
                   phase_name(status.phase), status.first_half ? "first" : "second", status.score[0], status.score[1],
                   status.secs_remaining);
    }
    announce_journal();
  }

  void announce_journal() {
    if (!resumed_ && journal_damage_.empty()) return;
    GameEvent event;
    event.header(header());
    event.revision(referee_.status().revision);
    event.game_time_ms(static_cast<uint32_t>(referee_.status().game_time_ms));
    event.kind(EVENT_JOURNAL);
    event.team(kNobody);
    const std::string reason =
        journal_damage_.empty() ? "resumed from the journal" : "journal damaged: " + journal_damage_;
    event.reason(reason.substr(0, kReasonLimit));
    event_writer_.write(event);
  }

  void journal_state() {
    if (!journal_) return;
    try {
      journal_->append_state(to_journal_state(referee_.snapshot()), referee_.status().game_time_ms);
    } catch (const std::exception& e) {
      ++journal_failures_;
      spdlog::error("journal: {}", e.what());
    }
  }

  // The script runs on simulator time, so it starts with the first world frame. A team
  // message's age is simulator time since the frame it arrived with.
  ScriptObservation observe() const {
    ScriptObservation observation;
    observation.status = &referee_.status();
    for (size_t slot = 0; slot < newest_messages_.size(); ++slot) {
      const auto& heard = newest_messages_[slot];
      if (!heard) continue;
      const uint64_t age = *sim_time_ms_ >= heard->arrival_sim_ms ? *sim_time_ms_ - heard->arrival_sim_ms : 0;
      observation.team_messages[slot] = heard->view;
      observation.team_messages[slot]->age_ms = age;
    }
    return observation;
  }

  void step_script() {
    if (!runner_ || !sim_time_ms_ || runner_->finished()) return;
    if (own_kill_announced_) {
      if (Clock::now() - *own_kill_announced_ < kOwnKillWait) return;
      spdlog::warn("script: nobody carried out 'kill controller' within {} s (no launcher?); going on",
                   std::chrono::duration_cast<std::chrono::seconds>(kOwnKillWait).count());
      own_kill_announced_.reset();
    }
    runner_->step(referee_.status().game_time_ms, *sim_time_ms_, referee_, observe());
    for (const auto& decision : referee_.take_decisions()) announce(decision);
    send_sim_requests();
    // Journaled before anything goes to the launcher: a kill of this controller follows at once.
    journal_script_lines(runner_->take_done_lines());
    bool reported = carry_out(runner_->take_outside_actions(), "script");
    for (const auto& result : runner_->take_new_results()) {
      reported = true;
      if (result.rfind("FAIL", 0) == 0) {
        spdlog::warn("script: {}", result);
      } else {
        spdlog::info("script: {}", result);
      }
      announce_script(result);
    }
    if (runner_->finished()) {  // not finished on entry: this is the step that ended it
      reported = true;
      const std::string summary = runner_->failed() ? "script finished: FAILED" : "script finished: passed";
      spdlog::info("{}", summary);
      announce_script(summary);
    }
    if (reported) status_dirty_ = true;
  }

  void journal_script_lines(const std::vector<DoneLine>& done) {
    if (!journal_ || done.empty()) return;
    std::vector<JournalScriptLine> records;
    for (const auto& line : done) records.push_back(JournalScriptLine{script_id_, line.line, line.results});
    try {
      journal_->append_script_lines(to_journal_state(referee_.snapshot()), records, referee_.status().game_time_ms);
    } catch (const std::exception& e) {
      ++journal_failures_;
      spdlog::error("journal: {}", e.what());
    }
  }

  // Kill, restart and stall go to the launcher; net faults go out on net/faults. Returns
  // whether there was anything.
  bool carry_out(const std::vector<OutsideAction>& actions, const char* source) {
    for (const auto& action : actions) {
      spdlog::info("{} line {}: {} (for the launcher)", source, action.line, action.text);
      if (action.kind == OutsideAction::Kind::Kill || action.kind == OutsideAction::Kind::Restart) {
        announce_process(action);
        if (action.kind == OutsideAction::Kind::Kill && action.target &&
            action.target->kind == script::ProcessTarget::Kind::Controller) {
          own_kill_announced_ = Clock::now();
        }
      } else if (action.kind == OutsideAction::Kind::Stall) {
        announce_script(action.text);
      } else {
        apply_net(action);
      }
    }
    return !actions.empty();
  }

  // A `net` command: the plan in force changes and goes out on net/faults, where every
  // participant of a match with match.fault_injection applies it beneath DDS.
  void apply_net(const OutsideAction& action) {
    const auto parsed = script::parse_command(action.text);
    const auto* command = std::get_if<script::Command>(&parsed);
    std::optional<std::string> error;
    bool is_net = true;
    if (command) {
      error = std::visit(
          [&](const auto& c) -> std::optional<std::string> {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, script::NetLoss> || std::is_same_v<T, script::NetDuplicate> ||
                          std::is_same_v<T, script::NetDelay> || std::is_same_v<T, script::NetPartition> ||
                          std::is_same_v<T, script::NetHeal>) {
              return net_plan_.apply(c);
            } else {
              is_net = false;
              return std::nullopt;
            }
          },
          *command);
    }
    if (!command || !is_net) error = "not a net command";
    if (error) {
      ++net_errors_;
      spdlog::error("line {}: {}: {}", action.line, action.text, *error);
      announce_script("FAIL net line " + std::to_string(action.line) + ": " + *error);
      return;
    }
    faults_writer_.write(net_plan_.message());
    spdlog::info("net/faults revision {}: {} link rules", net_plan_.revision(), net_plan_.links().size());
    announce_script("net: " + action.text);
  }

  void announce_process(const OutsideAction& action) {
    GameEvent event;
    event.header(header());
    event.revision(referee_.status().revision);
    event.game_time_ms(static_cast<uint32_t>(referee_.status().game_time_ms));
    event.kind(action.kind == OutsideAction::Kind::Kill ? EVENT_ROBOT_KILL : EVENT_ROBOT_RESTART);
    event.team(kNobody);
    if (action.target && action.target->kind == script::ProcessTarget::Kind::Robot) {
      event.team(static_cast<uint8_t>(action.target->robot.team));
      event.player(static_cast<uint8_t>(action.target->robot.player));
    }
    event.reason(action.text.substr(0, kReasonLimit));
    event_writer_.write(event);
  }

  void read_console() {
    if (!console_) return;
    if (console_->ended() && !console_ended_) {
      console_ended_ = true;
      status_dirty_ = true;
      spdlog::info("console: end of input; the match goes on");
    }
    for (auto& line : console_->take_lines()) {
      ++console_lines_;
      status_dirty_ = true;
      if (blank_or_comment(line)) continue;
      auto parsed = script::parse_command(line);
      if (auto* error = std::get_if<script::ParseError>(&parsed)) {
        error->file = "console";
        error->line = static_cast<int>(console_lines_);
        ++console_errors_;
        console_last_error_ = error->to_string();
        std::cerr << console_last_error_ << std::endl;
        spdlog::warn("{}", console_last_error_);
        announce_script(console_last_error_);
        continue;
      }
      auto command = std::get<script::Command>(std::move(parsed));
      spdlog::info("console line {}: {}", console_lines_, script::to_string(command));
      ++console_commands_;
      console_runner_->append(script::TimedCommand{std::nullopt, std::move(command), static_cast<int>(console_lines_)});
    }
  }

  // Console commands run through the same executor as the script, at once.
  void step_console() {
    if (!console_runner_ || !sim_time_ms_ || console_runner_->finished()) return;
    console_runner_->step(referee_.status().game_time_ms, *sim_time_ms_, referee_, observe());
    for (const auto& decision : referee_.take_decisions()) announce(decision);
    send_sim_requests();
    console_runner_->take_done_lines();  // the journal's snapshots keep what the console changed
    bool reported = carry_out(console_runner_->take_outside_actions(), "console");
    for (const auto& result : console_runner_->take_new_results()) {
      reported = true;
      std::cout << "console: " << result << std::endl;
      announce_script("console: " + result);
    }
    if (reported) status_dirty_ = true;
  }

  void announce_script(const std::string& reason) {
    GameEvent event;
    event.header(header());
    event.revision(referee_.status().revision);
    event.game_time_ms(static_cast<uint32_t>(referee_.status().game_time_ms));
    event.kind(EVENT_SCRIPT);
    event.team(kNobody);
    event.reason(reason.substr(0, kReasonLimit));
    event_writer_.write(event);
  }

  Header header() const {
    Header h;
    h.frame(frame_.load());
    h.sender().kind(PROCESS_GAME_CONTROLLER);
    return h;
  }

  // Issue 14: a ball that stays within 20 cm of one spot in PLAYING is a stall; one that passes
  // 10 s is named in the log with the robots near the ball, what they announce and do.
  void watch_stalls(const WorldView& view, Phase phase, uint64_t dt_ms) {
    const auto& status = referee_.status();
    const auto stall = stall_watch_.add(phase, status.half, view.ball_cm, dt_ms, status.game_time_ms, view.sim_time_ms);
    if (!stall) return;
    std::vector<StallRobot> near;
    for (int slot = 0; slot < kRobotSlots; ++slot) {
      const RobotView& robot = view.robots[static_cast<size_t>(slot)];
      if (!robot.active) continue;
      const double distance = league::distance_cm({robot.pose.x_cm, robot.pose.y_cm}, view.ball_cm);
      if (!(distance <= kStallNearRobotCm)) continue;
      StallRobot named{fmt::format("{} {}", slot < 4 ? "blue" : "red", slot % 4 + 1), distance, "unknown", ""};
      if (const auto& heard = newest_messages_[static_cast<size_t>(slot)]) {
        const auto role = league::role_from_code(heard->view.role);
        if (role) named.role = std::string(league::role_name(*role));
        named.activity = heard->activity;
      }
      near.push_back(std::move(named));
    }
    std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.distance_cm < b.distance_cm; });
    Stall named = *stall;
    named.robots = near;
    stall_watch_.name_robots(std::move(near));
    spdlog::warn("{}", describe_stall(named));
    status_dirty_ = true;
  }

  // For the log: the role a penalised robot last announced and where it believed it was, so a
  // reader of the log can tell which behaviour walked into a penalty, and a pose error from a
  // push.
  std::string penalised_role_note(const Decision& decision) const {
    if (decision.kind != Decision::Penalty || decision.team < 0) return {};
    const auto slot = slot_of(static_cast<uint8_t>(decision.team), static_cast<uint8_t>(decision.player));
    if (!slot || !newest_messages_[static_cast<size_t>(*slot)]) return {};
    const HeardMessage& heard = *newest_messages_[static_cast<size_t>(*slot)];
    const auto role = league::role_from_code(heard.view.role);
    return fmt::format(" (its last team message: {}, believing itself at ({:.1f}, {:.1f}))",
                       role ? league::role_name(*role) : std::string_view("unknown role"), heard.believed_world.x_cm,
                       heard.believed_world.y_cm);
  }

  void announce(const Decision& decision) {
    team_statistics_.add_decision(decision);
    spdlog::info("{}{}", decision.reason, penalised_role_note(decision));
    GameEvent event;
    event.header(header());
    event.revision(decision.revision);
    event.game_time_ms(static_cast<uint32_t>(decision.game_time_ms));
    event.kind(event_kind(decision.kind));
    event.team(decision.team < 0 ? kNobody : static_cast<uint8_t>(decision.team));
    event.player(static_cast<uint8_t>(decision.player));
    event.penalty(decision.penalty);
    event.place().x_cm(static_cast<float>(decision.place.x_cm));
    event.place().y_cm(static_cast<float>(decision.place.y_cm));
    event.place().heading_deg(static_cast<float>(decision.place.heading_deg));
    event.reason(decision.reason.substr(0, kReasonLimit));
    event_writer_.write(event);
    ++decisions_;
    if (journal_) {
      try {
        journal_->append_event(decision_kind_name(decision.kind), decision.reason, decision.game_time_ms);
      } catch (const std::exception& e) {
        ++journal_failures_;
        spdlog::error("journal: {}", e.what());
      }
    }
  }

  void send_sim_requests() {
    for (const auto& request : referee_.take_sim_requests()) {
      SimControl control;
      control.header(header());
      control.revision(++control_revision_);
      control.command(static_cast<SimCommandKind>(request.kind));
      control.team(static_cast<uint8_t>(std::max(request.team, 0)));
      control.player(static_cast<uint8_t>(request.player));
      control.place().x_cm(static_cast<float>(request.place.x_cm));
      control.place().y_cm(static_cast<float>(request.place.y_cm));
      control.place().heading_deg(static_cast<float>(request.place.heading_deg));
      control_writer_.write(control);
    }
  }

  void publish_state() {
    const auto& status = referee_.status();
    GameState state;
    state.header(header());
    state.revision(status.revision);
    state.state(static_cast<GamePhase>(status.phase));
    state.first_half(status.first_half);
    state.kick_off_team(status.kick_off_team);
    state.secs_remaining(status.secs_remaining);
    state.drop_in_team(status.drop_in_team);
    state.drop_in_time(status.drop_in_time);
    state.game_time_ms(static_cast<uint32_t>(status.game_time_ms));
    for (uint8_t colour = 0; colour < 2; ++colour) {
      auto& team = state.teams()[colour];
      team.team_colour(colour);
      team.team_number(colour + 1);
      team.score(status.score[colour]);
      team.formation(status.formation[colour]);
      for (size_t player = 0; player < 4; ++player) {
        team.players()[player].penalty(static_cast<uint16_t>(status.players[colour][player].penalty));
        team.players()[player].secs_till_unpenalised(status.players[colour][player].secs_till_unpenalised);
      }
    }
    state_writer_.write(state);
    ++states_published_;
    broadcaster_.send(to_gc_packet(status));
  }

  void write_status() {
    status_dirty_ = false;
    last_status_ = Clock::now();
    const auto& status = referee_.status();
    nlohmann::json fields = {
        {"process", runtime::kGameControllerName},
        {"state", phase_name(status.phase)},
        {"first_half", status.first_half},
        {"secs_remaining", status.secs_remaining},
        {"score", {{"blue", status.score[0]}, {"red", status.score[1]}}},
        {"revision", status.revision},
        {"decisions", decisions_},
        {"resumed_from_journal", resumed_},
        {"journal_damage", journal_damage_},
        {"journal_failures", journal_failures_},
        {"ignored_world_inputs", referee_.ignored_inputs()},
        {"states_published", states_published_},
        {"rgme_packets_sent", broadcaster_.packets_sent()},
        {"peers_alive", participant_.alive_peers()},
        {"peers_missing", participant_.missing_peers(expected_peers_)},
        {"peers_lost", participant_.lost_peers()},
        {"memory", runtime::memory_usage()},
        {"faults", runtime::fault_status(participant_)},
        {"team_statistics", team_statistics_.to_json()},
        {"stalls", stall_watch_.to_json()},
        {"net_faults",
         {{"revision", net_plan_.revision()}, {"links", net_plan_.links().size()}, {"errors", net_errors_}}},
        {"team_messages_heard", heard_},
        {"team_messages_rejected", team_messages_.counters().rejected.load()},
    };
    if (runner_) {
      fields["script"] = {{"finished", runner_->finished()},
                          {"failed", runner_->failed()},
                          {"results", runner_->results()},
                          {"lines_resumed_from_journal", script_lines_resumed_}};
    }
    if (console_runner_) {
      fields["console"] = {{"lines", console_lines_},        {"commands", console_commands_},
                           {"errors", console_errors_},      {"last_error", console_last_error_},
                           {"end_of_input", console_ended_}, {"results", console_runner_->results()}};
    }
    runtime::write_status_file(status_file_, fields);
  }

  runtime::MatchConfig config_;
  std::string status_file_;
  Referee referee_;
  std::optional<Journal> journal_;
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
  NetPlan net_plan_{first_revision_from_clock(), config_.seed};
  TeamStatistics team_statistics_;
  StallWatch stall_watch_;
  uint64_t net_errors_ = 0;
  comms::Writer<SimControl> control_writer_;
  bool resumed_ = false;
  std::string journal_damage_;
  uint64_t journal_failures_ = 0;
  uint64_t states_published_ = 0;
  uint64_t decisions_ = 0;
  uint32_t control_revision_ = 0;
  std::map<std::string, uint64_t> heard_;
  struct HeardMessage {
    TeamMessageView view;  // age_ms filled in by observe()
    uint64_t arrival_sim_ms = 0;
    league::Pose believed_world;  // where the robot thought it was, world frame (for the log)
    std::string activity;         // what it said it was doing (for the log)
  };
  std::array<std::optional<HeardMessage>, kRobotSlots> newest_messages_{};  // by slot
  std::optional<uint64_t> sim_time_ms_;                                     // of the newest world frame
  std::optional<ScriptRunner> runner_;
  std::string script_id_;
  std::optional<Clock::time_point> own_kill_announced_;
  size_t script_lines_resumed_ = 0;
  std::optional<uint64_t> last_raw_sim_ms_;
  uint64_t sim_offset_ms_ = 0;
  std::optional<ScriptRunner> console_runner_;
  std::optional<ConsoleReader> console_;
  uint64_t console_lines_ = 0;
  uint64_t console_commands_ = 0;
  uint64_t console_errors_ = 0;
  std::string console_last_error_;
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
        std::optional<LoadedScript> script;
        if (!script_path.empty()) {
          script = load_script(script_path);
          if (!script) {
            script_exit = 2;
            return;
          }
        }
        // Two participants (referee and monitor) in one process: no intraprocess delivery between
        // them (comms::route_intraprocess_through_transport says why).
        comms::route_intraprocess_through_transport();
        GameController(config, options.status_file, journal_path, std::move(script),
                       console || ::isatty(STDIN_FILENO) == 1)
            .run();
      });
  return code != 0 ? code : script_exit;
}
