#include "fourlegs/league/field.hpp"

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
