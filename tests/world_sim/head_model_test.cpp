// The head model: joint limits, speed limits (the head lag of thesis 2.2.6) and the camera's
// forward kinematics, checked against reference-facts' inverse kinematics and Table 2.1.

#include <fourlegs/league/angles.hpp>
#include <fourlegs/world_sim/head_model.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace fourlegs::world_sim {
namespace {

using league::deg_to_rad;
using league::rad_to_deg;

TEST(HeadModel, TargetsAreClampedToTheJointRanges) {
  HeadModel head;
  EXPECT_EQ(head.command({-120, 150, 90, 80}), CommandVerdict::Clamped);
  EXPECT_DOUBLE_EQ(head.target().tilt_deg, -80);
  EXPECT_DOUBLE_EQ(head.target().pan_deg, 93);
  EXPECT_DOUBLE_EQ(head.target().crane_deg, 50);
  EXPECT_DOUBLE_EQ(head.target().mouth_deg, 55);
  EXPECT_EQ(head.command({10, -150, -40, -5}), CommandVerdict::Clamped);
  EXPECT_DOUBLE_EQ(head.target().tilt_deg, 3);
  EXPECT_DOUBLE_EQ(head.target().pan_deg, -93);
  EXPECT_DOUBLE_EQ(head.target().crane_deg, -20);
  EXPECT_DOUBLE_EQ(head.target().mouth_deg, 0);
  EXPECT_EQ(head.clamped_commands(), 2u);
}

TEST(HeadModel, NonFiniteTargetsAreRejectedAndTheOldTargetStays) {
  HeadModel head;
  head.command({-10, 20, 5, 0});
  EXPECT_EQ(head.command({std::numeric_limits<double>::quiet_NaN(), 0, 0, 0}), CommandVerdict::Rejected);
  EXPECT_EQ(head.command({0, std::numeric_limits<double>::infinity(), 0, 0}), CommandVerdict::Rejected);
  EXPECT_EQ(head.rejected_commands(), 2u);
  EXPECT_DOUBLE_EQ(head.target().pan_deg, 20);
}

TEST(HeadModel, A90DegreePanStepTakesEightFrames) {
  // 360 deg/s: 12 degrees per vision frame, 90 degrees after 7.5 frames (the speed limit alone).
  HeadModel head(ideal_world().head);
  head.command({0, 90, 0, 0});
  int frames = 0;
  while (head.actual().pan_deg < 90) {
    for (int i = 0; i < 6; ++i) head.advance(kFrameSeconds / 6);
    ++frames;
    ASSERT_LT(frames, 100);
    if (frames == 1) {
      EXPECT_NEAR(head.actual().pan_deg, 12.0, 1e-9);
    }
  }
  EXPECT_EQ(frames, 8);
  EXPECT_DOUBLE_EQ(head.actual().pan_deg, 90);
}

TEST(HeadModel, TiltDropLagsAsThesis226Describes) {
  HeadModel head(ideal_world().head);
  head.reset({-20, 0, 0, 0});
  head.command({-80, 0, 0, 0});
  head.advance(kFrameSeconds);
  EXPECT_NEAR(head.actual().tilt_deg, -30, 1e-9);  // 300 deg/s
  for (int i = 0; i < 5; ++i) head.advance(kFrameSeconds);
  EXPECT_NEAR(head.actual().tilt_deg, -80, 1e-9);
}

// The reality gap's servo (reality_gap.hpp): late, bounded in acceleration, overshooting.
void advance_frames(HeadModel& head, double frames) {
  const int substeps = static_cast<int>(frames * 6.0 + 0.5);
  for (int i = 0; i < substeps; ++i) head.advance(kFrameSeconds / 6);
}

TEST(HeadServo, ACommandActsAfterTheOpenRLatency) {
  HeadModel head(calibrated_gap().head);  // 32 ms late
  head.command({0, 40, 0, 0});
  for (int i = 0; i < 30; ++i) head.advance(0.001);
  EXPECT_DOUBLE_EQ(head.acting_target().pan_deg, 0.0);
  EXPECT_DOUBLE_EQ(head.actual().pan_deg, 0.0);
  for (int i = 0; i < 3; ++i) head.advance(0.001);
  EXPECT_DOUBLE_EQ(head.acting_target().pan_deg, 40.0);
  EXPECT_DOUBLE_EQ(head.target().pan_deg, 40.0);
}

TEST(HeadServo, AHeadNotAdvancedKeepsOnlyItsNewestCommands) {
  HeadModel head(calibrated_gap().head);
  for (int i = 1; i <= 1000; ++i) head.command({0, static_cast<double>(i % 90), 0, 0});
  head.advance(0.05);  // past the latency: the newest command acts
  EXPECT_DOUBLE_EQ(head.acting_target().pan_deg, 1000 % 90);
}

TEST(HeadServo, StartsFromRestWithinItsAcceleration) {
  HeadServoGap servo = calibrated_gap().head;
  servo.command_latency_ms = 0.0;
  HeadModel head(servo);
  head.command({0, 90, 0, 0});
  for (int i = 0; i < 10; ++i) head.advance(0.001);
  // About half of a t^2 after 10 ms (steps of 1 ms: a dt^2 n (n + 1) / 2, 0.22 degrees at
  // 4000 deg/s^2), where the speed limit alone would have gone 3.6 degrees.
  EXPECT_GT(head.actual().pan_deg, 0.0);
  EXPECT_LE(head.actual().pan_deg, servo.max_accel_deg_s2 * 0.001 * 0.001 * 10 * 11 / 2 + 1e-9);
}

// The largest pan over a second after a pan step from 0 to `step_deg`, and where it settled.
std::pair<double, double> pan_step_response(double step_deg) {
  HeadModel head(calibrated_gap().head);
  head.command({0, step_deg, 0, 0});
  double most = 0.0;
  for (int frame = 0; frame < 30; ++frame) {
    advance_frames(head, 1);
    most = std::max(most, head.actual().pan_deg);
  }
  return {most, head.actual().pan_deg};
}

TEST(HeadServo, ALargeStepOvershootsAndSettles) {
  const auto [most, settled] = pan_step_response(70.0);
  EXPECT_GT(most, 70.5) << "the position loop brakes late against the bounded acceleration";
  EXPECT_LT(most, 80.0);
  EXPECT_NEAR(settled, 70.0, 0.5) << "settled after a second";
}

TEST(HeadServo, ASmallStepDoesNotOvershoot) {
  const auto [most, settled] = pan_step_response(8.0);
  EXPECT_LE(most, 8.0 + 1e-6);
  EXPECT_NEAR(settled, 8.0, 0.1);
}

// Thesis 2.2.6: the tilt told to drop to -80 and, two frames later, to come straight back. The
// speed limit alone turns at once; the servo goes on down after it was told to come back, and
// is back later.
TEST(HeadServo, ADropAndReturnCostsTheServoMoreThanTheSpeedLimit) {
  struct Excursion {
    double further_down_deg = 0.0;  // how far it went on down after the return command
    int back_frame = -1;            // frames after the return command until above -25 again
  };
  const auto drop_and_return = [](HeadModel head) {
    head.reset({-20, 0, 0, 0});
    head.command({-80, 0, 0, 0});
    advance_frames(head, 2);
    head.command({-20, 0, 0, 0});
    const double at_return = head.actual().tilt_deg;
    Excursion excursion;
    for (int frame = 1; frame <= 30; ++frame) {
      advance_frames(head, 1);
      excursion.further_down_deg = std::max(excursion.further_down_deg, at_return - head.actual().tilt_deg);
      if (excursion.back_frame < 0 && head.actual().tilt_deg > -25.0) excursion.back_frame = frame;
    }
    return excursion;
  };
  const Excursion ideal = drop_and_return(HeadModel(ideal_world().head));
  const Excursion servo = drop_and_return(HeadModel(calibrated_gap().head));
  EXPECT_DOUBLE_EQ(ideal.further_down_deg, 0.0);
  EXPECT_GT(servo.further_down_deg, 5.0);
  EXPECT_GT(servo.back_frame, ideal.back_frame);
}

TEST(HeadServo, ResetStopsTheHeadAndDropsPendingCommands) {
  HeadModel head(calibrated_gap().head);
  head.command({0, 60, 0, 0});
  advance_frames(head, 3);
  ASSERT_GT(head.actual().pan_deg, 1.0);
  head.reset({-10, 5, 0, 0});
  advance_frames(head, 5);
  EXPECT_DOUBLE_EQ(head.actual().pan_deg, 5.0);
  EXPECT_DOUBLE_EQ(head.acting_target().pan_deg, 5.0);
}

TEST(RealityGap, DefaultsAreValidAndBadValuesAreNamed) {
  EXPECT_FALSE(check_reality_gap(RealityGap{}).has_value());
  EXPECT_FALSE(check_reality_gap(ideal_world()).has_value());
  EXPECT_FALSE(check_reality_gap(calibrated_gap()).has_value());
  RealityGap gap = calibrated_gap();
  gap.camera.exposure_ms = -1.0;
  ASSERT_TRUE(check_reality_gap(gap).has_value());
  EXPECT_NE(check_reality_gap(gap)->find("reality_gap.camera_exposure_ms"), std::string::npos);
  gap = calibrated_gap();
  gap.head.max_accel_deg_s2 = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(check_reality_gap(gap).has_value());
  EXPECT_NE(check_reality_gap(gap)->find("reality_gap.head_accel_deg_s2"), std::string::npos);
}

// The original look-at routine of reference-facts, steps 1-6 (x left, y up, z forward).
HeadJoints look_at(double x, double y, double z) {
  const double body_tilt = deg_to_rad(kBodyTiltDeg);
  y -= kShoulderHeightCm + 1.95 * std::cos(body_tilt) - 0.25 * std::sin(body_tilt);
  const double total_tilt = std::atan2(y, z) - std::asin((kNeckLengthCm - kCameraOffCraneAxisCm) / std::hypot(y, z));
  const double crane_share =
      std::clamp(0.35 * total_tilt, deg_to_rad(0.9 * kCraneRangeDeg.min_deg), deg_to_rad(0.9 * kCraneRangeDeg.max_deg));
  const double tilt = std::clamp(total_tilt - crane_share, deg_to_rad(kTiltRangeDeg.min_deg) - body_tilt,
                                 deg_to_rad(kTiltRangeDeg.max_deg) - body_tilt);
  y -= kNeckLengthCm * std::cos(tilt);
  z += kNeckLengthCm * std::sin(tilt);
  const double z_tilted = y * std::sin(tilt) + z * std::cos(tilt);
  const double y_tilted = y * std::cos(tilt) - z * std::sin(tilt);
  const double distance = std::sqrt(x * x + y_tilted * y_tilted + z_tilted * z_tilted);
  HeadJoints joints;
  joints.pan_deg = rad_to_deg(std::atan2(x, z_tilted));
  joints.crane_deg =
      rad_to_deg(std::atan2(y_tilted, std::hypot(x, z_tilted)) + std::asin(kCameraOffCraneAxisCm / distance));
  joints.tilt_deg = rad_to_deg(tilt + body_tilt);
  return joints;
}

struct TableRow {
  double heading_deg, pan_deg, tilt_deg, crane_deg;
};

TEST(CameraPose, ForwardKinematicsInvertsTheLookAtRoutineOfTable21) {
  const TableRow rows[] = {{-110, -82.3516, -80, -22.8756},     {-85, -82.1701, -48.25, -2.34241},
                           {-60, -59.4275, 0.272559, -3.46988}, {65, 64.2943, -1.95755, -3.47373},
                           {80, 78.2579, -19.8986, -3.533},     {90, 83.8196, -80, -3.39664},
                           {105, 82.8111, -80, -18.0584}};
  const league::Pose body{100, 200, 90};  // facing +y
  for (const TableRow& row : rows) {
    const double lateral_cm = 100 * std::sin(deg_to_rad(row.heading_deg));
    const double forward_cm = 100 * std::cos(deg_to_rad(row.heading_deg));
    const HeadJoints joints = look_at(lateral_cm, 0, forward_cm);
    EXPECT_NEAR(joints.pan_deg, row.pan_deg, 1e-3) << row.heading_deg;
    EXPECT_NEAR(joints.tilt_deg, row.tilt_deg, 1e-3) << row.heading_deg;
    EXPECT_NEAR(joints.crane_deg, row.crane_deg, 1e-3) << row.heading_deg;

    // The camera at those joints looks straight at the point.
    const CameraPose camera = camera_pose_from_head(body, joints);
    const Eigen::Vector3d target(body.x_cm - lateral_cm, body.y_cm + kNeckBaseForwardOfCentreCm + forward_cm, 0);
    const Eigen::Vector3d to_target = target - camera.position_cm;
    const Eigen::Vector3d optical_axis = camera.world_from_camera.col(2);
    EXPECT_NEAR((to_target - to_target.dot(optical_axis) * optical_axis).norm(), 0.0, 1e-6) << row.heading_deg;
    EXPECT_GT(to_target.dot(optical_axis), 0);
  }
}

TEST(CameraPose, IsARightHandedCameraFrameXRightYDown) {
  const league::Pose body{50, 60, 0};  // facing +x, so right is -y
  const CameraPose camera = camera_pose_from_head(body, {0, 0, 0, 0});
  const Eigen::Matrix3d& r = camera.world_from_camera;
  EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(r.determinant(), 1, 1e-12);
  EXPECT_LT(r.col(0).y(), -0.99);  // x right
  EXPECT_LT(r.col(1).z(), -0.9);   // y down (head level up to the neck's 13 degree pitch)
  EXPECT_GT(r.col(2).x(), 0.9);    // z forward
  // Camera about 17-19 cm up and ahead of the neck base.
  EXPECT_GT(camera.position_cm.z(), 15);
  EXPECT_LT(camera.position_cm.z(), 20);
  EXPECT_GT(camera.position_cm.x(), body.x_cm + kNeckBaseForwardOfCentreCm);
}

TEST(CameraPose, PanLeftLooksLeft) {
  const league::Pose body{0, 0, 90};
  const CameraPose camera = camera_pose_from_head(body, {0, 60, 0, 0});
  EXPECT_LT(camera.world_from_camera.col(2).x(), -0.8);  // left of +y is -x
}

}  // namespace
}  // namespace fourlegs::world_sim
