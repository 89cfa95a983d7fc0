#include <fourlegs/game_controller/team_statistics.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/penalties.hpp>

#include <algorithm>
#include <string>

namespace fourlegs::game_controller {

void TeamStatistics::add_play(const ScriptObservation& observation, Phase phase, std::uint64_t dt_ms) {
  if (phase != Phase::Playing || dt_ms == 0) return;
  playing_ms_ += dt_ms;
  for (int team = 0; team < 2; ++team) {
    const int attackers = robots_announcing(observation, team, league::Role::Attacker);
    attackers_ms_[static_cast<std::size_t>(team)][static_cast<std::size_t>(std::min(attackers, 2))] += dt_ms;
  }
}

void TeamStatistics::add_decision(const Decision& decision) {
  if (decision.kind != Decision::Penalty || decision.team < 0 || decision.team > 1) return;
  if (decision.penalty >= penalties_[0].size()) return;
  ++penalties_[static_cast<std::size_t>(decision.team)][decision.penalty];
}

nlohmann::json kick_off_positions_json(std::uint64_t robots, std::uint64_t placed) {
  return {{"robots", robots},
          {"placed", placed},
          {"in_place_fraction",
           robots == 0 ? 0.0 : static_cast<double>(robots - std::min(placed, robots)) / static_cast<double>(robots)}};
}

nlohmann::json TeamStatistics::to_json(const KickOffTally& kick_off) const {
  nlohmann::json out = {{"playing_ms", playing_ms_}};
  for (int team = 0; team < 2; ++team) {
    const auto& buckets = attackers_ms_[static_cast<std::size_t>(team)];
    nlohmann::json penalties = nlohmann::json::object();
    for (std::size_t code = 1; code < penalties_[0].size(); ++code) {
      const auto count = penalties_[static_cast<std::size_t>(team)][code];
      if (count > 0) penalties[std::string(league::penalty_name(static_cast<league::Penalty>(code)))] = count;
    }
    out[std::string(league::team_name(static_cast<league::Team>(team)))] = {
        {"attackers_ms", {{"zero", buckets[0]}, {"one", buckets[1]}, {"two_or_more", buckets[2]}}},
        {"exactly_one_attacker_fraction",
         playing_ms_ == 0 ? 0.0 : static_cast<double>(buckets[1]) / static_cast<double>(playing_ms_)},
        {"penalties", penalties},
        {"kick_off_positions", kick_off_positions_json(kick_off.robots[static_cast<std::size_t>(team)],
                                                       kick_off.placed[static_cast<std::size_t>(team)])},
    };
  }
  return out;
}

}  // namespace fourlegs::game_controller
