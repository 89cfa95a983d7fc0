#pragma once

#include <string>

#include "fourlegs/league/frames.hpp"
#include "fourlegs/league/time_to_reach_ball.hpp"

// Time to reach ball and time to reach position, thesis 7.4.1 and 7.4.2, with the constants of
// reference-facts ("Time to reach ball"):
//
//   t_ms = distance/0.035 + |relative ball heading|/0.12 + 1.3 * |arrival heading - DAD|/0.12
//        + obstacle delay - 800 (attackerBonus) - 10000 (grabbingBonus)
//        + 2 * (lostBallFrames - 15)^2 when lostBallFrames > 15, clipped to +-32767.

namespace fourlegs::formation {

inline constexpr double kWalkRateCmPerMs = 0.035;  // timeToWalkToBall
inline constexpr double kTurnRateDegPerMs = 0.12;  // timeToTurnTowardsBall, timeToTurnToDAD
inline constexpr double kTurnToDadFactor = 1.3;
inline constexpr int kObstacleDelayMinPoints = 5;  // fewer points between robot and ball: no delay
inline constexpr double kObstacleDelayPerPointMs = 10.0;
inline constexpr int kObstacleOverflowPoints = 100;   // a count above this ...
inline constexpr int kObstacleOverflowCountsAs = 50;  // ... counts as this
using league::kAttackerBonusMs;
using league::kGrabbingBonusMs;
inline constexpr int kLostBallGraceFrames = 15;
inline constexpr double kLostBallPenaltyFactor = 2.0;
using league::kTimeToReachClipMs;

struct TimeToReachBallInput {
  league::Pose self;                // global, heading in degrees
  league::Point ball;               // global
  double dad_deg = 90.0;            // the desired attacking direction, global (chapter 5)
  int obstacle_points_to_ball = 0;  // obstacle points between the robot and the ball
  bool was_attacker_last_frame = false;
  bool has_grabbed_ball = false;
  int lost_ball_frames = 0;  // vision frames since the ball was last seen
};

// Each term on its own, so tests and the probe can show them; total_ms is their clipped sum.
struct TimeToReachBall {
  double time_to_walk_to_ball_ms = 0.0;
  double time_to_turn_towards_ball_ms = 0.0;
  double time_to_turn_to_dad_ms = 0.0;
  double obstacle_delay_ms = 0.0;
  double attacker_bonus_ms = 0.0;
  double grabbing_bonus_ms = 0.0;
  double lost_ball_delay_ms = 0.0;
  double total_ms = kTimeToReachClipMs;
  bool valid = true;
  std::string error;  // set when !valid; total_ms is then the clip (the slowest possible)
};

// 7.4.1 Time to Reach Ball. The DAD turn is measured from the heading the robot has when it
// arrives, the heading from the robot to the ball (selfH + ballH), per the thesis's "time taken
// to turn towards the DAD after the robot has reached the ball".
TimeToReachBall time_to_reach_ball(const TimeToReachBallInput& input);

// The obstacle delay term alone: 10 ms a point from 5 points up; above 100 counts as 50.
double obstacle_delay_ms(int obstacle_points);

// 7.4.2 Time to Reach Position: the walk and the turn towards the position, at the same rates;
// clipped like time to reach ball. Non-finite input gives the clip.
double time_to_reach_position_ms(const league::Pose& self, league::Point position);

}  // namespace fourlegs::formation
