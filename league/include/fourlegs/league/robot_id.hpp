#pragma once
// A robot of a match: its team and player number (1..kPlayersPerTeam, player 1 the goalie) and
// its slot, the index every process keeps per-robot data under: team * kPlayersPerTeam + player - 1
// (blue 1..4 are slots 0..3, red 1..4 slots 4..7).

#include <fourlegs/league/frames.hpp>

namespace fourlegs::league {

inline constexpr int kPlayersPerTeam = 4;
inline constexpr int kGoaliePlayer = 1;  // player numbers run 1..kPlayersPerTeam
inline constexpr int kRobotSlots = 2 * kPlayersPerTeam;

constexpr int slot_of(Team team, int player) { return static_cast<int>(team) * kPlayersPerTeam + player - 1; }
// The same, the team given by its colour code (0 blue, 1 red) as the network carries it.
constexpr int slot_of(int team_code, int player) { return team_code * kPlayersPerTeam + player - 1; }
constexpr Team team_of_slot(int slot) { return slot < kPlayersPerTeam ? Team::Blue : Team::Red; }
constexpr int team_code_of_slot(int slot) { return slot / kPlayersPerTeam; }
constexpr int player_of_slot(int slot) { return slot % kPlayersPerTeam + 1; }
constexpr bool is_slot(int slot) { return slot >= 0 && slot < kRobotSlots; }
constexpr bool is_player(int player) { return player >= 1 && player <= kPlayersPerTeam; }

}  // namespace fourlegs::league
