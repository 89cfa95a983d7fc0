#include <fourlegs/league/angles.hpp>
#include <fourlegs/player/locomotion.hpp>

#include <algorithm>
#include <cmath>

namespace fourlegs::player {

namespace {

const actuation::WalkSpeedLimits& default_limits() {
  return actuation::walk_speed_limits(actuation::WalkType::SkellipticalFast);
}

double clamp_turn(double turn_deg_s) {
  const auto& limits = default_limits();
  return std::clamp(turn_deg_s, -limits.turn_cw_deg_s, limits.turn_ccw_deg_s);
}

}  // namespace

bool arrived(const league::Pose& self, const WalkTarget& target) {
  if (league::distance_cm({self.x_cm, self.y_cm}, target.position) > kArrivedCm) return false;
  if (!target.final_heading_deg) return true;
  return std::abs(league::normaliseAngle_180(*target.final_heading_deg - self.heading_deg)) <= kArrivedHeadingDeg;
}

actuation::WalkCommand walk_to_target(const league::Pose& self, const WalkTarget& target) {
  if (arrived(self, target)) return actuation::WalkCommand::stand();
  const auto& limits = default_limits();
  const league::Point local = league::global_to_local(self, target.position);
  const double distance_cm = std::hypot(local.x_cm, local.y_cm);
  const double target_heading_rel_deg = league::local_heading_deg(local);

  if (distance_cm > kNearTargetCm) {
    // Far: face the target and walk at it; the turn is proportional and the walk slows while
    // the heading error is large, so the path curves in rather than overshooting.
    const double turn = clamp_turn(kTurnGainDegSPerDeg * target_heading_rel_deg);
    if (std::abs(target_heading_rel_deg) > kTurnFirstDeg) {
      return actuation::WalkCommand::walk(0.0, 0.0, turn, actuation::kAllSpeeds);
    }
    const double alignment = std::cos(league::deg_to_rad(target_heading_rel_deg));
    const double forward = std::min(limits.forward_cm_s, kWalkGainCmSPerCm * distance_cm) * alignment;
    return actuation::WalkCommand::walk(forward, 0.0, turn, actuation::kAllSpeeds);
  }
  // Near: move straight into place in the robot frame and turn to the final heading.
  const double final_heading = target.final_heading_deg.value_or(self.heading_deg);
  const double heading_error = league::normaliseAngle_180(final_heading - self.heading_deg);
  const double forward = std::clamp(kWalkGainCmSPerCm * local.y_cm, -limits.back_cm_s, limits.forward_cm_s);
  const double left = std::clamp(-kWalkGainCmSPerCm * local.x_cm, -limits.right_cm_s, limits.left_cm_s);
  return actuation::WalkCommand::walk(forward, left, clamp_turn(kTurnGainDegSPerDeg * heading_error),
                                      actuation::kAllSpeeds);
}

int obstacles_in_corridor(double heading_deg, double range_cm, std::span<const league::Point> obstacles_local) {
  // The corridor's axis in the robot frame: heading 0 is straight ahead (+y), positive left.
  const double heading_rad = league::deg_to_rad(heading_deg);
  const double axis_x = -std::sin(heading_rad);
  const double axis_y = std::cos(heading_rad);
  int count = 0;
  for (const league::Point& p : obstacles_local) {
    const double along = p.x_cm * axis_x + p.y_cm * axis_y;
    const double across = std::abs(p.x_cm * axis_y - p.y_cm * axis_x);
    if (along > 0.0 && along <= range_cm && across <= kDodgyDogCorridorWidthCm / 2.0) ++count;
  }
  return count;
}

std::optional<double> dodgy_dog_diversion_deg(league::Point destination_local,
                                              std::span<const league::Point> obstacles_local) {
  const double destination_heading = league::local_heading_deg(destination_local);
  const double range = std::min(kDodgyDogRangeCm, std::hypot(destination_local.x_cm, destination_local.y_cm));
  if (obstacles_in_corridor(destination_heading, range, obstacles_local) < kDodgyDogMinPoints) return 0.0;
  // Search outward from the destination's direction, left first on a tie (any fixed order
  // keeps the choice stable from frame to frame).
  for (double offset = kDodgyDogSearchStepDeg; offset <= kDodgyDogMaxDiversionDeg + 1e-9;
       offset += kDodgyDogSearchStepDeg) {
    for (const double sign : {1.0, -1.0}) {
      const double heading = destination_heading + sign * offset;
      if (obstacles_in_corridor(heading, range, obstacles_local) < kDodgyDogMinPoints) return sign * offset;
    }
  }
  return std::nullopt;
}

}  // namespace fourlegs::player
