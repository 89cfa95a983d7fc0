#include <fourlegs/league/angles.hpp>
#include <fourlegs/world_sim/head_model.hpp>

#include <algorithm>
#include <cmath>

namespace fourlegs::world_sim {

namespace {

double clamp_reporting(double value, JointRange range, bool& clamped) {
  const double limited = std::clamp(value, range.min_deg, range.max_deg);
  if (limited != value) clamped = true;
  return limited;
}

double move_toward(double actual, double target, double max_step) {
  if (target > actual) return std::min(target, actual + max_step);
  return std::max(target, actual - max_step);
}

}  // namespace

double neck_base_height_cm() {
  const double body_tilt_rad = league::deg_to_rad(kBodyTiltDeg);
  return kShoulderHeightCm + 1.95 * std::cos(body_tilt_rad) - 0.25 * std::sin(body_tilt_rad);
}

CommandVerdict HeadModel::command(const HeadJoints& target) {
  if (!std::isfinite(target.tilt_deg) || !std::isfinite(target.pan_deg) || !std::isfinite(target.crane_deg) ||
      !std::isfinite(target.mouth_deg)) {
    ++rejected_commands_;
    return CommandVerdict::Rejected;
  }
  bool clamped = false;
  target_.tilt_deg = clamp_reporting(target.tilt_deg, kTiltRangeDeg, clamped);
  target_.pan_deg = clamp_reporting(target.pan_deg, kPanRangeDeg, clamped);
  target_.crane_deg = clamp_reporting(target.crane_deg, kCraneRangeDeg, clamped);
  target_.mouth_deg = clamp_reporting(target.mouth_deg, kMouthRangeDeg, clamped);
  if (clamped) ++clamped_commands_;
  return clamped ? CommandVerdict::Clamped : CommandVerdict::Accepted;
}

void HeadModel::advance(double dt_s) {
  actual_.tilt_deg = move_toward(actual_.tilt_deg, target_.tilt_deg, kTiltSpeedDegS * dt_s);
  actual_.pan_deg = move_toward(actual_.pan_deg, target_.pan_deg, kPanSpeedDegS * dt_s);
  actual_.crane_deg = move_toward(actual_.crane_deg, target_.crane_deg, kCraneSpeedDegS * dt_s);
  actual_.mouth_deg = move_toward(actual_.mouth_deg, target_.mouth_deg, kMouthSpeedDegS * dt_s);
}

void HeadModel::reset(const HeadJoints& angles) {
  target_ = angles;
  actual_ = angles;
}

CameraPose camera_pose_from_head(const league::Pose& body, const HeadJoints& joints) {
  // Look-at frame of reference-facts: x lateral (positive left), y up, z forward.
  const double neck_pitch_rad = league::deg_to_rad(joints.tilt_deg - kBodyTiltDeg);
  const double pan_rad = league::deg_to_rad(joints.pan_deg);
  const double crane_rad = league::deg_to_rad(joints.crane_deg);

  const Eigen::Vector3d neck_base(0.0, neck_base_height_cm(), 0.0);
  // The neck's axis: up when the neck pitch is 0, tipping forward as it goes negative.
  const Eigen::Vector3d neck_axis(0.0, std::cos(neck_pitch_rad), -std::sin(neck_pitch_rad));
  const Eigen::Vector3d pitched_forward(0.0, std::sin(neck_pitch_rad), std::cos(neck_pitch_rad));
  const Eigen::Vector3d lateral(1.0, 0.0, 0.0);
  const Eigen::Vector3d neck_top = neck_base + kNeckLengthCm * neck_axis;

  const Eigen::Vector3d panned_forward = std::cos(pan_rad) * pitched_forward + std::sin(pan_rad) * lateral;
  const Eigen::Vector3d optical_axis = std::cos(crane_rad) * panned_forward + std::sin(crane_rad) * neck_axis;
  const Eigen::Vector3d camera_up = -std::sin(crane_rad) * panned_forward + std::cos(crane_rad) * neck_axis;
  const Eigen::Vector3d camera_position = neck_top - kCameraOffCraneAxisCm * camera_up;

  // Look-at frame -> world: its origin is on the ground below the neck base.
  const double heading_rad = league::deg_to_rad(body.heading_deg);
  const Eigen::Vector3d forward_world(std::cos(heading_rad), std::sin(heading_rad), 0.0);
  const Eigen::Vector3d left_world(-std::sin(heading_rad), std::cos(heading_rad), 0.0);
  const Eigen::Vector3d up_world(0.0, 0.0, 1.0);
  Eigen::Matrix3d world_from_look_at;
  world_from_look_at.col(0) = left_world;
  world_from_look_at.col(1) = up_world;
  world_from_look_at.col(2) = forward_world;
  const Eigen::Vector3d look_at_origin =
      Eigen::Vector3d(body.x_cm, body.y_cm, 0.0) + kNeckBaseForwardOfCentreCm * forward_world;

  const Eigen::Vector3d forward = world_from_look_at * optical_axis;
  const Eigen::Vector3d up = world_from_look_at * camera_up;
  CameraPose pose;
  pose.position_cm = look_at_origin + world_from_look_at * camera_position;
  // Camera axes: x right, y down, z forward.
  pose.world_from_camera.col(0) = forward.cross(up);
  pose.world_from_camera.col(1) = -up;
  pose.world_from_camera.col(2) = forward;
  return pose;
}

}  // namespace fourlegs::world_sim
