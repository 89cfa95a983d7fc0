#pragma once

#include "fourlegs/league/field.hpp"
#include "fourlegs/league/frames.hpp"

// The goalie (player 1). The thesis names it (6.5.2: it shares the defender's block, with
// looser criteria; 7.5: it never switches role; 7.6: it stays in its box) but gives no
// algorithm, so this is ours: stay in the own goal box between the ball and the goal centre,
// block a ball shot at the goal, clear a ball that comes into the box.

namespace fourlegs::role {

// The goalie guards the goal from this far in front of the goal centre, along the line to the
// ball: far enough out to narrow the angle, close enough to stay inside the 65 cm deep box.
inline constexpr double kGoalieGuardRadiusCm = 35.0;
// Keeps the goalie's centre this far inside the goal box's lines.
inline constexpr double kGoalieBoxMarginCm = 10.0;

// In the own goal box, on the line from the own goal centre (W/2, 0) to the ball, facing the
// ball. A ball level with or behind the goal line is guarded from the post on its side.
league::Pose goalie_position(league::Point ball);

// The goalie's block is the defender's (6.5.2) with looser criteria: any distance up to
// kGoalieBlockMaxBallDistanceCm, any speed from kGoalieBlockMinBallSpeedCmPerFrame, and the
// goalie's spread legs reach a little further sideways.
inline constexpr double kGoalieBlockMaxBallDistanceCm = 150.0;
inline constexpr double kGoalieBlockMinBallSpeedCmPerFrame = 1.5;
inline constexpr double kGoalieBlockReachCm = 30.0;
// The goalie clears a ball that is in its box or this close in front of it.
inline constexpr double kGoalieClearMarginCm = 15.0;

enum class GoalieAction { Position, Block, Clear };

struct GoalieInput {
  league::Pose self;  // global
  bool ball_visible = false;
  league::Point ball_global;  // world-model ball
  league::Point ball_local;   // robot-local (+x right, +y forward)
  league::Point ball_velocity_local_cm_per_frame;
};

// Block before clear: a fast shot needs the legs down now; a slow ball in the box is cleared.
GoalieAction decide_goalie_action(const GoalieInput& input);

bool should_goalie_block(const GoalieInput& input);
bool should_goalie_clear(const GoalieInput& input);

}  // namespace fourlegs::role
