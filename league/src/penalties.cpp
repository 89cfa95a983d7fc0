#include "fourlegs/league/penalties.hpp"

#include "ascii.hpp"

#include <cmath>

namespace fourlegs::league {

std::string_view penalty_name(Penalty penalty) {
  switch (penalty) {
    case Penalty::None: return "none";
    case Penalty::BallHolding: return "ball_holding";
    case Penalty::GoaliePushing: return "goalie_pushing";
    case Penalty::PlayerPushing: return "player_pushing";
    case Penalty::IllegalDefender: return "illegal_defender";
    case Penalty::IllegalDefense: return "illegal_defense";
    case Penalty::Obstruction: return "obstruction";
    case Penalty::ReqForPickup: return "req_for_pickup";
    case Penalty::Leaving: return "leaving";
    case Penalty::Damage: return "damage";
  }
  return "unknown";  // only reachable for a value cast from outside the enum
}

std::optional<Penalty> parse_penalty(std::string_view name) {
  for (Penalty penalty : kAllPenalties) {
    if (detail::equals_ignoring_case(name, penalty_name(penalty))) {
      return penalty;
    }
  }
  return std::nullopt;
}

std::optional<Penalty> penalty_from_code(std::uint16_t code) {
  for (Penalty penalty : kAllPenalties) {
    if (static_cast<std::uint16_t>(penalty) == code) {
      return penalty;
    }
  }
  return std::nullopt;
}

bool is_ball_at_chin(const Pose& robot, Point ball, double ball_z_cm) {
  if (!(ball_z_cm <= kChinZoneMaxBallHeightCm)) return false;
  const Point local = global_to_local(robot, ball);  // +x right, +y ahead
  return local.y_cm >= kChinZoneMinAheadCm && local.y_cm <= kChinZoneMaxAheadCm &&
         std::abs(local.x_cm) <= kChinZoneHalfWidthCm;
}

}  // namespace fourlegs::league
