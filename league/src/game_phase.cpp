#include "fourlegs/league/game_phase.hpp"

#include <array>

namespace fourlegs::league {

namespace {

struct PhaseNames {
  std::string_view name;
  std::string_view word;
};
constexpr std::array<PhaseNames, kGamePhases> kPhaseNames{{
    {"INITIAL", "initial"},
    {"READY", "ready"},
    {"SET", "set"},
    {"PLAYING", "playing"},
    {"FINISHED", "finished"},
}};

}  // namespace

std::string_view game_phase_name(GamePhase phase) {
  const auto index = static_cast<std::size_t>(phase);
  return index < kPhaseNames.size() ? kPhaseNames[index].name : "UNKNOWN";
}

std::string_view game_phase_word(GamePhase phase) {
  const auto index = static_cast<std::size_t>(phase);
  return index < kPhaseNames.size() ? kPhaseNames[index].word : "unknown";
}

std::optional<GamePhase> game_phase_from_code(int code) {
  if (code < 0 || code >= kGamePhases) return std::nullopt;
  return static_cast<GamePhase>(code);
}

std::optional<GamePhase> game_phase_from_word(std::string_view word) {
  for (int code = 0; code < kGamePhases; ++code) {
    if (kPhaseNames[static_cast<std::size_t>(code)].word == word) return static_cast<GamePhase>(code);
  }
  return std::nullopt;
}

}  // namespace fourlegs::league
