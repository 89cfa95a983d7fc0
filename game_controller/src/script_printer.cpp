// The script language's printer: every command and condition back as text that parses to the
// same value (script.hpp, to_string).

#include "script_language.hpp"

#include <cstdio>

namespace fourlegs::game_controller::script {

namespace detail {

std::string clock_text(Duration duration) {
  if (duration.ms % 1000 != 0) return to_string(duration);
  const std::int64_t seconds = duration.ms / 1000;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%lld:%02lld", static_cast<long long>(seconds / 60),
                static_cast<long long>(seconds % 60));
  return buffer;
}

}  // namespace detail

namespace {

using namespace detail;

std::string team_text(Team team) { return std::string(league::team_name(team)); }
std::string robot_text(const RobotId& robot) { return team_text(robot.team) + " " + std::to_string(robot.player); }

std::string robots_text(const RobotSet& set) {
  std::string out;
  for (std::size_t i = 0; i < set.groups.size(); ++i) {
    if (i > 0) out += ", ";
    out += team_text(set.groups[i].team);
    for (int player : set.groups[i].players) out += " " + std::to_string(player);
  }
  if (set.controller) out += set.groups.empty() ? "controller" : ", controller";
  return out;
}

std::string links_text(const LinkSelector& links) {
  std::string out;
  if (links.from) out += " from " + robots_text(*links.from);
  if (links.to) out += " to " + robots_text(*links.to);
  return out;
}

std::string target_text(const ProcessTarget& target) {
  switch (target.kind) {
    case ProcessTarget::Kind::Controller: return "controller";
    case ProcessTarget::Kind::Simulator: return "sim";
    case ProcessTarget::Kind::Robot: break;
  }
  return robot_text(target.robot);
}

std::string quote(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string value_text(const Value& value) {
  struct Visitor {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(double v) const { return format_number(v); }
    std::string operator()(Role v) const { return std::string(league::role_name(v)); }
    std::string operator()(Penalty v) const { return std::string(league::penalty_name(v)); }
    std::string operator()(Phase v) const { return state_word(v); }
    std::string operator()(Half v) const { return v == Half::First ? "first" : "second"; }
    std::string operator()(Team v) const { return team_text(v); }
    std::string operator()(const ScoreLine& v) const { return std::to_string(v.blue) + "-" + std::to_string(v.red); }
    std::string operator()(const std::vector<RobotId>& v) const {
      if (v.empty()) return "none";
      std::string out;
      for (std::size_t i = 0; i < v.size(); ++i) out += (i > 0 ? ", " : "") + robot_text(v[i]);
      return out;
    }
  };
  return std::visit(Visitor{}, value);
}

std::string comparison_text(const Comparison& comparison) {
  const Quantity& q = comparison.quantity;
  std::string out;
  if (q.kind == QuantityKind::SecondsRemaining) {
    out = "seconds remaining";
  } else if (q.kind == QuantityKind::Score) {
    out = "score";
    if (q.team) out += " " + team_text(*q.team);
  } else {
    out = quantity_info(q.kind).name;
    if (q.team) out += " of " + team_text(*q.team);
    if (q.player) out += " " + std::to_string(*q.player);
  }
  const bool numeric = std::holds_alternative<double>(comparison.value);
  switch (comparison.op) {
    case CompareOp::Truthy: return out;
    case CompareOp::Eq: out += numeric ? " == " : " is "; break;
    case CompareOp::Ne: out += numeric ? " != " : " is not "; break;
    case CompareOp::Lt: out += " < "; break;
    case CompareOp::Le: out += " <= "; break;
    case CompareOp::Gt: out += " > "; break;
    case CompareOp::Ge: out += " >= "; break;
  }
  return out + value_text(comparison.value);
}

struct CommandPrinter {
  std::string operator()(const SetState& c) const {
    switch (c.state) {
      case Phase::Playing: return "play";
      case Phase::Finished: return "finish";
      default: return state_word(c.state);
    }
  }
  std::string operator()(const Kickoff& c) const { return "kickoff " + team_text(c.team); }
  std::string operator()(const Goal& c) const { return "goal " + team_text(c.team); }
  std::string operator()(const BallOut& c) const {
    std::string out = "ball out by " + team_text(c.by);
    if (c.exit) out += " at " + format_number(c.exit->x_cm) + " " + format_number(c.exit->y_cm);
    return out;
  }
  std::string operator()(const PlaceBall& c) const {
    return "place ball " + format_number(c.position.x_cm) + " " + format_number(c.position.y_cm);
  }
  std::string operator()(const Penalise& c) const {
    const std::string who = c.the_attacker ? team_text(c.robot.team) + " attacker" : robot_text(c.robot);
    return "penalise " + who + " " + std::string(league::penalty_name(c.penalty));
  }
  std::string operator()(const Unpenalise& c) const { return "unpenalise " + robot_text(c.robot); }
  std::string operator()(const Formation& c) const {
    const auto* number = std::get_if<int>(&c.formation);
    return "formation " + team_text(c.team) + " " +
           (number ? std::to_string(*number) : std::get<std::string>(c.formation));
  }
  std::string operator()(const NetLoss& c) const {
    return "net loss " + format_number(c.probability) + links_text(c.links);
  }
  std::string operator()(const NetDuplicate& c) const {
    return "net duplicate " + format_number(c.probability) + links_text(c.links);
  }
  std::string operator()(const NetDelay& c) const {
    std::string out = "net delay " + to_string(c.delay);
    if (c.jitter.ms != 0) out += " jitter " + to_string(c.jitter);
    return out + links_text(c.links);
  }
  std::string operator()(const NetPartition& c) const {
    return "net partition " + robots_text(c.a) + " from " + robots_text(c.b);
  }
  std::string operator()(const NetHeal&) const { return "net heal"; }
  std::string operator()(const Kill& c) const { return "kill " + target_text(c.target); }
  std::string operator()(const Restart& c) const { return "restart " + target_text(c.target); }
  std::string operator()(const StallSim& c) const { return "stall sim " + to_string(c.duration); }
  std::string operator()(const WaitUntil& c) const {
    std::string out = "wait until " + to_string(c.condition);
    if (c.within) out += " within " + to_string(*c.within);
    return out;
  }
  std::string operator()(const Expect& c) const {
    std::string out = "expect ";
    if (c.label) out += quote(*c.label) + " ";
    return out + to_string(c.condition) + " within " + to_string(c.within);
  }
  std::string operator()(const Measure& c) const {
    std::string out = "measure " + quote(c.label) + " " + to_string(c.condition) + " for " + to_string(c.duration);
    if (c.min_fraction) out += " min " + format_number(*c.min_fraction);
    return out;
  }
};

}  // namespace

std::string to_string(Duration duration) {
  if (duration.ms % 1000 == 0) return std::to_string(duration.ms / 1000) + "s";
  return std::to_string(duration.ms) + "ms";
}

std::string to_string(const Condition& condition) {
  switch (condition.kind) {
    case Condition::Kind::Compare: return comparison_text(condition.compare);
    case Condition::Kind::Not: {
      const Condition& operand = condition.operands.at(0);
      const bool group = operand.kind == Condition::Kind::And || operand.kind == Condition::Kind::Or;
      return "not " + (group ? "(" + to_string(operand) + ")" : to_string(operand));
    }
    case Condition::Kind::And:
    case Condition::Kind::Or: {
      const bool is_and = condition.kind == Condition::Kind::And;
      std::string out;
      for (std::size_t i = 0; i < condition.operands.size(); ++i) {
        const Condition& operand = condition.operands[i];
        const bool group = operand.kind == Condition::Kind::Or || (is_and && operand.kind == Condition::Kind::And);
        if (i > 0) out += is_and ? " and " : " or ";
        out += group ? "(" + to_string(operand) + ")" : to_string(operand);
      }
      return out;
    }
  }
  return "";
}

std::string to_string(const Command& command) { return std::visit(CommandPrinter{}, command); }

std::string to_string(const TimedCommand& command) {
  std::string out;
  if (command.at) {
    out = command.at->kind == Time::Kind::At ? "at " + clock_text(command.at->value) + " "
                                             : "after " + to_string(command.at->value) + " ";
  }
  return out + to_string(command.command);
}

std::string to_string(const Script& script) {
  std::string out;
  for (const auto& command : script.commands) out += to_string(command) + "\n";
  return out;
}

}  // namespace fourlegs::game_controller::script
