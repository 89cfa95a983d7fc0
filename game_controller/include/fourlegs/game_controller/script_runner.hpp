#pragma once
// The script executor (docs/scripts.md, "Executor"; docs/scenarios.md): runs a parsed script
// (script.hpp) against the referee (rules.hpp). Pure logic: no DDS, no threads, no wall clock;
// the process calls step() every loop iteration with the game time, the simulator time and
// what it has observed. docs/scripts.md, section "Executor", describes the semantics.
//
// - Commands run one after another. `at T` waits until the game time (playing time) reaches T;
//   `after D` waits until D of simulator time after the previous command was done; without a
//   prefix a command runs as soon as the previous one is done. Several commands may run in
//   one step.
// - Referee commands (state, kickoff, goal, ball out, place ball, penalise, unpenalise,
//   formation) run on the Referee; a refused command becomes a FAIL result naming the line.
// - `net ...`, `kill`, `restart`, `stall` become OutsideAction records for the process or the
//   launcher to carry out (take_outside_actions). The script runs inside the controller and on
//   the simulator's clock, so once either is dead nothing in the script could restart it:
//   `kill controller` and `kill sim` must be followed by `restart controller` / `restart sim`
//   (no time, or `after D`); both lines are done at once and become ONE action (KillAndRestart),
//   so the launcher can never act on the kill without the restart, its delay the `after D` for
//   the launcher to count in wall time; the step ends there. A
//   kill not followed by its restart is a FAIL and kills nothing.
// - Every command that is done is reported once by take_done_lines(), with the results it
//   produced, for the journal; resume() goes on after the last line a killed controller had done.
// - `wait until`, `expect` and `measure` BLOCK the following commands: a wait until its
//   condition holds (FAIL at its `within` deadline, if any), an expect until its condition
//   holds (PASS) or its deadline passes (FAIL), a measure for its whole duration. Deadlines and
//   durations are simulator time from the moment the command started. A failure does not stop
//   the script: the next command runs.
// - `alive of TEAM N` is a team message from that robot within kTeamMessageFreshMs;
//   `wireless_down`, `missing` and `state of TEAM N` are what its newest fresh team message
//   says; roles and role counts leave out the robots the referee has penalised.
// - The console is a second runner whose script grows one line at a time (append()).

#include <fourlegs/game_controller/rules.hpp>
#include <fourlegs/game_controller/script.hpp>
#include <fourlegs/game_controller/script_result.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <fourlegs/league/roles.hpp>

namespace fourlegs::game_controller {

// A team message older than this counts as unknown: comparisons on it are false.
inline constexpr uint64_t kTeamMessageFreshMs = 1500;

// The newest team message of one robot, as the executor needs it.
struct TeamMessageView {
  std::optional<league::Role> role;  // nothing: its role octet is no role code
  bool has_lost_ball = false;
  bool wireless_down = false;       // it took its fixed wireless-down role (thesis 7.5)
  uint8_t missing_players = 0;      // bit p-1: it counts teammate p as missing
  uint64_t age_ms = 0;              // how long ago it arrived
  std::optional<Phase> game_state;  // the phase it last heard from the controller; nothing: none yet
};

struct ScriptObservation {
  const GameStatus* status = nullptr;
  // By slot (league::slot_of); nullopt = never heard.
  std::array<std::optional<TeamMessageView>, kRobotSlots> team_messages{};
  // How long the referee has been blind in all (ms of simulator time without world frames, the
  // one going on included): a `measure` over a blind stretch reports no figure.
  std::uint64_t blind_ms = 0;
};

// The newest team message of the robot in `slot` (league::slot_of) if it is fresh, or
// nullptr.
const TeamMessageView* fresh_message(const ScriptObservation& observation, int slot);
// The same, but nullptr while the referee has the robot penalised: it is off the field, and the
// last message it sent before the penalty (it sends none while penalised) is not its play.
const TeamMessageView* on_field_message(const ScriptObservation& observation, int slot);
// How many robots of `team` on the field announce `role` (`attackers of blue`, statistics).
int robots_announcing(const ScriptObservation& observation, int team, league::Role role);
// The lowest-numbered robot of `team` on the field announcing the attacker role, or 0
// (`penalise blue attacker ...`).
int announced_attacker(const ScriptObservation& observation, int team);

// A command the referee cannot carry out: for the process (net faults) or the launcher (kill,
// restart, stall). Typed: nobody parses the text again; it is the command as script::to_string
// prints it, for the log.
struct OutsideAction {
  // KillAndRestart: `kill controller` / `kill sim` with the restart on the next line, one action.
  enum class Kind : uint8_t { Net, Kill, Restart, Stall, KillAndRestart };
  Kind kind = Kind::Net;
  std::string text;
  int line = 0;
  std::optional<script::ProcessTarget> target;  // Kill, Restart and KillAndRestart
  // KillAndRestart: the wall time the launcher waits before the restart (the
  // script's `after D`, which the stopped clock cannot count); Stall: how long the simulator stops.
  uint64_t delay_ms = 0;
  std::optional<script::Command> net;  // Net: the net command
  friend bool operator==(const OutsideAction&, const OutsideAction&) = default;
};

const char* outside_action_kind_name(OutsideAction::Kind kind);  // "net", "kill", ...

// A command that is done, and the results it produced: what the journal keeps of a script.
struct DoneLine {
  int line = 0;
  std::vector<ScriptResult> results;
  friend bool operator==(const DoneLine&, const DoneLine&) = default;
};

class ScriptRunner {
 public:
  explicit ScriptRunner(script::Script script);

  // Before the first step: these lines were done by a controller that was killed. Commands run
  // one after another, so every command up to the last of them in script order ran: the runner
  // goes on after it, and no line ever runs twice. Their results count (failed() included) and
  // are not reported again. A command before that point without a record (its journal record
  // was damaged) is returned as lost; one that judges (wait until ... within, expect, measure)
  // gets a FAIL result saying that its outcome was lost, since nobody can say it passed.
  std::vector<int> resume(const std::vector<DoneLine>& done);
  // Adds a command at the end (the console); a finished runner runs it at the next step.
  void append(script::TimedCommand command);

  // Runs what is due at this game time (ms of playing time) and simulator time (ms; for
  // `after`, `within` and `measure`). Once finished, does nothing.
  void step(uint64_t game_time_ms, uint64_t sim_time_ms, Referee& referee, const ScriptObservation& observation);

  bool finished() const { return index_ >= script_.commands.size(); }
  bool failed() const { return failed_; }
  // One result per expect, measure and failure, in order; their texts read
  // "PASS line 12 'one attacker' after 1.2 s",
  // "FAIL line 12: attackers of blue == 1 not true within 5 s (was 2)".
  const std::vector<ScriptResult>& results() const { return results_; }
  // The results added since the last call.
  std::vector<ScriptResult> take_new_results();
  std::vector<OutsideAction> take_outside_actions();
  // The commands done since the last call, in order.
  std::vector<DoneLine> take_done_lines();

 private:
  bool gate_open(const script::TimedCommand& command, uint64_t game_time_ms, uint64_t sim_time_ms) const;
  void start(const script::TimedCommand& command, uint64_t sim_time_ms, Referee& referee,
             const ScriptObservation& observation);
  // Whether the (blocking) current command is done.
  bool advance(const script::TimedCommand& command, uint64_t sim_time_ms, const ScriptObservation& observation);
  void pass(int line, std::string text);
  void fail(int line, std::string text);
  void measured(int line, std::string text);
  void done(int line);
  // kill controller / kill sim: the restart on the next line, or an error.
  void kill_with_restart(const script::Kill& kill, int line);

  script::Script script_;
  size_t index_ = 0;
  bool started_ = false;
  bool failed_ = false;
  std::optional<uint64_t> previous_done_sim_ms_;  // the first step's time before any command
  uint64_t start_sim_ms_ = 0;
  // measure
  uint64_t held_ms_ = 0;
  uint64_t last_sample_sim_ms_ = 0;
  bool last_value_ = false;
  std::uint64_t blind_at_start_ms_ = 0;
  std::vector<ScriptResult> results_;
  size_t results_taken_ = 0;
  std::vector<OutsideAction> outside_;
  std::vector<DoneLine> done_;
  size_t results_at_last_done_ = 0;
  bool paired_restart_ = false;  // the current kill took the restart on the next line with it
};

}  // namespace fourlegs::game_controller
