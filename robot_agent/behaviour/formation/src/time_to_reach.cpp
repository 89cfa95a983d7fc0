#include "fourlegs/formation/time_to_reach.hpp"

#include <algorithm>
#include <cmath>

#include "fourlegs/league/angles.hpp"
#include "fourlegs/league/frames.hpp"

namespace fourlegs::formation {
namespace {

double clip_ms(double time_ms) { return std::clamp(time_ms, -kTimeToReachClipMs, kTimeToReachClipMs); }

}  // namespace

double obstacle_delay_ms(int obstacle_points) {
  const int counted = obstacle_points > kObstacleOverflowPoints ? kObstacleOverflowCountsAs : obstacle_points;
  return counted >= kObstacleDelayMinPoints ? kObstacleDelayPerPointMs * counted : 0.0;
}

TimeToReachBall time_to_reach_ball(const TimeToReachBallInput& input) {
  TimeToReachBall result;
  if (!league::is_finite(input.self) || !league::is_finite(input.ball) || !std::isfinite(input.dad_deg)) {
    result.valid = false;
    result.error =
        "time to reach ball: the pose, ball or DAD is not finite; fix the world model's estimate before using it";
    return result;
  }
  if (input.obstacle_points_to_ball < 0 || input.lost_ball_frames < 0) {
    result.valid = false;
    result.error = "time to reach ball: obstacle points and lost-ball frames must be >= 0; pass counts, not deltas";
    return result;
  }
  const league::Point self{input.self.x_cm, input.self.y_cm};
  const double ball_heading_deg = league::relative_heading_deg(input.self, input.ball);
  const double arrival_heading_deg = league::normaliseAngle_0_360(input.self.heading_deg + ball_heading_deg);
  result.time_to_walk_to_ball_ms = league::distance_cm(self, input.ball) / kWalkRateCmPerMs;
  result.time_to_turn_towards_ball_ms = std::abs(ball_heading_deg) / kTurnRateDegPerMs;
  result.time_to_turn_to_dad_ms =
      kTurnToDadFactor * std::abs(league::normaliseAngle_180(arrival_heading_deg - input.dad_deg)) / kTurnRateDegPerMs;
  result.obstacle_delay_ms = obstacle_delay_ms(input.obstacle_points_to_ball);
  result.attacker_bonus_ms = input.was_attacker_last_frame ? kAttackerBonusMs : 0.0;
  result.grabbing_bonus_ms = input.has_grabbed_ball ? kGrabbingBonusMs : 0.0;
  if (input.lost_ball_frames > kLostBallGraceFrames) {
    const double over = input.lost_ball_frames - kLostBallGraceFrames;
    result.lost_ball_delay_ms = kLostBallPenaltyFactor * over * over;
  }
  result.total_ms = clip_ms(result.time_to_walk_to_ball_ms + result.time_to_turn_towards_ball_ms +
                            result.time_to_turn_to_dad_ms + result.obstacle_delay_ms + result.attacker_bonus_ms +
                            result.grabbing_bonus_ms + result.lost_ball_delay_ms);
  return result;
}

double time_to_reach_position_ms(const league::Pose& self, league::Point position) {
  if (!league::is_finite(self) || !league::is_finite(position)) return kTimeToReachClipMs;
  const double walk_ms = league::distance_cm({self.x_cm, self.y_cm}, position) / kWalkRateCmPerMs;
  const double turn_ms = std::abs(league::relative_heading_deg(self, position)) / kTurnRateDegPerMs;
  return clip_ms(walk_ms + turn_ms);
}

}  // namespace fourlegs::formation
