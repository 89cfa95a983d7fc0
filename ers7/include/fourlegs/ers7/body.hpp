#pragma once
// The ERS-7's body as robot and simulator both use it: the footprint, the chest, and the reach of
// a grab (thesis 3.2.7, Algorithm 3.2; reference-facts, "Grab, approach and dribble constants").
//
// Robot-local: origin = the body centre on the ground (the robot's league::Pose), +x to the
// right, +y forward, z up. The thesis measures the ball from a point near the chest, not from
// the body centre: the original code reads BALL_AGAINST_CHEST_DIST 5.6 cm for a ball touching
// the chest, and GRAB_DIST 17 is measured from the same point, the "grab origin" at
// kGrabOriginForwardCm in front of the body centre. ballX / ballY are the ball centre relative
// to it (+x right, +y forward), the thesis's local ball position.

#include <fourlegs/league/field.hpp>
#include <fourlegs/league/penalties.hpp>

namespace fourlegs::ers7 {

// The footprint: an ERS-7-sized box centred on the body centre. The rules place robots by the
// same footprint (league/penalties.hpp), which is where its numbers live.
inline constexpr double kBodyLengthCm = league::kRobotFootprintLengthCm;  // 30
inline constexpr double kBodyWidthCm = league::kRobotFootprintWidthCm;    // 18
// The chest front (where the chest IR ray starts and a grabbed ball rests), forward of the body
// centre: the front face of the footprint.
inline constexpr double kChestFrontForwardCm = kBodyLengthCm / 2.0;  // 15

// sGrab.py of the original code: "Perceived ball dist when touching" the chest.
inline constexpr double BALL_AGAINST_CHEST_DIST = 5.6;
// The thesis's local ball origin (see above): a ball touching the chest is 5.6 cm from it.
inline constexpr double kGrabOriginForwardCm =
    kChestFrontForwardCm + league::kBallRadiusCm - BALL_AGAINST_CHEST_DIST;  // 13.6
// Where a held ball's centre is, robot-local: on the centre line, against the chest (ballY =
// BALL_AGAINST_CHEST_DIST), on the ground, under the chin between the front legs.
inline constexpr double kHeldBallForwardCm = kGrabOriginForwardCm + BALL_AGAINST_CHEST_DIST;  // 19.2

// Reference-facts: the grab fires within GRAB_DIST (thesis 3.2.7); the far edge of the reach.
inline constexpr double GRAB_DIST = 17.0;
// The reach window at the moment the head closes (Algorithm 3.2; ball centre from the grab
// origin): forward between the chest (ballY 5.6, less a little for the physics' contact slop)
// and GRAB_DIST; sideways within 5 cm, so the ball (radius 4.2) still passes between the front
// legs (the paws are about 7 cm either side of the centre line, PAW_KICK_X_OFFSET of
// sPawKick.py); a ball more than 3 cm off the ground (bouncing) escapes.
inline constexpr double kGrabReachMinForwardCm = 4.5;
inline constexpr double kGrabReachMaxForwardCm = GRAB_DIST;
inline constexpr double kGrabReachMaxSideCm = 5.0;
inline constexpr double kGrabReachMaxHeightCm = league::kBallRadiusCm + 3.0;

// The legs' load, as robot_agent reads it from world_sim (0..1 each): the rear legs' effort is
// the forward speed's shortfall against the commanded one; the turn effort is the body's turn
// rate error over the commanded rate, or over kTurnEffortReferenceDegS for a slow or no turn (a
// body turned by another robot while it walks straight loads the legs too). The robot reads
// back from a turn effort e a turn rate error of about e * max(|commanded|, reference).
inline constexpr double kTurnEffortReferenceDegS = 30.0;

}  // namespace fourlegs::ers7
