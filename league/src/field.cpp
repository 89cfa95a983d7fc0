#include "fourlegs/league/field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fourlegs::league {
namespace {

bool is_between_posts(double x_cm) { return x_cm >= kLeftPostXCm && x_cm <= kRightPostXCm; }

}  // namespace

std::array<Beacon, 4> beacons_in_team_frame(Team team) {
  std::array<Beacon, 4> beacons = kBeaconsWorld;
  for (Beacon& beacon : beacons) {
    beacon.position = world_to_team(beacon.position, team);
  }
  return beacons;
}

Colour own_goal_colour(Team team) { return team == Team::Blue ? Colour::Blue : Colour::Yellow; }

Colour target_goal_colour(Team team) { return own_goal_colour(opponent(team)); }

// The world frame is blue's, so the world's own end is blue's goal.
Team defending_team(FieldEnd world_end) { return world_end == FieldEnd::Own ? Team::Blue : Team::Red; }

bool is_inside_field(Point p) { return kFieldRect.contains(p); }

FieldLineMatch nearest_field_line(Point p) {
  FieldLineMatch best{std::numeric_limits<double>::infinity(), {1.0, 0.0}};
  for (const LineSegment& line : kFieldLines) {
    const double along_x = line.to.x_cm - line.from.x_cm;
    const double along_y = line.to.y_cm - line.from.y_cm;
    const double length_sq = along_x * along_x + along_y * along_y;
    const double t =
        std::clamp(((p.x_cm - line.from.x_cm) * along_x + (p.y_cm - line.from.y_cm) * along_y) / length_sq, 0.0, 1.0);
    const double offset_x = p.x_cm - (line.from.x_cm + t * along_x);
    const double offset_y = p.y_cm - (line.from.y_cm + t * along_y);
    const double distance = std::hypot(offset_x, offset_y);
    if (distance >= best.distance_cm) continue;
    best.distance_cm = distance;
    if ((t > 0.0 && t < 1.0) || distance < 1e-9) {
      // Across the line, toward the point's side.
      const double length = std::sqrt(length_sq);
      Point across{-along_y / length, along_x / length};
      if (across.x_cm * offset_x + across.y_cm * offset_y < 0.0) across = {-across.x_cm, -across.y_cm};
      best.normal = across;
    } else {
      best.normal = {offset_x / distance, offset_y / distance};
    }
  }
  const double from_centre_x = p.x_cm - kCentreCircle.centre.x_cm;
  const double from_centre_y = p.y_cm - kCentreCircle.centre.y_cm;
  const double radius = std::hypot(from_centre_x, from_centre_y);
  const double off_circle = radius - kCentreCircle.radius_cm;
  if (radius > 1e-9 && std::abs(off_circle) < best.distance_cm) {
    const double sign = off_circle >= 0.0 ? 1.0 : -1.0;
    best = {std::abs(off_circle), {sign * from_centre_x / radius, sign * from_centre_y / radius}};
  }
  return best;
}

bool is_ball_out_of_field(Point ball_centre) {
  return ball_centre.x_cm < -kBallWhollyOverLineCm || ball_centre.x_cm > kFieldWidthCm + kBallWhollyOverLineCm ||
         ball_centre.y_cm < -kBallWhollyOverLineCm || ball_centre.y_cm > kFieldLengthCm + kBallWhollyOverLineCm;
}

std::optional<FieldEnd> ball_in_goal(Point ball_centre) {
  if (!is_between_posts(ball_centre.x_cm)) {
    return std::nullopt;
  }
  if (ball_centre.y_cm < -kBallWhollyOverLineCm && ball_centre.y_cm >= -kGoalDepthCm) {
    return FieldEnd::Own;
  }
  if (ball_centre.y_cm > kFieldLengthCm + kBallWhollyOverLineCm && ball_centre.y_cm <= kFieldLengthCm + kGoalDepthCm) {
    return FieldEnd::Target;
  }
  return std::nullopt;
}

bool is_in_own_goal_box(Point p) { return kOwnGoalBox.contains(p); }

bool is_in_target_goal_box(Point p) { return kTargetGoalBox.contains(p); }

}  // namespace fourlegs::league
