#include "fourlegs/league/penalties.hpp"

#include "ascii.hpp"

#include <fourlegs/league/angles.hpp>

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

namespace {

// The footprint's half extent along `axis` (unit vector), for a robot heading `heading_rad`.
double half_extent_along(double heading_rad, double axis_x, double axis_y) {
  const double along = std::abs(std::cos(heading_rad) * axis_x + std::sin(heading_rad) * axis_y);
  const double across = std::abs(-std::sin(heading_rad) * axis_x + std::cos(heading_rad) * axis_y);
  return along * kRobotFootprintLengthCm / 2.0 + across * kRobotFootprintWidthCm / 2.0;
}

}  // namespace

// Separating axes of two rectangles: they are apart (by more than the gap) when, along one of
// the four edge directions, their projections are.
bool robots_touch(const Pose& a, const Pose& b) {
  const double ha = deg_to_rad(a.heading_deg);
  const double hb = deg_to_rad(b.heading_deg);
  const double dx = b.x_cm - a.x_cm;
  const double dy = b.y_cm - a.y_cm;
  for (const double heading : {ha, ha + kPi / 2.0, hb, hb + kPi / 2.0}) {
    const double axis_x = std::cos(heading);
    const double axis_y = std::sin(heading);
    const double distance = std::abs(dx * axis_x + dy * axis_y);
    if (distance > half_extent_along(ha, axis_x, axis_y) + half_extent_along(hb, axis_x, axis_y) + kRobotContactGapCm) {
      return false;
    }
  }
  return true;
}

}  // namespace fourlegs::league
