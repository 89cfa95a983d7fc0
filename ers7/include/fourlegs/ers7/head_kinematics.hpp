#pragma once
// The ERS-7 head (reference-facts, "Head"): joint ranges, the geometry of neck and camera, and
// the forward kinematics from the joint angles to the camera pose. The simulator renders each
// robot's image from camera_pose_from_head of the actual joints; the robot projects its image
// through the same function of the joint angles its sensors report.

#include <fourlegs/ers7/body.hpp>
#include <fourlegs/ers7/camera_model.hpp>
#include <fourlegs/league/frames.hpp>

namespace fourlegs::ers7 {

// Head joint targets or angles. mouth_deg: 0 closed, larger = open.
struct HeadJoints {
  double tilt_deg = 0;
  double pan_deg = 0;
  double crane_deg = 0;
  double mouth_deg = 0;
};

struct JointRange {
  double min_deg = 0;
  double max_deg = 0;
};

// Joint limits (reference-facts, "Head"). The ERS-7 jaw opens about 55 degrees.
inline constexpr JointRange kTiltRangeDeg{-80.0, 3.0};
inline constexpr JointRange kPanRangeDeg{-93.0, 93.0};
inline constexpr JointRange kCraneRangeDeg{-20.0, 50.0};
inline constexpr JointRange kMouthRangeDeg{0.0, 55.0};

// Robot geometry for the head kinematics (reference-facts, "Head"): the look-at frame of the
// original inverse kinematics has its origin on the ground below the neck base; the neck base
// sits kShoulderHeightCm + 1.95 cos(bodyTilt) - 0.25 sin(bodyTilt) above it.
inline constexpr double kShoulderHeightCm = 9.0;
inline constexpr double kBodyTiltDeg = 13.0;  // nose down
inline constexpr double kNeckLengthCm = 8.0;
inline constexpr double kCameraOffCraneAxisCm = 1.46;  // below the crane axis
// Where the neck base (the shoulders) is, ahead of the body centre (the centre of the robot's
// 30 cm footprint): the ERS-7's neck stands on the front of its trunk, 1.5 cm behind the chest
// plate (kChestFrontForwardCm, 15 cm ahead of the centre), so the camera looks down over a
// grabbed ball.
inline constexpr double kNeckBaseBehindChestCm = 1.5;
inline constexpr double kNeckBaseForwardOfCentreCm = kChestFrontForwardCm - kNeckBaseBehindChestCm;  // 13.5

double neck_base_height_cm();

// The camera pose of a robot whose body stands at `body` (body centre on the ground, any
// frame) with the head at `joints`. The forward kinematics is the inverse of reference-facts'
// look-at routine: the neck pitches by (tilt - bodyTilt) about the neck base, the head pans
// about the neck's axis at the neck top, the crane nods about the panned lateral axis there,
// and the camera sits kCameraOffCraneAxisCm below the crane axis.
CameraPose camera_pose_from_head(const league::Pose& body, const HeadJoints& joints);

// Inverse kinematics (reference-facts, "Head": the original look-at routine). Its frame is the
// one camera_pose_from_head works in: x lateral, positive LEFT; y up; z forward; origin on the
// ground below the neck base, which stands kNeckBaseForwardOfCentreCm ahead of the body centre.
// Thesis 2.2.6: behaviour tracks a ball by handing "the projected point of the ball" to "the
// head kinematics which belongs to the actuator control module"; Table 2.1 is its test.

// Step 3: the crane takes this share of the total tilt, limited to this share of its range.
inline constexpr double kCraneShareOfTotalTilt = 0.35;
inline constexpr double kCraneShareOfRange = 0.9;

// The head when a look-at point cannot be used (not a number): straight ahead, every joint at 0.
inline constexpr HeadJoints kHeadStraightAhead{};

// The neck base height of a body at the given shoulder height and tilt (step 1). While walking,
// the walk engine reports the live values; neck_base_height_cm() is the standing robot's.
double neck_base_height_cm(double shoulder_height_cm, double body_tilt_deg);

struct LookAtSolution {
  // What to command: `unlimited` with each joint limited to its range. mouth_deg is 0.
  HeadJoints joints;
  // The original routine's output (it limits only the neck tilt, in step 4): Table 2.1's values.
  // Beyond headings of about +-107 degrees its crane leaves the crane's range (-22.9 at +-110).
  HeadJoints unlimited;
  bool limited = false;   // some joint of `unlimited` was outside its range
  bool rejected = false;  // a non-finite input: joints = unlimited = kHeadStraightAhead
};

// Steps 1-6 of reference-facts' look-at routine for a point in the look-at frame (cm).
LookAtSolution solve_look_at(const Eigen::Vector3d& look_at_point_cm, double shoulder_height_cm = kShoulderHeightCm,
                             double body_tilt_deg = kBodyTiltDeg);
// solve_look_at(...).joints.
HeadJoints look_at(const Eigen::Vector3d& look_at_point_cm, double shoulder_height_cm = kShoulderHeightCm,
                   double body_tilt_deg = kBodyTiltDeg);

// A robot-local point (x right, y forward, from the body centre; height_cm above the ground) in
// the look-at frame: (-x, height, y - kNeckBaseForwardOfCentreCm).
Eigen::Vector3d look_at_point_from_robot_local(league::Point robot_local_cm, double height_cm = 0.0);
// look_at of a point on the ground given robot-local, e.g. a ball's projected ground point.
HeadJoints look_at_ground(league::Point robot_local_cm, double shoulder_height_cm = kShoulderHeightCm,
                          double body_tilt_deg = kBodyTiltDeg);

// Each joint (mouth included) limited to its range; `limited` is set when one had to be. A NaN
// joint stays NaN: callers reject non-finite joints first.
HeadJoints limit_to_joint_ranges(const HeadJoints& joints, bool& limited);

}  // namespace fourlegs::ers7
