// Thesis chapter 3, ball grabbing: the grabbing criteria (3.2.7), Algorithms 3.1-3.3 with the
// grab phases at their counters, the approach phases at 40 and 17 cm with their hysteresis, the
// side step adjustment and the head placed forward.
#include <fourlegs/skill/grab.hpp>

#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/angles.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace fourlegs::skill {
namespace {

using actuation::Actuator;
using actuation::ActuatorOutput;
using localisation::WorldModel;

constexpr double kNeck = ers7::kNeckBaseForwardOfCentreCm;

// The ball at (x, y) from the neck; visible unless lost > 0.
WorldModel world_with_neck_ball(double x_cm, double y_cm, std::uint64_t frame, int lost = 0) {
  const league::Point local{x_cm, y_cm + kNeck};
  WorldModel world;
  world.frame = frame;
  world.self.pose = {181.5, 200.0, 90.0};
  world.green_feature_count = 40;
  world.ball.visible = lost == 0;
  world.ball.lost_frames = lost;
  world.ball.ever_seen = true;
  world.ball.last_visual.seen = lost == 0;
  world.ball.last_visual.centre = {103.5, -500.0};  // tracking looks at the ball's own point
  world.ball.last_visual.radius_px = 1.0;
  world.ball.last_visual.local = local;
  world.ball.last_visual_local = local;
  world.ball.gps_valid = true;
  world.ball.local = local;
  world.ball.distance_cm = std::hypot(local.x_cm, local.y_cm);
  world.ball.heading_deg = league::local_heading_deg(local);
  world.ball.weighted_valid = true;
  world.ball.weighted_local = local;
  return world;
}

TEST(GrabbingCriteria, NeckRelativeBall) {
  const NeckBall ball = neck_relative({-5.0, kNeck + 5.0});
  EXPECT_DOUBLE_EQ(ball.y_cm, 5.0);
  EXPECT_NEAR(ball.distance_cm, std::sqrt(50.0), 1e-12);
  EXPECT_NEAR(ball.heading_deg, 45.0, 1e-12);  // to the left
}

TEST(GrabbingCriteria, FirstSetLinedUp) {
  EXPECT_EQ(grabbing_criteria(world_with_neck_ball(0.5, 7.9, 1), false), GrabCriteria::LinedUp);
  EXPECT_EQ(grabbing_criteria(world_with_neck_ball(-0.5, 6.0, 1), false), GrabCriteria::LinedUp);
  // y at 8 is not "less than 8"; x beyond 0.5 is not lined up: both fall to the second set.
  EXPECT_EQ(grabbing_criteria(world_with_neck_ball(0.0, 8.0, 1), false), GrabCriteria::Heading);
  EXPECT_EQ(grabbing_criteria(world_with_neck_ball(0.6, 7.0, 1), false), GrabCriteria::Heading);
}

TEST(GrabbingCriteria, SecondSetByHeading) {
  // 7 degrees to the right, at 12 cm.
  const double rad = league::deg_to_rad(7.0);
  WorldModel world = world_with_neck_ball(12.0 * std::sin(rad), 12.0 * std::cos(rad), 1);
  EXPECT_EQ(grabbing_criteria(world, false), GrabCriteria::Heading);
  // The weighted ball beyond 8 degrees.
  const double wide = league::deg_to_rad(9.0);
  WorldModel weighted_wide = world;
  weighted_wide.ball.weighted_local = {12.0 * std::sin(wide), kNeck + 12.0 * std::cos(wide)};
  EXPECT_EQ(grabbing_criteria(weighted_wide, false), GrabCriteria::None);
  // Both within 8 but 7 degrees apart (ball 4 right, weighted 3 left).
  const double right4 = league::deg_to_rad(4.0);
  const double left3 = league::deg_to_rad(-3.0);
  WorldModel apart = world_with_neck_ball(12.0 * std::sin(right4), 12.0 * std::cos(right4), 1);
  apart.ball.weighted_local = {12.0 * std::sin(left3), kNeck + 12.0 * std::cos(left3)};
  EXPECT_EQ(grabbing_criteria(apart, false), GrabCriteria::None);
  // The ball itself beyond 8 degrees.
  const double nine = league::deg_to_rad(9.0);
  EXPECT_EQ(grabbing_criteria(world_with_neck_ball(12.0 * std::sin(nine), 12.0 * std::cos(nine), 1), false),
            GrabCriteria::None);
}

TEST(GrabbingCriteria, CommonConditions) {
  EXPECT_EQ(grabbing_criteria(world_with_neck_ball(0.0, 17.0, 1), false), GrabCriteria::Heading);
  EXPECT_EQ(grabbing_criteria(world_with_neck_ball(0.0, 17.1, 1), false), GrabCriteria::None);    // GRAB_DIST
  EXPECT_EQ(grabbing_criteria(world_with_neck_ball(0.0, 5.0, 1, 1), false), GrabCriteria::None);  // not visual
  EXPECT_EQ(grabbing_criteria(world_with_neck_ball(0.0, 5.0, 1), true), GrabCriteria::None);      // big turn
  WorldModel nan_ball = world_with_neck_ball(std::nan(""), 5.0, 1);
  EXPECT_EQ(grabbing_criteria(nan_ball, false), GrabCriteria::None);
}

TEST(GrabbingCriteria, RecentBigTurnFromOdometry) {
  Grabber grabber;
  BallTracker tracker;
  Actuator actuator;
  WorldModel turning = world_with_neck_ball(0.0, 60.0, 100);
  turning.body.odometry_turn_ccw_deg = -kBigTurnDegPerFrame;
  grabber.perform_grab(turning, tracker, actuator);
  actuator.end_frame();
  EXPECT_TRUE(grabber.recently_made_big_turn(100 + kBigTurnRecentFrames - 1));
  EXPECT_FALSE(grabber.recently_made_big_turn(100 + kBigTurnRecentFrames));
  // A ball in the grab window right after the turn is not grabbed; five frames later it is.
  grabber.perform_grab(world_with_neck_ball(0.0, 5.0, 104), tracker, actuator);
  actuator.end_frame();
  EXPECT_EQ(grabber.grabbing_counter(), 0);
  grabber.perform_grab(world_with_neck_ball(0.0, 5.0, 105), tracker, actuator);
  actuator.end_frame();
  EXPECT_EQ(grabber.grabbing_counter(), 1);
}

// Algorithm 3.2: the head and mouth of each phase, at the counters where they change.
TEST(GrabBall, PhasesAtTheirCounters) {
  Grabber grabber;
  Actuator actuator;
  std::uint64_t frame = 500;
  auto step = [&](bool ball_visible) {
    WorldModel world = world_with_neck_ball(0.0, 5.0, frame++, ball_visible ? 0 : 1);
    const GrabStatus status = grabber.grab_ball(world, actuator);
    return std::make_pair(status, actuator.end_frame());
  };
  for (int counter = 1; counter <= 25; ++counter) {
    const auto [status, out] = step(counter < GRAB_CHECK_TIME);  // visible until the check phase
    EXPECT_EQ(out.head.pan_deg, 0.0);
    if (counter < GRAB_FORWARD_TIME) {  // 1..6
      EXPECT_EQ(out.head.tilt_deg, -25.0) << counter;
      EXPECT_EQ(out.head.crane_deg, 30.0) << counter;
      EXPECT_EQ(out.head.mouth_deg, actuation::kMouthClosedDeg);
      EXPECT_FALSE(grabber.closure_frame());
    } else if (counter < GRAB_CHECK_TIME) {  // 7..14
      EXPECT_EQ(out.head.tilt_deg, -45.0) << counter;
      EXPECT_EQ(out.head.crane_deg, 50.0) << counter;
      EXPECT_EQ(out.head.mouth_deg, actuation::kMouthClosedDeg);
      EXPECT_EQ(*grabber.closure_frame(), 506u);  // counter 7
    } else if (counter < GRAB_COMPLETE_TIME) {    // 15..24
      EXPECT_EQ(out.head.tilt_deg, -50.0) << counter;
      EXPECT_EQ(out.head.crane_deg, 40.0) << counter;
      EXPECT_EQ(out.head.mouth_deg, actuation::kMouthOpenDeg);
    } else {  // 25
      EXPECT_EQ(out.head.tilt_deg, -45.0);
      EXPECT_EQ(out.head.crane_deg, 50.0);
      EXPECT_EQ(out.head.mouth_deg, actuation::kMouthOpenDeg);
    }
    if (counter < GRAB_COMPLETE_TIME) {
      EXPECT_EQ(status, GrabStatus::Executing) << counter;
      EXPECT_EQ(grabber.grabbing_counter(), counter);
      EXPECT_FALSE(grabber.is_grabbed());
    } else {
      EXPECT_EQ(status, GrabStatus::Success);
      EXPECT_TRUE(grabber.is_grabbed());
      EXPECT_EQ(grabber.grabbing_counter(), 0);
    }
    EXPECT_EQ(out.walk.walk_type, actuation::WalkType::GrabDribble);
    EXPECT_GT(out.walk.forward, 0.0);
  }
  EXPECT_EQ(*grabber.grab_start_frame(), 500u);
  EXPECT_NEAR(grabber.grabbing_timer_ms(530), 1000.0, 1e-9);
}

TEST(GrabBall, VisibleBallFailsOnlyInTheCheckPhase) {
  for (int fail_at : {GRAB_CHECK_TIME, GRAB_COMPLETE_TIME - 1}) {
    Grabber grabber;
    Actuator actuator;
    GrabStatus status = GrabStatus::Executing;
    for (int counter = 1; counter <= fail_at; ++counter) {
      // The ball stays visible through phases 1 and 2 (counters 6, 7 and 14 included) and is
      // seen again at `fail_at`.
      const bool visible = counter < GRAB_CHECK_TIME || counter == fail_at;
      status = grabber.grab_ball(world_with_neck_ball(0.0, 5.0, 10 + counter, visible ? 0 : 1), actuator);
      actuator.end_frame();
      if (counter < fail_at) {
        EXPECT_EQ(status, GrabStatus::Executing) << counter;
      }
    }
    EXPECT_EQ(status, GrabStatus::Failed) << fail_at;
    EXPECT_EQ(grabber.grabbing_counter(), 0);
    EXPECT_FALSE(grabber.is_grabbed());
    EXPECT_FALSE(grabber.grab_start_frame());
  }
}

// Algorithm 3.1: each branch of the top level.
TEST(PerformGrab, TopLevelBranches) {
  Grabber grabber;
  BallTracker tracker;
  Actuator actuator;
  // Not grabbable: approach.
  EXPECT_EQ(grabber.perform_grab(world_with_neck_ball(0.0, 100.0, 1), tracker, actuator), GrabStatus::Executing);
  actuator.end_frame();
  EXPECT_EQ(grabber.grabbing_counter(), 0);
  // Grabbable: GrabBall starts ...
  EXPECT_EQ(grabber.perform_grab(world_with_neck_ball(0.0, 5.0, 2), tracker, actuator), GrabStatus::Executing);
  actuator.end_frame();
  EXPECT_EQ(grabber.grabbing_counter(), 1);
  // ... and goes on while gGrabbingCounter > 0, even with the ball out of the criteria.
  for (std::uint64_t frame = 3; frame < 2 + GRAB_COMPLETE_TIME - 1; ++frame) {
    EXPECT_EQ(grabber.perform_grab(world_with_neck_ball(3.0, 30.0, frame, 1), tracker, actuator),
              GrabStatus::Executing);
    actuator.end_frame();
  }
  EXPECT_EQ(grabber.perform_grab(world_with_neck_ball(3.0, 30.0, 2 + GRAB_COMPLETE_TIME - 1, 1), tracker, actuator),
            GrabStatus::Success);
  actuator.end_frame();
  // Grabbed: nothing more to do, and it says so without commanding anything.
  EXPECT_EQ(grabber.perform_grab(world_with_neck_ball(0.0, 100.0, 40), tracker, actuator), GrabStatus::Success);
  EXPECT_EQ(actuator.end_frame().walk, actuation::WalkCommand::stand());
  grabber.release();
  EXPECT_FALSE(grabber.is_grabbed());
}

TEST(PerformGrab, FailedGrabReturnsFailed) {
  Grabber grabber;
  BallTracker tracker;
  Actuator actuator;
  GrabStatus status = GrabStatus::Executing;
  for (std::uint64_t frame = 1; frame <= static_cast<std::uint64_t>(GRAB_CHECK_TIME); ++frame) {
    status = grabber.perform_grab(world_with_neck_ball(0.0, 5.0, frame), tracker, actuator);  // always visible
    actuator.end_frame();
  }
  EXPECT_EQ(status, GrabStatus::Failed);
}

TEST(PerformGrab, NoGrabWhileAKickMotionRuns) {
  Grabber grabber;
  BallTracker tracker;
  Actuator actuator;
  ASSERT_EQ(actuator.kick(actuation::Kick::Release), actuation::KickVerdict::Started);
  actuator.end_frame();
  grabber.perform_grab(world_with_neck_ball(0.0, 5.0, 1), tracker, actuator);
  actuator.end_frame();
  EXPECT_EQ(grabber.grabbing_counter(), 0);
}

ApproachPhase approach(Grabber& grabber, BallTracker& tracker, const WorldModel& world, ActuatorOutput* out = nullptr) {
  Actuator actuator;
  const ApproachPhase phase = grabber.approach_ball(world, tracker, actuator);
  const ActuatorOutput o = actuator.end_frame();
  if (out) *out = o;
  return phase;
}

// Algorithm 3.3: the three phases by distance.
TEST(ApproachBall, PhasesByDistance) {
  {
    Grabber grabber;
    BallTracker tracker;
    ActuatorOutput out;
    EXPECT_EQ(approach(grabber, tracker, world_with_neck_ball(0.0, 40.0, 1), &out), ApproachPhase::TrackAndFindBall);
    EXPECT_GT(out.walk.forward, 0.0);  // walking to the far ball
  }
  {
    Grabber grabber;
    BallTracker tracker;
    ActuatorOutput out;
    const WorldModel world = world_with_neck_ball(0.0, 39.0, 1);
    EXPECT_EQ(approach(grabber, tracker, world, &out), ApproachPhase::WalkTowardsBall);
    EXPECT_GT(out.walk.forward, 0.0);
    // 3.2.4: the head is placed forward: the neck further down than plain tracking would put it.
    const ers7::HeadJoints plain = ers7::look_at_ground(world.ball.last_visual.local);
    EXPECT_NEAR(out.head.tilt_deg, plain.tilt_deg - kHeadForwardLeanDeg, 1e-9);
    EXPECT_NEAR(out.head.crane_deg, plain.crane_deg + kHeadForwardLeanDeg, 1e-9);
  }
  {
    Grabber grabber;
    BallTracker tracker;
    ActuatorOutput out;
    EXPECT_EQ(approach(grabber, tracker, world_with_neck_ball(5.0, 15.0, 1), &out), ApproachPhase::SideStep);
    // 3.2.2: sideways only (no turn), to the ball's side (it is to the right: negative left).
    EXPECT_EQ(out.walk.walk_type, actuation::WalkType::ShortStep);
    EXPECT_EQ(out.walk.cmd_type, actuation::kAllStepSizes);
    EXPECT_LT(out.walk.left, 0.0);
    EXPECT_EQ(out.walk.turn_ccw, 0.0);
  }
  {
    Grabber grabber;
    BallTracker tracker;
    ActuatorOutput out;
    EXPECT_EQ(approach(grabber, tracker, world_with_neck_ball(-8.0, 12.0, 1), &out), ApproachPhase::TurnToLineUp);
    EXPECT_GT(out.walk.turn_ccw, 0.0);  // ball on the left: turn left
    EXPECT_EQ(out.walk.left, 0.0);
    EXPECT_EQ(out.walk.forward, 0.0);
  }
}

TEST(ApproachBall, CloseNeedsARecentBall) {
  Grabber grabber;
  BallTracker tracker;
  // Within CLOSE_DISTANCE but lost for LOST_BALL_GPS frames: the far phase.
  EXPECT_EQ(approach(grabber, tracker, world_with_neck_ball(0.0, 30.0, 1, LOST_BALL_GPS)),
            ApproachPhase::TrackAndFindBall);
  EXPECT_EQ(approach(grabber, tracker, world_with_neck_ball(0.0, 30.0, 2, LOST_BALL_GPS - 1)),
            ApproachPhase::WalkTowardsBall);
}

// 3.2.6: each phase holds for 5 frames after its distance was last met.
TEST(ApproachBall, DistanceHysteresis) {
  Grabber grabber;
  BallTracker tracker;
  EXPECT_EQ(approach(grabber, tracker, world_with_neck_ball(0.0, 39.0, 100)), ApproachPhase::WalkTowardsBall);
  EXPECT_EQ(approach(grabber, tracker, world_with_neck_ball(0.0, 45.0, 104)), ApproachPhase::WalkTowardsBall);
  EXPECT_EQ(approach(grabber, tracker, world_with_neck_ball(0.0, 45.0, 105)), ApproachPhase::TrackAndFindBall);

  EXPECT_EQ(approach(grabber, tracker, world_with_neck_ball(0.0, 16.0, 200)), ApproachPhase::SideStep);
  EXPECT_EQ(approach(grabber, tracker, world_with_neck_ball(0.0, 25.0, 204)), ApproachPhase::SideStep);
  EXPECT_EQ(approach(grabber, tracker, world_with_neck_ball(0.0, 25.0, 205)), ApproachPhase::WalkTowardsBall);
}

TEST(ApproachBall, Names) {
  EXPECT_EQ(approach_phase_name(ApproachPhase::SideStep), "side step");
  EXPECT_EQ(grab_status_name(GrabStatus::Failed), "failed");
}

}  // namespace
}  // namespace fourlegs::skill
