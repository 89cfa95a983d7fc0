#pragma once
// The game controller, shaped like the robot's RobotStack: the process shell
// (game_controller/shell/main.cpp) converts what it heard on DDS into a ControllerInput
// (controller_idl.hpp), calls step() once per loop turn and sends what the ControllerOutput
// says. Everything between is here and runs without DDS, threads or files other than the
// journal:
//
// - the referee (rules.hpp) judges each new ground-truth frame;
// - the script and the console (script_runner.hpp; the console is a second runner whose
//   script grows one line at a time) run on the referee, on the simulator's clock;
// - what the referee cannot do goes out typed: net faults change the plan in force
//   (net_plan.hpp) and go out on net/faults with an EVENT_NETWORK_FAULT; kill, restart and
//   stall become ProcessRequests for the launcher;
// - every decision and every second of game time is journaled, every script line that is done
//   with the state it left, so a restarted controller goes on with the same game and script;
// - the team statistics and the stall watch measure the play for the status file.
//
// Simulator time is made monotonic here: a restarted simulator starts its clock at 0 again, and
// the game, the script and the ages of team messages go on from where they were.

#include <fourlegs/idl/net_faults.h>
#include <fourlegs/game_controller/journal.hpp>
#include <fourlegs/game_controller/net_plan.hpp>
#include <fourlegs/game_controller/rules.hpp>
#include <fourlegs/game_controller/script.hpp>
#include <fourlegs/game_controller/script_result.hpp>
#include <fourlegs/game_controller/script_runner.hpp>
#include <fourlegs/game_controller/stall_watch.hpp>
#include <fourlegs/game_controller/team_statistics.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/penalties.hpp>
#include <fourlegs/league/robot_id.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace fourlegs::game_controller {

// A parsed script and its id: the CRC-32 of its text, which names the script's records in the
// journal.
struct LoadedScript {
  script::Script script;
  std::string id;
};

// Reads and parses a script file: the script, or every error (file:line:column: message).
std::variant<LoadedScript, std::vector<std::string>> load_script(const std::string& path);

// The controller of a whole match from the status files of each of its instances, in order (a
// scripted kill restarts it; each instance measures only its own time): decisions, freezes,
// journal failures, console counters and the team statistics add up (the exactly-one-attacker
// fractions from the summed times), stalls are listed from every instance with the longest of
// any, and journal damage is listed per instance. Statuses that are not objects are skipped.
nlohmann::json merge_controller_statuses(const std::vector<nlohmann::json>& instances);

// A team message the controller heard, in its own terms (controller_idl.hpp converts it).
struct HeardTeamMessage {
  int slot = 0;                 // league::slot_of
  TeamMessageView view;         // age_ms is the controller's to fill in
  league::Pose believed_world;  // where the robot thought it was, world frame (for the log)
  std::string activity;         // what it said it was doing (for the log)
};

// A console line as the console reader hands it on: its text, or for a line too long to be a
// command only how long it was (it is reported, and no part of it runs).
struct ConsoleLine {
  std::string text;
  std::size_t overlong = 0;
  std::size_t limit = 0;  // overlong: the reader's limit, for the message
};

// Lock-step: who answered a frame and who the simulator went on without (FrameMembers), as the
// shell read it.
struct FrameDropouts {
  std::uint32_t frame = 0;
  std::uint8_t answered = 0;  // bit per slot: the robots that answered the frame
  std::vector<int> robots;    // slots that answered the frame before and not this one
  bool controller = false;    // this controller's own answer came too late
};

struct ControllerInput {
  std::optional<WorldView> world;               // the newest ground truth since the last step
  std::vector<HeardTeamMessage> team_messages;  // since the last step, in arrival order
  std::vector<ConsoleLine> console_lines;       // since the last step
  bool console_ended = false;                   // the console's input has ended
  std::optional<FrameDropouts> dropouts;        // lock-step: the newest frame's members
  // Wall clock: how long a `kill controller` waits for the launcher's kill, and in real time
  // the script's clock while no world frames come.
  std::chrono::steady_clock::time_point now;
};

// What the launcher must do; the IDL's ProcessRequest.
struct ProcessRequest {
  // KillAndRestart: kill controller / kill sim and the restart, one request (the IDL's).
  enum class Kind : std::uint8_t { Kill, Restart, Stall, KillAndRestart };
  Kind kind = Kind::Kill;
  script::ProcessTarget target;  // Stall: the simulator
  std::uint64_t delay_ms = 0;    // Restart, KillAndRestart: wall time before the restart; Stall: how long
  friend bool operator==(const ProcessRequest&, const ProcessRequest&) = default;
};

// The kinds of gc/event, in the IDL's GameEventKind order.
enum class EventKind : std::uint8_t {
  StateChange,
  Goal,
  BallOut,
  Penalty,
  Unpenalise,
  Formation,
  NetworkFault,
  RobotKill,
  RobotRestart,
  Script,
  KickOff,
  BallPlaced,
  Journal,
  SimStall,
  Console,
  RobotPlaced,
};

EventKind event_kind_of(Decision::Kind kind);

// One gc/event.
struct ControllerEvent {
  EventKind kind = EventKind::Script;
  std::uint32_t revision = 0;
  std::uint64_t game_time_ms = 0;
  std::optional<league::Team> team;
  int player = 0;  // 1..4, 0 when the event concerns no single player
  league::Penalty penalty = league::Penalty::None;
  league::Pose place;
  std::optional<ScriptResult> result;     // Script and Console: a result
  std::optional<ProcessRequest> process;  // RobotKill, RobotRestart, SimStall
  int line = 0;                           // the script or console line, 0 if none
  std::string reason;
};

struct ControllerOutput {
  std::vector<ControllerEvent> events;       // gc/event, in order
  std::vector<SimRequest> sim_requests;      // sim/control, in order
  std::vector<NetFaults> net_faults;         // net/faults: each new plan, in order (each is a revision)
  bool state_changed = false;                // a decision or a second of game time: gc/state now
  bool status_changed = false;               // something the status file shows changed
  std::vector<std::string> console_answers;  // console results, for stdout
  std::vector<std::string> console_errors;   // console lines that did not parse, for stderr
};

struct ControllerOptions {
  RulesConfig rules;
  std::uint32_t seed = 0;                // the match's seed: the net faults' dice
  std::uint32_t first_net_revision = 1;  // first_revision_from_clock() in a process
  std::optional<LoadedScript> script;    // --script
  std::string journal_path;              // --journal; empty: no journal
  // --resume: a restart, so the journal must hold a game; an empty, header-only or missing one
  // is a JournalError, never a new game.
  bool resume = false;
  bool console = false;  // run console lines
  // Real time (match.clock): world frames can stop coming (a lossy link, a stopped process). A
  // gap is the referee being blind: the game clock is held (as the 2005 referee stopped it), and
  // the script's clock goes on with the wall clock, which no network fault can cut.
  bool realtime = false;
};

class Controller {
 public:
  // Opens and replays the journal (a damaged one is reported and moved aside; a journal that
  // cannot be opened, or holds no game when options.resume asks for one, throws JournalError)
  // and resumes the game and the script from it. A new journal gets the first state at once.
  explicit Controller(ControllerOptions options);

  ControllerOutput step(const ControllerInput& input);
  // The end of the process: the last state into the journal.
  void finish();

  const GameStatus& status() const { return referee_.status(); }
  // The controller's part of the status file: game, decisions, journal, statistics, stalls,
  // net faults, script and console.
  nlohmann::json status_json() const;

 private:
  struct Heard {
    TeamMessageView view;
    std::uint64_t arrival_sim_ms = 0;
    league::Pose believed_world;
    std::string activity;
  };

  void open_journal(const std::string& path, bool resume);
  std::uint64_t monotonic_sim_time(std::uint64_t raw_ms);
  void hear(const std::vector<HeardTeamMessage>& messages);
  void judge(WorldView view, ControllerOutput& out);
  void hold_game_clock(std::uint64_t last_seen_ms, ControllerOutput& out);
  // A restarted simulator starts from kick-off positions: ask it to put the ball and every robot
  // back where the old one's last frame had them.
  void restore_world(const WorldView& last, ControllerOutput& out);
  // Whether the script waits for a restarted simulator's world.
  bool waiting_for_new_sim();
  ScriptObservation observe() const;
  // Real time: how long the referee has been blind now (0 while world frames come).
  std::uint64_t blind_now_ms() const;
  // The script's clock at this step (simulator time; see ControllerOptions::realtime).
  std::uint64_t script_clock_ms();
  void step_script(ControllerOutput& out);
  void read_console(const ControllerInput& input, ControllerOutput& out);
  void step_console(ControllerOutput& out);
  // Decisions and simulator requests the referee made since the last call.
  void collect_referee(ControllerOutput& out);
  // Kill, restart and stall go to the launcher; net faults change the plan. Returns whether
  // there was anything.
  bool carry_out(const std::vector<OutsideAction>& actions, const char* source, ControllerOutput& out);
  void apply_net(const OutsideAction& action, ControllerOutput& out);
  void announce(const Decision& decision, ControllerOutput& out);
  void announce_result(EventKind kind, const ScriptResult& result, ControllerOutput& out) const;
  ControllerEvent event(EventKind kind, std::string reason) const;
  // Whether a stall was named now.
  bool watch_stalls(const WorldView& view, Phase phase, std::uint64_t dt_ms);
  std::string penalised_role_note(const Decision& decision) const;
  void journal_state();
  void journal_script_lines(const std::vector<DoneLine>& done);
  void journal_event(const Decision& decision);
  // A robot that stopped answering without a scripted kill, or this controller's late answer: the
  // simulator froze it (wall time), so the run is no longer the seed's; journaled with its frame.
  void journal_freezes(const FrameDropouts& dropouts, ControllerOutput& out);
  void journaled(const std::function<void(Journal&)>& write);

  Referee referee_;
  std::optional<Journal> journal_;
  NetPlan net_plan_;
  TeamStatistics team_statistics_;
  StallWatch stall_watch_;
  std::optional<ScriptRunner> runner_;
  std::string script_id_;
  std::optional<ScriptRunner> console_runner_;
  std::vector<ControllerEvent> pending_events_;  // the journal's news, out with the first step

  std::array<std::optional<Heard>, kRobotSlots> newest_messages_{};  // by slot
  std::optional<std::uint64_t> sim_time_ms_;                         // of the newest world frame
  std::optional<std::uint64_t> last_raw_sim_ms_;
  std::uint64_t sim_offset_ms_ = 0;
  // Real time: the referee's blindness (no world frames for more than kBlindGapMs).
  std::optional<std::chrono::steady_clock::time_point> last_world_wall_;
  std::uint64_t held_ms_ = 0;  // simulator time the game clock was held, in all
  std::uint64_t blind_periods_ = 0;
  std::uint64_t longest_blind_ms_ = 0;
  std::uint64_t script_time_ms_ = 0;  // the script's clock: simulator time, on the wall clock while blind
  bool realtime_ = false;
  std::chrono::steady_clock::time_point now_;  // the input's wall clock
  std::optional<std::chrono::steady_clock::time_point> own_kill_announced_;
  // A scripted kill or restart of the simulator: the script waits for the new simulator (until
  // this wall time at the latest), and then for the frame that shows the world put back.
  std::optional<std::chrono::steady_clock::time_point> new_sim_due_;
  std::optional<std::uint64_t> restored_at_ms_;  // the new simulator's first frame, whose answer put the world back
  std::optional<WorldView> last_world_;          // the newest frame judged (to put back after a restart)
  bool sim_restarted_ = false;                   // monotonic_sim_time saw the simulator's clock go back

  bool resumed_ = false;
  std::string journal_damage_;
  std::uint64_t journal_failures_ = 0;
  std::string journal_last_error_;
  std::array<bool, kRobotSlots> taken_out_{};  // a scripted kill or restart took them out, until they answer
  std::uint64_t freezes_ = 0;
  std::uint64_t decisions_ = 0;
  std::uint64_t net_errors_ = 0;
  std::size_t script_lines_resumed_ = 0;
  std::vector<int> script_lines_lost_;  // done before the restart, their records damaged: not run again
  std::uint64_t console_lines_ = 0;
  std::uint64_t console_commands_ = 0;
  std::uint64_t console_errors_ = 0;
  std::string console_last_error_;
  bool console_ended_ = false;
};

}  // namespace fourlegs::game_controller
