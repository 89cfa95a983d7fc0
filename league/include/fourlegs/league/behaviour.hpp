#pragma once
// Which behaviour a team plays: the thesis's (chapters 2 to 7), or the baseline opponent of the
// evaluation (docs/evaluation.md: fixed roles, chase and paw kick). The match config names it;
// the robot's Player plays it.

#include <cstdint>
#include <optional>
#include <string_view>

namespace fourlegs::league {

enum class Behaviour : std::uint8_t { Thesis, Baseline };

constexpr std::string_view behaviour_name(Behaviour behaviour) {
  return behaviour == Behaviour::Thesis ? "thesis" : "baseline";
}

constexpr std::optional<Behaviour> behaviour_from_name(std::string_view name) {
  if (name == "thesis") return Behaviour::Thesis;
  if (name == "baseline") return Behaviour::Baseline;
  return std::nullopt;
}

}  // namespace fourlegs::league
