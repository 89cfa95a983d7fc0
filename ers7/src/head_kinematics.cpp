#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/angles.hpp>

#include <algorithm>
#include <cmath>

namespace fourlegs::ers7 {

double neck_base_height_cm() {
  const double body_tilt_rad = league::deg_to_rad(kBodyTiltDeg);
  return kShoulderHeightCm + 1.95 * std::cos(body_tilt_rad) - 0.25 * std::sin(body_tilt_rad);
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

double neck_base_height_cm(double shoulder_height_cm, double body_tilt_deg) {
  const double body_tilt_rad = league::deg_to_rad(body_tilt_deg);
  return shoulder_height_cm + 1.95 * std::cos(body_tilt_rad) - 0.25 * std::sin(body_tilt_rad);
}

namespace {

double clamp_to(double value_deg, const JointRange& range, bool& limited) {
  const double clamped = std::clamp(value_deg, range.min_deg, range.max_deg);
  if (clamped != value_deg) limited = true;
  return clamped;
}

// asin of a ratio that exceeds 1 for points inside the neck's (or camera offset's) reach, where
// the routine has no answer: the 2005 routine takes 45 degrees there (a look-at point within
// 6.5 cm of the neck base), and so does this one, so the head goes where the original's went.
constexpr double kOriginalAngleOutOfReachRad = league::kPi / 4.0;
double original_asin(double ratio) { return ratio > 1.0 ? kOriginalAngleOutOfReachRad : std::asin(ratio); }

}  // namespace

HeadJoints limit_to_joint_ranges(const HeadJoints& joints, bool& limited) {
  HeadJoints out;
  out.tilt_deg = clamp_to(joints.tilt_deg, kTiltRangeDeg, limited);
  out.pan_deg = clamp_to(joints.pan_deg, kPanRangeDeg, limited);
  out.crane_deg = clamp_to(joints.crane_deg, kCraneRangeDeg, limited);
  out.mouth_deg = clamp_to(joints.mouth_deg, kMouthRangeDeg, limited);
  return out;
}

LookAtSolution solve_look_at(const Eigen::Vector3d& look_at_point_cm, double shoulder_height_cm, double body_tilt_deg) {
  LookAtSolution solution;
  if (!look_at_point_cm.allFinite() || !std::isfinite(shoulder_height_cm) || !std::isfinite(body_tilt_deg)) {
    solution.joints = solution.unlimited = kHeadStraightAhead;
    solution.rejected = true;
    return solution;
  }
  const double x = look_at_point_cm.x();
  // 1. Origin at the neck base.
  const double y = look_at_point_cm.y() - neck_base_height_cm(shoulder_height_cm, body_tilt_deg);
  const double z = look_at_point_cm.z();

  // 2. The total tilt that brings the camera, (neck length - camera offset) off the neck base's
  // line of sight, onto the point.
  const double total_tilt_deg =
      league::rad_to_deg(std::atan2(y, z) - original_asin((kNeckLengthCm - kCameraOffCraneAxisCm) / std::hypot(y, z)));
  // 3. The crane's share, only to find the neck's; step 5 sets the crane itself.
  const double crane_share_deg =
      std::clamp(kCraneShareOfTotalTilt * total_tilt_deg, kCraneShareOfRange * kCraneRangeDeg.min_deg,
                 kCraneShareOfRange * kCraneRangeDeg.max_deg);
  // 4. The neck's pitch from the vertical, in the ground frame: the joint's range less the body tilt.
  const double neck_pitch_deg = std::clamp(total_tilt_deg - crane_share_deg, kTiltRangeDeg.min_deg - body_tilt_deg,
                                           kTiltRangeDeg.max_deg - body_tilt_deg);

  // 5. From the neck top, in the frame pitched with the neck (up along the neck): pan about the
  // neck, then the crane raises the line of sight by the camera's offset below the crane axis.
  const double pitch_rad = league::deg_to_rad(neck_pitch_deg);
  const double from_top_y = y - kNeckLengthCm * std::cos(pitch_rad);
  const double from_top_z = z + kNeckLengthCm * std::sin(pitch_rad);
  const double along_neck = from_top_y * std::cos(pitch_rad) - from_top_z * std::sin(pitch_rad);
  const double pitched_forward = from_top_y * std::sin(pitch_rad) + from_top_z * std::cos(pitch_rad);
  const double distance_cm = std::sqrt(x * x + along_neck * along_neck + pitched_forward * pitched_forward);

  solution.unlimited.pan_deg = league::rad_to_deg(std::atan2(x, pitched_forward));
  solution.unlimited.crane_deg = league::rad_to_deg(std::atan2(along_neck, std::hypot(x, pitched_forward)) +
                                                    original_asin(kCameraOffCraneAxisCm / distance_cm));
  // 6. The tilt joint is measured from the body, which is tilted nose down.
  solution.unlimited.tilt_deg = neck_pitch_deg + body_tilt_deg;
  solution.joints = limit_to_joint_ranges(solution.unlimited, solution.limited);
  return solution;
}

HeadJoints look_at(const Eigen::Vector3d& look_at_point_cm, double shoulder_height_cm, double body_tilt_deg) {
  return solve_look_at(look_at_point_cm, shoulder_height_cm, body_tilt_deg).joints;
}

Eigen::Vector3d look_at_point_from_robot_local(league::Point robot_local_cm, double height_cm) {
  return {-robot_local_cm.x_cm, height_cm, robot_local_cm.y_cm - kNeckBaseForwardOfCentreCm};
}

HeadJoints look_at_ground(league::Point robot_local_cm, double shoulder_height_cm, double body_tilt_deg) {
  return look_at(look_at_point_from_robot_local(robot_local_cm), shoulder_height_cm, body_tilt_deg);
}

}  // namespace fourlegs::ers7
