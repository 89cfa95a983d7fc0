#pragma once
// The ERS-7 head: joint limits, speed-limited motion toward the commanded angles, and the
// camera pose from the body pose and the ACTUAL joint angles. A sudden head command takes
// several frames to complete, which is the head lag of thesis 2.2.6. Pure logic, no ODE.

#include <fourlegs/league/frames.hpp>
#include <fourlegs/world_sim/types.hpp>
#include <fourlegs/world_sim/walk_model.hpp>

#include <cstdint>

namespace fourlegs::world_sim {

struct JointRange {
  double min_deg = 0;
  double max_deg = 0;
};

// Joint limits (reference-facts, "Head"). The mouth is 0 closed, larger = open; the ERS-7
// jaw opens about 55 degrees.
inline constexpr JointRange kTiltRangeDeg{-80.0, 3.0};
inline constexpr JointRange kPanRangeDeg{-93.0, 93.0};
inline constexpr JointRange kCraneRangeDeg{-20.0, 50.0};
inline constexpr JointRange kMouthRangeDeg{0.0, 55.0};

// Joint speed limits. The ERS-7 head servos are geared for about 60 degrees in 0.16 s under
// load; we take 360 deg/s for the pan (a 90-degree pan step takes 0.25 s = 7.5 vision frames)
// and 300 deg/s for the tilt and crane, which carry the head's weight, and 400 deg/s for the
// light jaw. Thesis 2.2.6 describes the tilt's drop from about -20 to -80 as too fast for the
// motor to follow: at 300 deg/s it takes 6 frames.
inline constexpr double kTiltSpeedDegS = 300.0;
inline constexpr double kPanSpeedDegS = 360.0;
inline constexpr double kCraneSpeedDegS = 300.0;
inline constexpr double kMouthSpeedDegS = 400.0;

// Robot geometry for the head kinematics (reference-facts, "Head"): the look-at frame of the
// original inverse kinematics has its origin on the ground below the neck base; the neck base
// sits kShoulderHeightCm + 1.95 cos(bodyTilt) - 0.25 sin(bodyTilt) above it.
inline constexpr double kShoulderHeightCm = 9.0;
inline constexpr double kBodyTiltDeg = 13.0;  // nose down
inline constexpr double kNeckLengthCm = 8.0;
inline constexpr double kCameraOffCraneAxisCm = 1.46;  // below the crane axis
// Where the neck base (the shoulders) is, ahead of the body centre (the centre of the robot's
// 30 cm footprint): the ERS-7's neck stands on the front of its trunk, 1.5 cm behind the chest
// plate (physics.hpp's kRobotChestFrontCm, 15 cm), so the camera looks down over a grabbed ball.
inline constexpr double kNeckBaseForwardOfCentreCm = 13.5;
double neck_base_height_cm();

class HeadModel {
 public:
  // Targets outside the joint ranges are clamped; a NaN or infinite angle rejects the whole
  // command, and the previous target stays.
  CommandVerdict command(const HeadJoints& target);
  // Moves each actual angle toward its target by at most speed x dt.
  void advance(double dt_s);
  // Sets target and actual at once (the robot was placed or reset).
  void reset(const HeadJoints& angles = {});

  const HeadJoints& target() const { return target_; }
  const HeadJoints& actual() const { return actual_; }
  uint64_t rejected_commands() const { return rejected_commands_; }
  uint64_t clamped_commands() const { return clamped_commands_; }

 private:
  HeadJoints target_;
  HeadJoints actual_;
  uint64_t rejected_commands_ = 0;
  uint64_t clamped_commands_ = 0;
};

// The camera pose of a robot whose body stands at `body` (world frame, body centre on the
// ground) with the head at `joints` (actual angles). The forward kinematics is the inverse of
// reference-facts' look-at routine: the neck pitches by (tilt - bodyTilt) about the neck base,
// the head pans about the neck's axis at the neck top, the crane nods about the panned lateral
// axis there, and the camera sits kCameraOffCraneAxisCm below the crane axis.
CameraPose camera_pose_from_head(const league::Pose& body, const HeadJoints& joints);

}  // namespace fourlegs::world_sim
