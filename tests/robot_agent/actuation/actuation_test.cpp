#include <fourlegs/actuation/actuator.hpp>
#include <fourlegs/actuation/actuator_command_idl.hpp>
#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/angles.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace fourlegs::actuation {
namespace {

using ers7::HeadJoints;
using league::deg_to_rad;
using league::rad_to_deg;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Thesis Table 2.1: a point on the ground 100 cm away at `heading_deg`, in the look-at frame
// (X-Cord = the lateral x, positive left; Y-Cord = forward z), and the pan, tilt, crane the
// head kinematics computed for it.
struct Table21Row {
  double heading_deg, x_cm, z_cm, pan_deg, tilt_deg, crane_deg;
};
// clang-format off
constexpr std::array<Table21Row, 22> kTable21{{
    {-110, -93.9693, -34.202, -82.3516, -80, -22.8756},
    {-105, -96.5926, -25.8819, -82.8111, -80, -18.0584},
    {-100, -98.4808, -17.3648, -83.2031, -80, -13.2065},
    {-95, -99.6195, -8.71557, -83.537, -80, -8.31943},
    {-90, -100, 6.12303e-15, -83.8196, -80, -3.39664},
    {-85, -99.6195, 8.71557, -82.1701, -48.25, -2.34241},
    {-80, -98.4808, 17.3648, -78.2579, -19.8986, -3.533},
    {-75, -96.5926, 25.8819, -73.8021, -10.5361, -3.49519},
    {-70, -93.9693, 34.202, -69.1032, -5.26082, -3.48068},
    {-65, -90.6308, 42.2618, -64.2943, -1.95755, -3.47373},
    {-60, -86.6025, 50, -59.4275, 0.272559, -3.46988},
    {60, 86.6025, 50, 59.4275, 0.272559, -3.46988},
    {65, 90.6308, 42.2618, 64.2943, -1.95755, -3.47373},
    {70, 93.9693, 34.202, 69.1032, -5.26082, -3.48068},
    {75, 96.5926, 25.8819, 73.8021, -10.5361, -3.49519},
    {80, 98.4808, 17.3648, 78.2579, -19.8986, -3.533},
    {85, 99.6195, 8.71557, 82.1701, -48.25, -2.34241},
    {90, 100, 6.12303e-15, 83.8196, -80, -3.39664},
    {95, 99.6195, -8.71557, 83.537, -80, -8.31943},
    {100, 98.4808, -17.3648, 83.2031, -80, -13.2065},
    {105, 96.5926, -25.8819, 82.8111, -80, -18.0584},
    {110, 93.9693, -34.202, 82.3516, -80, -22.8756},
}};
// clang-format on

// The brief's tolerance per row; reference-facts says the routine reproduces the table to
// 0.001 degrees, which the test also holds it to (the table prints six significant digits).
constexpr double kTable21ToleranceDeg = 1.5;
constexpr double kTable21ReferenceFactsDeg = 0.001;

Eigen::Vector3d table_point(const Table21Row& row) { return {row.x_cm, 0.0, row.z_cm}; }

TEST(HeadKinematics, ReproducesEveryRowOfTable21) {
  double worst_deg = 0;
  for (const Table21Row& row : kTable21) {
    const ers7::LookAtSolution s = ers7::solve_look_at(table_point(row));
    ASSERT_FALSE(s.rejected);
    EXPECT_NEAR(s.unlimited.pan_deg, row.pan_deg, kTable21ToleranceDeg) << "heading " << row.heading_deg;
    EXPECT_NEAR(s.unlimited.tilt_deg, row.tilt_deg, kTable21ToleranceDeg) << "heading " << row.heading_deg;
    EXPECT_NEAR(s.unlimited.crane_deg, row.crane_deg, kTable21ToleranceDeg) << "heading " << row.heading_deg;
    worst_deg =
        std::max({worst_deg, std::abs(s.unlimited.pan_deg - row.pan_deg), std::abs(s.unlimited.tilt_deg - row.tilt_deg),
                  std::abs(s.unlimited.crane_deg - row.crane_deg)});
    std::printf("table 2.1 %5.0f | thesis %9.4f %9.4f %9.4f | ours %9.4f %9.4f %9.4f | commanded %9.4f %9.4f %9.4f\n",
                row.heading_deg, row.pan_deg, row.tilt_deg, row.crane_deg, s.unlimited.pan_deg, s.unlimited.tilt_deg,
                s.unlimited.crane_deg, s.joints.pan_deg, s.joints.tilt_deg, s.joints.crane_deg);
  }
  std::printf("table 2.1 worst difference %.6f deg\n", worst_deg);
  EXPECT_LT(worst_deg, kTable21ReferenceFactsDeg);
}

// The original routine leaves the crane unlimited; at +-110 degrees it asks -22.9, below the
// crane's -20. What look_at commands is the table with each joint limited to its range.
// Within 6.5 cm of the neck base (in the up-forward plane) step 2's asin has no answer; the
// 2005 routine took 45 degrees there, and so does ours (a right angle would tilt the neck 45
// degrees further down than the original did).
TEST(HeadKinematics, APointInsideTheNecksReachTakesTheOriginals45Degrees) {
  const Eigen::Vector3d point = ers7::look_at_point_from_robot_local({44.54, 16.49}, 10.44);
  const ers7::LookAtSolution s = ers7::solve_look_at(point);
  ASSERT_FALSE(s.rejected);
  EXPECT_NEAR(s.unlimited.tilt_deg, -21.68, 0.02);  // a right angle gave -66.68
}

TEST(HeadKinematics, CommandedJointsAreTable21WithinTheJointRanges) {
  for (const Table21Row& row : kTable21) {
    const ers7::LookAtSolution s = ers7::solve_look_at(table_point(row));
    const double expected_crane_deg = std::max(row.crane_deg, ers7::kCraneRangeDeg.min_deg);
    EXPECT_NEAR(s.joints.pan_deg, row.pan_deg, kTable21ReferenceFactsDeg) << "heading " << row.heading_deg;
    EXPECT_NEAR(s.joints.tilt_deg, row.tilt_deg, kTable21ReferenceFactsDeg) << "heading " << row.heading_deg;
    EXPECT_NEAR(s.joints.crane_deg, expected_crane_deg, kTable21ReferenceFactsDeg) << "heading " << row.heading_deg;
    EXPECT_EQ(s.limited, row.crane_deg < ers7::kCraneRangeDeg.min_deg) << "heading " << row.heading_deg;
    const HeadJoints j = ers7::look_at(table_point(row));
    EXPECT_EQ(j.pan_deg, s.joints.pan_deg);
    EXPECT_EQ(j.tilt_deg, s.joints.tilt_deg);
    EXPECT_EQ(j.crane_deg, s.joints.crane_deg);
    EXPECT_EQ(j.mouth_deg, 0.0);
  }
}

TEST(HeadKinematics, RobotLocalPointsMapToTheLookAtFrame) {
  // Robot-local x right, y forward from the body centre -> look-at x left, y up, z forward from
  // the ground below the neck base, kNeckBaseForwardOfCentreCm ahead of the centre.
  const Eigen::Vector3d p = ers7::look_at_point_from_robot_local({-10.0, 50.0}, 4.2);
  EXPECT_DOUBLE_EQ(p.x(), 10.0);
  EXPECT_DOUBLE_EQ(p.y(), 4.2);
  EXPECT_DOUBLE_EQ(p.z(), 50.0 - ers7::kNeckBaseForwardOfCentreCm);
  // A point to the robot's left pans the head left (positive), as relative headings are.
  EXPECT_GT(ers7::look_at_ground({-30.0, 80.0}).pan_deg, 10.0);
  EXPECT_LT(ers7::look_at_ground({30.0, 80.0}).pan_deg, -10.0);
  const HeadJoints g = ers7::look_at_ground({-30.0, 80.0});
  const HeadJoints l = ers7::look_at(ers7::look_at_point_from_robot_local({-30.0, 80.0}));
  EXPECT_EQ(g.pan_deg, l.pan_deg);
  EXPECT_EQ(g.tilt_deg, l.tilt_deg);
  EXPECT_EQ(g.crane_deg, l.crane_deg);
}

// The angle between the camera's optical axis and the ray from the camera to `target`.
double aim_error_deg(const ers7::CameraPose& camera, const Eigen::Vector3d& target) {
  const Eigen::Vector3d axis = camera.world_from_camera.col(2);
  const Eigen::Vector3d ray = target - camera.position_cm;
  return rad_to_deg(std::atan2(axis.cross(ray).norm(), axis.dot(ray)));
}

// camera_pose_from_head is the exact inverse of step 5: pan turns about the neck, the crane
// raises the axis in the plane of neck and point, and the camera's offset below the crane axis
// is what asin(1.46 / distance) corrects for. So the axis passes through the point up to
// rounding; atan2(|a x r|, a . r) keeps that rounding near 1e-13 rad. 1e-6 degrees is far above
// rounding and far below anything a robot could see (a pixel is 0.27 degrees).
constexpr double kAimToleranceDeg = 1e-6;

TEST(HeadKinematics, ForwardKinematicsOfLookAtPointsTheCameraAtThePoint) {
  const league::Pose body{120.0, 230.0, 35.0};  // any pose: the frames must compose
  double worst_deg = 0;
  int unlimited_points = 0;
  for (const double distance_cm : {25.0, 40.0, 60.0, 100.0, 150.0, 250.0, 400.0}) {
    for (double heading_deg = -90.0; heading_deg <= 90.0; heading_deg += 15.0) {
      const league::Point local{-distance_cm * std::sin(deg_to_rad(heading_deg)),
                                distance_cm * std::cos(deg_to_rad(heading_deg))};
      const ers7::LookAtSolution s = ers7::solve_look_at(ers7::look_at_point_from_robot_local(local));
      if (s.limited) continue;  // aims by the limited joints would not reach the point
      ++unlimited_points;
      const league::Point world = league::local_to_global(body, local);
      const double error_deg = aim_error_deg(ers7::camera_pose_from_head(body, s.joints), {world.x_cm, world.y_cm, 0});
      EXPECT_LT(error_deg, kAimToleranceDeg) << "distance " << distance_cm << " heading " << heading_deg;
      worst_deg = std::max(worst_deg, error_deg);
    }
  }
  std::printf("forward kinematics of look_at: %d points, worst aim error %.3g deg\n", unlimited_points, worst_deg);
  // Nearly all of the 91 points are in reach; the test must not pass vacuously.
  EXPECT_GE(unlimited_points, 80);
}

TEST(HeadKinematics, PointsAboveTheGroundAreAimedAtToo) {
  const league::Pose body{0.0, 0.0, 90.0};
  for (const double height_cm : {4.2, 15.0, 30.0}) {
    const league::Point local{20.0, 120.0};
    const ers7::LookAtSolution s = ers7::solve_look_at(ers7::look_at_point_from_robot_local(local, height_cm));
    ASSERT_FALSE(s.limited);
    const league::Point world = league::local_to_global(body, local);
    EXPECT_LT(aim_error_deg(ers7::camera_pose_from_head(body, s.joints), {world.x_cm, world.y_cm, height_cm}),
              kAimToleranceDeg);
  }
}

void expect_within_ranges(const HeadJoints& j) {
  EXPECT_GE(j.tilt_deg, ers7::kTiltRangeDeg.min_deg);
  EXPECT_LE(j.tilt_deg, ers7::kTiltRangeDeg.max_deg);
  EXPECT_GE(j.pan_deg, ers7::kPanRangeDeg.min_deg);
  EXPECT_LE(j.pan_deg, ers7::kPanRangeDeg.max_deg);
  EXPECT_GE(j.crane_deg, ers7::kCraneRangeDeg.min_deg);
  EXPECT_LE(j.crane_deg, ers7::kCraneRangeDeg.max_deg);
}

TEST(HeadKinematics, UnreachablePointsAreLimitedToTheJointRanges) {
  // Behind the robot on the ground: the neck drops to its lowest, which turns the point into a
  // small pan and a crane far below its range.
  const ers7::LookAtSolution behind = ers7::solve_look_at(ers7::look_at_point_from_robot_local({5.0, -100.0}));
  EXPECT_TRUE(behind.limited);
  EXPECT_DOUBLE_EQ(behind.joints.tilt_deg, ers7::kTiltRangeDeg.min_deg);
  EXPECT_LT(behind.unlimited.crane_deg, ers7::kCraneRangeDeg.min_deg);
  EXPECT_DOUBLE_EQ(behind.joints.crane_deg, ers7::kCraneRangeDeg.min_deg);
  expect_within_ranges(behind.joints);
  // Behind and above the neck: the neck stays up and the pan would be about 180 degrees.
  const ers7::LookAtSolution behind_up = ers7::solve_look_at(ers7::look_at_point_from_robot_local({5.0, -100.0}, 30.0));
  EXPECT_TRUE(behind_up.limited);
  EXPECT_GT(std::abs(behind_up.unlimited.pan_deg), ers7::kPanRangeDeg.max_deg);
  EXPECT_DOUBLE_EQ(behind_up.joints.pan_deg, ers7::kPanRangeDeg.min_deg);  // the point is to the right
  expect_within_ranges(behind_up.joints);
  // High overhead: the neck stops at its top, the crane at 50.
  const ers7::LookAtSolution up = ers7::solve_look_at({0.0, 300.0, 20.0});
  EXPECT_TRUE(up.limited);
  EXPECT_DOUBLE_EQ(up.joints.tilt_deg, ers7::kTiltRangeDeg.max_deg);
  EXPECT_DOUBLE_EQ(up.joints.crane_deg, ers7::kCraneRangeDeg.max_deg);
  // Right under the neck base, and at the neck top itself: the asin ratios exceed 1 there.
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, ers7::neck_base_height_cm() + 8.0, 0),
                                   Eigen::Vector3d(0, ers7::neck_base_height_cm(), 1.0)}) {
    const ers7::LookAtSolution s = ers7::solve_look_at(p);
    EXPECT_FALSE(s.rejected);
    EXPECT_TRUE(std::isfinite(s.joints.tilt_deg) && std::isfinite(s.joints.pan_deg) &&
                std::isfinite(s.joints.crane_deg));
    expect_within_ranges(s.joints);
  }
}

TEST(HeadKinematics, NonFiniteInputIsRejectedWithoutNaNOutput) {
  const std::vector<std::array<double, 5>> inputs{
      {kNaN, 0, 100, 9, 13}, {0, kNaN, 100, 9, 13}, {0, 0, kInf, 9, 13}, {0, 0, 100, kNaN, 13}, {0, 0, 100, 9, -kInf}};
  for (const auto& in : inputs) {
    const ers7::LookAtSolution s = ers7::solve_look_at({in[0], in[1], in[2]}, in[3], in[4]);
    EXPECT_TRUE(s.rejected);
    EXPECT_EQ(s.joints.tilt_deg, ers7::kHeadStraightAhead.tilt_deg);
    EXPECT_EQ(s.joints.pan_deg, ers7::kHeadStraightAhead.pan_deg);
    EXPECT_EQ(s.joints.crane_deg, ers7::kHeadStraightAhead.crane_deg);
    const HeadJoints j = ers7::look_at({in[0], in[1], in[2]}, in[3], in[4]);
    EXPECT_FALSE(std::isnan(j.tilt_deg) || std::isnan(j.pan_deg) || std::isnan(j.crane_deg));
  }
}

TEST(HeadKinematics, LiveBodyPostureMovesTheAnswer) {
  EXPECT_DOUBLE_EQ(ers7::neck_base_height_cm(ers7::kShoulderHeightCm, ers7::kBodyTiltDeg), ers7::neck_base_height_cm());
  const Eigen::Vector3d ground_ahead{0.0, 0.0, 60.0};
  const HeadJoints standing = ers7::look_at(ground_ahead);
  const HeadJoints higher = ers7::look_at(ground_ahead, ers7::kShoulderHeightCm + 3.0);
  // Higher shoulders look further down at the same point.
  EXPECT_LT(higher.tilt_deg + higher.crane_deg, standing.tilt_deg + standing.crane_deg);
  // A flatter body with the same neck base height gets a different tilt joint for the same neck.
  const HeadJoints flatter = ers7::look_at(ground_ahead, ers7::kShoulderHeightCm, 5.0);
  EXPECT_NE(flatter.tilt_deg, standing.tilt_deg);
}

TEST(WalkCommand, CmdTypeLettersAreValidated) {
  const CmdTypeParse ssd = parse_cmd_type("ssd");
  ASSERT_TRUE(ssd.cmd_type);
  EXPECT_EQ(*ssd.cmd_type, kDefaultCmdType);
  EXPECT_TRUE(ssd.error.empty());
  ASSERT_TRUE(parse_cmd_type("ddd").cmd_type);
  EXPECT_EQ(*parse_cmd_type("ddd").cmd_type, kAllStepSizes);
  EXPECT_EQ(parse_cmd_type("dsd").cmd_type->to_string(), "dsd");
  for (const char* bad : {"", "ss", "ssdd", "SSD", "sxd", "s d"}) {
    const CmdTypeParse p = parse_cmd_type(bad);
    EXPECT_FALSE(p.cmd_type) << bad;
    EXPECT_NE(p.error.find('"' + std::string(bad) + '"'), std::string::npos) << p.error;
    EXPECT_NE(p.error.find("'s' (speed)"), std::string::npos) << p.error;
  }
  EXPECT_NE(parse_cmd_type("sxd").error.find("'x' at position 2"), std::string::npos);
}

TEST(WalkCommand, NamedConstructorsReadLikeTheThesis) {
  EXPECT_EQ(kDefaultCmdType.to_string(), "ssd");
  const WalkCommand stand = WalkCommand::stand();
  EXPECT_EQ(stand.forward, 0.0);
  EXPECT_EQ(stand.left, 0.0);
  EXPECT_EQ(stand.turn_ccw, 0.0);
  EXPECT_EQ(stand.cmd_type, kDefaultCmdType);
  EXPECT_EQ(stand.walk_type, WalkType::SkellipticalFast);
  EXPECT_EQ(stand.minor_walk_type, kDefaultMinorWalkType);
  EXPECT_EQ(WalkCommand::walk(30, 5, 10), (WalkCommand{30, 5, 10, kDefaultCmdType, WalkType::SkellipticalFast, 0}));
  EXPECT_EQ(WalkCommand::turn(20), (WalkCommand{0, 0, 20, kDefaultCmdType, WalkType::SkellipticalFast, 0}));
  EXPECT_EQ(WalkCommand::side_step(-4, kAllStepSizes), (WalkCommand{0, -4, 0, kAllStepSizes}));
  EXPECT_EQ(WalkCommand::short_step(10, 0, 0).walk_type, WalkType::ShortStep);
  EXPECT_EQ(WalkCommand::grab_dribble(25, 0, 15).walk_type, WalkType::GrabDribble);
}

TEST(WalkCommand, WalkTypesAndSteps) {
  EXPECT_DOUBLE_EQ(full_step_ms(WalkType::SkellipticalFast), 352.0);
  EXPECT_DOUBLE_EQ(full_step_ms(WalkType::GrabDribble), 288.0);
  EXPECT_DOUBLE_EQ(full_step_ms(WalkType::ShortStep), 176.0);
  EXPECT_EQ(walk_speed_limits(WalkType::GrabDribble).forward_cm_s, 33.2);
  EXPECT_EQ(walk_speed_limits(WalkType::ShortStep).forward_cm_s, 40.6);
  EXPECT_EQ(walk_type_from_code(1), WalkType::GrabDribble);
  EXPECT_FALSE(walk_type_from_code(3));
  // 'd': a step size per full step, here 10 cm in 0.352 s; the default turn is a step size too.
  const WalkCommand w =
      WalkCommand::walk(10, 2, 35.2, CmdType{CmdLetter::StepSize, CmdLetter::Speed, CmdLetter::StepSize});
  EXPECT_NEAR(w.forward_cm_s(), 10 / 0.352, 1e-9);
  EXPECT_DOUBLE_EQ(w.left_cm_s(), 2.0);
  EXPECT_NEAR(w.turn_ccw_deg_s(), 100.0, 1e-9);
}

TEST(WalkCommand, WithinLimitsIsAcceptedUnchanged) {
  const WalkCommand w = WalkCommand::walk(40.0, -19.0, 10.0);
  const LimitedWalk l = limit_walk(w);
  EXPECT_EQ(l.verdict, WalkVerdict::Accepted);
  EXPECT_EQ(l.command, w);
  EXPECT_TRUE(l.problem.empty());
}

TEST(WalkCommand, SpeedsAreClampedToTheWalkTypesLimits) {
  const LimitedWalk fast = limit_walk(WalkCommand::walk(100, 50, 0, kAllSpeeds));
  EXPECT_EQ(fast.verdict, WalkVerdict::Clamped);
  EXPECT_DOUBLE_EQ(fast.command.forward, 40.6);
  EXPECT_DOUBLE_EQ(fast.command.left, 19.9);
  EXPECT_NE(fast.problem.find("forward"), std::string::npos) << fast.problem;
  const LimitedWalk right_back = limit_walk(WalkCommand::walk(-50, -50, 0, kAllSpeeds));
  EXPECT_DOUBLE_EQ(right_back.command.forward, -29.0);
  EXPECT_DOUBLE_EQ(right_back.command.left, -19.5);
  // The grab dribble walk cannot walk backwards (reference-facts: back 0).
  const LimitedWalk grab = limit_walk(WalkCommand::grab_dribble(-10, 30, 0, kAllSpeeds));
  EXPECT_EQ(grab.verdict, WalkVerdict::Clamped);
  EXPECT_DOUBLE_EQ(grab.command.forward, 0.0);
  EXPECT_DOUBLE_EQ(grab.command.left, 21.2);
  EXPECT_EQ(grab.command.walk_type, WalkType::GrabDribble);
  // Turning on the spot: 212 CCW, 221 CW; at full forward speed about 85.
  EXPECT_DOUBLE_EQ(limit_walk(WalkCommand::walk(0, 0, 500, kAllSpeeds)).command.turn_ccw, 212.0);
  EXPECT_DOUBLE_EQ(limit_walk(WalkCommand::walk(0, 0, -500, kAllSpeeds)).command.turn_ccw, -221.0);
  EXPECT_DOUBLE_EQ(limit_walk(WalkCommand::walk(40.6, 0, 500, kAllSpeeds)).command.turn_ccw, kTurnWhileWalkingFastDegS);
  EXPECT_DOUBLE_EQ(limit_walk(WalkCommand::grab_dribble(0, 0, -500, kAllSpeeds)).command.turn_ccw, -222.0);
}

TEST(WalkCommand, StepSizesAreClampedToTheStepTheSpeedLimitAllows) {
  // 30 cm per full step of the default walk would be 85 cm/s; the limit is 40.6 cm/s x 0.352 s.
  const LimitedWalk l = limit_walk(WalkCommand::walk(30, 0, 0, kAllStepSizes));
  EXPECT_EQ(l.verdict, WalkVerdict::Clamped);
  EXPECT_EQ(l.command.cmd_type, kAllStepSizes);
  EXPECT_NEAR(l.command.forward, 40.6 * 0.352, 1e-9);
  EXPECT_NEAR(l.command.forward_cm_s(), 40.6, 1e-9);
  // The short step walk's steps are half as long, at the same speed limit.
  EXPECT_NEAR(limit_walk(WalkCommand::short_step(30, 0, 0, kAllStepSizes)).command.forward, 40.6 * 0.176, 1e-9);
}

TEST(WalkCommand, BadCommandsAreRejectedToStanding) {
  for (const WalkCommand& bad :
       {WalkCommand::walk(kNaN, 0, 0), WalkCommand::walk(0, kInf, 0), WalkCommand::walk(0, 0, -kInf),
        WalkCommand{0, 0, 0, kDefaultCmdType, static_cast<WalkType>(9), 0},
        WalkCommand{10, 0, 0, kDefaultCmdType, WalkType::SkellipticalFast, 4}}) {
    const LimitedWalk l = limit_walk(bad);
    EXPECT_EQ(l.verdict, WalkVerdict::Rejected);
    EXPECT_EQ(l.command, WalkCommand::stand());
    EXPECT_NE(l.problem.find("standing instead"), std::string::npos) << l.problem;
  }
}

TEST(Kick, DurationsInFrames) {
  // Reference-facts, "Grab, approach and dribble constants".
  EXPECT_EQ(kick_duration_frames(Kick::HeadTap), 28);
  EXPECT_EQ(kick_duration_frames(Kick::NubotForward), 24);
  EXPECT_EQ(kick_duration_frames(Kick::SoftTap), 22);
  EXPECT_EQ(kick_duration_frames(Kick::UpennLeft), 15);
  EXPECT_EQ(kick_duration_frames(Kick::UpennRight), 15);
  EXPECT_EQ(kick_duration_frames(Kick::Release), 90);
  // Not in reference-facts: the simulator's lengths.
  EXPECT_EQ(kick_duration_frames(Kick::PawKick), 11);
  EXPECT_EQ(kick_duration_frames(Kick::GapKick), 20);
  EXPECT_EQ(kick_duration_frames(Kick::None), 0);
}

TEST(Kick, CodesAreTheIdlsAndTheSimulators) {
  for (std::uint8_t code = 0; code <= kLastKickCode; ++code) {
    ASSERT_TRUE(kick_from_code(code));
    EXPECT_EQ(static_cast<std::uint8_t>(*kick_from_code(code)), code);
    EXPECT_NE(kick_name(*kick_from_code(code)), "unknown");
  }
  EXPECT_FALSE(kick_from_code(kLastKickCode + 1));
  EXPECT_FALSE(kick_from_code(255));
  EXPECT_EQ(static_cast<int>(Kick::Release), 8);
  EXPECT_EQ(static_cast<int>(Kick::UpennRight), 3);
}

TEST(Kick, ExecutorIsBusyForExactlyTheKicksDuration) {
  for (std::uint8_t code = 1; code <= kLastKickCode; ++code) {
    const Kick kick = *kick_from_code(code);
    KickExecutor executor;
    ASSERT_EQ(executor.request(kick), KickVerdict::Started);
    int busy_frames = 0;
    int sent = 0;
    while (executor.busy()) {
      EXPECT_EQ(executor.active(), kick);
      EXPECT_EQ(executor.frames_remaining(), kick_duration_frames(kick) - busy_frames);
      if (busy_frames > 0) {
        EXPECT_EQ(executor.request(Kick::SoftTap), KickVerdict::Busy);
      }
      if (executor.end_frame() != Kick::None) ++sent;
      ++busy_frames;
      ASSERT_LE(busy_frames, 1000);
    }
    EXPECT_EQ(busy_frames, kick_duration_frames(kick)) << kick_name(kick);
    EXPECT_EQ(sent, 1) << "a kick is sent once, in its first frame";
    EXPECT_EQ(executor.frames_remaining(), 0);
    EXPECT_EQ(executor.requests_while_busy(), static_cast<std::uint64_t>(busy_frames - 1));
    EXPECT_EQ(executor.request(Kick::SoftTap), KickVerdict::Started) << "the frame after the end starts anew";
    EXPECT_EQ(executor.kicks_started(), 2u);
  }
}

TEST(Kick, NoKickAndUnknownKicksAreNotStarted) {
  KickExecutor executor;
  EXPECT_EQ(executor.request(Kick::None), KickVerdict::NoKick);
  EXPECT_EQ(executor.request(static_cast<Kick>(42)), KickVerdict::NoKick);
  EXPECT_FALSE(executor.busy());
  EXPECT_EQ(executor.invalid_requests(), 1u);
  EXPECT_EQ(executor.end_frame(), Kick::None);
}

TEST(Actuator, WalkIsSentEveryFrameAndStandsWithoutOne) {
  Actuator actuator;
  EXPECT_EQ(actuator.walk(WalkCommand::walk(100, 0, 0, kAllSpeeds)), WalkVerdict::Clamped);
  EXPECT_EQ(actuator.clamped_walks(), 1u);
  EXPECT_NE(actuator.last_problem().find("skelliptical"), std::string::npos) << actuator.last_problem();
  const ActuatorOutput first = actuator.end_frame();
  EXPECT_DOUBLE_EQ(first.walk.forward, 40.6);
  EXPECT_EQ(actuator.end_frame().walk, WalkCommand::stand());
  EXPECT_EQ(actuator.walk(WalkCommand::walk(kNaN, 0, 0)), WalkVerdict::Rejected);
  EXPECT_EQ(actuator.rejected_walks(), 1u);
  EXPECT_EQ(actuator.end_frame().walk, WalkCommand::stand());
}

TEST(Actuator, MouthFollowsAlgorithm32GrabBall) {
  Actuator actuator;
  EXPECT_FALSE(actuator.mouth_open());
  // Phase 1: head forward, mouth closed.
  EXPECT_EQ(actuator.head_joints(-25, 0, 30), HeadVerdict::Accepted);
  actuator.close_mouth();
  ActuatorOutput out = actuator.end_frame();
  EXPECT_EQ(out.head.tilt_deg, -25.0);
  EXPECT_EQ(out.head.crane_deg, 30.0);
  EXPECT_EQ(out.head.mouth_deg, kMouthClosedDeg);
  // Phase 3: over the ball, mouth open; it stays open until closed.
  actuator.head_joints(-50, 0, 40);
  actuator.open_mouth();
  EXPECT_TRUE(actuator.mouth_open());
  EXPECT_EQ(actuator.end_frame().head.mouth_deg, kMouthOpenDeg);
  out = actuator.end_frame();
  EXPECT_EQ(out.head.mouth_deg, kMouthOpenDeg);
  EXPECT_EQ(out.head.tilt_deg, -50.0);
  actuator.close_mouth();
  EXPECT_EQ(actuator.end_frame().head.mouth_deg, 0.0);
  EXPECT_EQ(kMouthOpenDeg, ers7::kMouthRangeDeg.max_deg);
}

TEST(Actuator, HeadByJointsIsLimitedAndNaNKeepsThePreviousTarget) {
  Actuator actuator;
  EXPECT_EQ(actuator.head_joints(-100, 120, 60), HeadVerdict::Limited);
  EXPECT_EQ(actuator.limited_heads(), 1u);
  ActuatorOutput out = actuator.end_frame();
  EXPECT_EQ(out.head.tilt_deg, -80.0);
  EXPECT_EQ(out.head.pan_deg, 93.0);
  EXPECT_EQ(out.head.crane_deg, 50.0);
  EXPECT_EQ(actuator.head_joints(kNaN, 0, 0), HeadVerdict::Rejected);
  EXPECT_EQ(actuator.look_at({0, kNaN, 50}), HeadVerdict::Rejected);
  EXPECT_EQ(actuator.rejected_heads(), 2u);
  out = actuator.end_frame();
  EXPECT_EQ(out.head.tilt_deg, -80.0);
  EXPECT_EQ(out.head.pan_deg, 93.0);
}

TEST(Actuator, HeadByLookAtPointUsesTheKinematics) {
  Actuator actuator;
  const BodyPosture walking{10.0, 11.0};
  EXPECT_EQ(actuator.look_at_robot_local({-20.0, 90.0}, 0.0, walking), HeadVerdict::Accepted);
  const ActuatorOutput out = actuator.end_frame();
  const HeadJoints expected = ers7::look_at_ground({-20.0, 90.0}, 10.0, 11.0);
  EXPECT_EQ(out.head.tilt_deg, expected.tilt_deg);
  EXPECT_EQ(out.head.pan_deg, expected.pan_deg);
  EXPECT_EQ(out.head.crane_deg, expected.crane_deg);
  EXPECT_EQ(actuator.look_at(table_point(kTable21.front())), HeadVerdict::Limited);
}

TEST(Actuator, KickIsSentInItsFirstFrameAndBehaviourSeesWhenItEnds) {
  Actuator actuator;
  EXPECT_EQ(actuator.kick(Kick::UpennRight), KickVerdict::Started);
  EXPECT_TRUE(actuator.kick_busy());
  EXPECT_EQ(actuator.end_frame().kick, Kick::UpennRight);
  int frames = 1;
  while (actuator.kick_busy()) {
    EXPECT_EQ(actuator.kick(Kick::HeadTap), KickVerdict::Busy);
    EXPECT_EQ(actuator.end_frame().kick, Kick::None);
    ++frames;
  }
  EXPECT_EQ(frames, kUpennSideSwipeFrames);
  EXPECT_EQ(actuator.active_kick(), Kick::None);
  EXPECT_EQ(actuator.kick(Kick::HeadTap), KickVerdict::Started);
  EXPECT_EQ(actuator.kick_frames_remaining(), kHeadTapFrames);
}

TEST(ActuatorCommandIdl, OutputFillsTheCommandTheSimulatorReads) {
  Actuator actuator;
  ASSERT_EQ(actuator.walk(WalkCommand::grab_dribble(8.0, -3.25, 12.0, kAllStepSizes)), WalkVerdict::Accepted);
  actuator.head_joints(-45, 0, 50);
  actuator.open_mouth();
  actuator.kick(Kick::GapKick);
  const ActuatorOutput out = actuator.end_frame();

  ::fourlegs::ActuatorCommand command;
  command.team(1);
  command.player(3);
  command.answers_frame(77);
  fill_actuator_command(out, command);
  EXPECT_EQ(command.team(), 1);
  EXPECT_EQ(command.player(), 3);
  EXPECT_EQ(command.answers_frame(), 77u);
  EXPECT_FLOAT_EQ(command.walk().forward(), 8.0f);
  EXPECT_FLOAT_EQ(command.walk().left(), -3.25f);
  EXPECT_FLOAT_EQ(command.walk().turn_ccw(), 12.0f);
  EXPECT_EQ(command.walk().cmd_type().to_string(), "ddd");
  EXPECT_EQ(command.walk().walk_type(), static_cast<uint8_t>(WalkType::GrabDribble));
  EXPECT_EQ(command.walk().minor_walk_type(), kDefaultMinorWalkType);
  EXPECT_FLOAT_EQ(command.head().tilt_deg(), -45.0f);
  EXPECT_FLOAT_EQ(command.head().pan_deg(), 0.0f);
  EXPECT_FLOAT_EQ(command.head().crane_deg(), 50.0f);
  EXPECT_FLOAT_EQ(command.head().mouth_deg(), static_cast<float>(kMouthOpenDeg));
  EXPECT_EQ(command.kick(), 7);
  // The letters go out as the thesis writes them and parse back.
  EXPECT_EQ(*parse_cmd_type(command.walk().cmd_type().to_string()).cmd_type, kAllStepSizes);

  fill_actuator_command(actuator.end_frame(), command);
  EXPECT_EQ(command.kick(), 0) << "the kick is sent once";
  EXPECT_EQ(command.walk().cmd_type().to_string(), "ssd");
  EXPECT_FLOAT_EQ(command.walk().forward(), 0.0f);
}

}  // namespace
}  // namespace fourlegs::actuation
