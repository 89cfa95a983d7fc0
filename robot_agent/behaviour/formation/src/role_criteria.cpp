#include "fourlegs/formation/role_criteria.hpp"

#include <algorithm>
#include <numeric>

namespace fourlegs::formation {

using role::Role;

namespace {

bool other_holds(std::span<const Role> roles, std::size_t me, Role wanted) {
  for (std::size_t i = 0; i < roles.size(); ++i) {
    if (i != me && roles[i] == wanted) return true;
  }
  return false;
}

// Of two players both wanting `second`, the one that should yield (line 15's "needs to break
// the symmetry").
bool yields_second_role(const RoleCandidate& me, const RoleCandidate& other) {
  if (me.time_to_reach_second_position_ms != other.time_to_reach_second_position_ms) {
    return me.time_to_reach_second_position_ms > other.time_to_reach_second_position_ms;
  }
  return me.player > other.player;
}

}  // namespace

bool reaches_ball_before(const RoleCandidate& a, const RoleCandidate& b) {
  if (a.time_to_reach_ball_ms != b.time_to_reach_ball_ms) return a.time_to_reach_ball_ms < b.time_to_reach_ball_ms;
  return a.player < b.player;
}

bool attacker_role_criteria(std::span<const RoleCandidate> players, std::span<const Role> roles, std::size_t me) {
  if (!other_holds(roles, me, Role::Attacker)) return true;  // line 1: no other attacker on the field
  if (players[me].has_grabbed_ball) return true;             // line 4
  bool smallest = true;                                      // line 7
  for (std::size_t i = 0; i < players.size(); ++i) {
    if (i != me && !reaches_ball_before(players[me], players[i])) smallest = false;
  }
  return smallest || players[me].time_to_reach_ball_ms < kCloseToBallAttackerTimeMs;
}

bool furthest_back_by_far(std::span<const RoleCandidate> players, std::size_t me) {
  bool any_other = false;
  for (std::size_t i = 0; i < players.size(); ++i) {
    if (i == me) continue;
    any_other = true;
    if (players[me].pose.y_cm + kFurthestBackByFarCm > players[i].pose.y_cm) return false;
  }
  return any_other;
}

bool second_role_criteria(std::span<const RoleCandidate> players, std::span<const Role> roles, std::size_t me,
                          Role second) {
  if (players.size() <= 2) return false;  // line 1: at most two field players
  const bool attacker = other_holds(roles, me, Role::Attacker);
  const bool other_second = other_holds(roles, me, second);
  if (attacker && !other_second) return true;           // line 4
  if (!attacker && other_second) return true;           // line 7
  if (furthest_back_by_far(players, me)) return false;  // line 10
  for (std::size_t i = 0; i < players.size(); ++i) {    // line 13
    if (i != me && roles[i] != Role::Attacker &&
        players[i].time_to_reach_defender_position_ms > players[me].time_to_reach_defender_position_ms) {
      return false;
    }
  }
  for (std::size_t i = 0; i < players.size(); ++i) {  // lines 14-18
    if (i != me && roles[i] == second && yields_second_role(players[me], players[i])) return false;
  }
  return true;
}

bool supporter_role_criteria(std::span<const RoleCandidate> players, std::span<const Role> roles, std::size_t me) {
  return second_role_criteria(players, roles, me, Role::Supporter);
}

bool striker_role_criteria(std::span<const RoleCandidate> players, std::span<const Role> roles, std::size_t me) {
  return second_role_criteria(players, roles, me, Role::Striker);
}

void assign_attackers(std::span<const RoleCandidate> players, std::span<Role> roles) {
  std::vector<std::size_t> order(players.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return reaches_ball_before(players[a], players[b]); });
  for (std::size_t i : order) {
    if (roles[i] == Role::None && attacker_role_criteria(players, roles, i)) roles[i] = Role::Attacker;
  }
}

void assign_second_role(std::span<const RoleCandidate> players, std::span<Role> roles, Formation formation) {
  const Role second = second_role(formation);
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < players.size(); ++i) {
    if (roles[i] == Role::None) order.push_back(i);
  }
  std::vector<bool> far_back(players.size());
  for (std::size_t i = 0; i < players.size(); ++i) far_back[i] = furthest_back_by_far(players, i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const RoleCandidate& pa = players[a];
    const RoleCandidate& pb = players[b];
    if (far_back[a] != far_back[b]) return !far_back[a];
    if (pa.time_to_reach_defender_position_ms != pb.time_to_reach_defender_position_ms) {
      return pa.time_to_reach_defender_position_ms > pb.time_to_reach_defender_position_ms;
    }
    if (pa.time_to_reach_second_position_ms != pb.time_to_reach_second_position_ms) {
      return pa.time_to_reach_second_position_ms < pb.time_to_reach_second_position_ms;
    }
    return pa.player < pb.player;
  });
  for (std::size_t i : order) {
    if (second_role_criteria(players, roles, i, second)) roles[i] = second;
  }
}

void assign_defenders(std::span<Role> roles) {
  for (Role& r : roles) {
    if (r == Role::None) r = Role::Defender;
  }
}

std::vector<Role> assign_roles(std::span<const RoleCandidate> players, Formation formation) {
  std::vector<Role> roles(players.size(), Role::None);
  assign_attackers(players, roles);
  assign_second_role(players, roles, formation);
  assign_defenders(roles);
  return roles;
}

}  // namespace fourlegs::formation
