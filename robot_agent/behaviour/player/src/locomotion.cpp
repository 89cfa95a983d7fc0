#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/player/locomotion.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace fourlegs::player {

namespace {

const actuation::WalkSpeedLimits& default_limits() {
  return actuation::walk_speed_limits(actuation::WalkType::SkellipticalFast);
}

double clamp_turn(double turn_deg_s) {
  const auto& limits = default_limits();
  return std::clamp(turn_deg_s, -limits.turn_cw_deg_s, limits.turn_ccw_deg_s);
}

// A line the centre may not cross: allowed while normal . p >= offset (normal of unit length,
// pointing into the allowed side).
struct GuardLine {
  double normal_x = 0.0;
  double normal_y = 0.0;
  double offset = 0.0;
};

// Takes out of `velocity` what would carry `p` over `line` within the look-ahead.
void respect(const GuardLine& line, double px, double py, double& vx, double& vy) {
  const double distance = line.normal_x * px + line.normal_y * py - line.offset;
  const double min_normal_speed = distance >= 0.0 ? -distance / kGuardLookAheadS : kGuardReturnCmS;
  const double normal_speed = line.normal_x * vx + line.normal_y * vy;
  if (normal_speed >= min_normal_speed) return;
  vx += line.normal_x * (min_normal_speed - normal_speed);
  vy += line.normal_y * (min_normal_speed - normal_speed);
}

// The own goal box's side the robot is furthest outside of (its sides and front; behind it is
// the goal line), as a line; inside the box, the side it is nearest to, to walk out by.
GuardLine own_goal_box_line(double px, double py) {
  const double min_x = league::MIN_GOALBOX_EDGE_X - kGuardBoxMarginCm;
  const double max_x = league::MAX_GOALBOX_EDGE_X + kGuardBoxMarginCm;
  const double front = league::GOALBOX_DEPTH + kGuardBoxMarginCm;
  const GuardLine left{-1.0, 0.0, -min_x};
  const GuardLine right{1.0, 0.0, max_x};
  const GuardLine ahead{0.0, 1.0, front};
  const double beyond_left = min_x - px;
  const double beyond_right = px - max_x;
  const double beyond_front = py - front;
  if (beyond_front >= beyond_left && beyond_front >= beyond_right) return ahead;
  return beyond_left >= beyond_right ? left : right;
}

// Whether the segment a-b passes through the open rectangle (Liang-Barsky clipping).
bool segment_crosses(league::Point a, league::Point b, const league::Rect& box) {
  const double dx = b.x_cm - a.x_cm;
  const double dy = b.y_cm - a.y_cm;
  double t_in = 0.0;
  double t_out = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x_cm - box.min_x_cm, box.max_x_cm - a.x_cm, a.y_cm - box.min_y_cm, box.max_y_cm - a.y_cm};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] <= 0.0) return false;  // parallel to this side and outside it (or on it)
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t_in = std::max(t_in, t);
    } else {
      t_out = std::min(t_out, t);
    }
  }
  return t_in < t_out;
}

// The own goal box as the guard keeps a field player out of it.
constexpr league::Rect kGuardedOwnGoalBox{league::MIN_GOALBOX_EDGE_X - kGuardBoxMarginCm, -kGuardOutsideCm,
                                          league::MAX_GOALBOX_EDGE_X + kGuardBoxMarginCm,
                                          league::GOALBOX_DEPTH + kGuardBoxMarginCm};

}  // namespace

league::Point out_of_own_goal_box(league::Point target) {
  const league::Rect& box = kGuardedOwnGoalBox;
  if (!box.contains(target)) return target;
  const double to_left = target.x_cm - box.min_x_cm;
  const double to_right = box.max_x_cm - target.x_cm;
  const double to_front = box.max_y_cm - target.y_cm;
  if (to_front <= to_left && to_front <= to_right) return {target.x_cm, box.max_y_cm + 1.0};
  return to_left <= to_right ? league::Point{box.min_x_cm - 1.0, target.y_cm}
                             : league::Point{box.max_x_cm + 1.0, target.y_cm};
}

league::Point way_round_own_goal_box(league::Point self, league::Point target) {
  const league::Rect& box = kGuardedOwnGoalBox;
  if (!segment_crosses(self, target, box)) return target;
  const league::Point corners[2] = {{box.min_x_cm - kRoundBoxCornerCm, box.max_y_cm + kRoundBoxCornerCm},
                                    {box.max_x_cm + kRoundBoxCornerCm, box.max_y_cm + kRoundBoxCornerCm}};
  std::optional<league::Point> best;
  double best_way_cm = 0.0;
  for (int i = 0; i < 2; ++i) {
    const league::Point corner = corners[i];
    if (segment_crosses(self, corner, box)) continue;
    const league::Point other = corners[1 - i];
    // From the corner, straight on, or along the box's front to the other corner first.
    const double on_cm = segment_crosses(corner, target, box)
                             ? league::distance_cm(corner, other) + league::distance_cm(other, target)
                             : league::distance_cm(corner, target);
    const double way_cm = league::distance_cm(self, corner) + on_cm;
    if (!best || way_cm < best_way_cm) {
      best = corner;
      best_way_cm = way_cm;
    }
  }
  return best.value_or(target);
}

actuation::WalkCommand guard_walk(const league::Pose& self, const actuation::WalkCommand& walk, bool field_player) {
  const double forward = walk.forward_cm_s();
  const double left = walk.left_cm_s();
  if (!std::isfinite(forward) || !std::isfinite(left) || !std::isfinite(self.x_cm) || !std::isfinite(self.y_cm) ||
      !std::isfinite(self.heading_deg)) {
    return walk;
  }
  const double h = league::deg_to_rad(self.heading_deg);
  const double c = std::cos(h);
  const double s = std::sin(h);
  double vx = forward * c - left * s;
  double vy = forward * s + left * c;
  const double out = kGuardOutsideCm;
  const GuardLine field[] = {{1.0, 0.0, -out},
                             {-1.0, 0.0, -(league::kFieldWidthCm + out)},
                             {0.0, 1.0, -out},
                             {0.0, -1.0, -(league::kFieldLengthCm + out)}};
  for (const GuardLine& line : field) respect(line, self.x_cm, self.y_cm, vx, vy);
  if (field_player) respect(own_goal_box_line(self.x_cm, self.y_cm), self.x_cm, self.y_cm, vx, vy);
  const double guarded_forward = vx * c + vy * s;
  const double guarded_left = -vx * s + vy * c;
  constexpr double kUnchangedCmS = 1e-9;
  if (std::abs(guarded_forward - forward) < kUnchangedCmS && std::abs(guarded_left - left) < kUnchangedCmS) {
    return walk;
  }
  actuation::WalkCommand guarded = walk;
  guarded.forward = guarded_forward;
  guarded.left = guarded_left;
  guarded.cmd_type.forward = actuation::CmdLetter::Speed;
  guarded.cmd_type.left = actuation::CmdLetter::Speed;
  return guarded;
}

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
