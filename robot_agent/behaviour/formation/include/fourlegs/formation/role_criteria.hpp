#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "fourlegs/formation/formation.hpp"
#include "fourlegs/league/frames.hpp"
#include "fourlegs/role/role.hpp"

// The role assignment criteria of thesis 7.4.3, Algorithms 7.1 (attacker), 7.2 (supporter) and
// 7.3 (striker), each a predicate over the field players (the goalie is not one) and the roles
// they hold so far, and the assignment that runs them in the formation's priority order:
// Attacker, Supporter, Defender (7.2) or Attacker, Striker, Defender (7.3).

namespace fourlegs::formation {

// Algorithm 7.1 line 7: "my estimated time is less than 1500ms" (the player is very close to
// the ball) makes an attacker even when another player's time is smaller.
inline constexpr double kCloseToBallAttackerTimeMs = 1500.0;
// Algorithm 7.2/7.3 line 10: "by far" = at least 30 cm behind all the other field players.
inline constexpr double kFurthestBackByFarCm = 30.0;

// One field player as the criteria read it.
struct RoleCandidate {
  int player = 0;
  league::Pose pose;                   // global
  double time_to_reach_ball_ms = 0.0;  // 7.4.1, as it reported it
  bool has_grabbed_ball = false;
  double time_to_reach_second_position_ms = 0.0;    // 7.4.2: to the supporter (7.2) or striker (7.3) position
  double time_to_reach_defender_position_ms = 0.0;  // 7.4.2: to the defender position
};

// Symmetry breaking on time to reach ball: the smaller time, and on a tie the smaller player
// number, comes first.
bool reaches_ball_before(const RoleCandidate& a, const RoleCandidate& b);

// `roles[i]` is the role players[i] holds so far (Role::None: not assigned). `me` indexes both.

// Algorithm 7.1 Attacker Role Criteria.
bool attacker_role_criteria(std::span<const RoleCandidate> players, std::span<const role::Role> roles, std::size_t me);

// "I am the furthest back on the field by far" (Algorithms 7.2 and 7.3 line 10).
bool furthest_back_by_far(std::span<const RoleCandidate> players, std::size_t me);

// Algorithm 7.2 Supporter Role Criteria, and Algorithm 7.3 Striker Role Criteria: the same
// algorithm with "supporter" replaced by "striker" (`second` is Role::Supporter or
// Role::Striker). Line 14's symmetry: of two players that would both hold `second`, the one
// with the larger time to reach the second position (then the larger player number) yields.
bool second_role_criteria(std::span<const RoleCandidate> players, std::span<const role::Role> roles, std::size_t me,
                          role::Role second);
bool supporter_role_criteria(std::span<const RoleCandidate> players, std::span<const role::Role> roles, std::size_t me);
bool striker_role_criteria(std::span<const RoleCandidate> players, std::span<const role::Role> roles, std::size_t me);

// The whole assignment, the same for every robot given the same candidates (the result has
// players' order). The roles are decided in the formation's priority order; within a role the
// candidates are tried in the order its criteria favour (time to reach ball for the attacker;
// for the supporter or striker: not furthest back by far, then the largest time to reach the
// defender position, then the smallest time to reach the second position, then the player
// number), each seeing the roles given before it. Whoever is left is a defender (7.4.3,
// "Defender Role Criteria").
std::vector<role::Role> assign_roles(std::span<const RoleCandidate> players, Formation formation);

// assign_roles' three steps, for a caller whose second-position times depend on who attacks
// (Algorithm 6.2 backs up on the side away from the attacker). `roles` has players' size.
void assign_attackers(std::span<const RoleCandidate> players, std::span<role::Role> roles);
void assign_second_role(std::span<const RoleCandidate> players, std::span<role::Role> roles, Formation formation);
void assign_defenders(std::span<role::Role> roles);

}  // namespace fourlegs::formation
