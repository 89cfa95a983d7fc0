#include "fourlegs/role/defender.hpp"

#include <algorithm>
#include <cmath>

#include "fourlegs/league/angles.hpp"

namespace fourlegs::role {

using league::FIELD_LENGTH;
using league::FIELD_WIDTH;
using league::GOALBOX_DEPTH;

DefenderZone defender_zone(double ball_y_cm) {
  if (ball_y_cm > kDefenderZone1MinBallYCm) return DefenderZone::Zone1;
  if (ball_y_cm >= kDefenderZone2MinBallYCm) return DefenderZone::Zone2;
  return DefenderZone::Zone3;
}

league::Point defender_position(league::Point ball) {
  const double offsetX = kDefenderOffsetXCm;
  const double ballX = ball.x_cm;
  const double ballY = ball.y_cm;
  switch (defender_zone(ballY)) {
    case DefenderZone::Zone1: return {FIELD_WIDTH / 2 + (ballX - FIELD_WIDTH / 2) / 2, FIELD_LENGTH * 0.32};
    case DefenderZone::Zone2: return {(ballX + FIELD_WIDTH / 2) / 2, std::max(GOALBOX_DEPTH + 27, ballY * 0.4)};
    case DefenderZone::Zone3: break;
  }
  const double defX = ballX > FIELD_WIDTH / 2 ? std::min(ballX - offsetX, FIELD_WIDTH / 2 + 80)
                                              : std::max(ballX + offsetX, FIELD_WIDTH / 2 - 80);
  return {defX, std::max(ballY, GOALBOX_DEPTH + 20)};
}

bool block_reachable_in_time(league::Point ball_local, league::Point velocity) {
  if (!(velocity.y_cm < 0.0) || !(ball_local.y_cm > 0.0)) return false;  // not coming at us (or NaN)
  const double frames_to_axis = -ball_local.y_cm / velocity.y_cm;
  const double crossing_x_cm = ball_local.x_cm + velocity.x_cm * frames_to_axis;
  return std::abs(crossing_x_cm) <= kBlockReachCm;
}

bool facing_down_the_field(double heading_deg) { return league::normaliseAngle_0_360(heading_deg) >= 180.0; }

bool should_defender_block(const BallBlockInput& input) {
  const bool in_defending_position =
      league::distance_cm({input.self.x_cm, input.self.y_cm}, input.defending_position) <= kDefenderInPositionCm;
  const double ball_distance_cm = std::hypot(input.ball_local.x_cm, input.ball_local.y_cm);
  const double ball_speed_cm_per_frame =
      std::hypot(input.ball_velocity_local_cm_per_frame.x_cm, input.ball_velocity_local_cm_per_frame.y_cm);
  return in_defending_position && !facing_down_the_field(input.self.heading_deg) && !input.own_goal_visible &&
         input.ball_visible && block_reachable_in_time(input.ball_local, input.ball_velocity_local_cm_per_frame) &&
         ball_distance_cm >= kBlockMinBallDistanceCm && ball_distance_cm <= kBlockMaxBallDistanceCm &&
         ball_speed_cm_per_frame >= kBlockMinBallSpeedCmPerFrame &&
         ball_speed_cm_per_frame <= kBlockMaxBallSpeedCmPerFrame;
}

}  // namespace fourlegs::role
