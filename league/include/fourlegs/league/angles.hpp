#pragma once

// The angle helpers of the thesis's behaviour pseudo-code (chapter 5, e.g. the angle lists
// before Algorithms 5.2, 5.4 and 5.6). The names are the thesis's, so its formulas read
// directly:
//
//   selfH2BallH  = normaliseAngle_0_360(selfH + ballH)
//   ballH2OGoalH = getHeadingBetween(ballX, ballY, OWN_GOAL_X, OWN_GOAL_Y)
//   selfH2OGoalH = normaliseAngle_180(selfH2BallH - ballH2OGoalH)
//
// All angles are degrees, counter-clockwise from +x (reference-facts, "Units and frames").

namespace fourlegs::league {

inline constexpr double kPi = 3.14159265358979323846;

constexpr double deg_to_rad(double angle_deg) { return angle_deg * (kPi / 180.0); }
constexpr double rad_to_deg(double angle_rad) { return angle_rad * (180.0 / kPi); }

// Maps any angle to (-180, 180]: the signed difference between two headings, as the thesis
// uses it for selfH2OGoalH, selfH2TGoalH, selfH2CenterH and selfH2dad. -180 maps to 180.
double normaliseAngle_180(double angle_deg);

// Maps any angle to [0, 360): the range of a global heading (selfH, selfH2BallH). The thesis
// relies on it when it tests `selfH >= 180` for "facing down the field" (Algorithm 5.2).
double normaliseAngle_0_360(double angle_deg);

// Global heading of the vector from (fromX, fromY) to (toX, toY), in [0, 360).
//
// [0, 360) and not (-180, 180] because Algorithm 5.2 compares it directly with selfH2BallH,
// which is in [0, 360): `ballH2MinOGoalBoxH < selfH2BallH < ballH2MaxOGoalBoxH`. From a ball
// in front of the own goal both goal-box corners lie below it, at headings between 180 and
// 360, so the test only works in that range. Every other use takes a difference through
// normaliseAngle_180, which does not depend on the range. A zero vector gives 0.
double getHeadingBetween(double fromX, double fromY, double toX, double toY);

}  // namespace fourlegs::league
