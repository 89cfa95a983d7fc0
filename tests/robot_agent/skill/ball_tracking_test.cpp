// Thesis chapter 2, ball tracking and finding: a test per mechanism and per branch of
// Algorithm 2.2, with hand-made world models.
#include <fourlegs/skill/ball_tracking.hpp>

#include <fourlegs/ers7/camera_model.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace fourlegs::skill {
namespace {

using actuation::Actuator;
using localisation::WorldModel;

constexpr league::Pose kSelf{181.5, 200.0, 90.0};

// A ball percept whose image ray misses the ground, so tracking falls back to its local point:
// the tests of the finding routine then know exactly where the head looks.
perception::BallPercept far_percept(league::Point local) {
  perception::BallPercept ball;
  ball.seen = true;
  ball.centre = {103.5, -500.0};
  ball.radius_px = 1.0;
  ball.local = local;
  ball.distance_cm = std::hypot(local.x_cm, local.y_cm);
  ball.heading_deg = league::local_heading_deg(local);
  return ball;
}

// A world in which the ball was last seen at `local` and has now been lost for `lost` frames.
WorldModel world_with_ball(int lost, std::uint64_t frame, league::Point local = {30.0, 150.0}) {
  WorldModel world;
  world.frame = frame;
  world.self.pose = kSelf;
  world.green_feature_count = 40;
  world.ball.visible = lost == 0;
  world.ball.lost_frames = lost;
  world.ball.ever_seen = true;
  world.ball.last_visual = far_percept(local);
  world.ball.last_visual_local = local;
  world.ball.visual_global = league::local_to_global(kSelf, local);
  world.ball.gps_valid = true;
  world.ball.local = local;
  world.ball.global = league::local_to_global(kSelf, local);
  world.ball.distance_cm = std::hypot(local.x_cm, local.y_cm);
  world.ball.heading_deg = league::local_heading_deg(local);
  world.ball.weighted_valid = true;
  world.ball.weighted_local = local;
  return world;
}

FindAction find(BallTracker& tracker, const WorldModel& world, const TrackOptions& options = {}) {
  Actuator actuator;
  const FindAction action = tracker.perform_track_and_find_ball(world, actuator, options).action;
  actuator.end_frame();
  return action;
}

ers7::HeadJoints head_after(BallTracker& tracker, const WorldModel& world, TrackResult* result = nullptr,
                            actuation::WalkCommand* walk = nullptr, const TrackOptions& options = {}) {
  Actuator actuator;
  const TrackResult r = tracker.perform_track_and_find_ball(world, actuator, options);
  if (result) *result = r;
  const actuation::ActuatorOutput out = actuator.end_frame();
  if (walk) *walk = out.walk;
  return out.head;
}

// 2.2.1: the ray from the camera through the ball's top meets the ground beyond the ball, about
// twice as far away.
TEST(TrackingMethod, ProjectsTheBallTopToTheGround) {
  const ers7::HeadJoints head{-20.0, 0.0, 0.0, 0.0};
  const league::Point ball_local{0.0, 80.0};
  const ers7::CameraPose camera = ers7::camera_pose_from_head({0.0, 0.0, 90.0}, head);
  const auto k = ers7::ers7_intrinsics();
  const Eigen::Vector3d centre(ball_local.x_cm, ball_local.y_cm, league::kBallRadiusCm);
  const Eigen::Vector3d top(ball_local.x_cm, ball_local.y_cm, 2.0 * league::kBallRadiusCm);
  const auto centre_px = ers7::project(k, camera, centre);
  const auto top_px = ers7::project(k, camera, top);
  ASSERT_TRUE(centre_px && top_px);
  perception::BallPercept percept;
  percept.centre = {centre_px->x(), centre_px->y()};
  percept.radius_px = centre_px->y() - top_px->y();

  const auto ground = project_ball_top_to_ground(percept, head);
  ASSERT_TRUE(ground);
  const Eigen::Vector3d c = camera.position_cm;
  const double scale = c.z() / (c.z() - top.z());
  const Eigen::Vector3d expected = c + (top - c) * scale;
  EXPECT_NEAR(ground->x_cm, expected.x(), 0.1);
  EXPECT_NEAR(ground->y_cm, expected.y(), 0.1);
  EXPECT_GT(ground->y_cm, 1.5 * ball_local.y_cm);  // "twice as far as where the ball is"
  EXPECT_LT(ground->y_cm, 3.0 * ball_local.y_cm);
}

TEST(TrackingMethod, TopAboveTheHorizonHasNoGroundPoint) {
  EXPECT_FALSE(project_ball_top_to_ground(far_percept({0.0, 100.0}), {}));
}

TEST(TrackingMethod, TrackVisualBallLooksAtTheProjectedPoint) {
  const ers7::HeadJoints head{-20.0, 0.0, 0.0, 0.0};
  WorldModel world = world_with_ball(0, 100, {0.0, 80.0});
  world.body.head = head;
  world.ball.gps_valid = false;
  const ers7::CameraPose camera = ers7::camera_pose_from_head({0.0, 0.0, 90.0}, head);
  const auto k = ers7::ers7_intrinsics();
  const auto centre_px = ers7::project(k, camera, {0.0, 80.0, league::kBallRadiusCm});
  const auto top_px = ers7::project(k, camera, {0.0, 80.0, 2.0 * league::kBallRadiusCm});
  world.ball.last_visual.centre = {centre_px->x(), centre_px->y()};
  world.ball.last_visual.radius_px = centre_px->y() - top_px->y();
  BallTracker tracker;
  TrackResult result;
  const ers7::HeadJoints joints = head_after(tracker, world, &result);
  EXPECT_EQ(result.action, FindAction::TrackVisualBall);
  EXPECT_FALSE(result.body_controlled);
  ASSERT_TRUE(result.look_at_local);
  EXPECT_GT(result.look_at_local->y_cm, 120.0);
  const ers7::HeadJoints expected = ers7::look_at_ground(*result.look_at_local);
  EXPECT_NEAR(joints.tilt_deg, expected.tilt_deg, 1e-9);
  EXPECT_NEAR(joints.crane_deg, expected.crane_deg, 1e-9);
}

// 2.2.2: one frame of velocity added at the projected point.
TEST(BallVelocity, HalfVelocityAdjustment) {
  const league::Point adjusted = half_velocity_adjustment({10.0, 100.0}, {30.0, -60.0});
  EXPECT_NEAR(adjusted.x_cm, 11.0, 1e-9);
  EXPECT_NEAR(adjusted.y_cm, 98.0, 1e-9);
  const league::Point nan_velocity = half_velocity_adjustment({10.0, 100.0}, {std::nan(""), 0.0});
  EXPECT_EQ(nan_velocity, (league::Point{10.0, 100.0}));
}

TEST(BallVelocity, TrackingAddsTheFilterVelocity) {
  WorldModel world = world_with_ball(0, 100, {0.0, 150.0});
  world.ball.velocity_local_cm_s = {60.0, 0.0};
  const auto with_velocity = BallTracker::visual_track_point(world, false, true);
  EXPECT_NEAR(with_velocity.look_at_local.x_cm, 2.0, 1e-9);
  world.ball.gps_valid = false;  // no filter, no velocity
  EXPECT_NEAR(BallTracker::visual_track_point(world, false, true).look_at_local.x_cm, 0.0, 1e-9);
}

// 2.2.6 and Table 2.1: beyond +-90 degrees the tilt drops to -80; clipped to 80 it never does.
TEST(HeadingClip, ClipsToEightyDegreesKeepingTheRange) {
  const double neck = ers7::kNeckBaseForwardOfCentreCm;
  for (double heading : {-110.0, -95.0, -85.0, 85.0, 95.0, 110.0}) {
    const double rad = league::deg_to_rad(heading);
    const league::Point p{-100.0 * std::sin(rad), neck + 100.0 * std::cos(rad)};
    const league::Point clipped = clip_look_at_heading(p);
    EXPECT_NEAR(std::hypot(clipped.x_cm, clipped.y_cm - neck), 100.0, 1e-9);
    EXPECT_NEAR(league::rad_to_deg(std::atan2(-clipped.x_cm, clipped.y_cm - neck)), std::copysign(80.0, heading), 1e-9);
    const ers7::LookAtSolution solution = ers7::solve_look_at(ers7::look_at_point_from_robot_local(clipped));
    EXPECT_NEAR(solution.unlimited.tilt_deg, -19.8986, 0.01) << heading;  // Table 2.1, row +-80
    if (std::abs(heading) >= 90.0) {
      EXPECT_NEAR(ers7::solve_look_at(ers7::look_at_point_from_robot_local(p)).unlimited.tilt_deg, -80.0, 1e-6);
    }
  }
  const league::Point inside{-50.0, neck + 50.0};
  EXPECT_EQ(clip_look_at_heading(inside), inside);
}

TEST(HeadingClip, AppliesOnlyWhileSpinning) {
  // A ball caught in the corner of the view at 100 degrees to the left.
  const double rad = league::deg_to_rad(100.0);
  const league::Point local{-100.0 * std::sin(rad), ers7::kNeckBaseForwardOfCentreCm + 100.0 * std::cos(rad)};
  WorldModel world = world_with_ball(0, 100, local);
  world.ball.gps_valid = false;
  BallTracker standing;
  TrackResult result;
  EXPECT_NEAR(head_after(standing, world, &result).tilt_deg, -80.0, 1e-6);
  EXPECT_FALSE(result.heading_clipped);

  BallTracker spinning;
  TrackOptions options;
  options.spinning = true;
  EXPECT_GT(head_after(spinning, world, &result, nullptr, options).tilt_deg, -25.0);
  EXPECT_TRUE(result.heading_clipped);

  // The odometry alone says the robot is turning.
  world.body.odometry_turn_ccw_deg = 6.0;
  BallTracker odometry;
  EXPECT_GT(head_after(odometry, world, &result).tilt_deg, -25.0);
  EXPECT_TRUE(result.heading_clipped);

  // 2.4.1's comparison runs without the clip.
  options.heading_clip = false;
  BallTracker unclipped;
  EXPECT_NEAR(head_after(unclipped, world, &result, nullptr, options).tilt_deg, -80.0, 1e-6);
}

// Algorithm 2.1: the four quadrants of the image, against the world's vertical and the horizon.
TEST(ReacquiringDirection, FourQuadrants) {
  const ers7::HeadJoints straight{0.0, 0.0, 0.0, 0.0};
  const perception::Horizon none{};
  EXPECT_EQ(calculate_reacquiring_direction(straight, none, {10.0, 10.0}), ReacquiringDirection::TopLeft);
  EXPECT_EQ(calculate_reacquiring_direction(straight, none, {200.0, 10.0}), ReacquiringDirection::TopRight);
  EXPECT_EQ(calculate_reacquiring_direction(straight, none, {10.0, 150.0}), ReacquiringDirection::BottomLeft);
  EXPECT_EQ(calculate_reacquiring_direction(straight, none, {200.0, 150.0}), ReacquiringDirection::BottomRight);
  // Looking down and to the side: the image's vertical still points up the image.
  const ers7::HeadJoints down_left{-50.0, 40.0, 10.0, 0.0};
  EXPECT_EQ(calculate_reacquiring_direction(down_left, none, {200.0, 150.0}), ReacquiringDirection::BottomRight);
  EXPECT_EQ(calculate_reacquiring_direction(down_left, none, {10.0, 5.0}), ReacquiringDirection::TopLeft);
}

TEST(ReacquiringDirection, HorizontalAngleFollowsTheHorizon) {
  const ers7::HeadJoints straight{0.0, 0.0, 0.0, 0.0};
  // Just left of the centre, low in the image.
  const perception::ImagePoint ball{95.0, 150.0};
  EXPECT_EQ(calculate_reacquiring_direction(straight, {}, ball), ReacquiringDirection::BottomLeft);
  // A steep horizon (from the top left to the bottom right) turns "right" down the image.
  perception::Horizon steep;
  steep.valid = true;
  steep.left = {0.0, 0.0};
  steep.right = {207.0, 159.0};
  EXPECT_EQ(calculate_reacquiring_direction(straight, steep, ball), ReacquiringDirection::BottomRight);
}

TEST(ReacquiringDirection, LastVisualSearchMovesTheHeadTowardsIt) {
  BallTracker tracker;
  WorldModel seen = world_with_ball(0, 100, {30.0, 150.0});
  seen.ball.last_visual.centre = {200.0, 10.0};  // leaving the image at the top right
  head_after(tracker, seen);
  WorldModel lost = world_with_ball(2, 102, {30.0, 150.0});
  lost.ball.last_visual.centre = {200.0, 10.0};
  TrackResult result;
  const ers7::HeadJoints joints = head_after(tracker, lost, &result);
  EXPECT_EQ(result.action, FindAction::LastVisual);
  ASSERT_TRUE(tracker.reacquiring_direction());
  EXPECT_EQ(*tracker.reacquiring_direction(), ReacquiringDirection::TopRight);
  const ers7::HeadJoints plain = ers7::look_at_ground({30.0, 150.0});
  EXPECT_NEAR(joints.pan_deg, plain.pan_deg - 2.0 * kReacquirePanStepDeg, 1e-9);  // right = pan negative
  EXPECT_NEAR(joints.crane_deg, plain.crane_deg + 2.0 * kReacquireCraneStepDeg, 1e-9);
}

// 2.2.4 and Algorithm 2.2: the normal finding routine at its frame thresholds.
TEST(NormalFindingRoutine, FrameThresholds) {
  struct Case {
    int lost;
    FindAction expected;
  };
  for (const Case c :
       {Case{0, FindAction::TrackVisualBall}, Case{1, FindAction::LastVisual}, Case{3, FindAction::LastVisual},
        Case{4, FindAction::Gps}, Case{10, FindAction::Gps}, Case{11, FindAction::Scan}, Case{65, FindAction::Scan},
        Case{66, FindAction::Spin}, Case{166, FindAction::Spin}}) {
    BallTracker tracker;
    EXPECT_EQ(find(tracker, world_with_ball(c.lost, 1000 + static_cast<std::uint64_t>(c.lost))), c.expected)
        << "lost " << c.lost;
  }
}

TEST(NormalFindingRoutine, WirelessBallAfterSixtyFiveFramesAndTheAttackersSpinAfter166) {
  WorldModel world = world_with_ball(66, 2000);
  world.ball.wireless_valid = true;
  world.ball.wireless_global = {300.0, 100.0};
  BallTracker tracker;
  actuation::WalkCommand walk;
  TrackResult result;
  head_after(tracker, world, &result, &walk);
  EXPECT_EQ(result.action, FindAction::WirelessBall);
  EXPECT_TRUE(result.body_controlled);
  const double heading = league::relative_heading_deg(kSelf, world.ball.wireless_global);
  EXPECT_LT(heading, 0.0);
  EXPECT_LT(walk.turn_ccw, 0.0);  // turns to it

  world.ball.lost_frames = 165;
  EXPECT_EQ(find(tracker, world), FindAction::WirelessBall);
  world.ball.lost_frames = 166;
  EXPECT_EQ(find(tracker, world), FindAction::Spin);
  TrackOptions supporter;
  supporter.attacker = false;
  BallTracker other;
  EXPECT_EQ(find(other, world, supporter), FindAction::WirelessBall);
}

TEST(NormalFindingRoutine, FourToTenFramesChooseByWhereTheBallWasLastSeen) {
  BallTracker tracker;
  // Right in front: look down under the chin.
  TrackResult result;
  const ers7::HeadJoints down = head_after(tracker, world_with_ball(5, 100, {0.0, 20.0}), &result);
  EXPECT_EQ(result.action, FindAction::LookingDown);
  EXPECT_LT(down.tilt_deg, -40.0);
  // Close: the weighted visual ball.
  WorldModel close = world_with_ball(5, 101, {20.0, 45.0});
  close.ball.weighted_local = {15.0, 40.0};
  head_after(tracker, close, &result);
  EXPECT_EQ(result.action, FindAction::WeightedVisualBall);
  EXPECT_EQ(*result.look_at_local, (league::Point{15.0, 40.0}));
  // Far: the world-model ball.
  WorldModel far = world_with_ball(5, 102, {30.0, 150.0});
  far.ball.local = {40.0, 160.0};
  head_after(tracker, far, &result);
  EXPECT_EQ(result.action, FindAction::Gps);
  EXPECT_EQ(*result.look_at_local, (league::Point{40.0, 160.0}));
  EXPECT_FALSE(result.body_controlled);
}

TEST(NormalFindingRoutine, NeverSeenBallStartsWithTheScan) {
  WorldModel world = world_with_ball(1, 100);
  world.ball.ever_seen = false;
  BallTracker tracker;
  EXPECT_EQ(find(tracker, world), FindAction::Scan);
}

TEST(NormalFindingRoutine, ScanSweepsThePan) {
  BallTracker tracker;
  double min_pan = 0.0;
  double max_pan = 0.0;
  for (int lost = 11; lost < 66; ++lost) {
    const ers7::HeadJoints head = head_after(tracker, world_with_ball(lost, 1000 + static_cast<std::uint64_t>(lost)));
    min_pan = std::min(min_pan, head.pan_deg);
    max_pan = std::max(max_pan, head.pan_deg);
  }
  EXPECT_LE(min_pan, -kScanPanLimitDeg + 1e-9);
  EXPECT_GE(max_pan, kScanPanLimitDeg - 1e-9);
}

// A caller that walks the body itself (to a position) gets a head-only search: where the
// routine would spin, the head sweeps the whole pan range; it never commands the body.
TEST(NormalFindingRoutine, HeadOnlySearchScansWhereTheRoutineWouldSpin) {
  TrackOptions head_only;
  head_only.head_only = true;
  BallTracker tracker;
  double min_pan = 0.0;
  double max_pan = 0.0;
  for (int lost = 170; lost < 230; ++lost) {
    TrackResult result;
    actuation::WalkCommand walk;
    const ers7::HeadJoints head =
        head_after(tracker, world_with_ball(lost, 3000 + static_cast<std::uint64_t>(lost)), &result, &walk, head_only);
    EXPECT_FALSE(result.body_controlled) << lost;
    EXPECT_EQ(walk, actuation::WalkCommand::stand()) << lost;
    EXPECT_EQ(result.action, FindAction::Scan) << lost;
    min_pan = std::min(min_pan, head.pan_deg);
    max_pan = std::max(max_pan, head.pan_deg);
  }
  EXPECT_LE(min_pan, -kScanPanLimitDeg + 1e-9);
  EXPECT_GE(max_pan, kScanPanLimitDeg - 1e-9);
  // The same frames without the option spin the body, the head held into the turn.
  BallTracker spinning;
  TrackResult result;
  head_after(spinning, world_with_ball(170, 4000), &result);
  EXPECT_EQ(result.action, FindAction::Spin);
  EXPECT_TRUE(result.body_controlled);
}

TEST(NormalFindingRoutine, HeadOnlySearchLooksAtTheWirelessBallWithoutTurning) {
  WorldModel world = world_with_ball(66, 2000);
  world.ball.wireless_valid = true;
  world.ball.wireless_global = {300.0, 100.0};
  TrackOptions head_only;
  head_only.head_only = true;
  head_only.attacker = false;
  BallTracker tracker;
  TrackResult result;
  actuation::WalkCommand walk;
  head_after(tracker, world, &result, &walk, head_only);
  EXPECT_EQ(result.action, FindAction::WirelessBall);
  EXPECT_FALSE(result.body_controlled);
  EXPECT_EQ(walk, actuation::WalkCommand::stand());
  ASSERT_TRUE(result.look_at_local.has_value());
  // The wireless ball is to the right (negative heading): the head looks right (+x).
  EXPECT_LT(league::relative_heading_deg(kSelf, world.ball.wireless_global), 0.0);
  EXPECT_GT(result.look_at_local->x_cm, 0.0);
}

// 2.2.5: all three criteria, each one missing in turn.
TEST(NoGreenBackOff, ThreeCriteria) {
  WorldModel world = world_with_ball(20, 500);
  world.green_feature_count = 0;
  world.body.head.pan_deg = 45.0;
  EXPECT_TRUE(no_green_back_off(world));
  BallTracker tracker;
  actuation::WalkCommand walk;
  TrackResult result;
  head_after(tracker, world, &result, &walk);
  EXPECT_EQ(result.action, FindAction::ScanBackingOff);
  EXPECT_LT(walk.forward, 0.0);

  WorldModel green = world;
  green.green_feature_count = 1;
  EXPECT_FALSE(no_green_back_off(green));
  BallTracker on_the_spot;
  head_after(on_the_spot, green, &result, &walk);
  EXPECT_EQ(result.action, FindAction::Scan);
  EXPECT_EQ(walk.forward, 0.0);

  WorldModel looking_aside = world;
  looking_aside.body.head.pan_deg = -46.0;
  EXPECT_FALSE(no_green_back_off(looking_aside));

  WorldModel seen = world;
  seen.ball.visible = true;
  EXPECT_FALSE(no_green_back_off(seen));
}

// 2.2.7: a hint is used in frames 4..10 of the loss and for 15 frames after it was set.
TEST(BallHint, ValidFifteenFramesInFramesFourToTen) {
  const league::Point hint{50.0, 450.0};
  const league::Point hint_local = league::global_to_local(kSelf, hint);
  {
    BallTracker tracker;
    tracker.set_ball_hint(hint, 100);
    TrackResult result;
    head_after(tracker, world_with_ball(4, 115), &result);
    EXPECT_EQ(result.action, FindAction::BallHint);
    EXPECT_NEAR(result.look_at_local->x_cm, hint_local.x_cm, 1e-9);
    EXPECT_NEAR(result.look_at_local->y_cm, hint_local.y_cm, 1e-9);
    EXPECT_EQ(find(tracker, world_with_ball(10, 115)), FindAction::BallHint);
    EXPECT_EQ(find(tracker, world_with_ball(3, 115)), FindAction::LastVisual);
    EXPECT_EQ(find(tracker, world_with_ball(11, 115)), FindAction::Scan);
    EXPECT_EQ(find(tracker, world_with_ball(5, 116)), FindAction::Gps);  // 16 frames old
  }
}

// 2.2.8: each action hint, its 15-frame validity, and its end.
TEST(ActionHint, SpinHintSpinsAtOnceAndOnlyWithinFifteenFrames) {
  BallTracker tracker;
  tracker.set_action_hint(ActionHint::Spin, 100);
  TrackResult result;
  actuation::WalkCommand walk;
  head_after(tracker, world_with_ball(0, 110), &result);  // still visible
  EXPECT_EQ(result.action, FindAction::TrackVisualBall);
  head_after(tracker, world_with_ball(1, 115), &result, &walk);
  EXPECT_EQ(result.action, FindAction::ActionHintSpin);
  EXPECT_TRUE(result.body_controlled);
  EXPECT_NE(walk.turn_ccw, 0.0);
  EXPECT_EQ(find(tracker, world_with_ball(30, 144)), FindAction::ActionHintSpin);

  BallTracker late;
  late.set_action_hint(ActionHint::Spin, 100);
  EXPECT_EQ(find(late, world_with_ball(1, 116)), FindAction::LastVisual);
}

// A freeze guard: a spin looks 100 cm out on its first turn, at its feet on the second, out
// again on the third (a ball 23 cm away was never in the image of a 36 s spin).
TEST(NormalFindingRoutine, SpinLooksFarAndNearOnAlternateTurns) {
  BallTracker tracker;
  auto spin_frame = [&](int i, ers7::HeadJoints* head) {
    TrackResult result;
    *head = head_after(tracker, world_with_ball(200 + i, 5000 + static_cast<std::uint64_t>(i)), &result);
    EXPECT_EQ(result.action, FindAction::Spin);
    return std::hypot(result.look_at_local->x_cm, result.look_at_local->y_cm);
  };
  ers7::HeadJoints far_head;
  ers7::HeadJoints near_head;
  for (int i = 0; i < 3 * kSpinTurnFrames; ++i) {
    ers7::HeadJoints head;
    const double distance = spin_frame(i, &head);
    const int turn = i / kSpinTurnFrames;
    // The near point's heading from the neck base is clipped to 80 degrees (2.2.6), which moves
    // it a little.
    EXPECT_NEAR(distance, turn == 1 ? kSpinNearLookDistanceCm : kSpinLookDistanceCm, 2.0) << "frame " << i;
    if (i == 0) far_head = head;
    if (i == kSpinTurnFrames) near_head = head;
  }
  EXPECT_LT(near_head.tilt_deg + near_head.crane_deg, far_head.tilt_deg + far_head.crane_deg - 10.0);
  // Seeing the ball ends the spin; the next spin starts far again.
  head_after(tracker, world_with_ball(0, 9000));
  TrackResult result;
  head_after(tracker, world_with_ball(200, 9001), &result);
  EXPECT_EQ(result.action, FindAction::Spin);
  EXPECT_NEAR(std::hypot(result.look_at_local->x_cm, result.look_at_local->y_cm), kSpinLookDistanceCm, 2.0);
}

TEST(ActionHint, SpinHintEndsAfterOneTurnAndLine22KeepsSpinning) {
  BallTracker tracker;
  tracker.set_action_hint(ActionHint::Spin, 100);
  for (int lost = 1; lost <= kSpinHintFrames; ++lost) {
    EXPECT_EQ(find(tracker, world_with_ball(lost, 100 + static_cast<std::uint64_t>(lost))), FindAction::ActionHintSpin);
  }
  // Lost for 61 frames (< LOST_BALL_SCAN), but the robot was spinning just then: no scan.
  const int lost = kSpinHintFrames + 1;
  EXPECT_EQ(find(tracker, world_with_ball(lost, 100 + static_cast<std::uint64_t>(lost))), FindAction::Spin);
  WorldModel wireless = world_with_ball(lost + 1, 102 + static_cast<std::uint64_t>(lost));
  wireless.ball.wireless_valid = true;
  wireless.ball.wireless_global = {100.0, 300.0};
  EXPECT_EQ(find(tracker, wireless), FindAction::WirelessBall);
}

TEST(ActionHint, FollowHintWalksForwardLookingThenScanning) {
  BallTracker tracker;
  tracker.set_action_hint(ActionHint::Follow, 200);
  WorldModel first = world_with_ball(1, 201);
  first.ball.local = {0.0, 120.0};
  TrackResult result;
  actuation::WalkCommand walk;
  head_after(tracker, first, &result, &walk);
  EXPECT_EQ(result.action, FindAction::ActionHintFollow);
  ASSERT_TRUE(result.look_at_local);
  EXPECT_EQ(*result.look_at_local, (league::Point{0.0, 120.0}));
  EXPECT_GT(walk.forward, 0.0);
  EXPECT_EQ(walk.turn_ccw, 0.0);
  // Second phase: scanning, still walking.
  head_after(tracker, world_with_ball(1 + kFollowLookFrames, 201 + kFollowLookFrames), &result, &walk);
  EXPECT_EQ(result.action, FindAction::ActionHintFollow);
  EXPECT_FALSE(result.look_at_local);
  EXPECT_GT(walk.forward, 0.0);
  // It ends where the normal routine leaves its head-only search.
  EXPECT_EQ(find(tracker, world_with_ball(65, 265)), FindAction::ActionHintFollow);
  EXPECT_EQ(find(tracker, world_with_ball(66, 266)), FindAction::Spin);
}

TEST(ActionHint, ScanHintScansImmediatelyAndClearsWhenSeen) {
  BallTracker tracker;
  tracker.set_action_hint(ActionHint::Scan, 300);
  TrackResult result;
  actuation::WalkCommand walk;
  head_after(tracker, world_with_ball(1, 301), &result, &walk);
  EXPECT_EQ(result.action, FindAction::ActionHintScan);
  EXPECT_FALSE(result.body_controlled);  // the attacker chases on meanwhile
  EXPECT_EQ(tracker.running_action_hint(), ActionHint::Scan);
  EXPECT_EQ(find(tracker, world_with_ball(0, 302)), FindAction::TrackVisualBall);
  EXPECT_EQ(tracker.running_action_hint(), ActionHint::None);
  EXPECT_EQ(find(tracker, world_with_ball(1, 303)), FindAction::LastVisual);
}

// 2.2.9: the throw-in point from the ball-out signal, for either team kicking out.
TEST(BallOutSignal, LikelyThrowInPoint) {
  WorldModel world = world_with_ball(5, 100);
  world.ball.global = {20.0, 400.0};
  EXPECT_FALSE(likely_throw_in_point(world));
  world.game.heard = true;
  world.game.drop_in_by_own_team = true;
  world.game.drop_in_time_s = 1;
  // We kicked it out on the left in our attacking half: the halfway point on that side.
  ASSERT_TRUE(likely_throw_in_point(world));
  EXPECT_EQ(*likely_throw_in_point(world), (league::Point{40.0, league::kFieldLengthCm / 2.0}));
  // They did: in their frame it left on their right, in their defending half.
  world.game.drop_in_by_own_team = false;
  EXPECT_EQ(*likely_throw_in_point(world), (league::Point{40.0, league::kFieldLengthCm - 100.0}));
  world.game.drop_in_time_s = kBallOutSignalValidS + 1;
  EXPECT_FALSE(likely_throw_in_point(world));
}

TEST(BallOutSignal, FindByBallOutSignalInFramesFourToTen) {
  WorldModel world = world_with_ball(6, 100);
  world.ball.global = {20.0, 400.0};
  world.game.heard = true;
  world.game.drop_in_by_own_team = true;
  world.game.drop_in_time_s = 0;
  BallTracker tracker;
  TrackResult result;
  head_after(tracker, world, &result);
  EXPECT_EQ(result.action, FindAction::BallOutSignal);
  // A valid ball hint comes first (Algorithm 2.2 line 9 before line 12).
  tracker.set_ball_hint({100.0, 100.0}, 100);
  head_after(tracker, world, &result);
  EXPECT_EQ(result.action, FindAction::BallHint);
}

TEST(TopLevel, NamesEveryAction) {
  EXPECT_EQ(find_action_name(FindAction::ScanBackingOff), "findByScanBackingOff");
  EXPECT_EQ(find_action_name(FindAction::Spin), "findBySpin");
  EXPECT_EQ(reacquiring_direction_name(ReacquiringDirection::BottomLeft), "bottom left");
}

TEST(TopLevel, NonFiniteInputsNeverCrashOrPoisonTheHead) {
  WorldModel world = world_with_ball(0, 100, {std::nan(""), 100.0});
  world.ball.last_visual.centre = {std::nan(""), 10.0};
  BallTracker tracker;
  Actuator actuator;
  tracker.perform_track_and_find_ball(world, actuator);
  const auto out = actuator.end_frame();
  EXPECT_TRUE(std::isfinite(out.head.tilt_deg) && std::isfinite(out.head.pan_deg));
  EXPECT_EQ(actuator.rejected_heads(), 1u);
}

}  // namespace
}  // namespace fourlegs::skill
