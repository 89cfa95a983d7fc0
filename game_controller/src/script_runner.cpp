#include <fourlegs/game_controller/script_runner.hpp>

#include <fourlegs/league/formations.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <type_traits>
#include <utility>
#include <variant>

namespace fourlegs::game_controller {

const TeamMessageView* fresh_message(const ScriptObservation& observation, int slot) {
  if (slot < 0 || slot >= kRobotSlots) return nullptr;
  const auto& message = observation.team_messages[static_cast<size_t>(slot)];
  if (!message || message->age_ms > kTeamMessageFreshMs) return nullptr;
  return &*message;
}

const TeamMessageView* on_field_message(const ScriptObservation& observation, int slot) {
  const TeamMessageView* message = fresh_message(observation, slot);
  if (!message || !observation.status) return message;
  const auto& player = observation.status->players[static_cast<size_t>(slot / league::kPlayersPerTeam)]
                                                  [static_cast<size_t>(slot % league::kPlayersPerTeam)];
  return player.penalty != league::Penalty::None ? nullptr : message;
}

int announced_attacker(const ScriptObservation& observation, int team) {
  for (int player = 1; player <= league::kPlayersPerTeam; ++player) {
    const auto* message = on_field_message(observation, league::slot_of(team, player));
    if (message && message->role == league::Role::Attacker) return player;
  }
  return 0;
}

int robots_announcing(const ScriptObservation& observation, int team, league::Role role) {
  int count = 0;
  for (int player = 1; player <= league::kPlayersPerTeam; ++player) {
    const auto* message = on_field_message(observation, league::slot_of(team, player));
    if (message && message->role == role) ++count;
  }
  return count;
}

namespace {

using script::CompareOp;
using script::Comparison;
using script::Condition;

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

// "5 s", "1.2 s", "0.25 s".
std::string seconds_text(uint64_t ms) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", static_cast<double>(ms) / 1000.0);
  std::string text = buffer;
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text + " s";
}

std::string number_text(double value) {
  char buffer[32];
  if (value == std::floor(value) && std::fabs(value) < 1e15) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
  }
  return buffer;
}

std::string state_name(Phase phase) { return std::string(league::game_phase_word(phase)); }

// What a quantity is now: unknown (monostate), a truth value, or a script value.
// A set of robots (the `missing` quantity) is kept sorted by team and player, so == compares sets.
using Observed = std::variant<std::monostate, bool, double, script::Role, league::Penalty, Phase, script::Half,
                              league::Team, script::ScoreLine, std::vector<script::RobotId>>;

std::vector<script::RobotId> sorted_robots(std::vector<script::RobotId> robots) {
  std::sort(robots.begin(), robots.end(), [](const script::RobotId& a, const script::RobotId& b) {
    return std::pair(static_cast<int>(a.team), a.player) < std::pair(static_cast<int>(b.team), b.player);
  });
  robots.erase(std::unique(robots.begin(), robots.end()), robots.end());
  return robots;
}

std::string observed_text(const Observed& value) {
  return std::visit(Overloaded{
                        [](std::monostate) -> std::string { return "unknown"; },
                        [](bool b) -> std::string { return b ? "true" : "false"; },
                        [](double d) { return number_text(d); },
                        [](script::Role r) { return std::string(league::role_name(r)); },
                        [](league::Penalty p) { return std::string(league::penalty_name(p)); },
                        [](Phase p) -> std::string { return state_name(p); },
                        [](script::Half h) -> std::string { return h == script::Half::First ? "first" : "second"; },
                        [](league::Team t) { return std::string(league::team_name(t)); },
                        [](const script::ScoreLine& s) { return std::to_string(s.blue) + "-" + std::to_string(s.red); },
                        [](const std::vector<script::RobotId>& robots) -> std::string {
                          if (robots.empty()) return "none";
                          std::string text;
                          for (const auto& robot : robots) {
                            if (!text.empty()) text += ", ";
                            text += std::string(league::team_name(robot.team)) + " " + std::to_string(robot.player);
                          }
                          return text;
                        },
                    },
                    value);
}

void collect_comparisons(const Condition& condition, std::vector<const Comparison*>& out) {
  if (condition.kind == Condition::Kind::Compare) {
    out.push_back(&condition.compare);
    return;
  }
  for (const auto& operand : condition.operands) collect_comparisons(operand, out);
}

std::optional<int> slot_of(const script::Quantity& quantity) {
  if (!quantity.team || !quantity.player) return std::nullopt;
  if (!league::is_player(*quantity.player)) return std::nullopt;
  return league::slot_of(*quantity.team, *quantity.player);
}

// A robot's fresh team message, if it has one and the quantity names a robot.
const TeamMessageView* robot_message(const script::Quantity& quantity, const ScriptObservation& observation) {
  auto slot = slot_of(quantity);
  return slot ? fresh_message(observation, *slot) : nullptr;
}

Observed count_announcing(const script::Quantity& quantity, const ScriptObservation& observation, league::Role code) {
  if (!quantity.team) return {};
  return static_cast<double>(robots_announcing(observation, static_cast<int>(*quantity.team), code));
}

Observed observe(const script::Quantity& quantity, const ScriptObservation& observation) {
  using script::QuantityKind;
  const GameStatus* status = observation.status;
  switch (quantity.kind) {
    case QuantityKind::Alive: {
      auto slot = slot_of(quantity);
      if (!slot) return {};
      return fresh_message(observation, *slot) != nullptr;
    }
    case QuantityKind::LostBall: {
      const auto* message = robot_message(quantity, observation);
      if (!message) return {};
      return message->has_lost_ball;
    }
    case QuantityKind::WirelessDown: {
      const auto* message = robot_message(quantity, observation);
      if (!message) return {};
      return message->wireless_down;
    }
    case QuantityKind::Missing: {
      const auto* message = robot_message(quantity, observation);
      if (!message) return {};
      std::vector<script::RobotId> missing;
      for (int player = 1; player <= league::kPlayersPerTeam; ++player) {
        if ((message->missing_players & (1u << (player - 1))) != 0) missing.push_back({*quantity.team, player});
      }
      return sorted_robots(std::move(missing));
    }
    case QuantityKind::Role: {
      const auto* message = robot_message(quantity, observation);
      if (!message) return {};
      // A penalised robot is off the field and has no role there, whatever it last announced.
      if (!on_field_message(observation, *slot_of(quantity))) return {};
      // A robot that has not decided yet announces none, unknown to a condition.
      if (!message->role || *message->role == league::Role::None) return {};
      return *message->role;
    }
    case QuantityKind::Attackers: return count_announcing(quantity, observation, league::Role::Attacker);
    case QuantityKind::Supporters: return count_announcing(quantity, observation, league::Role::Supporter);
    case QuantityKind::Strikers: return count_announcing(quantity, observation, league::Role::Striker);
    case QuantityKind::Defenders: return count_announcing(quantity, observation, league::Role::Defender);
    case QuantityKind::Goalies: return count_announcing(quantity, observation, league::Role::Goalie);
    case QuantityKind::State: {
      if (quantity.player) {
        // As the robot last heard it: a robot that has the game state announces it.
        const auto* message = robot_message(quantity, observation);
        if (!message || !message->game_state) return {};
        return *message->game_state;
      }
      if (!status) return {};
      return status->phase;
    }
    case QuantityKind::Score:
      if (!status) return {};
      if (quantity.team) return static_cast<double>(status->score[static_cast<size_t>(*quantity.team)]);
      return script::ScoreLine{status->score[0], status->score[1]};
    case QuantityKind::Penalty:
      if (!status || !slot_of(quantity)) return {};
      return status->players[static_cast<size_t>(*quantity.team)][static_cast<size_t>(*quantity.player - 1)].penalty;
    case QuantityKind::Half:
      if (!status) return {};
      return status->first_half ? script::Half::First : script::Half::Second;
    case QuantityKind::SecondsRemaining:
      if (!status) return {};
      return static_cast<double>(status->secs_remaining);
    case QuantityKind::Kickoff:
      if (!status) return {};
      return status->kick_off_team == 0 ? league::Team::Blue : league::Team::Red;
  }
  return {};
}

// The right-hand side as an Observed, to compare with like alternatives.
Observed expected_of(const script::Value& value) {
  return std::visit(Overloaded{
                        [](std::monostate) -> Observed { return {}; },
                        [](const std::vector<script::RobotId>& robots) -> Observed { return sorted_robots(robots); },
                        [](const auto& v) -> Observed { return v; },
                    },
                    value);
}

bool compare(const Comparison& comparison, const ScriptObservation& observation) {
  const Observed now = observe(comparison.quantity, observation);
  if (std::holds_alternative<std::monostate>(now)) return false;  // unknown: every comparison is false
  if (comparison.op == CompareOp::Truthy) {
    const bool* b = std::get_if<bool>(&now);
    return b && *b;
  }
  const Observed expected = expected_of(comparison.value);
  if (const double* n = std::get_if<double>(&now)) {
    const double* e = std::get_if<double>(&expected);
    if (!e) return false;
    switch (comparison.op) {
      case CompareOp::Eq: return *n == *e;
      case CompareOp::Ne: return *n != *e;
      case CompareOp::Lt: return *n < *e;
      case CompareOp::Le: return *n <= *e;
      case CompareOp::Gt: return *n > *e;
      case CompareOp::Ge: return *n >= *e;
      case CompareOp::Truthy: return false;
    }
    return false;
  }
  if (now.index() != expected.index()) return false;
  switch (comparison.op) {
    case CompareOp::Eq: return now == expected;
    case CompareOp::Ne: return now != expected;
    default: return false;  // the parser allows order comparisons on numbers only
  }
}

bool holds(const Condition& condition, const ScriptObservation& observation) {
  switch (condition.kind) {
    case Condition::Kind::Compare: return compare(condition.compare, observation);
    case Condition::Kind::And:
      return std::all_of(condition.operands.begin(), condition.operands.end(),
                         [&](const Condition& c) { return holds(c, observation); });
    case Condition::Kind::Or:
      return std::any_of(condition.operands.begin(), condition.operands.end(),
                         [&](const Condition& c) { return holds(c, observation); });
    case Condition::Kind::Not: return condition.operands.empty() || !holds(condition.operands.front(), observation);
  }
  return false;
}

// "(was 2)" for one quantity, "(was attackers of blue 2, state playing)" for several.
std::string was_text(const Condition& condition, const ScriptObservation& observation) {
  std::vector<const Comparison*> comparisons;
  collect_comparisons(condition, comparisons);
  if (comparisons.size() == 1) return "(was " + observed_text(observe(comparisons[0]->quantity, observation)) + ")";
  std::string text = "(was ";
  for (size_t i = 0; i < comparisons.size(); ++i) {
    Condition single;
    single.compare.quantity = comparisons[i]->quantity;
    if (i > 0) text += ", ";
    text += script::to_string(single) + " " + observed_text(observe(comparisons[i]->quantity, observation));
  }
  return text + ")";
}

std::string label_text(const std::optional<std::string>& label, const Condition& condition) {
  return "'" + (label ? *label : script::to_string(condition)) + "'";
}

// Whether the command gives a verdict or a figure (a result line) when it is done.
bool judges(const script::Command& command) {
  if (const auto* wait = std::get_if<script::WaitUntil>(&command)) return wait->within.has_value();
  return std::holds_alternative<script::Expect>(command) || std::holds_alternative<script::Measure>(command);
}

}  // namespace

const char* outside_action_kind_name(OutsideAction::Kind kind) {
  switch (kind) {
    case OutsideAction::Kind::Net: return "net";
    case OutsideAction::Kind::Kill: return "kill";
    case OutsideAction::Kind::Restart: return "restart";
    case OutsideAction::Kind::Stall: return "stall";
    case OutsideAction::Kind::KillAndRestart: return "kill and restart";
  }
  return "?";
}

ScriptRunner::ScriptRunner(script::Script script) : script_(std::move(script)) {}

std::vector<int> ScriptRunner::resume(const std::vector<DoneLine>& done) {
  std::map<int, const DoneLine*> by_line;
  for (const auto& line : done) by_line[line.line] = &line;
  size_t resume_at = 0;  // after the last command done, in script order
  for (size_t i = 0; i < script_.commands.size(); ++i) {
    if (by_line.contains(script_.commands[i].line)) resume_at = i + 1;
  }
  std::vector<int> lost;
  for (size_t i = 0; i < resume_at; ++i) {
    const auto& command = script_.commands[i];
    const auto found = by_line.find(command.line);
    if (found != by_line.end()) {
      for (const auto& result : found->second->results) {
        if (result.verdict == Verdict::Fail) failed_ = true;
        results_.push_back(result);
      }
      continue;
    }
    lost.push_back(command.line);
    if (judges(command.command)) {
      failed_ = true;
      results_.push_back({Verdict::Fail, command.line,
                          "FAIL line " + std::to_string(command.line) +
                              ": its outcome was lost with a damaged journal record (it ran before the controller "
                              "restarted and is not run again)"});
    }
  }
  index_ = resume_at;
  results_taken_ = results_.size();
  results_at_last_done_ = results_.size();
  return lost;
}

void ScriptRunner::append(script::TimedCommand command) { script_.commands.push_back(std::move(command)); }

std::vector<DoneLine> ScriptRunner::take_done_lines() { return std::exchange(done_, {}); }

void ScriptRunner::done(int line) {
  DoneLine record{line, {}};
  record.results.assign(results_.begin() + static_cast<std::ptrdiff_t>(results_at_last_done_), results_.end());
  results_at_last_done_ = results_.size();
  done_.push_back(std::move(record));
}

void ScriptRunner::kill_with_restart(const script::Kill& kill, int line) {
  const bool controller = kill.target.kind == script::ProcessTarget::Kind::Controller;
  const std::string name = controller ? "controller" : "sim";
  const script::TimedCommand* next = index_ + 1 < script_.commands.size() ? &script_.commands[index_ + 1] : nullptr;
  const auto* restart = next ? std::get_if<script::Restart>(&next->command) : nullptr;
  if (!restart || restart->target != kill.target || (next->at && next->at->kind != script::Time::Kind::After)) {
    fail(line, "FAIL line " + std::to_string(line) + ": kill " + name + " must be followed by 'restart " + name +
                   "' (at once or 'after D'): the script runs in the controller on the simulator's clock, so nothing "
                   "after a kill of either could restart it; nothing was killed");
    return;
  }
  const uint64_t delay_ms = next->at ? static_cast<uint64_t>(std::max<int64_t>(next->at->value.ms, 0)) : 0;
  outside_.push_back(OutsideAction{OutsideAction::Kind::KillAndRestart,
                                   "kill " + name + ", then " + script::to_string(*next), line, kill.target, delay_ms});
  paired_restart_ = true;
}

std::vector<ScriptResult> ScriptRunner::take_new_results() {
  std::vector<ScriptResult> fresh(results_.begin() + static_cast<std::ptrdiff_t>(results_taken_), results_.end());
  results_taken_ = results_.size();
  return fresh;
}

std::vector<OutsideAction> ScriptRunner::take_outside_actions() { return std::exchange(outside_, {}); }

void ScriptRunner::pass(int line, std::string text) {
  results_.push_back(ScriptResult{Verdict::Pass, line, std::move(text)});
}

void ScriptRunner::fail(int line, std::string text) {
  failed_ = true;
  results_.push_back(ScriptResult{Verdict::Fail, line, std::move(text)});
}

void ScriptRunner::measured(int line, std::string text) {
  results_.push_back(ScriptResult{Verdict::Measure, line, std::move(text)});
}

bool ScriptRunner::gate_open(const script::TimedCommand& command, uint64_t game_time_ms, uint64_t sim_time_ms) const {
  if (!command.at) return true;
  const auto value = static_cast<uint64_t>(std::max<int64_t>(command.at->value.ms, 0));
  if (command.at->kind == script::Time::Kind::At) return game_time_ms >= value;
  return sim_time_ms >= previous_done_sim_ms_.value_or(sim_time_ms) + value;
}

void ScriptRunner::start(const script::TimedCommand& timed, uint64_t sim_time_ms, Referee& referee,
                         const ScriptObservation& observation) {
  started_ = true;
  start_sim_ms_ = sim_time_ms;
  const int line = timed.line;
  auto referee_result = [&](const CommandError& error) {
    if (error)
      fail(line, "FAIL line " + std::to_string(line) + ": " + script::to_string(timed.command) + ": " + *error);
  };
  auto net = [&] {
    outside_.push_back(
        OutsideAction{OutsideAction::Kind::Net, script::to_string(timed.command), line, {}, 0, timed.command});
  };
  std::visit(Overloaded{
                 [&](const script::SetState& c) { referee_result(referee.set_phase(c.state)); },
                 [&](const script::Kickoff& c) { referee_result(referee.set_kick_off(static_cast<int>(c.team))); },
                 [&](const script::Goal& c) { referee_result(referee.goal(static_cast<int>(c.team))); },
                 [&](const script::BallOut& c) { referee_result(referee.ball_out(static_cast<int>(c.by), c.exit)); },
                 [&](const script::PlaceBall& c) { referee_result(referee.place_ball(c.position)); },
                 [&](const script::Penalise& c) {
                   const int team = static_cast<int>(c.robot.team);
                   const int player = c.the_attacker ? announced_attacker(observation, team) : c.robot.player;
                   if (player == 0) {
                     referee_result("no robot of " + std::string(league::team_name(c.robot.team)) +
                                    " on the field announces the attacker role now; wait until attackers of " +
                                    std::string(league::team_name(c.robot.team)) + " >= 1 first");
                     return;
                   }
                   referee_result(referee.penalise(team, player, c.penalty));
                 },
                 [&](const script::Unpenalise& c) {
                   referee_result(referee.unpenalise(static_cast<int>(c.robot.team), c.robot.player));
                 },
                 [&](const script::Formation& c) {
                   std::optional<int> number;
                   if (const int* given = std::get_if<int>(&c.formation)) {
                     number = *given;
                   } else if (auto named = league::formation_from_name(std::get<std::string>(c.formation))) {
                     number = static_cast<int>(*named);
                   }
                   if (!number) {
                     referee_result("unknown formation '" + std::get<std::string>(c.formation) + "'");
                   } else if (*number < 0 || *number > 255) {
                     referee_result("formation number " + std::to_string(*number) + " does not fit the signal (0-255)");
                   } else {
                     referee_result(referee.set_formation(static_cast<int>(c.team), static_cast<uint8_t>(*number)));
                   }
                 },
                 [&](const script::NetLoss&) { net(); },
                 [&](const script::NetDuplicate&) { net(); },
                 [&](const script::NetDelay&) { net(); },
                 [&](const script::NetPartition&) { net(); },
                 [&](const script::NetHeal&) { net(); },
                 [&](const script::Kill& c) {
                   if (c.target.kind == script::ProcessTarget::Kind::Robot) {
                     outside_.push_back(
                         OutsideAction{OutsideAction::Kind::Kill, script::to_string(timed.command), line, c.target});
                   } else {
                     kill_with_restart(c, line);
                   }
                 },
                 [&](const script::Restart& c) {
                   outside_.push_back(
                       OutsideAction{OutsideAction::Kind::Restart, script::to_string(timed.command), line, c.target});
                 },
                 [&](const script::StallSim& c) {
                   outside_.push_back(OutsideAction{OutsideAction::Kind::Stall,
                                                    script::to_string(timed.command),
                                                    line,
                                                    {},
                                                    static_cast<uint64_t>(std::max<int64_t>(c.duration.ms, 0))});
                 },
                 [&](const script::WaitUntil&) {},
                 [&](const script::Expect&) {},
                 [&](const script::Measure& c) {
                   held_ms_ = 0;
                   last_sample_sim_ms_ = sim_time_ms;
                   last_value_ = holds(c.condition, observation);
                   blind_at_start_ms_ = observation.blind_ms;
                 },
             },
             timed.command);
}

bool ScriptRunner::advance(const script::TimedCommand& timed, uint64_t sim_time_ms,
                           const ScriptObservation& observation) {
  const std::string at_line = "line " + std::to_string(timed.line);
  const uint64_t elapsed = sim_time_ms >= start_sim_ms_ ? sim_time_ms - start_sim_ms_ : 0;
  return std::visit(
      Overloaded{
          [&](const script::WaitUntil& c) {
            if (holds(c.condition, observation)) return true;
            if (c.within && elapsed >= static_cast<uint64_t>(c.within->ms)) {
              fail(timed.line, "FAIL " + at_line + ": " + script::to_string(c.condition) + " not true within " +
                                   seconds_text(static_cast<uint64_t>(c.within->ms)) + " " +
                                   was_text(c.condition, observation));
              return true;
            }
            return false;
          },
          [&](const script::Expect& c) {
            if (holds(c.condition, observation)) {
              pass(timed.line,
                   "PASS " + at_line + " " + label_text(c.label, c.condition) + " after " + seconds_text(elapsed));
              return true;
            }
            if (elapsed >= static_cast<uint64_t>(c.within.ms)) {
              fail(timed.line, "FAIL " + at_line + (c.label ? " '" + *c.label + "'" : std::string()) + ": " +
                                   script::to_string(c.condition) + " not true within " +
                                   seconds_text(static_cast<uint64_t>(c.within.ms)) + " " +
                                   was_text(c.condition, observation));
              return true;
            }
            return false;
          },
          [&](const script::Measure& c) {
            const uint64_t duration = static_cast<uint64_t>(std::max<int64_t>(c.duration.ms, 0));
            const uint64_t end = start_sim_ms_ + duration;
            const uint64_t until = std::min(std::max(sim_time_ms, last_sample_sim_ms_), end);
            if (last_value_ && until > last_sample_sim_ms_) held_ms_ += until - last_sample_sim_ms_;
            last_sample_sim_ms_ = std::max(last_sample_sim_ms_, until);
            last_value_ = holds(c.condition, observation);
            if (sim_time_ms < end) return false;
            // A referee that saw no world for part of the measure cannot say what held then.
            if (const uint64_t blind = observation.blind_ms - std::min(observation.blind_ms, blind_at_start_ms_);
                blind > 0) {
              const std::string text = at_line + " '" + c.label + "' over " + seconds_text(duration) +
                                       ": no figure, the referee was blind (no world frames) for " +
                                       seconds_text(blind) + " of it";
              if (c.min_fraction) {
                fail(timed.line, "FAIL " + text);
              } else {
                measured(timed.line, "MEASURE " + text);
              }
              return true;
            }
            const double fraction = duration == 0 ? (last_value_ ? 1.0 : 0.0)
                                                  : static_cast<double>(held_ms_) / static_cast<double>(duration);
            char figure[32];
            std::snprintf(figure, sizeof figure, "%.3f", fraction);
            std::string text = at_line + " '" + c.label + "' held " + figure + " of " + seconds_text(duration);
            if (c.min_fraction) {
              char min[32];
              std::snprintf(min, sizeof min, "%.3f", *c.min_fraction);
              if (fraction < *c.min_fraction) {
                fail(timed.line, "FAIL " + text + " (min " + min + ")");
              } else {
                pass(timed.line, "PASS " + text + " (min " + min + ")");
              }
            } else {
              measured(timed.line, "MEASURE " + text);
            }
            return true;
          },
          [](const auto&) { return true; },  // instantaneous commands
      },
      timed.command);
}

void ScriptRunner::step(uint64_t game_time_ms, uint64_t sim_time_ms, Referee& referee,
                        const ScriptObservation& observation) {
  if (!previous_done_sim_ms_) previous_done_sim_ms_ = sim_time_ms;
  while (true) {
    if (finished()) return;
    const auto& timed = script_.commands[index_];
    if (!started_) {
      if (!gate_open(timed, game_time_ms, sim_time_ms)) return;
      start(timed, sim_time_ms, referee, observation);
    }
    if (!advance(timed, sim_time_ms, observation)) return;
    started_ = false;
    previous_done_sim_ms_ = sim_time_ms;
    done(timed.line);
    ++index_;
    if (paired_restart_) {
      // Nothing more this step: the launcher is about to kill the controller or the simulator,
      // and what follows must not race with that.
      paired_restart_ = false;
      done(script_.commands[index_].line);
      ++index_;
      return;
    }
  }
}

}  // namespace fourlegs::game_controller
