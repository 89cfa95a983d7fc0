#pragma once
// Which behaviour a team plays: the thesis's (chapters 2 to 7); the baseline opponent of the
// evaluation (docs/evaluation.md: fixed roles, chase and paw kick); or the strong opponent, a
// team that plays back, written with the thesis's skills (docs/evaluation.md, "Who beats whom"):
// the wireless-down roles of 7.5 (a goalie, two attackers, a defender), attackers that grab,
// turn to the desired attack direction and kick the ball away from the grab (4.3, Algorithm
// 4.9's clearing kick), charge a contested ball (5.2.5) with a paw kick instead of grabbing it,
// and a defender that blocks (6.5.2) and clears the ball out of its own half. The match config
// names it; the robot's Player plays it.

#include <cstdint>
#include <optional>
#include <string_view>

namespace fourlegs::league {

enum class Behaviour : std::uint8_t { Thesis, Baseline, Strong };

// The words the match config and a sweep plan accept, for an error message.
inline constexpr std::string_view kBehaviourNames = "thesis, strong or baseline";

constexpr std::string_view behaviour_name(Behaviour behaviour) {
  switch (behaviour) {
    case Behaviour::Thesis: return "thesis";
    case Behaviour::Baseline: return "baseline";
    case Behaviour::Strong: return "strong";
  }
  return "thesis";
}

constexpr std::optional<Behaviour> behaviour_from_name(std::string_view name) {
  if (name == "thesis") return Behaviour::Thesis;
  if (name == "baseline") return Behaviour::Baseline;
  if (name == "strong") return Behaviour::Strong;
  return std::nullopt;
}

}  // namespace fourlegs::league
