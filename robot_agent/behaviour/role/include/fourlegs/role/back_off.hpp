#pragma once

#include <vector>

#include "fourlegs/league/frames.hpp"

// The supporter's three back off mechanisms, thesis 6.3.2 (the defender uses them too, 7.2.2;
// READY uses the paw one against leg locks). Each is a pure step: the state it keeps between
// frames goes in and comes out.

namespace fourlegs::role {

enum class BackOffMove { None, StepBack, StepBackLeft, StepBackRight, TurnAround };

// "All of these reaction behaviours will be executed for at least 8 vision frames."
inline constexpr int kPawBackOffFrames = 8;

struct PawBackOff {
  BackOffMove move = BackOffMove::None;
  int frames_left = 0;  // frames still to run after this one
};

// Back Off Using Two Front Feet Sensors: both paws -> step back; left paw -> step back right;
// right paw -> step back left. A fresh touch restarts the 8 frames with its own reaction.
PawBackOff update_paw_back_off(const PawBackOff& previous, bool left_paw, bool right_paw);

// Back off using the world model teammate information and ball position. The thesis lists
// the mechanism without details; ours: a non-attacker backs off when a teammate is close and
// nearer the ball than it is, with the ball close too, so the two do not contest it. It steps
// back away from the teammate's side.
inline constexpr double kTeammateBackOffDistanceCm = 50.0;
inline constexpr double kTeammateBackOffBallDistanceCm = 100.0;

struct TeammateBackOffInput {
  league::Pose self;                     // global
  league::Point ball;                    // global
  std::vector<league::Point> teammates;  // valid teammates' positions, global
};

BackOffMove world_model_teammate_back_off(const TeammateBackOffInput& input);

// Back Off Using Visual Green Feature Count ("no green"): step back for the first 20 frames,
// then turn around, until the green feature count averaged over the last 30 frames is above
// the threshold again. Not while penalised or looking down.
inline constexpr int kNoGreenStepBackFrames = 20;
inline constexpr int kGreenAverageFrames = 30;  // the world model's average (2.2.5, 6.3.2)
// The thesis gives no threshold; green cells below the horizon, averaged.
inline constexpr double kNoGreenAverageThreshold = 10.0;
// Looking down = the neck tilted further than this (ERS-7 tilt range -80..3).
inline constexpr double kLookingDownTiltDeg = -50.0;

struct NoGreenBackOffInput {
  double green_feature_average = 0.0;  // over the last kGreenAverageFrames frames
  bool penalised = false;
  double head_tilt_deg = 0.0;
};

struct NoGreenBackOff {
  bool active = false;
  int frames_active = 0;  // frames run so far, this one included
  BackOffMove move = BackOffMove::None;
};

NoGreenBackOff update_no_green_back_off(const NoGreenBackOff& previous, const NoGreenBackOffInput& input);

}  // namespace fourlegs::role
