#include <fourlegs/game_controller/bridge.hpp>
#include <fourlegs/game_controller/controller.hpp>
#include <fourlegs/league/frame_clock.hpp>
#include <fourlegs/league/roles.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <type_traits>

namespace fourlegs::game_controller {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kSimRestartJumpMs = 1000;  // simulator time this far back is a restarted simulator
// Real time: world frames come every 33 ms; none for this long is a referee gone blind.
constexpr std::uint64_t kBlindGapMs = 500;
// What a restarted simulator's first frame counts for: one frame period, in whole ms.
constexpr auto kRestartedFrameMs = static_cast<std::uint64_t>(league::kFrameMs);
constexpr double kStallNearRobotCm = 100.0;  // a stall's log line names the robots this near the ball
// After announcing `kill controller` the script waits this long for the launcher's kill -9; a
// controller run without a launcher then goes on with the script.
constexpr auto kOwnKillWait = std::chrono::seconds(5);
// How long past its restart delay the script waits for a restarted simulator (no launcher?).
constexpr auto kNewSimWait = std::chrono::seconds(15);

std::string hex_id(std::uint32_t value) {
  char text[9];
  std::snprintf(text, sizeof text, "%08x", value);
  return text;
}

// A line the console reader did not keep (longer than its limit): an error, not a command.
std::variant<script::Command, script::ParseError> overlong_line(std::size_t length, std::size_t limit) {
  return script::ParseError{"", 0, 1,
                            "the line has " + std::to_string(length) +
                                " characters, more than a console line may have (" + std::to_string(limit) +
                                "): none of it runs"};
}

bool blank_or_comment(const std::string& line) {
  const std::size_t first = line.find_first_not_of(" \t");
  return first == std::string::npos || line[first] == '#';
}

// The commands the network plan carries out (docs/faults.md); the one list of them.
template <typename T>
constexpr bool kIsNetCommand = std::is_same_v<T, script::NetLoss> || std::is_same_v<T, script::NetDuplicate> ||
                               std::is_same_v<T, script::NetDelay> || std::is_same_v<T, script::NetPartition> ||
                               std::is_same_v<T, script::NetHeal>;

std::optional<ProcessRequest> process_request_of(const OutsideAction& action) {
  switch (action.kind) {
    case OutsideAction::Kind::Kill:
      if (!action.target) return std::nullopt;
      return ProcessRequest{ProcessRequest::Kind::Kill, *action.target, 0};
    case OutsideAction::Kind::Restart:
      if (!action.target) return std::nullopt;
      return ProcessRequest{ProcessRequest::Kind::Restart, *action.target, action.delay_ms};
    case OutsideAction::Kind::KillAndRestart:
      if (!action.target) return std::nullopt;
      return ProcessRequest{ProcessRequest::Kind::KillAndRestart, *action.target, action.delay_ms};
    case OutsideAction::Kind::Stall:
      return ProcessRequest{ProcessRequest::Kind::Stall, {script::ProcessTarget::Kind::Simulator, {}}, action.delay_ms};
    case OutsideAction::Kind::Net: return std::nullopt;
  }
  return std::nullopt;
}

EventKind event_kind_of(ProcessRequest::Kind kind) {
  switch (kind) {
    case ProcessRequest::Kind::Kill:
    case ProcessRequest::Kind::KillAndRestart: return EventKind::RobotKill;
    case ProcessRequest::Kind::Restart: return EventKind::RobotRestart;
    case ProcessRequest::Kind::Stall: return EventKind::SimStall;
  }
  return EventKind::Script;
}

}  // namespace

std::variant<LoadedScript, std::vector<std::string>> load_script(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return std::vector<std::string>{"cannot read script " + path};
  std::ostringstream text;
  text << file.rdbuf();
  auto parsed = script::parse_script(text.str(), path);
  if (auto* errors = std::get_if<std::vector<script::ParseError>>(&parsed)) {
    std::vector<std::string> lines;
    for (const auto& error : *errors) lines.push_back(error.to_string());
    return lines;
  }
  return LoadedScript{std::get<script::Script>(std::move(parsed)), hex_id(crc32(text.str()))};
}

EventKind event_kind_of(Decision::Kind kind) {
  switch (kind) {
    case Decision::StateChange: return EventKind::StateChange;
    case Decision::Goal: return EventKind::Goal;
    case Decision::BallOut: return EventKind::BallOut;
    case Decision::Penalty: return EventKind::Penalty;
    case Decision::Unpenalise: return EventKind::Unpenalise;
    case Decision::Formation: return EventKind::Formation;
    case Decision::KickOff: return EventKind::KickOff;
    case Decision::BallPlaced: return EventKind::BallPlaced;
    case Decision::RobotPlaced: return EventKind::RobotPlaced;
  }
  return EventKind::Script;
}

Controller::Controller(ControllerOptions options)
    : referee_(options.rules), net_plan_(options.first_net_revision, options.seed), realtime_(options.realtime) {
  if (options.script) {
    spdlog::info("running script {} ({} commands)", options.script->script.file,
                 options.script->script.commands.size());
    script_id_ = options.script->id;
    runner_.emplace(std::move(options.script->script));
  }
  if (!options.journal_path.empty()) open_journal(options.journal_path, options.resume);
  if (options.console) {
    console_runner_.emplace(script::Script{"console", {}});
    spdlog::info("console: type script commands on stdin (docs/scripts.md)");
  }
}

// A restarted controller replays its journal and goes on with the same game; a damaged tail is
// reported (log, gc/event, status) and moved aside by Journal::open.
void Controller::open_journal(const std::string& path, bool resume) {
  if (resume && !std::filesystem::exists(path)) {
    throw JournalError("game controller journal '" + path +
                       "' does not exist, but this controller was restarted to go on with its game (--resume); the "
                       "game is lost, so the match cannot go on: start a new match");
  }
  journal_.emplace(Journal::open(path));
  const auto& replayed = journal_->replayed();
  if (resume && !replayed.state) {
    const std::string found = replayed.damage             ? "only damaged records (" + *replayed.damage + ")"
                              : replayed.records_read > 0 ? "only its header"
                                                          : "nothing (it is empty)";
    throw JournalError("game controller journal '" + path + "' holds " + found +
                       ", but this controller was restarted to go on with its game (--resume); a new game would "
                       "replay goals and kills, so the match cannot go on: start a new match");
  }
  if (replayed.damage) {
    journal_damage_ = *replayed.damage;
    spdlog::error("journal {} is damaged ({} lines): {}; the damaged file was moved to {}", path,
                  replayed.damaged_lines, *replayed.damage,
                  journal_->moved_aside() ? journal_->moved_aside()->string() : std::string("(nowhere)"));
  }
  if (runner_) {
    std::vector<DoneLine> done;
    std::size_t other_script = 0;
    for (const auto& record : replayed.script_lines) {
      if (record.script == script_id_) {
        done.push_back(DoneLine{record.line, record.results});
      } else {
        ++other_script;
      }
    }
    if (other_script > 0) {
      spdlog::warn("journal {} holds {} lines of another script; they are not skipped in this one", path, other_script);
    }
    if (!done.empty()) {
      spdlog::info("script: {} lines already ran before the restart; going on after them", done.size());
      script_lines_resumed_ = done.size();
      script_lines_lost_ = runner_->resume(done);
      for (const int line : script_lines_lost_) {
        spdlog::error("script: line {} ran before the restart but its journal record is damaged; it is not run again",
                      line);
      }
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
  if (!replayed.state) journal_state();  // a new game: its first state at once, so a restart finds it
  if (resumed_ || !journal_damage_.empty()) {
    pending_events_.push_back(event(EventKind::Journal, journal_damage_.empty()
                                                            ? "resumed from the journal"
                                                            : "journal damaged: " + journal_damage_));
  }
}

ControllerOutput Controller::step(const ControllerInput& input) {
  ControllerOutput out;
  now_ = input.now;
  out.events = std::exchange(pending_events_, {});
  out.status_changed = !out.events.empty();
  hear(input.team_messages);
  if (input.dropouts) journal_freezes(*input.dropouts, out);
  const std::uint32_t revision_before = referee_.status().revision;
  const std::uint32_t secs_before = referee_.status().secs_remaining;
  if (input.world) judge(*input.world, out);
  read_console(input, out);
  step_script(out);
  step_console(out);
  const auto& status = referee_.status();
  out.state_changed = status.revision != revision_before || status.secs_remaining != secs_before;
  // Every decision and every second of game time: a restart loses at most a second.
  if (out.state_changed) journal_state();
  return out;
}

void Controller::finish() { journal_state(); }

// A team message's age is simulator time since the frame it arrived with.
void Controller::hear(const std::vector<HeardTeamMessage>& messages) {
  for (const auto& message : messages) {
    if (!league::is_slot(message.slot)) continue;
    newest_messages_[static_cast<std::size_t>(message.slot)] =
        Heard{message.view, sim_time_ms_.value_or(0), message.believed_world, message.activity};
  }
}

std::uint64_t Controller::monotonic_sim_time(std::uint64_t raw_ms) {
  if (last_raw_sim_ms_ && raw_ms + kSimRestartJumpMs < *last_raw_sim_ms_) {
    sim_offset_ms_ += *last_raw_sim_ms_ - raw_ms + kRestartedFrameMs;
    sim_restarted_ = true;
    spdlog::warn("simulator time went back from {} ms to {} ms: a restarted simulator; game time goes on",
                 *last_raw_sim_ms_, raw_ms);
  }
  last_raw_sim_ms_ = raw_ms;
  return raw_ms + sim_offset_ms_;
}

void Controller::judge(WorldView view, ControllerOutput& out) {
  const std::optional<std::uint64_t> previous_sim_ms = sim_time_ms_;
  const std::uint64_t held_before_ms = held_ms_;
  sim_time_ms_ = monotonic_sim_time(view.sim_time_ms);
  if (realtime_ && previous_sim_ms && *sim_time_ms_ > *previous_sim_ms + kBlindGapMs) {
    hold_game_clock(*previous_sim_ms, out);
  }
  last_world_wall_ = now_;
  if (std::exchange(sim_restarted_, false) && last_world_) {
    restore_world(*last_world_, out);
    restored_at_ms_ = *sim_time_ms_;
    new_sim_due_.reset();
  }
  view.sim_time_ms = *sim_time_ms_ - held_ms_;  // the referee's clock: held while it was blind
  last_world_ = view;
  const Phase phase_before = referee_.status().phase;
  for (const auto& decision : referee_.update(view)) announce(decision, out);
  if (previous_sim_ms && *sim_time_ms_ - held_ms_ > *previous_sim_ms - held_before_ms) {
    const std::uint64_t dt_ms = (*sim_time_ms_ - held_ms_) - (*previous_sim_ms - held_before_ms);
    team_statistics_.add_play(observe(), phase_before, dt_ms);
    if (watch_stalls(view, phase_before, dt_ms)) out.status_changed = true;
  }
  for (auto& request : referee_.take_sim_requests()) out.sim_requests.push_back(request);
}

// Real time: no world frames from `last_seen_ms` until this one. The referee saw nothing of that
// stretch, so it counts none of it: the game clock (and the penalty and state timers with it)
// goes on by one frame, as the 2005 referee stopped the clock.
void Controller::hold_game_clock(std::uint64_t last_seen_ms, ControllerOutput& out) {
  const std::uint64_t gap_ms = *sim_time_ms_ - last_seen_ms;
  const std::uint64_t held = gap_ms - std::min(gap_ms, kRestartedFrameMs);
  held_ms_ += held;
  ++blind_periods_;
  longest_blind_ms_ = std::max(longest_blind_ms_, gap_ms);
  const std::string reason = "the referee was blind for " + std::to_string(gap_ms) +
                             " ms (no world frames from simulator time " + std::to_string(last_seen_ms) + " to " +
                             std::to_string(*sim_time_ms_) + " ms): the game clock was held";
  spdlog::warn("{}", reason);
  journaled([&](Journal& journal) { journal.append_event("blind", reason, referee_.status().game_time_ms); });
  out.status_changed = true;
}

void Controller::restore_world(const WorldView& last, ControllerOutput& out) {
  out.sim_requests.push_back({SimRequest::PlaceBall, -1, 0, {last.ball_cm.x_cm, last.ball_cm.y_cm, 0.0}});
  int robots = 0;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const auto& robot = last.robots[static_cast<std::size_t>(slot)];
    const int team = static_cast<int>(league::team_of_slot(slot));
    const int player = league::player_of_slot(slot);
    if (robot.active) {
      out.sim_requests.push_back({SimRequest::PlaceRobot, team, player, robot.pose});
      ++robots;
    } else if (referee_.status()
                   .players[static_cast<std::size_t>(team)][static_cast<std::size_t>(player - 1)]
                   .penalty != league::Penalty::None) {
      out.sim_requests.push_back({SimRequest::RemoveRobot, team, player, {}});
    }
  }
  spdlog::info(
      "a restarted simulator: the world is put back as the old one's last frame showed it (ball at "
      "({:.1f}, {:.1f}), {} robots)",
      last.ball_cm.x_cm, last.ball_cm.y_cm, robots);
}

bool Controller::waiting_for_new_sim() {
  if (new_sim_due_) {
    if (now_ < *new_sim_due_) return true;
    spdlog::warn("script: no new simulator came after its restart (no launcher?); going on");
    new_sim_due_.reset();
  }
  if (restored_at_ms_) {
    // The answer to the new simulator's first frame put the world back; the frame after it shows it.
    if (sim_time_ms_ && *sim_time_ms_ <= *restored_at_ms_) return true;
    restored_at_ms_.reset();
  }
  return false;
}

std::uint64_t Controller::blind_now_ms() const {
  if (!realtime_ || !last_world_wall_ || now_ <= *last_world_wall_) return 0;
  const auto since = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(now_ - *last_world_wall_).count());
  return since > kBlindGapMs ? since : 0;
}

std::uint64_t Controller::script_clock_ms() {
  script_time_ms_ = std::max(script_time_ms_, sim_time_ms_.value_or(0) + blind_now_ms());
  return script_time_ms_;
}

ScriptObservation Controller::observe() const {
  ScriptObservation observation;
  observation.status = &referee_.status();
  observation.blind_ms = held_ms_ + blind_now_ms();
  for (std::size_t slot = 0; slot < newest_messages_.size(); ++slot) {
    const auto& heard = newest_messages_[slot];
    if (!heard) continue;
    const std::uint64_t now = sim_time_ms_.value_or(0);
    observation.team_messages[slot] = heard->view;
    observation.team_messages[slot]->age_ms = now >= heard->arrival_sim_ms ? now - heard->arrival_sim_ms : 0;
  }
  return observation;
}

void Controller::collect_referee(ControllerOutput& out) {
  for (const auto& decision : referee_.take_decisions()) announce(decision, out);
  for (auto& request : referee_.take_sim_requests()) out.sim_requests.push_back(request);
}

// The script runs on simulator time, so it starts with the first world frame.
void Controller::step_script(ControllerOutput& out) {
  if (!runner_ || !sim_time_ms_ || runner_->finished()) return;
  if (own_kill_announced_) {
    if (now_ - *own_kill_announced_ < kOwnKillWait) return;
    spdlog::warn("script: nobody carried out 'kill controller' within {} s (no launcher?); going on",
                 std::chrono::duration_cast<std::chrono::seconds>(kOwnKillWait).count());
    own_kill_announced_.reset();
  }
  if (waiting_for_new_sim()) return;
  runner_->step(referee_.status().game_time_ms, script_clock_ms(), referee_, observe());
  collect_referee(out);
  // Journaled before anything goes to the launcher: a kill of this controller follows at once.
  journal_script_lines(runner_->take_done_lines());
  bool reported = carry_out(runner_->take_outside_actions(), "script", out);
  for (const auto& result : runner_->take_new_results()) {
    reported = true;
    if (result.verdict == Verdict::Fail) {
      spdlog::warn("script: {}", result.text);
    } else {
      spdlog::info("script: {}", result.text);
    }
    announce_result(EventKind::Script, result, out);
  }
  if (runner_->finished()) {  // not finished on entry: this is the step that ended it
    reported = true;
    const std::string summary = runner_->failed() ? "script finished: FAILED" : "script finished: passed";
    spdlog::info("{}", summary);
    out.events.push_back(event(EventKind::Script, summary));
  }
  if (reported) out.status_changed = true;
}

bool Controller::carry_out(const std::vector<OutsideAction>& actions, const char* source, ControllerOutput& out) {
  for (const auto& action : actions) {
    if (action.kind == OutsideAction::Kind::Net) {
      apply_net(action, out);
      continue;
    }
    spdlog::info("{} line {}: {} (for the launcher)", source, action.line, action.text);
    const auto request = process_request_of(action);
    if (!request) continue;
    if ((request->kind == ProcessRequest::Kind::Kill || request->kind == ProcessRequest::Kind::KillAndRestart) &&
        request->target.kind == script::ProcessTarget::Kind::Controller) {
      own_kill_announced_ = now_;
    }
    if ((request->kind == ProcessRequest::Kind::Restart || request->kind == ProcessRequest::Kind::KillAndRestart) &&
        request->target.kind == script::ProcessTarget::Kind::Simulator) {
      // What the script says next is about the new simulator's world, not the old one's.
      new_sim_due_ = now_ + std::chrono::milliseconds(request->delay_ms) + kNewSimWait;
    }
    ControllerEvent announced = event(event_kind_of(request->kind), action.text);
    if (request->target.kind == script::ProcessTarget::Kind::Robot) {
      announced.team = request->target.robot.team;
      announced.player = request->target.robot.player;
    }
    announced.process = request;
    announced.line = action.line;
    out.events.push_back(std::move(announced));
    // In lock-step the simulator takes a killed robot out of the frame exchange at this frame, and
    // waits for a restarted one at the next (docs/determinism.md), so the frame does not depend
    // on when the launcher's kill lands. (In real time it ignores both.)
    if (request->target.kind == script::ProcessTarget::Kind::Robot && request->kind != ProcessRequest::Kind::Stall) {
      const int team = static_cast<int>(request->target.robot.team);
      const int player = request->target.robot.player;
      out.sim_requests.push_back({SimRequest::RobotLeaves, team, player, {}});
      if (request->kind == ProcessRequest::Kind::Restart)
        out.sim_requests.push_back({SimRequest::RobotJoins, team, player, {}});
      if (const int slot = league::slot_of(team, player); league::is_slot(slot)) {
        taken_out_[static_cast<std::size_t>(slot)] = true;
      }
    }
  }
  return !actions.empty();
}

// A `net` command: the plan in force changes and goes out on net/faults, where every participant
// of a match with match.fault_injection applies it beneath DDS.
void Controller::apply_net(const OutsideAction& action, ControllerOutput& out) {
  const auto apply = [&](const auto& command) -> std::optional<std::string> {
    if constexpr (kIsNetCommand<std::decay_t<decltype(command)>>) {
      return net_plan_.apply(command);
    } else {
      return std::string("not a net command");
    }
  };
  const std::optional<std::string> error =
      action.net ? std::visit(apply, *action.net) : std::optional<std::string>("not a net command");
  if (error) {
    ++net_errors_;
    spdlog::error("line {}: {}: {}", action.line, action.text, *error);
    announce_result(
        EventKind::Script,
        ScriptResult{Verdict::Fail, action.line, "FAIL net line " + std::to_string(action.line) + ": " + *error}, out);
    return;
  }
  out.net_faults.push_back(net_plan_.message());
  spdlog::info("net/faults revision {}: {} link rules", net_plan_.revision(), net_plan_.links().size());
  ControllerEvent announced = event(EventKind::NetworkFault, "net: " + action.text);
  announced.line = action.line;
  out.events.push_back(std::move(announced));
}

void Controller::read_console(const ControllerInput& input, ControllerOutput& out) {
  if (!console_runner_) return;
  if (input.console_ended && !console_ended_) {
    console_ended_ = true;
    out.status_changed = true;
    spdlog::info("console: end of input; the match goes on");
  }
  for (const auto& [line, overlong, limit] : input.console_lines) {
    ++console_lines_;
    out.status_changed = true;
    if (overlong == 0 && blank_or_comment(line)) continue;
    auto parsed = overlong > 0 ? overlong_line(overlong, limit) : script::parse_command(line);
    if (auto* error = std::get_if<script::ParseError>(&parsed)) {
      error->file = "console";
      error->line = static_cast<int>(console_lines_);
      ++console_errors_;
      console_last_error_ = error->to_string();
      out.console_errors.push_back(console_last_error_);
      spdlog::warn("{}", console_last_error_);
      ControllerEvent announced = event(EventKind::Console, console_last_error_);
      announced.line = static_cast<int>(console_lines_);
      out.events.push_back(std::move(announced));
      continue;
    }
    auto command = std::get<script::Command>(std::move(parsed));
    spdlog::info("console line {}: {}", console_lines_, script::to_string(command));
    ++console_commands_;
    console_runner_->append(script::TimedCommand{std::nullopt, std::move(command), static_cast<int>(console_lines_)});
  }
}

// Console commands run through the same executor as the script, at once.
void Controller::step_console(ControllerOutput& out) {
  if (!console_runner_ || !sim_time_ms_ || console_runner_->finished()) return;
  console_runner_->step(referee_.status().game_time_ms, script_clock_ms(), referee_, observe());
  collect_referee(out);
  console_runner_->take_done_lines();  // the journal's snapshots keep what the console changed
  bool reported = carry_out(console_runner_->take_outside_actions(), "console", out);
  for (const auto& result : console_runner_->take_new_results()) {
    reported = true;
    out.console_answers.push_back("console: " + result.text);
    announce_result(EventKind::Console, result, out);
  }
  if (reported) out.status_changed = true;
}

ControllerEvent Controller::event(EventKind kind, std::string reason) const {
  ControllerEvent announced;
  announced.kind = kind;
  announced.revision = referee_.status().revision;
  announced.game_time_ms = referee_.status().game_time_ms;
  announced.reason = std::move(reason);
  return announced;
}

void Controller::announce_result(EventKind kind, const ScriptResult& result, ControllerOutput& out) const {
  ControllerEvent announced = event(kind, kind == EventKind::Console ? "console: " + result.text : result.text);
  announced.result = result;
  announced.line = result.line;
  out.events.push_back(std::move(announced));
}

// A ball that stays within 20 cm of one spot in PLAYING is a stall; one that passes 10 s is named
// in the log with the robots near the ball, what they announce and do.
bool Controller::watch_stalls(const WorldView& view, Phase phase, std::uint64_t dt_ms) {
  const auto& status = referee_.status();
  const auto stall = stall_watch_.add(phase, status.half, view.ball_cm, dt_ms, status.game_time_ms, view.sim_time_ms);
  if (!stall) return false;
  std::vector<StallRobot> near;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const RobotView& robot = view.robots[static_cast<std::size_t>(slot)];
    if (!robot.active) continue;
    const double distance = league::distance_cm({robot.pose.x_cm, robot.pose.y_cm}, view.ball_cm);
    if (!(distance <= kStallNearRobotCm)) continue;
    StallRobot named{
        std::string(league::team_name(league::team_of_slot(slot))) + " " + std::to_string(league::player_of_slot(slot)),
        distance, "unknown", ""};
    if (const auto& heard = newest_messages_[static_cast<std::size_t>(slot)]) {
      if (heard->view.role) named.role = std::string(league::role_name(*heard->view.role));
      named.activity = heard->activity;
    }
    near.push_back(std::move(named));
  }
  std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.distance_cm < b.distance_cm; });
  Stall named = *stall;
  named.robots = near;
  stall_watch_.name_robots(std::move(near));
  spdlog::warn("{}", describe_stall(named));
  return true;
}

// For the log: the role a penalised robot last announced and where it believed it was, so a
// reader of the log can tell which behaviour walked into a penalty, and a pose error from a push.
std::string Controller::penalised_role_note(const Decision& decision) const {
  if (decision.kind != Decision::Penalty || decision.team < 0 || decision.team > 1) return {};
  if (!league::is_player(decision.player)) return {};
  const auto& heard = newest_messages_[static_cast<std::size_t>(league::slot_of(decision.team, decision.player))];
  if (!heard) return {};
  char where[64];
  std::snprintf(where, sizeof where, "(%.1f, %.1f)", heard->believed_world.x_cm, heard->believed_world.y_cm);
  const std::string role = heard->view.role ? std::string(league::role_name(*heard->view.role)) : "unknown role";
  return " (its last team message: " + role + ", believing itself at " + where + ")";
}

void Controller::announce(const Decision& decision, ControllerOutput& out) {
  team_statistics_.add_decision(decision);
  spdlog::info("{}{}", decision.reason, penalised_role_note(decision));
  ControllerEvent announced;
  announced.kind = event_kind_of(decision.kind);
  announced.revision = decision.revision;
  announced.game_time_ms = decision.game_time_ms;
  if (decision.team == 0 || decision.team == 1) announced.team = static_cast<league::Team>(decision.team);
  announced.player = decision.player;
  announced.penalty = static_cast<league::Penalty>(decision.penalty);
  announced.place = decision.place;
  announced.reason = decision.reason;
  out.events.push_back(std::move(announced));
  ++decisions_;
  journal_event(decision);
}

void Controller::journal_state() {
  journaled([&](Journal& journal) {
    journal.append_state(to_journal_state(referee_.snapshot()), referee_.status().game_time_ms);
  });
}

void Controller::journal_script_lines(const std::vector<DoneLine>& done) {
  if (done.empty()) return;
  std::vector<JournalScriptLine> records;
  records.reserve(done.size());
  for (const auto& line : done) records.push_back(JournalScriptLine{script_id_, line.line, line.results});
  journaled([&](Journal& journal) {
    journal.append_script_lines(to_journal_state(referee_.snapshot()), records, referee_.status().game_time_ms);
  });
}

void Controller::journal_freezes(const FrameDropouts& dropouts, ControllerOutput& out) {
  for (std::size_t slot = 0; slot < taken_out_.size(); ++slot) {
    if ((dropouts.answered & (1u << slot)) != 0) taken_out_[slot] = false;  // back, or never gone
  }
  std::vector<std::string> reasons;
  for (const int slot : dropouts.robots) {
    if (!league::is_slot(slot) || taken_out_[static_cast<std::size_t>(slot)]) continue;
    reasons.push_back(std::string(league::team_name(league::team_of_slot(slot))) + " " +
                      std::to_string(league::player_of_slot(slot)) + " did not answer frame " +
                      std::to_string(dropouts.frame) + " within the frame timeout: the simulator went on without it");
  }
  if (dropouts.controller) {
    reasons.push_back("the controller's answer to frame " + std::to_string(dropouts.frame) +
                      " came after the frame timeout: the simulator went on without it");
  }
  const std::uint64_t game_time_ms = referee_.status().game_time_ms;
  for (const auto& reason : reasons) {
    ++freezes_;
    spdlog::warn("{} (this run is no longer reproducible from its seed)", reason);
    journaled([&](Journal& journal) { journal.append_event("freeze", reason, game_time_ms); });
  }
  if (!reasons.empty()) out.status_changed = true;
}

void Controller::journal_event(const Decision& decision) {
  journaled([&](Journal& journal) {
    journal.append_event(decision_kind_name(decision.kind), decision.reason, decision.game_time_ms);
  });
}

// A journal that cannot be written is counted and logged (on stderr, the process's log) with the
// last error in the status, where the launcher finds it and fails the match naming the journal;
// the game goes on (a restart would then lose what was not written).
void Controller::journaled(const std::function<void(Journal&)>& write) {
  if (!journal_) return;
  try {
    write(*journal_);
  } catch (const std::exception& e) {
    ++journal_failures_;
    journal_last_error_ = e.what();
    spdlog::error("journal: {}", e.what());
  }
}

nlohmann::json Controller::status_json() const {
  const auto& status = referee_.status();
  nlohmann::json fields = {
      {"state", phase_name(status.phase)},
      {"first_half", status.first_half},
      {"secs_remaining", status.secs_remaining},
      {"score", {{"blue", status.score[0]}, {"red", status.score[1]}}},
      {"revision", status.revision},
      {"decisions", decisions_},
      {"resumed_from_journal", resumed_},
      {"journal_damage", journal_damage_},
      {"journal_failures", journal_failures_},
      {"journal_last_error", journal_last_error_},
      {"journal_path", journal_ ? journal_->path().string() : std::string()},
      {"freezes", freezes_},
      {"blind",
       {{"periods", blind_periods_},
        {"held_ms", held_ms_},
        {"longest_ms", longest_blind_ms_},
        {"now_ms", blind_now_ms()}}},
      {"ignored_world_inputs", referee_.ignored_inputs()},
      {"team_statistics", team_statistics_.to_json(referee_.kick_off_positions())},
      {"stalls", stall_watch_.to_json()},
      {"net_faults",
       {{"revision", net_plan_.revision()}, {"links", net_plan_.links().size()}, {"errors", net_errors_}}},
  };
  auto results_json = [](const ScriptRunner& runner) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& result : runner.results()) list.push_back(to_json(result));
    return list;
  };
  if (runner_) {
    fields["script"] = {{"finished", runner_->finished()},
                        {"failed", runner_->failed()},
                        {"results", results_json(*runner_)},
                        {"lines_resumed_from_journal", script_lines_resumed_},
                        {"lines_lost_in_journal_damage", script_lines_lost_}};
  }
  if (console_runner_) {
    fields["console"] = {{"lines", console_lines_},        {"commands", console_commands_},
                         {"errors", console_errors_},      {"last_error", console_last_error_},
                         {"end_of_input", console_ended_}, {"results", results_json(*console_runner_)}};
  }
  return fields;
}

namespace {

// A non-negative integer of an object, 0 when it has none.
std::uint64_t count_of(const nlohmann::json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) return 0;
  const auto& value = object[key];
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer() && value.get<std::int64_t>() >= 0)
    return static_cast<std::uint64_t>(value.get<std::int64_t>());
  return 0;
}

void add_team_statistics(nlohmann::json& total, const nlohmann::json& instance) {
  if (!instance.is_object()) return;
  total["playing_ms"] = count_of(total, "playing_ms") + count_of(instance, "playing_ms");
  for (const char* team : {"blue", "red"}) {
    if (!instance.contains(team) || !instance[team].is_object()) continue;
    const auto& from = instance[team];
    auto& into = total[team];
    for (const char* bucket : {"zero", "one", "two_or_more"}) {
      into["attackers_ms"][bucket] =
          count_of(into["attackers_ms"], bucket) + count_of(from.value("attackers_ms", nlohmann::json()), bucket);
    }
    const auto kick_off = from.value("kick_off_positions", nlohmann::json::object());
    into["kick_off_positions"] = kick_off_positions_json(
        count_of(into.value("kick_off_positions", nlohmann::json::object()), "robots") + count_of(kick_off, "robots"),
        count_of(into.value("kick_off_positions", nlohmann::json::object()), "placed") + count_of(kick_off, "placed"));
    if (!into.contains("penalties")) into["penalties"] = nlohmann::json::object();
    const auto penalties = from.value("penalties", nlohmann::json::object());
    for (const auto& [name, count] : penalties.items()) {
      if (count.is_number_unsigned())
        into["penalties"][name] = count_of(into["penalties"], name.c_str()) + count.get<std::uint64_t>();
    }
  }
}

}  // namespace

nlohmann::json merge_controller_statuses(const std::vector<nlohmann::json>& instances) {
  nlohmann::json merged = {{"instances", 0},
                           {"decisions", 0},
                           {"freezes", 0},
                           {"journal_failures", 0},
                           {"journal_damage", nlohmann::json::array()},
                           {"team_statistics", {{"playing_ms", 0}}}};
  nlohmann::json stalls = nlohmann::json::array();
  double longest_s = 0.0;
  bool any_console = false;
  nlohmann::json console = {{"lines", 0}, {"commands", 0}, {"errors", 0}};
  for (const auto& status : instances) {
    if (!status.is_object()) continue;
    merged["instances"] = merged["instances"].get<int>() + 1;
    for (const char* key : {"decisions", "freezes", "journal_failures"}) {
      merged[key] = count_of(merged, key) + count_of(status, key);
    }
    if (const auto damage = status.value("journal_damage", std::string()); !damage.empty()) {
      merged["journal_damage"].push_back(damage);
    }
    add_team_statistics(merged["team_statistics"], status.value("team_statistics", nlohmann::json()));
    if (const auto blind = status.value("blind", nlohmann::json()); blind.is_object()) {
      auto& into = merged["blind"];
      into["periods"] = count_of(into, "periods") + count_of(blind, "periods");
      into["held_ms"] = count_of(into, "held_ms") + count_of(blind, "held_ms");
      into["longest_ms"] = std::max(count_of(into, "longest_ms"), count_of(blind, "longest_ms"));
    }
    const auto watch = status.value("stalls", nlohmann::json());
    if (watch.is_object()) {
      longest_s = std::max(longest_s, watch.value("longest_still_ball_s", 0.0));
      for (const auto& stall : watch.value("stalls", nlohmann::json::array())) stalls.push_back(stall);
      for (const char* key : {"radius_cm", "report_s"}) {
        if (watch.contains(key)) merged["stalls"][key] = watch[key];
      }
    }
    if (status.contains("console") && status["console"].is_object()) {
      any_console = true;
      for (const char* key : {"lines", "commands", "errors"}) {
        console[key] = count_of(console, key) + count_of(status["console"], key);
      }
    }
  }
  auto& statistics = merged["team_statistics"];
  const auto playing_ms = count_of(statistics, "playing_ms");
  for (const char* team : {"blue", "red"}) {
    if (!statistics.contains(team)) continue;
    const auto one = count_of(statistics[team]["attackers_ms"], "one");
    statistics[team]["exactly_one_attacker_fraction"] =
        playing_ms == 0 ? 0.0 : static_cast<double>(one) / static_cast<double>(playing_ms);
  }
  merged["stalls"]["longest_still_ball_s"] = longest_s;
  merged["stalls"]["stalls_over_10s"] = stalls.size();
  merged["stalls"]["stalls"] = std::move(stalls);
  if (any_console) merged["console"] = std::move(console);
  return merged;
}

}  // namespace fourlegs::game_controller
