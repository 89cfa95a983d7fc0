#pragma once

#include "fourlegs/league/field.hpp"
#include "fourlegs/league/frames.hpp"

// Defender positioning and ball blocking, thesis 6.5 (Figure 6.8, Algorithm 6.4). Team frame,
// cm.

namespace fourlegs::role {

// 6.5.1's zones by the ball's y; a ball on a boundary belongs to the zone further back.
enum class DefenderZone { Zone1 = 1, Zone2 = 2, Zone3 = 3 };

inline constexpr double kDefenderZone1MinBallYCm = league::FIELD_LENGTH * 0.6;
inline constexpr double kDefenderZone2MinBallYCm = league::FIELD_LENGTH * 0.22;

DefenderZone defender_zone(double ball_y_cm);

inline constexpr double kDefenderOffsetXCm = 70.0;  // Algorithm 6.4 line 1

// Algorithm 6.4 Calculating defender positioning.
league::Point defender_position(league::Point ball);

// 6.5.2's block trigger criteria. The thesis gives the distance and speed windows; the other
// numbers are ours, named here.
inline constexpr double kBlockMinBallDistanceCm = 30.0;
inline constexpr double kBlockMaxBallDistanceCm = 80.0;
inline constexpr double kBlockMinBallSpeedCmPerFrame = 2.0;
inline constexpr double kBlockMaxBallSpeedCmPerFrame = 10.0;
// "In its defending position": within this distance of Algorithm 6.4's point.
inline constexpr double kDefenderInPositionCm = 30.0;
// "The block can be reached in time": the ball's path crosses the robot's lateral axis within
// this distance of the robot's centre, which a block's spread legs cover without a step.
inline constexpr double kBlockReachCm = 25.0;

// What 6.5.2's criteria read. Ball position and velocity are robot-local (+x right,
// +y forward); velocity in cm per vision frame.
struct BallBlockInput {
  league::Pose self;                 // global
  league::Point defending_position;  // Algorithm 6.4's point, global
  bool own_goal_visible = false;
  bool ball_visible = false;
  league::Point ball_local;
  league::Point ball_velocity_local_cm_per_frame;
};

// "The block can be reached in time": the ball comes towards the robot and its straight path
// crosses the robot's lateral axis within kBlockReachCm.
bool block_reachable_in_time(league::Point ball_local, league::Point ball_velocity_local_cm_per_frame);

// Facing down the field = facing the own goal half: a global heading in [180, 360), the test
// Algorithm 5.2 uses for selfH.
bool facing_down_the_field(double heading_deg);

// 6.5.2 Ball Blocking: the defender's block trigger criteria, all seven of them.
bool should_defender_block(const BallBlockInput& input);

}  // namespace fourlegs::role
