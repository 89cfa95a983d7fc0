// The script language's recursive-descent parser; the grammar is in script.hpp.

#include "script_language.hpp"

#include <fourlegs/league/formations.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace fourlegs::game_controller::script {
namespace {

using namespace detail;

// ---- Parser ------------------------------------------------------------------------------

struct ParsedLine {
  std::optional<TimedCommand> command;  // empty for a blank or comment line
  int time_column = 0;
};

class Parser {
 public:
  Parser(std::vector<Token> tokens, int line) : tokens_(std::move(tokens)), line_(line) {}

  ParsedLine parse_line() {
    ParsedLine parsed;
    if (peek().kind == Token::Kind::End) return parsed;
    TimedCommand timed;
    timed.line = line_;
    if (is_word("at") || is_word("after")) {
      const Token keyword = next();
      parsed.time_column = keyword.column;
      const Token& value = peek();
      const std::string what =
          keyword.text == "at" ? "a game time (e.g. 1:30, 90 or 90s)" : "a duration (e.g. 5, 2s, 1500ms, 0:30)";
      if (value.kind != Token::Kind::Number) fail_expected(what);
      const auto ms = duration_ms_of(value.text, BareNumber::Seconds);
      if (!ms) fail(value, "bad time '" + printable(value.text) + "' after '" + keyword.text + "': expected " + what);
      next();
      timed.at = Time{keyword.text == "at" ? Time::Kind::At : Time::Kind::After, Duration{*ms}};
      if (peek().kind == Token::Kind::End) fail_expected("a command");
    }
    timed.command = parse_command();
    expect_end();
    parsed.command = std::move(timed);
    return parsed;
  }

  Command parse_command() {
    const Token& first = peek();
    if (first.kind != Token::Kind::Word) fail_expected("a command");
    const std::string word = next().text;
    if (const auto state = state_of(word)) {
      return SetState{*state, line_};
    }
    if (word == "kickoff") return Kickoff{expect_team(), line_};
    if (word == "goal") return Goal{expect_team(), line_};
    if (word == "ball") {
      expect_word("out");
      expect_word("by");
      BallOut out{expect_team(), std::nullopt, line_};
      if (is_word("at")) {
        next();
        out.exit = expect_point();
      }
      return out;
    }
    if (word == "place") {
      expect_word("ball");
      return PlaceBall{expect_point(), line_};
    }
    if (word == "penalise" || word == "penalize") {
      Penalise penalise{{}, Penalty::BallHolding, line_};
      if (peek_word_after_team("attacker")) {
        penalise.robot = {expect_team(), 0};
        next();
        penalise.the_attacker = true;
      } else {
        penalise.robot = expect_robot();
      }
      const Token& name = peek();
      const auto names = penalty_names(false);
      const std::string what = "a penalty (" + join_or(names) + ")";
      if (name.kind != Token::Kind::Word) fail_expected(what);
      const auto penalty = league::parse_penalty(name.text);
      if (penalty == Penalty::None) {
        fail(name, "'none' is not a penalty to give; write 'unpenalise " +
                       (penalise.the_attacker ? std::string(league::team_name(penalise.robot.team)) + " N"
                                              : robot_text(penalise.robot)) +
                       "'");
      }
      if (!penalty) fail_expected(what, suggestion(name.text, names));
      next();
      penalise.penalty = *penalty;
      return penalise;
    }
    if (word == "unpenalise" || word == "unpenalize") return Unpenalise{expect_robot(), line_};
    if (word == "formation") {
      Formation formation{expect_team(), 0, line_};
      const Token& value = peek();
      if (value.kind == Token::Kind::Word) {
        const std::string name = lower(value.text);
        if (!league::formation_from_name(name)) {
          std::vector<std::string_view> names;
          names.reserve(league::kFormationNames.size());
          for (const auto& entry : league::kFormationNames) names.push_back(entry.name);
          fail_expected("a formation (" + join_or(names) + ") or a formation number", suggestion(value.text, names));
        }
        next();
        formation.formation = name;
      } else if (value.kind == Token::Kind::Number) {
        const auto number = integer_of(value.text);
        if (!number || *number < 0 || *number > 1000) {
          fail(value, "bad formation number '" + printable(value.text) + "': expected a whole number from 0 to 1000");
        }
        next();
        formation.formation = static_cast<int>(*number);
      } else {
        fail_expected("a formation name (e.g. supporter_defender) or number");
      }
      return formation;
    }
    if (word == "net") return parse_net();
    if (word == "kill") return Kill{expect_target(), line_};
    if (word == "restart") return Restart{expect_target(), line_};
    if (word == "stall") {
      expect_word("sim");
      return StallSim{expect_duration(), line_};
    }
    if (word == "wait") {
      expect_word("until");
      WaitUntil wait{parse_condition(), std::nullopt, line_};
      if (is_word("within")) {
        next();
        wait.within = expect_duration();
      }
      return wait;
    }
    if (word == "expect") {
      Expect expect;
      expect.line = line_;
      if (peek().kind == Token::Kind::String) expect.label = next().text;
      expect.condition = parse_condition();
      expect_word("within", "after the condition");
      expect.within = expect_duration();
      return expect;
    }
    if (word == "measure") {
      Measure measure;
      measure.line = line_;
      if (peek().kind != Token::Kind::String) fail_expected("a label in quotes (e.g. \"one attacker\")");
      measure.label = next().text;
      measure.condition = parse_condition();
      expect_word("for", "after the condition");
      measure.duration = expect_duration();
      if (is_word("min")) {
        next();
        measure.min_fraction = expect_probability("fraction");
      }
      return measure;
    }
    if (word == "at" || word == "after") fail(first, "a time prefix ('" + word + "') must come first on the line");
    fail(first, "unknown command '" + printable(word) + "'" + suggestion(word, kCommandWords));
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  Token next() {
    Token token = tokens_[pos_];
    if (pos_ + 1 < tokens_.size()) ++pos_;
    previous_ = token.text;
    return token;
  }
  bool is_word(std::string_view word) const { return peek().kind == Token::Kind::Word && peek().text == word; }
  // Whether the token after the next one (the team) is the word `word`.
  bool peek_word_after_team(std::string_view word) const {
    if (pos_ + 1 >= tokens_.size()) return false;
    const Token& after = tokens_[pos_ + 1];
    return after.kind == Token::Kind::Word && after.text == word;
  }
  bool is_op(std::string_view op) const { return peek().kind == Token::Kind::Op && peek().text == op; }

  static std::string describe(const Token& token) {
    switch (token.kind) {
      case Token::Kind::End: return "end of line";
      case Token::Kind::String: return "the string \"" + printable(token.text) + "\"";
      default: return "'" + printable(token.text) + "'";
    }
  }

  [[noreturn]] void fail(const Token& token, std::string message) const {
    throw Failure{token.column, std::move(message)};
  }
  [[noreturn]] void fail_expected(const std::string& what, const std::string& hint = "") const {
    std::string message = "expected " + what;
    if (!previous_.empty()) message += " after '" + printable(previous_) + "'";
    message += ", found " + describe(peek()) + hint;
    fail(peek(), std::move(message));
  }

  void expect_end() {
    if (peek().kind != Token::Kind::End) fail_expected("end of line");
  }

  void expect_word(std::string_view word, std::string_view where = "") {
    if (is_word(word)) {
      next();
      return;
    }
    std::string message = "expected '" + std::string(word) + "'";
    if (!where.empty()) {
      message += " " + std::string(where);
    } else if (!previous_.empty()) {
      message += " after '" + printable(previous_) + "'";
    }
    message += ", found " + describe(peek());
    if (peek().kind == Token::Kind::Word) message += suggestion(peek().text, {word});
    fail(peek(), std::move(message));
  }

  std::optional<Team> peek_team() const {
    if (peek().kind != Token::Kind::Word) return std::nullopt;
    return league::parse_team(peek().text);
  }

  Team expect_team() {
    const auto team = peek_team();
    if (!team) {
      fail_expected("a team (blue or red)",
                    peek().kind == Token::Kind::Word ? suggestion(peek().text, {"blue", "red"}) : "");
    }
    next();
    return *team;
  }

  int expect_player() {
    const Token& token = peek();
    if (token.kind != Token::Kind::Number) fail_expected("a player number (1 to 4)");
    const auto number = integer_of(token.text);
    if (!number || *number < 1 || *number > league::kPlayersPerTeam) {
      fail(token, "bad player number '" + printable(token.text) + "': players are numbered 1 to 4");
    }
    next();
    return static_cast<int>(*number);
  }

  RobotId expect_robot() {
    RobotId robot;
    robot.team = expect_team();
    robot.player = expect_player();
    return robot;
  }

  static std::string robot_text(const RobotId& robot) {
    return std::string(league::team_name(robot.team)) + " " + std::to_string(robot.player);
  }

  double expect_number(const std::string& what) {
    const Token& token = peek();
    if (token.kind != Token::Kind::Number) fail_expected(what);
    const auto value = number_of(token.text);
    if (!value) fail(token, "bad number '" + printable(token.text) + "': expected " + what);
    next();
    return *value;
  }

  double expect_probability(const std::string& what) {
    const Token& token = peek();
    const double value = expect_number("a " + what + " from 0 to 1");
    if (value < 0.0 || value > 1.0) {
      fail(token, "bad " + what + " '" + printable(token.text) + "': it must be from 0 to 1");
    }
    return value;
  }

  Point expect_point() {
    Point point;
    for (double* coordinate : {&point.x_cm, &point.y_cm}) {
      const Token& token = peek();
      *coordinate = expect_number(coordinate == &point.x_cm ? "an x coordinate in cm" : "a y coordinate in cm");
      if (std::abs(*coordinate) > kMaxCoordinateCm)
        fail(token, "coordinate '" + printable(token.text) + "' is far off the field");
    }
    return point;
  }

  Duration expect_duration() {
    const std::string what = "a duration (e.g. 2s, 1500ms, 0:30)";
    const Token& token = peek();
    if (token.kind != Token::Kind::Number) fail_expected(what);
    const auto ms = duration_ms_of(token.text, BareNumber::Rejected);
    if (!ms) {
      std::string message = "bad duration '" + printable(token.text) + "': expected " + what;
      if (number_of(token.text)) message += "; a duration needs a unit";
      fail(token, std::move(message));
    }
    next();
    return Duration{*ms};
  }

  ProcessTarget expect_target() {
    ProcessTarget target;
    if (is_word("controller")) {
      next();
      target.kind = ProcessTarget::Kind::Controller;
    } else if (is_word("sim")) {
      next();
      target.kind = ProcessTarget::Kind::Simulator;
    } else if (peek_team()) {
      target.robot = expect_robot();
    } else {
      fail_expected(
          "a robot (blue or red and a player 1 to 4), 'controller' or 'sim'",
          peek().kind == Token::Kind::Word ? suggestion(peek().text, {"blue", "red", "controller", "sim"}) : "");
    }
    return target;
  }

  RobotSet expect_robots() {
    RobotSet set;
    while (true) {
      if (is_word("controller")) {
        next();
        set.controller = true;
        if (!is_op(",")) break;
        next();
        continue;
      }
      RobotGroup group;
      if (!peek_team()) fail_expected("a team (blue or red, optionally with player numbers) or 'controller'");
      group.team = expect_team();
      while (peek().kind == Token::Kind::Number) {
        const int player = expect_player();
        if (std::find(group.players.begin(), group.players.end(), player) == group.players.end()) {
          group.players.push_back(player);
        }
      }
      set.groups.push_back(std::move(group));
      if (!is_op(",")) break;
      next();
    }
    return set;
  }

  LinkSelector parse_links() {
    LinkSelector links;
    bool team_given = false;
    while (is_word("from") || is_word("to") || is_word("team")) {
      const Token keyword = next();
      if (keyword.text == "team") {
        if (links.from || links.to) fail(keyword, "'team' cannot be combined with 'from' or 'to'");
        const Team team = expect_team();
        links.from = links.to = RobotSet{{RobotGroup{team, {}}}};
        team_given = true;
        continue;
      }
      if (team_given) fail(keyword, "'" + keyword.text + "' cannot be combined with 'team'");
      auto& side = keyword.text == "from" ? links.from : links.to;
      if (side) fail(keyword, "'" + keyword.text + "' is given twice");
      side = expect_robots();
    }
    return links;
  }

  Command parse_net() {
    const Token& sub = peek();
    if (sub.kind != Token::Kind::Word || std::find(kNetWords.begin(), kNetWords.end(), sub.text) == kNetWords.end()) {
      fail_expected("a network fault (loss, delay, duplicate, partition or heal)",
                    sub.kind == Token::Kind::Word ? suggestion(sub.text, kNetWords) : "");
    }
    const std::string word = next().text;
    if (word == "loss") {
      NetLoss loss{expect_probability("loss probability"), {}, line_};
      loss.links = parse_links();
      return loss;
    }
    if (word == "duplicate") {
      NetDuplicate duplicate{expect_probability("duplication probability"), {}, line_};
      duplicate.links = parse_links();
      return duplicate;
    }
    if (word == "delay") {
      NetDelay delay;
      delay.line = line_;
      delay.delay = expect_duration();
      if (is_word("jitter")) {
        next();
        delay.jitter = expect_duration();
      }
      delay.links = parse_links();
      return delay;
    }
    if (word == "partition") {
      NetPartition partition;
      partition.line = line_;
      partition.a = expect_robots();
      expect_word("from");
      partition.b = expect_robots();
      return partition;
    }
    return NetHeal{line_};
  }

  // ---- Conditions ----

  Condition parse_condition() {
    if (peek().kind == Token::Kind::End) fail_expected("a condition (e.g. 'role of blue 3 is attacker')");
    return parse_or(0);
  }

  Condition parse_or(int depth) {
    Condition left = parse_and(depth);
    if (!is_word("or")) return left;
    Condition node;
    node.kind = Condition::Kind::Or;
    node.operands.push_back(std::move(left));
    while (is_word("or")) {
      next();
      node.operands.push_back(parse_and(depth));
    }
    return node;
  }

  Condition parse_and(int depth) {
    Condition left = parse_unary(depth);
    if (!is_word("and")) return left;
    Condition node;
    node.kind = Condition::Kind::And;
    node.operands.push_back(std::move(left));
    while (is_word("and")) {
      next();
      node.operands.push_back(parse_unary(depth));
    }
    return node;
  }

  Condition parse_unary(int depth) {
    if (depth > kMaxNesting) fail(peek(), "condition nested too deeply");
    if (is_word("not")) {
      next();
      Condition node;
      node.kind = Condition::Kind::Not;
      node.operands.push_back(parse_unary(depth + 1));
      return node;
    }
    if (is_op("(")) {
      next();
      Condition inner = parse_or(depth + 1);
      if (!is_op(")")) fail_expected("')' or 'and' / 'or'");
      next();
      return inner;
    }
    Condition node;
    node.compare = parse_comparison();
    return node;
  }

  Comparison parse_comparison() {
    const Token& name_token = peek();
    std::vector<std::string_view> names;
    names.reserve(quantities().size() + 1);
    for (const auto& info : quantities()) names.push_back(info.name);
    names.emplace_back("seconds");
    const std::string what = "a condition (a quantity: " + join_or(names) + ")";
    if (name_token.kind != Token::Kind::Word) fail_expected(what);
    std::string name = name_token.text;
    const QuantityInfo* info = find_quantity(name);
    if (name == "seconds") {
      next();
      expect_word("remaining");
      name = "seconds_remaining";
      info = find_quantity(name);
    } else {
      if (!info) fail_expected(what, suggestion(name, names));
      next();
    }
    Comparison comparison;
    comparison.quantity.kind = info->kind;
    ValueType type = info->type;
    switch (info->args) {
      case QuantityArgs::None: break;
      case QuantityArgs::Team:
        if (info->kind == QuantityKind::Score) {
          // `score blue == 2`, `score of blue == 2`, or the score line: `score is 1-0`.
          if (is_word("of")) {
            next();
            comparison.quantity.team = expect_team();
          } else if (peek_team()) {
            comparison.quantity.team = expect_team();
          } else {
            type = ValueType::Score;
          }
          break;
        }
        expect_word("of");
        comparison.quantity.team = expect_team();
        break;
      case QuantityArgs::Robot:
        expect_word("of");
        comparison.quantity.team = expect_team();
        comparison.quantity.player = expect_player();
        break;
      case QuantityArgs::OptionalRobot:
        if (is_word("of")) {
          next();
          comparison.quantity.team = expect_team();
          comparison.quantity.player = expect_player();
        }
        break;
    }
    const bool has_op =
        peek().kind == Token::Kind::Op && peek().text != "(" && peek().text != ")" && peek().text != ",";
    if (type == ValueType::Bool) {
      if (has_op || is_word("is")) {
        fail(peek(), "'" + name + "' is true or false and takes no comparison: write '" + name + " of ...' or 'not " +
                         name + " of ...'");
      }
      return comparison;
    }
    const Token& op_token = peek();
    if (is_word("is")) {
      next();
      comparison.op = CompareOp::Eq;
      if (is_word("not")) {
        next();
        comparison.op = CompareOp::Ne;
      }
    } else if (has_op) {
      const std::string& op = op_token.text;
      comparison.op = op == "=="   ? CompareOp::Eq
                      : op == "!=" ? CompareOp::Ne
                      : op == "<"  ? CompareOp::Lt
                      : op == "<=" ? CompareOp::Le
                      : op == ">"  ? CompareOp::Gt
                                   : CompareOp::Ge;
      if (type != ValueType::Number && comparison.op != CompareOp::Eq && comparison.op != CompareOp::Ne) {
        fail(op_token, "'" + op + "' cannot compare '" + name + "'; use 'is', 'is not', '==' or '!='");
      }
      next();
    } else {
      fail_expected("a comparison ('is', '==', '!=', '<', '<=', '>' or '>=')");
    }
    comparison.value = parse_value(type);
    return comparison;
  }

  template <typename T>
  T expect_named(const std::vector<std::string_view>& names, const std::string& what,
                 std::optional<T> (*lookup)(std::string_view)) {
    const Token& token = peek();
    const std::string full = what + " (" + join_or(names) + ")";
    if (token.kind != Token::Kind::Word) fail_expected(full);
    const auto value = lookup(token.text);
    if (!value) fail_expected(full, suggestion(token.text, names));
    next();
    return *value;
  }

  Value parse_value(ValueType type) {
    switch (type) {
      case ValueType::Bool: return std::monostate{};
      case ValueType::Number: return expect_number("a number");
      case ValueType::Role:
        return expect_named<Role>(kRoleNames, "a role", [](std::string_view w) -> std::optional<Role> {
          const auto role = league::role_from_name(w);
          return role == Role::None ? std::nullopt : role;
        });
      case ValueType::Penalty:
        return expect_named<Penalty>(penalty_names(true), "a penalty",
                                     [](std::string_view w) { return league::parse_penalty(w); });
      case ValueType::State:
        return expect_named<Phase>(kStateNames, "a game state", [](std::string_view w) { return state_of(w); });
      case ValueType::Half:
        return expect_named<Half>(kHalfNames, "a half", [](std::string_view w) -> std::optional<Half> {
          if (w == "first") return Half::First;
          if (w == "second") return Half::Second;
          return std::nullopt;
        });
      case ValueType::Team: return expect_team();
      case ValueType::Score: {
        const Token& token = peek();
        const std::string what = "a score blue-red (e.g. 1-0)";
        if (token.kind != Token::Kind::Number) fail_expected(what);
        const auto dash = token.text.find('-');
        const auto blue =
            dash == std::string::npos ? std::nullopt : integer_of(std::string_view(token.text).substr(0, dash));
        const auto red =
            dash == std::string::npos ? std::nullopt : integer_of(std::string_view(token.text).substr(dash + 1));
        if (!blue || !red || *blue < 0 || *red < 0 || *blue > 1000 || *red > 1000) {
          fail(token, "bad score '" + printable(token.text) + "': expected " + what);
        }
        next();
        return ScoreLine{static_cast<int>(*blue), static_cast<int>(*red)};
      }
      case ValueType::Robots: {
        std::vector<RobotId> robots;
        if (is_word("none")) {
          next();
          return robots;
        }
        if (!peek_team()) fail_expected("robots (e.g. 'blue 2' or 'blue 2 3') or 'none'");
        while (true) {
          const Team team = expect_team();
          do {
            const RobotId robot{team, expect_player()};
            if (std::find(robots.begin(), robots.end(), robot) == robots.end()) robots.push_back(robot);
          } while (peek().kind == Token::Kind::Number);
          if (!is_op(",")) break;
          next();
        }
        return robots;
      }
    }
    return std::monostate{};
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int line_;
  std::string previous_;
};

ParsedLine parse_one(std::string_view text, int line) {
  Parser parser(lex(text), line);
  return parser.parse_line();
}

ParseError make_error(std::string_view file, int line, const Failure& failure) {
  return ParseError{std::string(file), line, failure.column, failure.message};
}

}  // namespace

std::string ParseError::to_string() const {
  std::string out;
  if (!file.empty()) out += file + ":";
  return out + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

std::variant<Script, std::vector<ParseError>> parse_script(std::string_view text, std::string_view file_name) {
  Script script;
  script.file = std::string(file_name);
  std::vector<ParseError> errors;
  std::int64_t earliest_ms = 0;  // the earliest game time the current line can run at
  int earliest_line = 0;         // the line that set it (0: the start)
  int line_number = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find('\n', start);
    const std::string_view line =
        text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    ++line_number;
    try {
      ParsedLine parsed = parse_one(line, line_number);
      if (parsed.command) {
        const auto& at = parsed.command->at;
        if (at && at->kind == Time::Kind::At) {
          if (at->value.ms < earliest_ms) {
            errors.push_back(ParseError{script.file, line_number, parsed.time_column,
                                        "time 'at " + clock_text(at->value) + "' is earlier than " +
                                            clock_text(Duration{earliest_ms}) + ", the time of line " +
                                            std::to_string(earliest_line) + "; times must not go back"});
          } else {
            earliest_ms = at->value.ms;
            earliest_line = line_number;
          }
        } else if (at) {
          earliest_ms = std::min(earliest_ms + at->value.ms, kMaxDurationMs * 2);
          earliest_line = line_number;
        }
        script.commands.push_back(std::move(*parsed.command));
      }
    } catch (const Failure& failure) {
      errors.push_back(make_error(file_name, line_number, failure));
    }
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  if (!errors.empty()) return errors;
  return script;
}

std::variant<TimedCommand, ParseError> parse_timed_command(std::string_view line) {
  try {
    ParsedLine parsed = parse_one(line, 1);
    if (!parsed.command) return ParseError{"", 1, 1, "expected a command, found end of line"};
    return std::move(*parsed.command);
  } catch (const Failure& failure) {
    return make_error("", 1, failure);
  }
}

std::variant<Command, ParseError> parse_command(std::string_view line) {
  auto parsed = parse_timed_command(line);
  if (auto* error = std::get_if<ParseError>(&parsed)) return std::move(*error);
  auto& timed = std::get<TimedCommand>(parsed);
  if (timed.at) {
    const auto first = line.find_first_not_of(" \t");
    return ParseError{"", 1, static_cast<int>(first == std::string_view::npos ? 0 : first) + 1,
                      "a console command takes no time ('at' or 'after'): it runs at once"};
  }
  return std::move(timed.command);
}

}  // namespace fourlegs::game_controller::script
