#pragma once
// Getting somewhere on the field: walking to a point and arriving facing a heading (what the
// supporter, striker, defender, goalie and the ready phase all do), and the dodgy dog of
// thesis 6.2.5, which bends the path around obstacles between the robot and where it goes.

#include <fourlegs/actuation/walk_command.hpp>
#include <fourlegs/league/frames.hpp>

#include <optional>
#include <span>

namespace fourlegs::player {

// Within this distance the robot stops turning toward the target and side-steps into place,
// turning to the final heading instead (as the 2005 go-to-target-facing-heading did).
inline constexpr double kNearTargetCm = 40.0;
// Close enough to stand: a robot that arrives within these stops walking.
inline constexpr double kArrivedCm = 8.0;
inline constexpr double kArrivedHeadingDeg = 10.0;
// Far from the target, a heading error above this turns on the spot before walking.
inline constexpr double kTurnFirstDeg = 60.0;
// Proportional gains: turn speed per degree of heading error, walk speed per cm of distance.
inline constexpr double kTurnGainDegSPerDeg = 2.5;
inline constexpr double kWalkGainCmSPerCm = 1.5;

struct WalkTarget {
  league::Point position;                   // global (team frame)
  std::optional<double> final_heading_deg;  // arrive facing this; nullopt = face the way of travel
};

// Walk from `self` toward `target` at up to the default walk's speeds, all components speeds
// ("sss"): turn toward the target first when it is far and behind; near it, side-step and back
// into place while turning to the final heading. Returns stand() once arrived.
actuation::WalkCommand walk_to_target(const league::Pose& self, const WalkTarget& target);

bool arrived(const league::Pose& self, const WalkTarget& target);

// The field guard (ours; the referee's 2005 rules, game_controller rules.cpp): a walk may not
// carry the robot's centre more than kGuardOutsideCm past a touch or goal line (leaving the
// field is called at 15 cm), nor, for a field player, into its own goal box (illegal defender,
// called on the centre). Within kGuardLookAheadS of such a line the velocity toward it is taken
// out, so the robot slides along the line instead of crossing it; a robot already past it
// walks back at kGuardReturnCmS. The turn is kept. The box counts kGuardBoxMarginCm larger, for
// the pose error.
inline constexpr double kGuardLookAheadS = 0.5;
inline constexpr double kGuardOutsideCm = 5.0;
inline constexpr double kGuardBoxMarginCm = 10.0;
inline constexpr double kGuardReturnCmS = 10.0;

// `self` in the team frame (own goal at y = 0). Returns `walk` itself when no line is near; a
// changed walk has speeds ('s') for forward and left.
actuation::WalkCommand guard_walk(const league::Pose& self, const actuation::WalkCommand& walk, bool field_player);

// The way round the own goal box (ours, with the field guard): the guard slides a field player
// along the box, so a target beyond it (behind the ball beside the box, across the box) was
// never reached: the robot slid down the box's side to the goal line and stood there. When the
// straight way from `self` to `target` (team frame) runs through the box as the guard sees it,
// the result is the front corner, kRoundBoxCornerCm outside the box, with the shorter way on;
// otherwise `target`.
inline constexpr double kRoundBoxCornerCm = 25.0;
league::Point way_round_own_goal_box(league::Point self, league::Point target);
// A field player's target where the guard lets it stand: a point in the own goal box (with the
// guard's margin) moved 1 cm past the nearest of the box's sides and front; others unchanged.
league::Point out_of_own_goal_box(league::Point target);

// Dodgy dog (reference-facts, "Grab, approach and dribble constants"): obstacle points in a
// corridor of this width toward the destination, within this range, bend the path by at most
// this much toward the nearest clear direction.
inline constexpr double kDodgyDogCorridorWidthCm = 40.0;
inline constexpr double kDodgyDogRangeCm = 150.0;
inline constexpr double kDodgyDogMaxDiversionDeg = 60.0;
inline constexpr double kDodgyDogSearchStepDeg = 5.0;
// An obstacle feature counts only when at least this many points fall in a corridor: single
// points are noise (thesis 6.2.5: "checks for any obstacles in between").
inline constexpr int kDodgyDogMinPoints = 2;

// How far (deg, positive left) to bend the path away from the direction of a destination at
// `destination_local` (robot frame), given obstacle points in the robot frame: 0 when the way
// is clear, else the offset of the clear direction nearest to the destination's, within
// kDodgyDogMaxDiversionDeg, else nullopt (no clear way: keep going straight).
std::optional<double> dodgy_dog_diversion_deg(league::Point destination_local,
                                              std::span<const league::Point> obstacles_local);

// Obstacle points in the corridor from the robot toward relative heading `heading_deg`, up
// to `range_cm` (robot frame).
int obstacles_in_corridor(double heading_deg, double range_cm, std::span<const league::Point> obstacles_local);

}  // namespace fourlegs::player
