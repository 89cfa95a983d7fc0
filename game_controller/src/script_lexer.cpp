// The script language's lexer and words (script_language.hpp).

#include "script_language.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace fourlegs::game_controller::script::detail {

// ---- Lexer -------------------------------------------------------------------------------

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
        // A number runs on through units (30s), times (1:30) and scores (1-0).
        const bool score_dash = d == '-' && i + 1 < line.size() && is_digit(line[i + 1]) && is_digit(line[i - 1]);
        if (!(is_digit(d) || is_alpha(d) || d == '.' || d == ':' || score_dash)) break;
        ++i;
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
// The league's roles but `none`, which no script condition asks for.
const std::vector<std::string_view> kRoleNames = [] {
  std::vector<std::string_view> names;
  for (const auto& entry : league::kRoleNames) {
    if (entry.role != Role::None) names.push_back(entry.name);
  }
  return names;
}();
const std::vector<std::string_view> kStateNames = [] {
  std::vector<std::string_view> names;
  names.reserve(league::kGamePhases);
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

}  // namespace fourlegs::game_controller::script::detail
