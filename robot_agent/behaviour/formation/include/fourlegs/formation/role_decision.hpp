#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fourlegs/formation/formation.hpp"
#include "fourlegs/formation/role_criteria.hpp"
#include "fourlegs/formation/team_report.hpp"
#include "fourlegs/league/frames.hpp"
#include "fourlegs/role/role.hpp"

// Dynamic role switching (thesis 7.4): the role this robot plays this frame, decided from its
// own estimate and its valid teammates' messages. Every robot runs the same assignment over the
// same field players, so robots with the same data agree on every role.

namespace fourlegs::formation {

struct RoleDecisionInput {
  Formation formation = Formation::SupporterDefender;
  int self_player = 0;     // 1..4
  league::Pose self_pose;  // global
  double self_time_to_reach_ball_ms = 32767.0;
  bool self_has_grabbed_ball = false;
  league::Point ball;                     // global (the world-model ball)
  bool wireless_down = false;             // 7.5: is_wireless_down() this frame
  std::vector<TeammateReport> teammates;  // any order; invalid, penalised or goalie ones are skipped
};

struct PlayerRole {
  int player = 0;
  role::Role role = role::Role::None;
  friend bool operator==(const PlayerRole&, const PlayerRole&) = default;
};

struct RoleDecision {
  role::Role role = role::Role::None;
  bool wireless_down = false;             // fixed roles of 7.5 were used
  std::vector<PlayerRole> team;           // the field players' assignment, by player number
  std::vector<RoleCandidate> candidates;  // what the criteria read, by player number
  // Reports refused (bad player number, a duplicate or this robot's own number, a non-finite
  // value): counted, never used. The text names the last one and how to fix it.
  std::uint64_t rejected_reports = 0;
  std::string last_rejected_report;
};

// Player 1: goalie, always (7.5). Wireless down: the fixed role of the player number (7.5).
// Otherwise the formation's role criteria (7.4.3) over this robot and its valid, unpenalised
// field teammates, with the times to reach position to Algorithm 6.4's defender point and to the
// supporter (Algorithm 6.2 + 7.2.3, backing up the assigned attacker) or striker (Algorithm 6.3)
// point for the ball given.
RoleDecision decide_role(const RoleDecisionInput& input);

}  // namespace fourlegs::formation
