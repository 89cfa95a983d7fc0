#pragma once
// What the controller measures of the teams' play (docs/evaluation.md), from the team
// messages it monitors and its own decisions: for each team the playing time with no, exactly
// one and two or more robots announcing the attacker role, the penalties called per code, and
// the robots judged at the ends of READY and placed by hand (the referee's KickOffTally).
// Written into the controller's status file, and so into results.json.

#include <fourlegs/game_controller/phase.hpp>
#include <fourlegs/game_controller/rules.hpp>
#include <fourlegs/game_controller/script_runner.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>

namespace fourlegs::game_controller {

// {robots, placed, in_place_fraction}: the share of robots judged that were in place by themselves.
nlohmann::json kick_off_positions_json(std::uint64_t robots, std::uint64_t placed);

class TeamStatistics {
 public:
  // `dt_ms` of playing time passed with the team messages of `observation`: the robots on the
  // field (robots_announcing: fresh messages, penalised robots left out). Nothing is counted
  // outside PLAYING.
  void add_play(const ScriptObservation& observation, Phase phase, std::uint64_t dt_ms);
  void add_decision(const Decision& decision);

  // Per team ("blue", "red"): attackers_ms {zero, one, two_or_more}, exactly_one_fraction,
  // penalties {name: count}, kick_off_positions {robots, placed, in_place_fraction}; and the
  // playing time measured.
  nlohmann::json to_json(const KickOffTally& kick_off = {}) const;

  std::uint64_t playing_ms() const { return playing_ms_; }
  std::uint64_t attackers_ms(int team, int bucket) const {
    return attackers_ms_[static_cast<std::size_t>(team)][static_cast<std::size_t>(bucket)];
  }

 private:
  std::uint64_t playing_ms_ = 0;
  std::array<std::array<std::uint64_t, 3>, 2> attackers_ms_{};  // [team][0 / 1 / 2+]
  std::array<std::array<std::uint32_t, 10>, 2> penalties_{};    // [team][penalty code]
};

}  // namespace fourlegs::game_controller
