#pragma once

#include <cstddef>
#include <string_view>

// Private to the league library: case-insensitive matching of the names users type on the
// console and in scripts ("BLUE", "Ball_Holding"). ASCII only, independent of the locale.

namespace fourlegs::league::detail {

constexpr char to_lower_ascii(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

constexpr bool equals_ignoring_case(std::string_view text, std::string_view lower_case_word) {
  if (text.size() != lower_case_word.size()) {
    return false;
  }
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (to_lower_ascii(text[i]) != lower_case_word[i]) {
      return false;
    }
  }
  return true;
}

}  // namespace fourlegs::league::detail
