#pragma once
// The game controller's script language (docs/scripts.md; the scenarios of docs/scenarios.md): a lexer
// and parser into a typed AST. Pure library: nothing here runs a command. The console takes
// the same commands, one per line (parse_command); a script file is parsed whole
// (parse_script) and nothing of it may run unless it parses. docs/scripts.md has the full
// reference and examples.
//
// Grammar (one command per line; `#` starts a comment; blank lines are ignored; keywords are
// lower case; numbers are decimal; columns are 1-based byte offsets):
//
//   line        := [time] command
//   time        := 'at' clock | 'after' duration        (game time = seconds of playing time)
//   clock       := M:SS[.fff] | S[.fff] | duration        ('at 90', 'at 1:30', 'at 1500ms')
//   duration    := N 's' | N 'ms' | M:SS               ('2s', '1.5s', '1500ms', '0:30');
//                  after 'after' a bare number means seconds
//   team        := 'blue' | 'red'
//   player      := 1..4
//   command     := 'initial' | 'ready' | 'set' | 'play' | 'finish'
//                | 'kickoff' team | 'goal' team
//                | 'ball' 'out' 'by' team ['at' X Y]          (cm, world frame)
//                | 'place' 'ball' X Y
//                | 'penalise' team player PENALTY            (penalties.hpp names, not none)
//                | 'unpenalise' team player
//                | 'formation' team (NAME | N)               (NAME of league/formations.hpp)
//                | 'net' 'loss' P links | 'net' 'duplicate' P links     (0 <= P <= 1)
//                | 'net' 'delay' duration ['jitter' duration] links
//                | 'net' 'partition' robots 'from' robots
//                | 'net' 'heal'
//                | ('kill' | 'restart') (team player | 'controller' | 'sim')
//                | 'stall' 'sim' duration
//                | 'wait' 'until' condition ['within' duration]
//                | 'expect' [STRING] condition 'within' duration
//                | 'measure' STRING condition 'for' duration ['min' P]
//   links       := { 'from' robots | 'to' robots | 'team' team }   (each at most once; no
//                  clause = every link; 'team T' = 'from T to T'; 'from' = senders,
//                  'to' = receivers)
//   robots      := group {',' group};  group := team {player}  ('blue' = the whole team)
//   condition   := and {'or' and};  and := unary {'and' unary}
//   unary       := 'not' unary | '(' condition ')' | quantity [compare]
//   quantity    := NAME ['of' team [player]] | 'score' team | 'seconds' 'remaining'
//   compare     := ('==' | '!=' | '<' | '<=' | '>' | '>=') value | 'is' ['not'] value
//
// Quantities (name, arguments, value type) are a table in script.cpp (kQuantities): adding
// one is one row. Boolean quantities (lost_ball, wireless_down, alive) stand alone.

#include <fourlegs/game_controller/phase.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/penalties.hpp>
#include <fourlegs/league/roles.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace fourlegs::game_controller::script {

using league::Penalty;
using league::Point;
using league::Team;

// A span of game time in milliseconds.
struct Duration {
  std::int64_t ms = 0;
  friend auto operator<=>(const Duration&, const Duration&) = default;
};

// The optional time prefix of a line: `at` (absolute game time) or `after` (relative to the
// previous line's time).
struct Time {
  enum class Kind : std::uint8_t { At, After };
  Kind kind = Kind::At;
  Duration value;
  friend bool operator==(const Time&, const Time&) = default;
};

struct RobotId {
  Team team = Team::Blue;
  int player = 1;  // 1..league::kPlayersPerTeam
  friend bool operator==(const RobotId&, const RobotId&) = default;
};

// A team, or some of its players (players empty = the whole team).
struct RobotGroup {
  Team team = Team::Blue;
  std::vector<int> players;
  friend bool operator==(const RobotGroup&, const RobotGroup&) = default;
};

// A union of groups: `blue 1 2, red`; in net commands also `controller`, the game controller
// (its gc/state is the "game controller data" of thesis 7.5's wireless-down check).
struct RobotSet {
  std::vector<RobotGroup> groups;
  bool controller = false;
  friend bool operator==(const RobotSet&, const RobotSet&) = default;
};

// Which links a fault applies to: a link is a sender and a receiver; an absent side matches
// every endpoint (robots, controller and simulator alike).
struct LinkSelector {
  std::optional<RobotSet> from;
  std::optional<RobotSet> to;
  friend bool operator==(const LinkSelector&, const LinkSelector&) = default;
};

// ---- Conditions --------------------------------------------------------------------------

// The roles a script names are the league's (`none`, a robot that has not decided yet, is not
// one a script can ask for).
using league::Role;
enum class Half : std::uint8_t { First, Second };

enum class CompareOp : std::uint8_t { Truthy, Eq, Ne, Lt, Le, Gt, Ge };

struct ScoreLine {
  int blue = 0;
  int red = 0;
  friend bool operator==(const ScoreLine&, const ScoreLine&) = default;
};

// The right-hand side of a comparison; which alternative is allowed depends on the quantity.
// A vector of RobotId is a set of robots (empty = `none`).
using Value = std::variant<std::monostate, double, Role, Penalty, Phase, Half, Team, ScoreLine, std::vector<RobotId>>;

enum class QuantityArgs : std::uint8_t { None, Team, Robot, OptionalRobot };
enum class ValueType : std::uint8_t { Bool, Number, Role, Penalty, State, Half, Team, Score, Robots };

// The quantities a condition can read. Adding one is one enumerator: the compiler then names
// every switch that must learn it (quantity_info, the printer, the runner's observation).
enum class QuantityKind : std::uint8_t {
  Role,
  Attackers,
  Supporters,
  Strikers,
  Defenders,
  Goalies,
  Score,
  Penalty,
  LostBall,
  WirelessDown,
  Alive,
  Missing,
  State,
  Half,
  SecondsRemaining,
  Kickoff,
};
inline constexpr int kQuantityKinds = static_cast<int>(QuantityKind::Kickoff) + 1;

// A quantity of game state or team messages, with its arguments.
struct Quantity {
  QuantityKind kind = QuantityKind::State;
  std::optional<Team> team;
  std::optional<int> player;
  friend bool operator==(const Quantity&, const Quantity&) = default;
};

struct Comparison {
  Quantity quantity;
  CompareOp op = CompareOp::Truthy;
  Value value;  // monostate for Truthy
  friend bool operator==(const Comparison&, const Comparison&) = default;
};

struct Condition {
  enum class Kind : std::uint8_t { Compare, And, Or, Not };
  Kind kind = Kind::Compare;
  Comparison compare;               // Kind::Compare
  std::vector<Condition> operands;  // And / Or: two or more; Not: one
  friend bool operator==(const Condition&, const Condition&) = default;
};

struct QuantityInfo {
  QuantityKind kind;
  std::string_view name;  // canonical, e.g. "role", "attackers", "score", "seconds_remaining"
  QuantityArgs args;
  ValueType type;
  std::string_view help;
};
const QuantityInfo& quantity_info(QuantityKind kind);
// Every quantity, in QuantityKind order.
const std::vector<QuantityInfo>& quantities();
const QuantityInfo* find_quantity(std::string_view name);

// ---- Commands ----------------------------------------------------------------------------

struct SetState {
  Phase state = Phase::Initial;  // initial, ready, set, play (Playing), finish (Finished)
  int line = 0;
  friend bool operator==(const SetState&, const SetState&) = default;
};
struct Kickoff {
  Team team = Team::Blue;
  int line = 0;
  friend bool operator==(const Kickoff&, const Kickoff&) = default;
};
struct Goal {
  Team team = Team::Blue;
  int line = 0;
  friend bool operator==(const Goal&, const Goal&) = default;
};
struct BallOut {
  Team by = Team::Blue;       // the team that kicked it out
  std::optional<Point> exit;  // where it left the field, cm, world frame
  int line = 0;
  friend bool operator==(const BallOut&, const BallOut&) = default;
};
struct PlaceBall {
  Point position;
  int line = 0;
  friend bool operator==(const PlaceBall&, const PlaceBall&) = default;
};
struct Penalise {
  RobotId robot;
  Penalty penalty = Penalty::BallHolding;  // never Penalty::None
  int line = 0;
  // `penalise blue attacker ...`: whoever of robot.team announces the attacker role when the
  // command runs (robot.player is then 0); the executor picks it.
  bool the_attacker = false;
  friend bool operator==(const Penalise&, const Penalise&) = default;
};
struct Unpenalise {
  RobotId robot;
  int line = 0;
  friend bool operator==(const Unpenalise&, const Unpenalise&) = default;
};
struct Formation {
  Team team = Team::Blue;
  std::variant<int, std::string> formation;  // a number, or a name like "supporter_defender"
  int line = 0;
  friend bool operator==(const Formation&, const Formation&) = default;
};
struct NetLoss {
  double probability = 0.0;  // 0..1
  LinkSelector links;
  int line = 0;
  friend bool operator==(const NetLoss&, const NetLoss&) = default;
};
struct NetDuplicate {
  double probability = 0.0;  // 0..1
  LinkSelector links;
  int line = 0;
  friend bool operator==(const NetDuplicate&, const NetDuplicate&) = default;
};
struct NetDelay {
  Duration delay;
  Duration jitter;
  LinkSelector links;
  int line = 0;
  friend bool operator==(const NetDelay&, const NetDelay&) = default;
};
// Cuts every link between a member of `a` and a member of `b`, both ways; a robot is never
// cut from itself (`net partition blue 2 from blue` isolates blue 2 from its teammates).
struct NetPartition {
  RobotSet a;
  RobotSet b;
  int line = 0;
  friend bool operator==(const NetPartition&, const NetPartition&) = default;
};
struct NetHeal {  // clears every fault
  int line = 0;
  friend bool operator==(const NetHeal&, const NetHeal&) = default;
};

struct ProcessTarget {
  enum class Kind : std::uint8_t { Robot, Controller, Simulator };
  Kind kind = Kind::Robot;
  RobotId robot;  // Kind::Robot only
  friend bool operator==(const ProcessTarget&, const ProcessTarget&) = default;
};
struct Kill {  // kill -9, carried out by the launcher
  ProcessTarget target;
  int line = 0;
  friend bool operator==(const Kill&, const Kill&) = default;
};
struct Restart {
  ProcessTarget target;
  int line = 0;
  friend bool operator==(const Restart&, const Restart&) = default;
};
struct StallSim {
  Duration duration;
  int line = 0;
  friend bool operator==(const StallSim&, const StallSim&) = default;
};
struct WaitUntil {
  Condition condition;
  std::optional<Duration> within;  // fails the script when the condition is not met in time
  int line = 0;
  friend bool operator==(const WaitUntil&, const WaitUntil&) = default;
};
struct Expect {
  std::optional<std::string> label;
  Condition condition;
  Duration within;
  int line = 0;
  friend bool operator==(const Expect&, const Expect&) = default;
};
// Records the fraction of game time over `duration` during which the condition holds (docs/scenarios.md
// scenario a); with `min`, the script fails when the fraction is lower.
struct Measure {
  std::string label;
  Condition condition;
  Duration duration;
  std::optional<double> min_fraction;
  int line = 0;
  friend bool operator==(const Measure&, const Measure&) = default;
};

using Command =
    std::variant<SetState, Kickoff, Goal, BallOut, PlaceBall, Penalise, Unpenalise, Formation, NetLoss, NetDuplicate,
                 NetDelay, NetPartition, NetHeal, Kill, Restart, StallSim, WaitUntil, Expect, Measure>;

struct TimedCommand {
  std::optional<Time> at;
  Command command;
  int line = 0;
  friend bool operator==(const TimedCommand&, const TimedCommand&) = default;
};

struct Script {
  std::string file;
  std::vector<TimedCommand> commands;
};

struct ParseError {
  std::string file;  // empty for a console line
  int line = 0;      // 1-based
  int column = 0;    // 1-based byte offset
  std::string message;
  // "file:line:column: message" (without "file:" when file is empty).
  std::string to_string() const;
};

// Parses a whole script; on failure returns every error, in line order (one per line at most,
// plus out-of-order times).
std::variant<Script, std::vector<ParseError>> parse_script(std::string_view text, std::string_view file_name);
// Parses one console line (no time prefix allowed; a blank or comment line is an error).
std::variant<Command, ParseError> parse_command(std::string_view line);
// Parses one line that may carry a time prefix, as a script line.
std::variant<TimedCommand, ParseError> parse_timed_command(std::string_view line);

// Canonical text that parses back to the same AST (except the line number).
std::string to_string(const Command& command);
std::string to_string(const TimedCommand& command);
std::string to_string(const Condition& condition);
std::string to_string(Duration duration);
std::string to_string(const Script& script);

int line_of(const Command& command);

}  // namespace fourlegs::game_controller::script
