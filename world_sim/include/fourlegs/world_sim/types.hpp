#pragma once
// Plain data shared by the simulator's modules (physics, ball handling, camera renderer).
// World frame = the blue team's frame (reference-facts): x across the field (cm), y along it
// towards the yellow goal (cm), z up (cm); headings in degrees CCW from +x.

#include <fourlegs/ers7/camera_model.hpp>
#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/ers7/kicks.hpp>
#include <fourlegs/ers7/walk.hpp>
#include <fourlegs/league/frame_clock.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/robot_id.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>

namespace fourlegs::world_sim {

inline constexpr int kRobotSlots = league::kRobotSlots;         // league::slot_of
inline constexpr double kFrameSeconds = league::kFrameSeconds;  // one vision frame

using league::player_of_slot;
using league::slot_of;
// The team's colour code (0 blue, 1 red), as the simulator's data keep it.
constexpr int team_of_slot(int slot) { return league::team_code_of_slot(slot); }

// The walk command of thesis 3.2.3. cmd_type has one letter per component (forward, left,
// turn): 's' = the value is a speed (cm/s, deg/s), 'd' = a step size (cm or deg per full step).
struct WalkRequest {
  double forward = 0;
  double left = 0;
  double turn_ccw = 0;
  std::string cmd_type = "ssd";
  int walk_type = 0;  // WalkType below
  int minor_walk_type = 0;
};

// The walk types (ers7/walk.hpp): 0 skelliptical fast forward, 1 grab dribble, 2 short step.
using ers7::WalkType;

// Head joint targets or actual angles (ers7/head_kinematics.hpp).
using HeadJoints = ers7::HeadJoints;

// The kicks (ers7/kicks.hpp: codes, lengths, strike frames, directions).
using ers7::Kick;

// The ERS-7 camera (ers7/camera_model.hpp).
using CameraPose = ers7::CameraPose;
using ers7::kHorizontalFovDeg;
using ers7::kImageHeight;
using ers7::kImageWidth;
using ers7::kVerticalFovDeg;

// What the camera renderer needs to know of one robot.
struct RobotAppearance {
  league::Pose pose;  // world frame, body centre on the ground
  int team = 0;       // 0 blue, 1 red
  bool on_field = true;
};

struct Scene {
  Eigen::Vector3d ball_cm = Eigen::Vector3d::Zero();  // ball centre, world frame
  bool ball_on_field = true;
  std::array<RobotAppearance, kRobotSlots> robots{};
};

}  // namespace fourlegs::world_sim
