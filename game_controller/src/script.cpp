#include <fourlegs/game_controller/script.hpp>

#include <fourlegs/league/formations.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

// Lexer and recursive-descent parser of the script language; the grammar is in script.hpp.

namespace fourlegs::game_controller::script {
namespace {

constexpr int kMaxNesting = 32;
constexpr std::int64_t kMaxDurationMs = 100LL * 3600 * 1000;  // 100 hours
constexpr double kMaxCoordinateCm = 100000.0;

// ---- Lexer -------------------------------------------------------------------------------

struct Token {
  enum class Kind : std::uint8_t { Word, Number, String, Op, End };
  Kind kind = Kind::End;
  std::string text;  // a String's text is unescaped
  int column = 1;
};

struct Failure {
  int column;
  std::string message;
};

bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string printable(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", c);
      out += buffer;
    }
  }
  if (text.size() > kMax) out += "...";
  return out;
}

std::vector<Token> lex(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  const auto column = [](std::size_t at) { return static_cast<int>(std::min<std::size_t>(at, 1 << 30)) + 1; };
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    if (c == '#') break;
    Token token;
    token.column = column(i);
    const std::size_t start = i;
    const bool signed_number =
        (c == '-' || c == '+') && i + 1 < line.size() && (is_digit(line[i + 1]) || line[i + 1] == '.');
    if (is_digit(c) || signed_number || (c == '.' && i + 1 < line.size() && is_digit(line[i + 1]))) {
      token.kind = Token::Kind::Number;
      ++i;
      while (i < line.size()) {
        const char d = line[i];
        if (is_digit(d) || is_alpha(d) || d == '.' || d == ':') {
          ++i;
        } else if (d == '-' && i + 1 < line.size() && is_digit(line[i + 1]) && is_digit(line[i - 1])) {
          ++i;  // a score: 1-0
        } else {
          break;
        }
      }
      token.text = std::string(line.substr(start, i - start));
    } else if (is_alpha(c)) {
      token.kind = Token::Kind::Word;
      while (i < line.size() && (is_alpha(line[i]) || is_digit(line[i]))) ++i;
      token.text = std::string(line.substr(start, i - start));
    } else if (c == '"') {
      token.kind = Token::Kind::String;
      ++i;
      bool closed = false;
      while (i < line.size()) {
        const char d = line[i];
        if (d == '"') {
          closed = true;
          ++i;
          break;
        }
        if (d == '\\') {
          if (i + 1 < line.size() && (line[i + 1] == '"' || line[i + 1] == '\\')) {
            token.text += line[i + 1];
            i += 2;
            continue;
          }
          throw Failure{column(i), "unknown escape in a string (only \\\" and \\\\ are allowed)"};
        }
        if (static_cast<unsigned char>(d) < 0x20 || d == 0x7f) {
          throw Failure{column(i), "unexpected character '" + printable(line.substr(i, 1)) + "' in a string"};
        }
        token.text += d;
        ++i;
      }
      if (!closed) throw Failure{token.column, "unterminated string (a '\"' opened here is never closed)"};
    } else {
      token.kind = Token::Kind::Op;
      const std::string_view two = line.substr(i, 2);
      if (two == "==" || two == "!=" || two == "<=" || two == ">=") {
        token.text = std::string(two);
        i += 2;
      } else if (c == '<' || c == '>' || c == '(' || c == ')' || c == ',') {
        token.text = std::string(1, c);
        ++i;
      } else if (c == '=') {
        throw Failure{column(i), "unexpected '='; did you mean '=='?"};
      } else {
        throw Failure{column(i), "unexpected character '" + printable(line.substr(i, 1)) + "'"};
      }
    }
    tokens.push_back(std::move(token));
  }
  Token end;
  end.kind = Token::Kind::End;
  end.column = column(std::min(i, line.size()));  // the comment's '#', or just past the line
  tokens.push_back(std::move(end));
  return tokens;
}

// ---- Helpers -----------------------------------------------------------------------------

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment distance (adjacent transpositions cost 1).
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

// "; did you mean 'x'?" for the nearest candidate, or "".
std::string suggestion(std::string_view word, const std::vector<std::string_view>& candidates) {
  if (word.size() > 64) return "";
  const std::string lowered = lower(word);
  std::size_t best = 3;
  std::string_view best_word;
  for (std::string_view candidate : candidates) {
    const std::size_t distance = edit_distance(lowered, candidate);
    if (distance < best && distance < std::max<std::size_t>(candidate.size() / 2, 1) + 1) {
      best = distance;
      best_word = candidate;
    }
  }
  // A prefix ("pen" for "penalise") also counts.
  if (best_word.empty() && lowered.size() >= 3) {
    for (std::string_view candidate : candidates) {
      if (candidate.substr(0, lowered.size()) == lowered) {
        best_word = candidate;
        break;
      }
    }
  }
  if (best_word.empty()) return "";
  return "; did you mean '" + std::string(best_word) + "'?";
}

std::string format_number(double value) {
  char buffer[512];  // the shortest fixed form of any finite double fits
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  return std::string(buffer, result.ptr);
}

std::optional<double> number_of(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::fixed);
  if (result.ec != std::errc{} || result.ptr != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::int64_t> integer_of(std::string_view text) {
  if (text.empty() || text.size() > 18) return std::nullopt;
  std::int64_t value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc{} || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

enum class BareNumber : std::uint8_t { Rejected, Seconds };

// `2s`, `1.5s`, `1500ms`, `0:30`, `1:30.5`; a bare number as seconds when allowed.
std::optional<std::int64_t> duration_ms_of(std::string_view text, BareNumber bare) {
  if (text.empty() || text.front() == '-' || text.front() == '+') return std::nullopt;
  double seconds = 0.0;
  if (const auto colon = text.find(':'); colon != std::string_view::npos) {
    const auto minutes = integer_of(text.substr(0, colon));
    const std::string_view rest = text.substr(colon + 1);
    if (!minutes || rest.size() < 2 || !is_digit(rest[0]) || !is_digit(rest[1]) ||
        (rest.size() > 2 && rest[2] != '.')) {
      return std::nullopt;
    }
    const auto secs = number_of(rest);
    if (!secs || *secs >= 60.0 || *minutes > 6000) return std::nullopt;
    seconds = static_cast<double>(*minutes) * 60.0 + *secs;
  } else {
    double scale = 1.0;
    std::string_view digits = text;
    if (text.size() > 2 && text.substr(text.size() - 2) == "ms") {
      scale = 0.001;
      digits = text.substr(0, text.size() - 2);
    } else if (text.size() > 1 && text.back() == 's') {
      digits = text.substr(0, text.size() - 1);
    } else if (bare == BareNumber::Rejected) {
      return std::nullopt;
    }
    const auto value = number_of(digits);
    if (!value || *value < 0.0) return std::nullopt;
    seconds = *value * scale;
  }
  if (!(seconds * 1000.0 <= static_cast<double>(kMaxDurationMs))) return std::nullopt;
  return static_cast<std::int64_t>(std::llround(seconds * 1000.0));
}

// ---- Tables ------------------------------------------------------------------------------

const std::vector<std::string_view> kCommandWords{"initial", "ready", "set",     "play",     "finish",     "kickoff",
                                                  "goal",    "ball",  "place",   "penalise", "unpenalise", "formation",
                                                  "net",     "kill",  "restart", "stall",    "wait",       "expect",
                                                  "measure", "at",    "after"};
const std::vector<std::string_view> kNetWords{"loss", "duplicate", "delay", "partition", "heal"};
const std::vector<std::string_view> kRoleNames{"attacker", "supporter", "striker", "defender", "goalie"};
const std::vector<std::string_view> kStateNames = [] {
  std::vector<std::string_view> names;
  for (int code = 0; code < league::kGamePhases; ++code) names.push_back(league::game_phase_word(Phase(code)));
  return names;
}();
const std::vector<std::string_view> kHalfNames{"first", "second"};

std::vector<std::string_view> penalty_names(bool with_none) {
  std::vector<std::string_view> names;
  for (Penalty penalty : league::kAllPenalties) {
    if (with_none || penalty != Penalty::None) names.push_back(league::penalty_name(penalty));
  }
  return names;
}

std::string join_or(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

std::string state_word(Phase phase) { return std::string(league::game_phase_word(phase)); }

// The league's words, and the commands' "play" and "finish" for the last two.
std::optional<Phase> state_of(std::string_view word) {
  if (word == "play") return Phase::Playing;
  if (word == "finish") return Phase::Finished;
  return league::game_phase_from_word(word);
}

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
    for (const auto& info : quantities()) names.push_back(info.name);
    names.push_back("seconds");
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
          for (std::size_t i = 0; i < kRoleNames.size(); ++i) {
            if (kRoleNames[i] == w) return static_cast<Role>(i);
          }
          return std::nullopt;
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

// ---- Printing ----------------------------------------------------------------------------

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

std::string clock_text(Duration duration) {
  if (duration.ms % 1000 != 0) return to_string(duration);
  const std::int64_t seconds = duration.ms / 1000;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%lld:%02lld", static_cast<long long>(seconds / 60),
                static_cast<long long>(seconds % 60));
  return buffer;
}

std::string value_text(const Value& value) {
  struct Visitor {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(double v) const { return format_number(v); }
    std::string operator()(Role v) const { return std::string(kRoleNames[static_cast<std::size_t>(v)]); }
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

ParseError make_error(std::string_view file, int line, const Failure& failure) {
  return ParseError{std::string(file), line, failure.column, failure.message};
}

}  // namespace

namespace {

using enum QuantityKind;
// One row per QuantityKind, in its order: a kind without its row does not compile.
constexpr std::array<QuantityInfo, kQuantityKinds> kQuantities{{
    {Role, "role", QuantityArgs::Robot, ValueType::Role, "the role a robot announces in its team messages"},
    {Attackers, "attackers", QuantityArgs::Team, ValueType::Number,
     "how many robots of a team announce the attacker role"},
    {Supporters, "supporters", QuantityArgs::Team, ValueType::Number, "how many announce the supporter role"},
    {Strikers, "strikers", QuantityArgs::Team, ValueType::Number, "how many announce the striker role"},
    {Defenders, "defenders", QuantityArgs::Team, ValueType::Number, "how many announce the defender role"},
    {Goalies, "goalies", QuantityArgs::Team, ValueType::Number, "how many announce the goalie role"},
    {Score, "score", QuantityArgs::Team, ValueType::Number, "a team's goals (without a team: the score line blue-red)"},
    {Penalty, "penalty", QuantityArgs::Robot, ValueType::Penalty, "a robot's current penalty, or none"},
    {LostBall, "lost_ball", QuantityArgs::Robot, ValueType::Bool, "a robot's lost-ball flag"},
    {WirelessDown, "wireless_down", QuantityArgs::Robot, ValueType::Bool, "a robot has taken its wireless-down role"},
    {Alive, "alive", QuantityArgs::Robot, ValueType::Bool, "a robot is publishing team messages"},
    {Missing, "missing", QuantityArgs::Robot, ValueType::Robots, "the teammates a robot counts as missing"},
    {State, "state", QuantityArgs::OptionalRobot, ValueType::State, "the game state (of a robot: as it last heard it)"},
    {Half, "half", QuantityArgs::None, ValueType::Half, "the half being played"},
    {SecondsRemaining, "seconds_remaining", QuantityArgs::None, ValueType::Number, "seconds left in the half"},
    {Kickoff, "kickoff", QuantityArgs::None, ValueType::Team, "the team to kick off"},
}};

constexpr bool rows_in_kind_order() {
  for (int i = 0; i < kQuantityKinds; ++i) {
    if (static_cast<int>(kQuantities[static_cast<std::size_t>(i)].kind) != i ||
        kQuantities[static_cast<std::size_t>(i)].name.empty()) {
      return false;
    }
  }
  return true;
}
static_assert(rows_in_kind_order(), "kQuantities: one row per QuantityKind, in its order");

}  // namespace

const QuantityInfo& quantity_info(QuantityKind kind) { return kQuantities.at(static_cast<std::size_t>(kind)); }

const std::vector<QuantityInfo>& quantities() {
  static const std::vector<QuantityInfo> table(kQuantities.begin(), kQuantities.end());
  return table;
}

const QuantityInfo* find_quantity(std::string_view name) {
  for (const auto& info : quantities()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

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

int line_of(const Command& command) {
  return std::visit([](const auto& c) { return c.line; }, command);
}

}  // namespace fourlegs::game_controller::script
