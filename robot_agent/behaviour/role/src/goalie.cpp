#include "fourlegs/role/goalie.hpp"

#include <algorithm>
#include <cmath>

#include "fourlegs/league/angles.hpp"

namespace fourlegs::role {

using league::GOALBOX_DEPTH;
using league::MAX_GOALBOX_EDGE_X;
using league::MIN_GOALBOX_EDGE_X;
using league::OWN_GOAL_X;
using league::OWN_GOAL_Y;

namespace {

// The smallest forward component of the goal-to-ball direction: a ball beside or behind the
// goal line is guarded as if it were just in front of it, at the post on its side.
constexpr double kMinGuardDirectionY = 0.2;

}  // namespace

league::Pose goalie_position(league::Point ball) {
  double dx = ball.x_cm - OWN_GOAL_X;
  double dy = ball.y_cm - OWN_GOAL_Y;
  double length = std::hypot(dx, dy);
  if (!std::isfinite(length) || length < 1e-6) {
    dx = 0.0;
    dy = 1.0;
    length = 1.0;
  }
  dx /= length;
  dy /= length;
  if (dy < kMinGuardDirectionY) {
    dy = kMinGuardDirectionY;
    dx = (dx < 0.0 ? -1.0 : 1.0) * std::sqrt(1.0 - dy * dy);
  }
  const double x_cm = std::clamp(OWN_GOAL_X + dx * kGoalieGuardRadiusCm, MIN_GOALBOX_EDGE_X + kGoalieBoxMarginCm,
                                 MAX_GOALBOX_EDGE_X - kGoalieBoxMarginCm);
  const double y_cm =
      std::clamp(OWN_GOAL_Y + dy * kGoalieGuardRadiusCm, kGoalieBoxMarginCm, GOALBOX_DEPTH - kGoalieBoxMarginCm);
  const double heading_deg = std::isfinite(ball.x_cm) && std::isfinite(ball.y_cm)
                                 ? league::getHeadingBetween(x_cm, y_cm, ball.x_cm, ball.y_cm)
                                 : 90.0;
  return {x_cm, y_cm, heading_deg};
}

bool should_goalie_block(const GoalieInput& input) {
  if (!input.ball_visible) return false;
  const league::Point v = input.ball_velocity_local_cm_per_frame;
  const league::Point b = input.ball_local;
  if (!(v.y_cm < 0.0) || !(b.y_cm > 0.0)) return false;
  const double crossing_x_cm = b.x_cm + v.x_cm * (-b.y_cm / v.y_cm);
  return std::hypot(b.x_cm, b.y_cm) <= kGoalieBlockMaxBallDistanceCm &&
         std::hypot(v.x_cm, v.y_cm) >= kGoalieBlockMinBallSpeedCmPerFrame &&
         std::abs(crossing_x_cm) <= kGoalieBlockReachCm;
}

bool should_goalie_clear(const GoalieInput& input) {
  // From behind the goal line too (a freeze guard, docs/traceability_chapters6_7.md): a ball in play lies up to a
  // radius past it, and a ball there beside the goal is the goalie's alone (field players keep out of the box and the
  // margin the field guard keeps round it). A goalie that left it there froze a match for 61 s.
  const league::Rect clear_area{MIN_GOALBOX_EDGE_X - kGoalieClearMarginCm, OWN_GOAL_Y - kGoalieClearMarginCm,
                                MAX_GOALBOX_EDGE_X + kGoalieClearMarginCm, GOALBOX_DEPTH + kGoalieClearMarginCm};
  return input.ball_visible && clear_area.contains(ball_in_play(input.ball_global));
}

league::Point ball_in_play(league::Point ball) {
  const league::Rect& goal = league::kOwnGoalInterior;
  if (ball.x_cm >= goal.min_x_cm && ball.x_cm <= goal.max_x_cm && ball.y_cm < goal.max_y_cm) ball.y_cm = goal.max_y_cm;
  return ball;
}

GoalieClear goalie_clear(league::Point ball) {
  GoalieClear clear;
  if (!std::isfinite(ball.x_cm) || !std::isfinite(ball.y_cm)) ball = {OWN_GOAL_X, GOALBOX_DEPTH};
  ball = ball_in_play(ball);
  clear.clear_heading_deg =
      league::getHeadingBetween(OWN_GOAL_X, OWN_GOAL_Y - kGoalieClearPivotBehindCm, ball.x_cm, ball.y_cm);
  const auto stand_for = [&](double facing_deg) {
    const double rad = league::deg_to_rad(facing_deg);
    return league::Pose{ball.x_cm - kGoalieClearStandOffCm * std::cos(rad),
                        ball.y_cm - kGoalieClearStandOffCm * std::sin(rad), league::normaliseAngle_0_360(facing_deg)};
  };
  clear.stand = stand_for(clear.clear_heading_deg);
  if (clear.stand.y_cm >= kGoalieClearMinApproachYCm) return clear;
  // By the goal line: face along it, out toward the ball's side; the swipe turns the ball back
  // upfield onto the clear heading. Left of the goal centre the ball goes to the robot's right.
  const bool left_side = ball.x_cm < OWN_GOAL_X;
  clear.kick = left_side ? GoalieClearKick::SwipeToTheRight : GoalieClearKick::SwipeToTheLeft;
  clear.stand = stand_for(clear.clear_heading_deg + (left_side ? kGoalieSwipeTurnDeg : -kGoalieSwipeTurnDeg));
  if (clear.stand.y_cm < kGoalieSwipeMinStandYCm) {
    // On the circle round the ball, at the lowest allowed stand: facing down onto the ball.
    const double down_deg = league::rad_to_deg(
        std::asin(std::clamp((ball.y_cm - kGoalieSwipeMinStandYCm) / kGoalieClearStandOffCm, -1.0, 1.0)));
    clear.stand = stand_for(left_side ? 180.0 - down_deg : down_deg);
  }
  return clear;
}

GoalieAction decide_goalie_action(const GoalieInput& input) {
  if (should_goalie_block(input)) return GoalieAction::Block;
  if (should_goalie_clear(input)) return GoalieAction::Clear;
  return GoalieAction::Position;
}

}  // namespace fourlegs::role
