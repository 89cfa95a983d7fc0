#pragma once
// The script language's shared pieces (script.hpp has the grammar): the lexer, the helpers that
// read numbers and durations, and the words of the language, used by the parser
// (script_parser.cpp) and the printer (script_printer.cpp). Private to the controller library.

#include <fourlegs/game_controller/script.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fourlegs::game_controller::script::detail {

inline constexpr int kMaxNesting = 32;
inline constexpr std::int64_t kMaxDurationMs = 100LL * 3600 * 1000;  // 100 hours
inline constexpr double kMaxCoordinateCm = 100000.0;

// ---- Lexer (script_lexer.cpp) ------------------------------------------------------------

struct Token {
  enum class Kind : std::uint8_t { Word, Number, String, Op, End };
  Kind kind = Kind::End;
  std::string text;  // a String's text is unescaped
  int column = 1;
};

// What the lexer and the parser throw: the column and the message of a ParseError.
struct Failure {
  int column;
  std::string message;
};

bool is_alpha(char c);
bool is_digit(char c);
// At most 40 characters, anything not printable as \xNN: safe to quote in a message.
std::string printable(std::string_view text);
// One line's tokens, ending with an End token; throws Failure.
std::vector<Token> lex(std::string_view line);

std::size_t edit_distance(std::string_view a, std::string_view b);
std::string lower(std::string_view text);
// "; did you mean 'word'?" for a near candidate, or "".
std::string suggestion(std::string_view word, const std::vector<std::string_view>& candidates);
std::string format_number(double value);
std::optional<double> number_of(std::string_view text);
std::optional<std::int64_t> integer_of(std::string_view text);
enum class BareNumber : std::uint8_t { Rejected, Seconds };
std::optional<std::int64_t> duration_ms_of(std::string_view text, BareNumber bare);

// ---- Words -------------------------------------------------------------------------------

extern const std::vector<std::string_view> kCommandWords;
extern const std::vector<std::string_view> kNetWords;
extern const std::vector<std::string_view> kRoleNames;
extern const std::vector<std::string_view> kStateNames;
extern const std::vector<std::string_view> kHalfNames;
std::vector<std::string_view> penalty_names(bool with_none);
std::string join_or(const std::vector<std::string_view>& names);
std::string state_word(Phase phase);
std::optional<Phase> state_of(std::string_view word);

// ---- Printer (script_printer.cpp) --------------------------------------------------------

// `1:30` for whole seconds, else as to_string(Duration).
std::string clock_text(Duration duration);

}  // namespace fourlegs::game_controller::script::detail
