#include "fourlegs/role/attacker.hpp"

#include <cmath>

namespace fourlegs::role {

using league::GOALBOX_DEPTH;
using league::MAX_GOALBOX_EDGE_X;
using league::MIN_GOALBOX_EDGE_X;

bool should_attacker_back_off(const AttackerBackOffInput& input) {
  const bool visual_ball_far =
      !input.visual_ball_distance_cm || *input.visual_ball_distance_cm > kAttackerBackOffMinBallDistanceCm;
  const bool no_recent_grab_attempt =
      !input.frames_since_grab_attempt || *input.frames_since_grab_attempt > kAttackerBackOffGrabAttemptFrames;
  return input.stuck && visual_ball_far && input.gps_ball_distance_cm > kAttackerBackOffMinBallDistanceCm &&
         !input.has_grabbed_ball && no_recent_grab_attempt;
}

GoalBoxAvoidance own_goal_box_avoidance(const GoalBoxAvoidanceInput& input) {
  if (!league::is_in_own_goal_box(input.ball) || input.has_grabbed_ball) {
    return {GoalBoxAvoidanceCase::None, input.ball};
  }
  const league::Rect near_box{MIN_GOALBOX_EDGE_X - kGoalBoxAvoidanceNearCm, -league::kCarpetEndMarginCm,
                              MAX_GOALBOX_EDGE_X + kGoalBoxAvoidanceNearCm, GOALBOX_DEPTH + kGoalBoxAvoidanceNearCm};
  if (!near_box.contains(input.self)) return {GoalBoxAvoidanceCase::FarAway, input.ball};
  const bool left_of_box = input.self.x_cm < MIN_GOALBOX_EDGE_X;
  const bool right_of_box = input.self.x_cm > MAX_GOALBOX_EDGE_X;
  if (input.self.y_cm <= GOALBOX_DEPTH && (left_of_box || right_of_box)) {
    const double corner_x_cm = left_of_box ? MIN_GOALBOX_EDGE_X - kGoalBoxAvoidanceCornerMarginCm
                                           : MAX_GOALBOX_EDGE_X + kGoalBoxAvoidanceCornerMarginCm;
    return {GoalBoxAvoidanceCase::NextToBox, {corner_x_cm, GOALBOX_DEPTH + kGoalBoxAvoidanceCornerMarginCm}};
  }
  // Stay on the side of the ball the robot is already on, so it does not cross the ball's line
  // to the goal.
  const double side = input.self.x_cm < input.ball.x_cm ? -1.0 : 1.0;
  return {GoalBoxAvoidanceCase::InFrontOfBox,
          {input.ball.x_cm + side * kGoalBoxAvoidanceBesideBallCm, GOALBOX_DEPTH + kGoalBoxAvoidanceFrontMarginCm}};
}

std::optional<league::Point> lookable_beacon(const ActiveLocalisationInput& input) {
  std::optional<league::Point> best;
  double best_abs_heading_deg = kActiveLocaliseMaxBeaconHeadingDeg;
  for (const league::Point& beacon : input.beacons) {
    const double abs_heading_deg = std::abs(league::relative_heading_deg(input.self, beacon));
    if (abs_heading_deg <= best_abs_heading_deg) {
      best = beacon;
      best_abs_heading_deg = abs_heading_deg;
    }
  }
  return best;
}

bool should_actively_localise(const ActiveLocalisationInput& input) {
  const bool not_recently = !input.frames_since_active_localisation ||
                            *input.frames_since_active_localisation >= kActiveLocaliseMinFramesSinceLast;
  return input.ball_seen_frames_in_row >= kActiveLocaliseMinBallSeenFrames && not_recently &&
         input.ball_distance_cm > kActiveLocaliseMinBallDistanceCm &&
         std::abs(input.ball_heading_deg) <= kActiveLocaliseMaxBallHeadingDeg &&
         input.ball_speed_cm_s < kActiveLocaliseMaxBallSpeedCmS &&
         input.obstacle_points_to_ball < kActiveLocaliseMaxObstaclePoints && lookable_beacon(input).has_value();
}

bool reselection_exception_holds(const ActionReselectionInput& input) {
  const bool ball_close = input.ball_distance_cm < kReselectCloseBallCm;
  const bool grab_action_near_ball =
      input.action_requires_grab && input.ball_distance_cm < input.grab_activate_distance_cm;
  return ball_close || grab_action_near_ball || input.has_grabbed_ball || input.started_kicking;
}

bool should_reselect_action(const ActionReselectionInput& input) {
  return input.action_finished || !reselection_exception_holds(input);
}

bool should_attacker_dodgy_dog(const DodgyDogTriggerInput& input) {
  return !input.has_grabbed_ball && !input.started_grab_motion &&
         input.ball_distance_cm > input.grab_activate_distance_cm && input.forward_cm_s > std::abs(input.left_cm_s) &&
         input.forward_cm_s > 0.5 * input.max_forward_cm_s;
}

}  // namespace fourlegs::role
