#pragma once
// Plain data shared by the simulator's modules (physics, ball handling, camera renderer).
// World frame = the blue team's frame (reference-facts): x across the field (cm), y along it
// towards the yellow goal (cm), z up (cm); headings in degrees CCW from +x.

#include <fourlegs/league/frames.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>

namespace fourlegs::world_sim {

inline constexpr int kRobotSlots = 8;            // slot = team * 4 + player - 1
inline constexpr double kFrameSeconds = 1.0 / 30.0;  // one vision frame

inline int slot_of(int team, int player) { return team * 4 + player - 1; }
inline int team_of_slot(int slot) { return slot / 4; }
inline int player_of_slot(int slot) { return slot % 4 + 1; }

// The walk command of thesis 3.2.3. cmd_type has one letter per component (forward, left,
// turn): 's' = the value is a speed (cm/s, deg/s), 'd' = a step size (cm or deg per full step).
struct WalkRequest {
  double forward = 0;
  double left = 0;
  double turn_ccw = 0;
  std::string cmd_type = "ssd";
  int walk_type = 0;        // WalkType below
  int minor_walk_type = 0;
};

enum class WalkType : int {
  SkellipticalFast = 0,  // the default fast forward walk, period 22 (reference-facts)
  GrabDribble = 1,       // thesis 4.2.1, period 18
  ShortStep = 2,         // thesis 3.2.1: the default walk with smaller half steps
};

// Head joint targets or actual angles (reference-facts limits: tilt -80..3, pan -93..93,
// crane -20..50). mouth_deg: 0 closed, larger = open.
struct HeadJoints {
  double tilt_deg = 0;
  double pan_deg = 0;
  double crane_deg = 0;
  double mouth_deg = 0;
};

enum class Kick : uint8_t {
  None = 0,
  PawKick = 1,        // while walking
  UpennLeft = 2,      // UPenn side swipe with the left leg: the ball goes to the robot's right
  UpennRight = 3,     // ... with the right leg: the ball goes left (thesis Algorithms 4.8, 5.2)
  HeadTap = 4,
  NubotForward = 5,
  SoftTap = 6,
  GapKick = 7,
  Release = 8,        // let go of a held ball (thesis 4.2.7)
};

// Pinhole camera. Camera axes: x right, y down, z forward (optical axis).
struct CameraPose {
  Eigen::Vector3d position_cm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d world_from_camera = Eigen::Matrix3d::Identity();
};

// ERS-7 camera (reference-facts).
inline constexpr int kImageWidth = 208;
inline constexpr int kImageHeight = 160;
inline constexpr double kHorizontalFovDeg = 56.9;
inline constexpr double kVerticalFovDeg = 45.2;

// What the camera renderer needs to know of one robot.
struct RobotAppearance {
  league::Pose pose;   // world frame, body centre on the ground
  int team = 0;        // 0 blue, 1 red
  bool on_field = true;
};

struct Scene {
  Eigen::Vector3d ball_cm = Eigen::Vector3d::Zero();  // ball centre, world frame
  bool ball_on_field = true;
  std::array<RobotAppearance, kRobotSlots> robots{};
};

}  // namespace fourlegs::world_sim
