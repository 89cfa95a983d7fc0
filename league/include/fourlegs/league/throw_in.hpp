#pragma once

#include <array>

#include "fourlegs/league/field.hpp"
#include "fourlegs/league/frames.hpp"

// The 2005 ball-out rule (reference-facts, "Ball out and throw-in points"; thesis 1.3, 2.2.9
// and 5.2.2): a ball that leaves the field is placed on one of six throw-in points, on the
// side where it left, moved toward the goal of the team that kicked it out.

namespace fourlegs::league {

inline constexpr double kThrowInInsetCm = 40.0;          // inside each touch line
inline constexpr double kThrowInFromGoalLineCm = 100.0;  // the points nearest each goal line

inline constexpr double kThrowInLeftXCm = kThrowInInsetCm;
inline constexpr double kThrowInRightXCm = kFieldWidthCm - kThrowInInsetCm;

// The six points, in the team frame. The set is symmetric under the half turn, so it is the
// same in the world frame and in both teams' frames.
inline constexpr std::array<Point, 6> kThrowInPoints{{
    {kThrowInLeftXCm, kThrowInFromGoalLineCm},
    {kThrowInLeftXCm, kFieldLengthCm / 2.0},
    {kThrowInLeftXCm, kFieldLengthCm - kThrowInFromGoalLineCm},
    {kThrowInRightXCm, kThrowInFromGoalLineCm},
    {kThrowInRightXCm, kFieldLengthCm / 2.0},
    {kThrowInRightXCm, kFieldLengthCm - kThrowInFromGoalLineCm},
}};

// Where the ball goes, everything in the kicker's own team frame: its side is the half of the
// width where it left (x < W/2 is the left), its half is the half of the length (y < L/2 is
// the kicker's defending half). Out in the attacking half -> the halfway point on that side;
// out in the defending half -> the point 100 cm from the kicker's own goal line on that side.
// A ball that leaves over a goal line follows the same rule. On the halfway line (y = L/2)
// the halfway point is chosen, the nearer of the two; on x = W/2 the right side is chosen.
Point throw_in_point_in_kicker_frame(Point ball_exit_in_kicker_frame);

// The same rule with the exit point and the result in the world (= blue's) frame.
Point throw_in_point(Point ball_exit_world, Team kicked_out_by);

}  // namespace fourlegs::league
