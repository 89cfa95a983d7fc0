#include "fourlegs/formation/role_decision.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "fourlegs/formation/positions.hpp"
#include "fourlegs/formation/time_to_reach.hpp"
#include "fourlegs/formation/wireless_down.hpp"
#include "fourlegs/league/frames.hpp"
#include "fourlegs/role/defender.hpp"
#include "fourlegs/role/striker.hpp"
#include "fourlegs/role/supporter.hpp"

namespace fourlegs::formation {

using role::Role;

namespace {

void reject(RoleDecision& decision, const TeammateReport& report, const std::string& why) {
  ++decision.rejected_reports;
  decision.last_rejected_report = "teammate report of player " + std::to_string(report.player) + ": " + why;
}

// The point the formation's second role heads for, backing up the attacker where 6.2 asks.
league::Point second_position(Formation formation, league::Point ball, const RoleCandidate* attacker) {
  if (formation == Formation::StrikerDefender) return role::striker_position(ball);
  role::SupporterPositionInput input;
  input.ball = ball;
  input.can_see_ball = true;  // the shared ball, so every robot computes the same point
  if (attacker)
    input.attacker_mate = role::AttackerMate{{attacker->pose.x_cm, attacker->pose.y_cm}, attacker->has_grabbed_ball};
  return formation_supporter_position(input);
}

}  // namespace

RoleDecision decide_role(const RoleDecisionInput& input) {
  RoleDecision decision;
  if (input.self_player == role::kGoaliePlayer) {
    decision.role = Role::Goalie;
    return decision;
  }
  if (input.wireless_down) {
    decision.wireless_down = true;
    decision.role = wireless_down_role(input.self_player).value_or(Role::Defender);
    decision.team.push_back({input.self_player, decision.role});
    return decision;
  }

  std::vector<RoleCandidate>& players = decision.candidates;
  double self_time_ms = input.self_time_to_reach_ball_ms;
  if (std::isnan(self_time_ms)) {
    // A NaN would break the ordering the assignment sorts by; the slowest time keeps it sound.
    ++decision.rejected_reports;
    decision.last_rejected_report =
        "this robot's time to reach ball is NaN; fix the time_to_reach_ball() inputs (it is taken as 32767 ms)";
    self_time_ms = kTimeToReachClipMs;
  }
  players.push_back({input.self_player, input.self_pose, self_time_ms, input.self_has_grabbed_ball});
  for (const TeammateReport& report : input.teammates) {
    if (!report.valid || report.penalised || report.player == role::kGoaliePlayer) continue;
    if (report.player < kMinPlayer || report.player > kMaxPlayer) {
      reject(decision, report, "player number outside 1..4; check the sender's configuration");
      continue;
    }
    if (report.player == input.self_player) {
      reject(decision, report, "carries this robot's own number; two robots share a player number");
      continue;
    }
    if (std::any_of(players.begin(), players.end(),
                    [&](const RoleCandidate& c) { return c.player == report.player; })) {
      reject(decision, report, "duplicate report; pass one report per teammate");
      continue;
    }
    if (!league::is_finite(report.pose) || std::isnan(report.time_to_reach_ball_ms)) {
      reject(decision, report, "pose or time to reach ball is not finite; the message is corrupt");
      continue;
    }
    players.push_back({report.player, report.pose, report.time_to_reach_ball_ms, report.has_grabbed_ball});
  }
  std::sort(players.begin(), players.end(),
            [](const RoleCandidate& a, const RoleCandidate& b) { return a.player < b.player; });

  const league::Point defender_point = role::defender_position(input.ball);
  for (RoleCandidate& candidate : players) {
    candidate.time_to_reach_defender_position_ms = time_to_reach_position_ms(candidate.pose, defender_point);
  }
  std::vector<Role> roles(players.size(), Role::None);
  assign_attackers(players, roles);
  const auto attacker = std::find(roles.begin(), roles.end(), Role::Attacker);
  const RoleCandidate* attacker_candidate =
      attacker == roles.end() ? nullptr : &players[static_cast<std::size_t>(attacker - roles.begin())];
  const league::Point second_point = second_position(input.formation, input.ball, attacker_candidate);
  for (RoleCandidate& candidate : players) {
    candidate.time_to_reach_second_position_ms = time_to_reach_position_ms(candidate.pose, second_point);
  }
  assign_second_role(players, roles, input.formation);
  assign_defenders(roles);

  for (std::size_t i = 0; i < players.size(); ++i) {
    decision.team.push_back({players[i].player, roles[i]});
    if (players[i].player == input.self_player) decision.role = roles[i];
  }
  return decision;
}

}  // namespace fourlegs::formation
