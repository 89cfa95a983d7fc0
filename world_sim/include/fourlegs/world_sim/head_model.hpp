#pragma once
// The ERS-7 head: joint limits, servo motion toward the commanded angles, and the camera pose
// from the body pose and the ACTUAL joint angles. A sudden head command takes several frames to
// complete, which is the head lag of thesis 2.2.6: each joint is speed-limited, and with the
// reality gap's servo (reality_gap.hpp) it also acts on a command late, accelerates at a
// bounded rate and overshoots a large step. Pure logic, no ODE.

#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/world_sim/reality_gap.hpp>
#include <fourlegs/world_sim/types.hpp>
#include <fourlegs/world_sim/walk_model.hpp>

#include <array>
#include <cstdint>
#include <deque>

namespace fourlegs::world_sim {

using ers7::JointRange;
using ers7::kCraneRangeDeg;
using ers7::kMouthRangeDeg;
using ers7::kPanRangeDeg;
using ers7::kTiltRangeDeg;

// Joint speed limits. The ERS-7 head servos are geared for about 60 degrees in 0.16 s under
// load; we take 360 deg/s for the pan (a 90-degree pan step takes 0.25 s = 7.5 vision frames)
// and 300 deg/s for the tilt and crane, which carry the head's weight, and 400 deg/s for the
// light jaw. Thesis 2.2.6 describes the tilt's drop from about -20 to -80 as too fast for the
// motor to follow: at 300 deg/s it takes 6 frames.
inline constexpr double kTiltSpeedDegS = 300.0;
inline constexpr double kPanSpeedDegS = 360.0;
inline constexpr double kCraneSpeedDegS = 300.0;
inline constexpr double kMouthSpeedDegS = 400.0;

using ers7::kBodyTiltDeg;
using ers7::kCameraOffCraneAxisCm;
using ers7::kNeckBaseForwardOfCentreCm;
using ers7::kNeckLengthCm;
using ers7::kShoulderHeightCm;
using ers7::neck_base_height_cm;

class HeadModel {
 public:
  explicit HeadModel(HeadServoGap servo = {}) : servo_(servo) {}

  // Targets outside the joint ranges are clamped; a NaN or infinite angle rejects the whole
  // command, and the previous target stays.
  CommandVerdict command(const HeadJoints& target);
  // Moves each actual angle toward the target the servo acts on (the last command at least the
  // servo's latency old), by at most speed x dt, within the servo's acceleration.
  void advance(double dt_s);
  // Sets target and actual at once, at rest, with no command pending (the robot was placed or
  // reset).
  void reset(const HeadJoints& angles = {});

  // The last command, and the one the servo acts on now (older by its latency).
  const HeadJoints& target() const { return target_; }
  const HeadJoints& acting_target() const { return acting_; }
  const HeadJoints& actual() const { return actual_; }
  uint64_t rejected_commands() const { return rejected_commands_; }
  uint64_t clamped_commands() const { return clamped_commands_; }

 private:
  struct Pending {
    double due_s = 0.0;
    HeadJoints target;
  };
  // One joint's step: the position loop asks for a speed, bounded by the joint's speed limit,
  // and the speed moves toward it within the acceleration limit.
  double step_joint(double actual, double target, double speed_limit_deg_s, double& velocity_deg_s, double dt_s) const;

  HeadServoGap servo_;
  HeadJoints target_;
  HeadJoints acting_;
  HeadJoints actual_;
  std::array<double, 4> velocity_deg_s_{};  // tilt, pan, crane, mouth (head_model.cpp, kJoints)
  double clock_s_ = 0.0;
  std::deque<Pending> pending_;
  uint64_t rejected_commands_ = 0;
  uint64_t clamped_commands_ = 0;
};

// The camera pose from the actual joints (ers7/head_kinematics.hpp).
using ers7::camera_pose_from_head;

}  // namespace fourlegs::world_sim
