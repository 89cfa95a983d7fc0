// The inputs of the attacker action selection (thesis 5.2): field division, the angles of 5.3,
// the desired attack direction by region and contested ball detection.

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/skill/action_selection.hpp>

#include <cmath>
#include <string>

namespace fourlegs::skill {

using league::FIELD_LENGTH;
using league::FIELD_WIDTH;
using league::getHeadingBetween;
using league::normaliseAngle_0_360;
using league::normaliseAngle_180;
using league::Point;

namespace {

std::string not_finite(std::string_view what, std::string_view fix) {
  std::string message = "attacker action selection: ";
  message += what;
  message += " is not a finite number; ";
  message += fix;
  return message;
}

}  // namespace

std::optional<std::string> validate(const AttackerSituation& situation) {
  if (!std::isfinite(situation.self_heading_deg)) {
    return not_finite("self_heading_deg (selfH)", "pass the self estimate's global heading in degrees");
  }
  if (!std::isfinite(situation.ball.x_cm) || !std::isfinite(situation.ball.y_cm)) {
    return not_finite("ball (ballX, ballY)", "pass the ball's global position in cm (team frame)");
  }
  if (!std::isfinite(situation.ball_heading_deg)) {
    return not_finite("ball_heading_deg (ballH)", "pass the ball's heading relative to the robot in degrees");
  }
  return std::nullopt;
}

FieldThird field_third(double ball_y_cm) {
  if (ball_y_cm < FIELD_LENGTH * kDefensiveThirdEndFraction) return FieldThird::Defensive;
  if (ball_y_cm < FIELD_LENGTH * kMiddleThirdEndFraction) return FieldThird::Middle;
  return FieldThird::Offensive;
}

double edge_width_cm(double ball_y_cm) {
  return field_third(ball_y_cm) == FieldThird::Offensive ? kOffensiveEdgeWidthCm : kEdgeWidthCm;
}

bool ball_near_left_edge(Point ball) { return ball.x_cm <= edge_width_cm(ball.y_cm); }

bool ball_near_right_edge(Point ball) { return ball.x_cm >= FIELD_WIDTH - edge_width_cm(ball.y_cm); }

bool ball_near_edge(Point ball) { return ball_near_left_edge(ball) || ball_near_right_edge(ball); }

bool ball_in_top_left_corner(Point ball) { return ball.x_cm + (FIELD_LENGTH - ball.y_cm) < kCornerLegCm; }

bool ball_in_top_right_corner(Point ball) {
  return (FIELD_WIDTH - ball.x_cm) + (FIELD_LENGTH - ball.y_cm) < kCornerLegCm;
}

bool ball_in_top_corner(Point ball) { return ball_in_top_left_corner(ball) || ball_in_top_right_corner(ball); }

std::optional<std::string> validate(const ContestedBallInputs& inputs) {
  if (inputs.gps_obstacles_between_robot_and_ball < 0 || inputs.gps_obstacles_behind_robot < 0) {
    return std::string(
        "contested ball detection: a GPS obstacle count is negative; pass the number of cached obstacle features "
        "in each corridor (0 or more)");
  }
  if (!std::isfinite(inputs.left_rear_rotator_max_step_pwm) || !std::isfinite(inputs.right_rear_rotator_max_step_pwm)) {
    return std::string(
        "contested ball detection: a rear rotator max step PWM is not a finite number; pass the last step's "
        "largest PWM of each rear rotator joint");
  }
  return std::nullopt;
}

// 5.2.5 Contested Ball Situation, criteria 1 to 3.
ContestedBall is_ball_contested(const ContestedBallInputs& inputs) {
  ContestedBall result;
  result.by_gps_obstacles = inputs.gps_obstacles_between_robot_and_ball >= kMinGpsObstaclesBetweenRobotAndBall &&
                            inputs.gps_obstacles_behind_robot >= kMinGpsObstaclesBehindRobot;
  // A NaN compares false, so a non-finite PWM never satisfies criterion 2.
  result.by_rear_leg_effort = inputs.left_rear_rotator_max_step_pwm > kRearRotatorPwmThreshold &&
                              inputs.right_rear_rotator_max_step_pwm > kRearRotatorPwmThreshold;
  result.by_front_paws = inputs.left_front_paw_hit || inputs.right_front_paw_hit;
  result.contested = result.by_gps_obstacles || result.by_rear_leg_effort || result.by_front_paws;
  return result;
}

double selfH2BallH(double selfH_deg, double ballH_deg) { return normaliseAngle_0_360(selfH_deg + ballH_deg); }

double selfH2(double selfH2BallH_deg, double ballH2Target_deg) {
  return normaliseAngle_180(selfH2BallH_deg - ballH2Target_deg);
}

double ballH2OGoalH(Point ball) {
  return getHeadingBetween(ball.x_cm, ball.y_cm, league::OWN_GOAL_X, league::OWN_GOAL_Y);
}

double ballH2MinOGoalBoxH(Point ball) {
  return getHeadingBetween(ball.x_cm, ball.y_cm, league::MIN_GOALBOX_EDGE_X, league::OWN_GOAL_Y);
}

double ballH2MaxOGoalBoxH(Point ball) {
  return getHeadingBetween(ball.x_cm, ball.y_cm, league::MAX_GOALBOX_EDGE_X, league::OWN_GOAL_Y);
}

double ballH2CenterH(Point ball) {
  return getHeadingBetween(ball.x_cm, ball.y_cm, FIELD_WIDTH / 2.0, ball.y_cm + kCenterAheadCm);
}

double ballH2TGoalH_middle_third(Point ball) {
  return getHeadingBetween(ball.x_cm, ball.y_cm, league::TARGET_GOAL_X,
                           league::TARGET_GOAL_Y + kMiddleThirdTGoalYOffsetCm);
}

double ballH2TGoalH_offensive_third(Point ball) {
  return getHeadingBetween(ball.x_cm, ball.y_cm, league::TARGET_GOAL_X,
                           league::TARGET_GOAL_Y + kOffensiveTGoalYOffsetCm);
}

double ballH2CrossingH(Point ball) {
  return getHeadingBetween(ball.x_cm, ball.y_cm, league::TARGET_GOAL_X,
                           league::TARGET_GOAL_Y + kOffensiveTGoalYOffsetCm - kCrossingBeforeTGoalYCm);
}

double ballH2TGoalH_in_edge(Point ball) {
  return getHeadingBetween(ball.x_cm, ball.y_cm, league::TARGET_GOAL_X, league::TARGET_GOAL_Y);
}

DefensiveThirdAngles defensive_third_angles(const AttackerSituation& s) {
  DefensiveThirdAngles a{};
  a.selfH2BallH = selfH2BallH(s.self_heading_deg, s.ball_heading_deg);
  a.ballH2OGoalH = ballH2OGoalH(s.ball);
  a.ballH2MinOGoalBoxH = ballH2MinOGoalBoxH(s.ball);
  a.ballH2MaxOGoalBoxH = ballH2MaxOGoalBoxH(s.ball);
  a.selfH2OGoalH = selfH2(a.selfH2BallH, a.ballH2OGoalH);
  a.ballH2CenterH = ballH2CenterH(s.ball);
  a.selfH2CenterH = selfH2(a.selfH2BallH, a.ballH2CenterH);
  a.ballH2TGoalH = ballH2TGoalH_middle_third(s.ball);
  a.selfH2TGoalH = selfH2(a.selfH2BallH, a.ballH2TGoalH);
  return a;
}

MiddleThirdAngles middle_third_angles(const AttackerSituation& s) {
  MiddleThirdAngles a{};
  a.selfH2BallH = selfH2BallH(s.self_heading_deg, s.ball_heading_deg);
  a.ballH2OGoalH = ballH2OGoalH(s.ball);
  a.selfH2OGoalH = selfH2(a.selfH2BallH, a.ballH2OGoalH);
  a.ballH2TGoalH = ballH2TGoalH_middle_third(s.ball);
  a.selfH2TGoalH = selfH2(a.selfH2BallH, a.ballH2TGoalH);
  a.ballH2CenterH = ballH2CenterH(s.ball);
  a.selfH2CenterH = selfH2(a.selfH2BallH, a.ballH2CenterH);
  return a;
}

OffensiveThirdAngles offensive_third_angles(const AttackerSituation& s) {
  OffensiveThirdAngles a{};
  a.selfH2BallH = selfH2BallH(s.self_heading_deg, s.ball_heading_deg);
  a.ballH2TGoalH = ballH2TGoalH_offensive_third(s.ball);
  a.selfH2TGoalH = selfH2(a.selfH2BallH, a.ballH2TGoalH);
  a.ballH2CrossingH = ballH2CrossingH(s.ball);
  a.selfH2CrossingH = selfH2(a.selfH2BallH, a.ballH2CrossingH);
  a.ballH2CenterH = ballH2CenterH(s.ball);
  a.selfH2CenterH = selfH2(a.selfH2BallH, a.ballH2CenterH);
  return a;
}

EdgeAngles edge_angles(const AttackerSituation& s) {
  EdgeAngles a{};
  a.selfH2BallH = selfH2BallH(s.self_heading_deg, s.ball_heading_deg);
  a.ballH2TGoalH = ballH2TGoalH_in_edge(s.ball);
  a.selfH2TGoalH = selfH2(a.selfH2BallH, a.ballH2TGoalH);
  return a;
}

// 5.2.3 Desired Attack Direction, items 1 to 4.
double desired_attack_direction_deg(Point ball) {
  switch (field_third(ball.y_cm)) {
    case FieldThird::Defensive: return ball_near_edge(ball) ? ballH2TGoalH_in_edge(ball) : ballH2CenterH(ball);
    case FieldThird::Middle: return ball_near_edge(ball) ? ballH2TGoalH_in_edge(ball) : ballH2TGoalH_middle_third(ball);
    case FieldThird::Offensive:
      return ball_in_top_corner(ball) ? ballH2CrossingH(ball) : ballH2TGoalH_offensive_third(ball);
  }
  return ballH2TGoalH_offensive_third(ball);
}

}  // namespace fourlegs::skill
