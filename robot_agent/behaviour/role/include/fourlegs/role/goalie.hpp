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

// The clear. The ball goes away from the goal: along the line from a point
// kGoalieClearPivotBehindCm behind the goal centre through the ball, so upfield and out to the
// side it is on, never toward the goal. The goalie kicks it there from the goal side of the
// ball, so it never walks round the ball and over its own goal line:
// - a paw kick straight along that line when the goalie can stand behind the ball at least
//   kGoalieClearMinApproachYCm in front of the goal line;
// - otherwise (a ball by the goal line) a side swipe (thesis 5.2.1, the UPenn kick turns the
//   ball about 50 degrees to the side away from the swiping leg): the goalie faces along the
//   line, out toward the ball's touch line, and the swipe turns the ball upfield (the thesis's
//   "kick the ball either straight out or to the side of the goal box", 6.2.2).
inline constexpr double kGoalieClearPivotBehindCm = 60.0;
inline constexpr double kGoalieClearMinApproachYCm = 20.0;
// Robot centre to ball centre when the kick strikes: 13.5 cm to the neck base
// (ers7::kNeckBaseForwardOfCentreCm) and about 10 cm on to the ball.
inline constexpr double kGoalieClearStandOffCm = 24.0;
// The side swipe turns the ball by this much (world_sim ball_handling.cpp, UPENN_OFFSET_ANGLE).
inline constexpr double kGoalieSwipeTurnDeg = 50.0;
// The goalie's centre stays this far in front of the goal line when it swipes, so its side
// clears the goal posts and the line (the body is about 18 cm wide): for a ball closer to the
// line it faces a little down, onto the ball, rather than standing lower.
inline constexpr double kGoalieSwipeMinStandYCm = 12.0;

enum class GoalieClearKick { PawKick, SwipeToTheRight, SwipeToTheLeft };

struct GoalieClear {
  double clear_heading_deg = 90.0;  // where the ball should go, global
  GoalieClearKick kick = GoalieClearKick::PawKick;
  league::Pose stand;  // where the goalie kicks from, facing the way the kick needs
};

GoalieClear goalie_clear(league::Point ball);

// The ball as the goalie plays it (ours, a freeze guard): a ball believed inside the own goal
// (between the posts, behind the line) while play goes on is on the goal line, since a ball
// wholly over it would have ended play with a goal; a goalie 20 cm off near its goal line saw a
// ball 5 cm over the line 21 cm deep in its goal and left it there for 36 s. Anywhere else the
// ball is as given.
league::Point ball_in_play(league::Point ball);

bool should_goalie_block(const GoalieInput& input);
bool should_goalie_clear(const GoalieInput& input);

}  // namespace fourlegs::role
