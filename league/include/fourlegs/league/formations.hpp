#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

// The formations of thesis chapter 7 and the number each has in the formation signal (gc/state
// TeamInfo.formation, team/message formation). Thesis 7.1: "We can switch between formations at
// runtime both programmatically and using a wireless signal." This table is the one map from
// names to signal numbers: the script parser, the executor, gc/state and docs/scripts.md use it.

namespace fourlegs::league {

enum class Formation : std::uint8_t {
  SupporterDefender = 0,  // 7.2: attacker, supporter, defender (and goalie); the default
  StrikerDefender = 1,    // 7.3: attacker, striker, defender (and goalie)
};

struct FormationName {
  Formation formation;
  std::string_view name;  // as scripts and the console write it
};

inline constexpr std::array<FormationName, 2> kFormationNames{{
    {Formation::SupporterDefender, "supporter_defender"},
    {Formation::StrikerDefender, "striker_defender"},
}};

inline constexpr std::optional<Formation> formation_from_name(std::string_view name) {
  for (const auto& entry : kFormationNames) {
    if (entry.name == name) return entry.formation;
  }
  return std::nullopt;
}

inline constexpr std::string_view formation_name(Formation formation) {
  for (const auto& entry : kFormationNames) {
    if (entry.formation == formation) return entry.name;
  }
  return "?";
}

// A signal number of the table, or nothing: other numbers are allowed on the wire (a team may
// define more formations) but have no name.
inline constexpr std::optional<Formation> formation_from_signal(std::uint8_t signal) {
  for (const auto& entry : kFormationNames) {
    if (static_cast<std::uint8_t>(entry.formation) == signal) return entry.formation;
  }
  return std::nullopt;
}

}  // namespace fourlegs::league
