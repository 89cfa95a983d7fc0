#include "fourlegs/world_sim/ball_handling.hpp"

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/frames.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace fourlegs::world_sim {
namespace {

using Action = BallHandlingOutput::Action;
using Event = BallHandlingOutput::Event;

// --- helpers -----------------------------------------------------------------------------------

// A ball at (ballX, ballY) from the grab origin of `pose` (the thesis's local ball position).
Eigen::Vector3d ball_at(const league::Pose& pose, double ball_x_cm, double ball_y_cm) {
  const league::Point p = league::local_to_global(pose, {ball_x_cm, ball_y_cm + kGrabOriginForwardCm});
  return {p.x_cm, p.y_cm, kBallRadiusCm};
}

BallHandlingInput input_for(const league::Pose& pose, double ball_x_cm, double ball_y_cm) {
  BallHandlingInput in;
  in.robot_pose = pose;
  in.ball_cm = ball_at(pose, ball_x_cm, ball_y_cm);
  in.head_actual = {0.0, 0.0, 0.0, 0.0};
  return in;
}

// The velocity in the robot frame (x right, y forward).
Eigen::Vector2d to_local(const league::Pose& pose, const Eigen::Vector3d& v_world) {
  const double h = league::deg_to_rad(pose.heading_deg);
  return {v_world.x() * std::sin(h) - v_world.y() * std::cos(h), v_world.x() * std::cos(h) + v_world.y() * std::sin(h)};
}

double relative_heading_of(const league::Pose& pose, const Eigen::Vector3d& v_world) {
  const Eigen::Vector2d l = to_local(pose, v_world);
  return league::local_heading_deg({l.x(), l.y()});
}

// Algorithm 3.2 GrabBall's head targets for gGrabbingCounter (reference-facts times, the code's
// GRAB_CHECK_TIME 11 would do as well: the closure happens in the second phase either way).
HeadJoints grab_ball_target(int gGrabbingCounter) {
  constexpr int GRAB_FORWARD_TIME = 7;
  constexpr int GRAB_CHECK_TIME = 15;
  constexpr int GRAB_COMPLETE_TIME = 25;
  if (gGrabbingCounter < GRAB_FORWARD_TIME) return {-25.0, 0.0, 30.0, 0.0};
  if (gGrabbingCounter < GRAB_CHECK_TIME) return {-45.0, 0.0, 50.0, 0.0};
  if (gGrabbingCounter < GRAB_COMPLETE_TIME) return {-50.0, 0.0, 40.0, 40.0};
  return {-45.0, 0.0, 50.0, 40.0};
}

// A head with joint speed limits (the physics' job; here 4 degrees per frame, 120 deg/s), so the
// actual angles lag the targets as on the robot (thesis 2.2.6).
double approach(double actual, double target, double max_step) {
  return actual + std::clamp(target - actual, -max_step, max_step);
}
void step_head(HeadJoints& actual, const HeadJoints& target) {
  constexpr double kStepDeg = 4.0;
  actual.tilt_deg = approach(actual.tilt_deg, target.tilt_deg, kStepDeg);
  actual.pan_deg = approach(actual.pan_deg, target.pan_deg, kStepDeg);
  actual.crane_deg = approach(actual.crane_deg, target.crane_deg, kStepDeg);
  actual.mouth_deg = target.mouth_deg;
}

struct GrabRun {
  bool held = false;
  bool knocked = false;
  int grab_counter = -1;  // gGrabbingCounter at the grab
  HeadJoints head_at_grab;
  BallHandlingOutput knock;
};

// Drives the actual head through Algorithm 3.2 frame by frame over the input's ball.
GrabRun run_grab(BallHandler& handler, BallHandlingInput in) {
  GrabRun run;
  in.head_actual = {-10.0, 0.0, 20.0, 0.0};  // tracking the close ball, head leaned forward (3.2.4)
  for (int counter = 1; counter <= 30; ++counter) {
    step_head(in.head_actual, grab_ball_target(counter));
    const BallHandlingOutput out = handler.update(in);
    if (out.event == Event::GrabSucceeded) {
      run.held = true;
      run.grab_counter = counter;
      run.head_at_grab = in.head_actual;
      EXPECT_EQ(out.action, Action::Hold);
      return run;
    }
    if (out.event == Event::GrabKnocked) {
      run.knocked = true;
      run.knock = out;
      EXPECT_EQ(out.action, Action::SetVelocity);
    }
  }
  return run;
}

double grab_rate(const BallHandlingInput& in, int trials, int* knocks = nullptr) {
  int held = 0;
  for (int seed = 0; seed < trials; ++seed) {
    BallHandler handler(static_cast<uint32_t>(seed));
    const GrabRun run = run_grab(handler, in);
    held += run.held ? 1 : 0;
    if (knocks != nullptr && run.knocked) ++*knocks;
  }
  return static_cast<double>(held) / trials;
}

const league::Pose kPose{100.0, 200.0, 90.0};

// Grabs a still ball under the chin, retrying seeds until it succeeds; leaves the head down.
BallHandlingInput grabbed(BallHandler& handler, const league::Pose& pose = kPose) {
  BallHandlingInput in = input_for(pose, 0.0, BALL_AGAINST_CHEST_DIST);
  in.head_actual = {-45.0, 0.0, 50.0, 40.0};
  for (int attempt = 0; attempt < 50 && !handler.holding(); ++attempt) {
    BallHandlingInput up = in;
    up.head_actual.tilt_deg = -10.0;  // re-arm
    handler.update(up);
    handler.update(in);
  }
  EXPECT_TRUE(handler.holding());
  return in;
}

// --- grab --------------------------------------------------------------------------------------

TEST(BallHandling, Algorithm32HeadSequenceGrabsStillBallInReach) {
  BallHandlingInput in = input_for(kPose, 0.0, 8.0);
  int held = 0;
  for (int seed = 0; seed < 200; ++seed) {
    BallHandler handler(static_cast<uint32_t>(seed));
    const GrabRun run = run_grab(handler, in);
    if (!run.held) continue;
    ++held;
    // Not in the first phase (tilt -25 / crane 30): only once the actual head is down.
    EXPECT_GE(run.grab_counter, 7);
    EXPECT_LT(run.head_at_grab.tilt_deg, kGrabClosedTiltDeg);
    EXPECT_GT(run.head_at_grab.crane_deg, kGrabClosedMinCraneDeg);
    EXPECT_TRUE(handler.holding());
    EXPECT_EQ(handler.holding_ms(), 0u);
    EXPECT_EQ(handler.grab_attempts(), 1u);
  }
  EXPECT_GT(held, 180);  // kGrabStillSuccessProbability 0.95
  EXPECT_LT(held, 200);  // but not certain
}

TEST(BallHandling, GrabFiredAtGrabDistWhileWalkingOntoTheBall) {
  // Algorithm 3.1/3.2 as played: the grab fires with the ball at GRAB_DIST and the robot walks on
  // at full speed (sGrab.py walks MAX_FORWARD while grabbing); the chest pushes the ball once it
  // touches it. By the time the actual head has come down the ball is in reach.
  int held = 0;
  for (int seed = 0; seed < 200; ++seed) {
    BallHandler handler(static_cast<uint32_t>(seed));
    league::Pose pose{181.5, 100.0, 90.0};
    const Eigen::Vector3d ball_start = ball_at(pose, 0.0, GRAB_DIST);
    Eigen::Vector3d ball = ball_start;
    HeadJoints head{-10.0, 0.0, 20.0, 0.0};
    constexpr double kWalkCmS = 40.6;  // reference-facts, the default walk's forward speed
    for (int counter = 1; counter <= 25 && !handler.holding(); ++counter) {
      step_head(head, grab_ball_target(counter));
      pose.y_cm += kWalkCmS * kFrameSeconds;
      BallHandlingInput in;
      in.robot_pose = pose;
      in.robot_velocity_cm_s = {0.0, kWalkCmS};
      in.head_actual = head;
      // Pushed by the chest: never closer than touching it, moving with the robot meanwhile.
      const double touching_y = pose.y_cm + kGrabOriginForwardCm + BALL_AGAINST_CHEST_DIST;
      const bool pushed = ball.y() <= touching_y;
      ball.y() = std::max(ball.y(), touching_y);
      in.ball_cm = ball;
      in.ball_velocity_cm_s = pushed ? Eigen::Vector3d(0.0, kWalkCmS, 0.0) : Eigen::Vector3d::Zero();
      handler.update(in);
    }
    held += handler.holding() ? 1 : 0;
  }
  EXPECT_GT(held, 180);
}

TEST(BallHandling, GrabsAcrossTheReachWindow) {
  constexpr double kInsideCm = 1e-6;  // the edges, less rounding of the frame transform
  for (double y : {kGrabReachMinForwardCm + kInsideCm, BALL_AGAINST_CHEST_DIST, 12.0, GRAB_DIST - kInsideCm}) {
    for (double x : {-kGrabReachMaxSideCm + kInsideCm, 0.0, kGrabReachMaxSideCm - kInsideCm}) {
      EXPECT_GT(grab_rate(input_for(kPose, x, y), 100), 0.85) << x << " " << y;
    }
  }
}

TEST(BallHandling, HeadHeldInFirstPhaseNeverGrabs) {
  BallHandler handler(1);
  BallHandlingInput in = input_for(kPose, 0.0, 8.0);
  in.head_actual = {-25.0, 0.0, 30.0, 0.0};
  for (int i = 0; i < 100; ++i) EXPECT_EQ(handler.update(in).action, Action::None);
  EXPECT_FALSE(handler.holding());
  EXPECT_EQ(handler.grab_attempts(), 0u);
}

TEST(BallHandling, TiltDownWithoutCraneUpIsNoGrab) {
  BallHandler handler(1);
  BallHandlingInput in = input_for(kPose, 0.0, 8.0);
  in.head_actual = {-50.0, 0.0, 0.0, 0.0};  // looking down at the feet, not Algorithm 3.2
  for (int i = 0; i < 30; ++i) handler.update(in);
  EXPECT_FALSE(handler.holding());
  in.head_actual = {-50.0, 40.0, 45.0, 0.0};  // panned to the side
  for (int i = 0; i < 30; ++i) handler.update(in);
  EXPECT_FALSE(handler.holding());
}

TEST(BallHandling, OneAttemptPerHeadClosure) {
  // A failed closure does not turn into a success by holding the head down: the head must come
  // back up (a new Algorithm 3.2) for the next try.
  BallHandler handler(3);
  BallHandlingInput in = input_for(kPose, 0.0, 30.0);  // out of reach
  in.head_actual = {-45.0, 0.0, 50.0, 0.0};
  handler.update(in);
  EXPECT_EQ(handler.grab_attempts(), 1u);
  in.ball_cm = ball_at(kPose, 0.0, 8.0);  // now in reach, head still down
  for (int i = 0; i < 30; ++i) handler.update(in);
  EXPECT_FALSE(handler.holding());
  EXPECT_EQ(handler.grab_attempts(), 1u);
  // Head up past kGrabRearmTiltDeg, then down again: a second attempt.
  in.head_actual.tilt_deg = -25.0;
  handler.update(in);
  in.head_actual.tilt_deg = -45.0;
  for (int i = 0; i < 5 && !handler.holding(); ++i) {
    handler.update(in);
  }
  EXPECT_EQ(handler.grab_attempts(), 2u);
}

TEST(BallHandling, GrabFailsTooFarAhead) {
  int knocks = 0;
  EXPECT_EQ(grab_rate(input_for(kPose, 0.0, GRAB_DIST + 2.0), 200, &knocks), 0.0);
  EXPECT_GT(knocks, 60);  // still under the head: knocked about 60% of the time
  knocks = 0;
  EXPECT_EQ(grab_rate(input_for(kPose, 0.0, 40.0), 200, &knocks), 0.0);
  EXPECT_EQ(knocks, 0);  // far beyond the head: untouched
}

TEST(BallHandling, GrabFailsTooFarToTheSide) {
  int knocks = 0;
  EXPECT_EQ(grab_rate(input_for(kPose, 7.0, 8.0), 200, &knocks), 0.0);
  EXPECT_GT(knocks, 80);
  EXPECT_LT(knocks, 160);
  knocks = 0;
  EXPECT_EQ(grab_rate(input_for(kPose, -20.0, 8.0), 200, &knocks), 0.0);
  EXPECT_EQ(knocks, 0);
}

TEST(BallHandling, GrabFailsBehindTheChestOrInTheAir) {
  EXPECT_EQ(grab_rate(input_for(kPose, 0.0, -10.0), 50), 0.0);
  BallHandlingInput in = input_for(kPose, 0.0, 8.0);
  in.ball_cm.z() = 20.0;
  EXPECT_EQ(grab_rate(in, 50), 0.0);
}

TEST(BallHandling, KnockedBallMovesAwayFromTheRobot) {
  for (double heading : {0.0, 90.0, 200.0, 315.0}) {
    const league::Pose pose{50.0, 60.0, heading};
    for (int seed = 0; seed < 100; ++seed) {
      BallHandler handler(static_cast<uint32_t>(seed));
      const GrabRun run = run_grab(handler, input_for(pose, 7.0, 10.0));
      if (!run.knocked) continue;
      const Eigen::Vector2d v = to_local(pose, run.knock.ball_velocity_cm_s);
      EXPECT_GT(v.x(), 0.0);  // the ball was to the right: knocked further right
      EXPECT_GE(v.norm(), kKnockMinSpeedCmS - 1e-9);
      EXPECT_LE(v.norm(), kKnockMaxSpeedCmS + 1e-9);
    }
  }
}

TEST(BallHandling, MovingBallIsHarderToGrab) {
  BallHandlingInput still = input_for(kPose, 0.0, 8.0);
  BallHandlingInput moving = still;
  moving.ball_velocity_cm_s = {40.0, 0.0, 0.0};  // world +x: across the robot facing +y
  BallHandlingInput fast = still;
  fast.ball_velocity_cm_s = {0.0, -120.0, 0.0};  // rolling hard into the robot
  const double still_rate = grab_rate(still, 400);
  const double moving_rate = grab_rate(moving, 400);
  const double fast_rate = grab_rate(fast, 400);
  EXPECT_GT(still_rate, 0.9);
  EXPECT_LT(moving_rate, still_rate - 0.25);
  EXPECT_LT(fast_rate, moving_rate + 0.05);
  EXPECT_LT(fast_rate, 0.6);
  // The formula itself: monotone in speed, the lateral component counts double.
  EXPECT_DOUBLE_EQ(grab_success_probability({0.0, 0.0}), kGrabStillSuccessProbability);
  EXPECT_GT(grab_success_probability({0.0, 30.0}), grab_success_probability({0.0, 60.0}));
  EXPECT_GT(grab_success_probability({0.0, 30.0}), grab_success_probability({30.0, 0.0}));
}

TEST(BallHandling, RobotWalkingIntoStillBallIsARelativeSpeed) {
  // Thesis 3.1.1: not slowing down for the grab risks knocking the ball.
  BallHandlingInput walking = input_for(kPose, 0.0, 8.0);
  walking.robot_velocity_cm_s = {0.0, 40.0};  // facing +y
  const double rate = grab_rate(walking, 400);
  EXPECT_GT(rate, 0.6);
  EXPECT_LT(rate, 0.88);
}

TEST(BallHandling, NoGrabOfABallAnotherRobotHolds) {
  BallHandlingInput in = input_for(kPose, 0.0, 8.0);
  in.ball_held_by_other = true;
  int knocks = 0;
  EXPECT_EQ(grab_rate(in, 50, &knocks), 0.0);
  EXPECT_EQ(knocks, 0);
}

// --- holding -----------------------------------------------------------------------------------

TEST(BallHandling, HeldBallMovesWithTheChin) {
  BallHandler handler(5);
  BallHandlingInput in = grabbed(handler);
  in.robot_velocity_cm_s = {0.0, 30.0};
  in.robot_turn_deg_s = 90.0;
  const BallHandlingOutput out = handler.update(in);
  EXPECT_EQ(out.action, Action::Hold);
  EXPECT_EQ(out.event, Event::Holding);
  EXPECT_DOUBLE_EQ(out.chin_offset_cm.x(), 0.0);
  EXPECT_DOUBLE_EQ(out.chin_offset_cm.y(), kHeldBallForwardCm);
  EXPECT_DOUBLE_EQ(out.chin_offset_cm.z(), kBallRadiusCm);
  // The chin point's velocity: the walk plus the turn sweeping it to the left (-x world here).
  EXPECT_NEAR(out.ball_velocity_cm_s.y(), 30.0, 1e-9);
  EXPECT_NEAR(out.ball_velocity_cm_s.x(), -league::deg_to_rad(90.0) * kHeldBallForwardCm, 1e-9);
}

TEST(BallHandling, HoldingMsCountsFramesAndResets) {
  BallHandler handler(7);
  BallHandlingInput in = grabbed(handler);
  EXPECT_EQ(handler.holding_ms(), 0u);
  uint32_t previous = 0;
  for (int frame = 1; frame <= 90; ++frame) {
    ASSERT_EQ(handler.update(in).action, Action::Hold);
    const uint32_t now = handler.holding_ms();
    EXPECT_GE(now - previous, 33u);
    EXPECT_LE(now - previous, 34u);
    previous = now;
  }
  EXPECT_EQ(handler.holding_ms(), 3000u);  // 90 frames = the referee's 3 s
  in.head_actual.tilt_deg = 0.0;
  EXPECT_EQ(handler.update(in).action, Action::Release);
  EXPECT_EQ(handler.holding_ms(), 0u);
  EXPECT_FALSE(handler.holding());
}

TEST(BallHandling, SlipsOnFastTurnsOnly) {
  int slipped_fast = 0;
  for (int seed = 0; seed < 100; ++seed) {
    BallHandler handler(static_cast<uint32_t>(seed));
    BallHandlingInput in = grabbed(handler);
    in.robot_turn_deg_s = 250.0;
    for (int frame = 0; frame < 100; ++frame) {
      const BallHandlingOutput out = handler.update(in);
      if (out.action == Action::Release) {
        EXPECT_EQ(out.event, Event::SlipTurn);
        // CCW turn: the ball keeps the chin's velocity and leaves on the outside of the turn,
        // to the robot's right of the chin's motion.
        const Eigen::Vector2d chin = robot_point_velocity_cm_s(in.robot_pose, in.robot_velocity_cm_s,
                                                               in.robot_turn_deg_s, {0.0, kHeldBallForwardCm});
        const Eigen::Vector3d relative = out.ball_velocity_cm_s - Eigen::Vector3d(chin.x(), chin.y(), 0.0);
        EXPECT_NEAR(to_local(in.robot_pose, relative).x(), kTurnSlipOutwardSpeedCmS, 1e-9);
        ++slipped_fast;
        break;
      }
    }
  }
  EXPECT_GT(slipped_fast, 80);  // 3% per frame over 100 frames: ~95%
  for (int seed = 0; seed < 20; ++seed) {
    BallHandler handler(static_cast<uint32_t>(seed));
    BallHandlingInput in = grabbed(handler);
    in.robot_turn_deg_s = -kGrabTurnSlipLimitDegS;  // the grab turn at the limit, clockwise
    for (int frame = 0; frame < 300; ++frame) ASSERT_EQ(handler.update(in).action, Action::Hold);
  }
}

TEST(BallHandling, GrabTurnAtFullSpeedSometimesLosesTheBall) {
  // A 180-degree turn at the grab dribble's 220 deg/s (26 frames): about 42% slip.
  int slipped = 0;
  for (int seed = 0; seed < 400; ++seed) {
    BallHandler handler(static_cast<uint32_t>(seed));
    BallHandlingInput in = grabbed(handler);
    in.robot_turn_deg_s = -220.0;
    for (int frame = 0; frame < 26; ++frame) {
      if (handler.update(in).event == Event::SlipTurn) {
        ++slipped;
        break;
      }
    }
  }
  EXPECT_GT(slipped, 120);
  EXPECT_LT(slipped, 220);
}

TEST(BallHandling, SlipsWhenPushed) {
  int slipped = 0;
  for (int seed = 0; seed < 50; ++seed) {
    BallHandler handler(static_cast<uint32_t>(seed));
    BallHandlingInput in = grabbed(handler);
    in.pushed = true;
    for (int frame = 0; frame < 300; ++frame) {
      const BallHandlingOutput out = handler.update(in);
      if (out.action == Action::Release) {
        EXPECT_EQ(out.event, Event::SlipPush);
        EXPECT_GT(to_local(in.robot_pose, out.ball_velocity_cm_s).y(), 0.0);  // out in front
        ++slipped;
        break;
      }
    }
  }
  EXPECT_EQ(slipped, 50);  // 2.5% per frame over 300 frames: 99.9%
  // One frame of contact rarely costs the ball.
  int one_frame = 0;
  for (int seed = 0; seed < 400; ++seed) {
    BallHandler handler(static_cast<uint32_t>(seed));
    BallHandlingInput in = grabbed(handler);
    in.pushed = true;
    one_frame += handler.update(in).action == Action::Release ? 1 : 0;
  }
  EXPECT_LT(one_frame, 30);
  // Not pushed: never.
  BallHandler handler(9);
  BallHandlingInput in = grabbed(handler);
  for (int frame = 0; frame < 300; ++frame) ASSERT_EQ(handler.update(in).action, Action::Hold);
}

TEST(BallHandling, DropsWhenTheHeadIsLifted) {
  BallHandler handler(11);
  BallHandlingInput in = grabbed(handler);
  in.head_actual.tilt_deg = -25.0;  // lower than the lift limit: still held
  EXPECT_EQ(handler.update(in).action, Action::Hold);
  in.head_actual.tilt_deg = -15.0;
  const BallHandlingOutput out = handler.update(in);
  EXPECT_EQ(out.action, Action::Release);
  EXPECT_EQ(out.event, Event::HeadLifted);
  EXPECT_FALSE(handler.holding());
  EXPECT_NEAR(to_local(in.robot_pose, out.ball_velocity_cm_s).y(), kHeadLiftDropSpeedCmS, 1e-9);
}

TEST(BallHandling, ReleasedWhenAnotherRobotHoldsOrTheBallIsGone) {
  {
    BallHandler handler(13);
    BallHandlingInput in = grabbed(handler);
    in.ball_held_by_other = true;
    EXPECT_EQ(handler.update(in).event, Event::HeldByOther);
    EXPECT_FALSE(handler.holding());
  }
  {
    BallHandler handler(13);
    BallHandlingInput in = grabbed(handler);
    in.ball_cm = {10.0, 10.0, kBallRadiusCm};  // the referee moved it to a throw-in point
    // Held for the settle frames (the ball is still drawn in), then let go.
    for (int frame = 0; frame < kHoldSettleFrames; ++frame) EXPECT_EQ(handler.update(in).action, Action::Hold);
    EXPECT_EQ(handler.update(in).event, Event::BallDisplaced);
    EXPECT_FALSE(handler.holding());
  }
}

TEST(BallHandling, RefereeTakesTheBallAndResets) {
  BallHandler handler(19);
  BallHandlingInput in = grabbed(handler);
  handler.ball_taken_away();
  EXPECT_FALSE(handler.holding());
  EXPECT_EQ(handler.holding_ms(), 0u);
  in.ball_cm = {10.0, 10.0, kBallRadiusCm};
  EXPECT_EQ(handler.update(in).action, Action::None);  // head still down: no new grab either
  in = grabbed(handler);
  in.kick_request = Kick::NubotForward;
  handler.update(in);
  EXPECT_EQ(handler.active_kick(), Kick::NubotForward);
  handler.reset();
  EXPECT_FALSE(handler.holding());
  EXPECT_EQ(handler.active_kick(), Kick::None);
  EXPECT_EQ(handler.kick_frames_left(), 0);
}

TEST(BallHandling, ReleaseLetsTheBallGoInFront) {
  for (double heading : {0.0, 90.0, 180.0, 250.0}) {
    const league::Pose pose{200.0, 300.0, heading};
    BallHandler handler(17);
    BallHandlingInput in = grabbed(handler, pose);
    in.kick_request = Kick::Release;
    const KickSpec& spec = kick_spec(Kick::Release);
    for (int frame = 1; frame <= spec.length_frames; ++frame) {
      const BallHandlingOutput out = handler.update(in);
      in.kick_request = Kick::None;
      if (frame < spec.strike_frame) {
        EXPECT_EQ(out.action, Action::Hold);
      } else if (frame == spec.strike_frame) {
        ASSERT_EQ(out.action, Action::Release);
        EXPECT_EQ(out.event, Event::Released);
        const double speed = out.ball_velocity_cm_s.head<2>().norm();
        EXPECT_GE(speed, spec.speed_cm_s * (1 - spec.speed_noise_fraction) - 1e-9);
        EXPECT_LE(speed, spec.speed_cm_s * (1 + spec.speed_noise_fraction) + 1e-9);
        EXPECT_LE(std::abs(relative_heading_of(pose, out.ball_velocity_cm_s)), spec.direction_noise_deg + 1e-9);
      } else {
        EXPECT_EQ(out.action, Action::None);
      }
    }
    EXPECT_FALSE(handler.holding());
    EXPECT_EQ(handler.active_kick(), Kick::None);
  }
}

TEST(BallHandling, ReleaseWithNothingHeldDoesNothing) {
  BallHandler handler(1);
  BallHandlingInput in = input_for(kPose, 0.0, 8.0);  // a free ball under the chin
  in.kick_request = Kick::Release;
  for (int frame = 0; frame < 90; ++frame) {
    EXPECT_EQ(handler.update(in).action, Action::None);
    in.kick_request = Kick::None;
  }
}

// --- kicks -------------------------------------------------------------------------------------

const std::vector<Kick> kAllKicks{Kick::PawKick,      Kick::UpennLeft, Kick::UpennRight, Kick::HeadTap,
                                  Kick::NubotForward, Kick::SoftTap,   Kick::GapKick,    Kick::Release};

TEST(BallHandling, KickLengthsFromReferenceFacts) {
  EXPECT_EQ(kick_spec(Kick::HeadTap).length_frames, 28);
  EXPECT_EQ(kick_spec(Kick::NubotForward).length_frames, 24);
  EXPECT_EQ(kick_spec(Kick::SoftTap).length_frames, 22);
  EXPECT_EQ(kick_spec(Kick::UpennLeft).length_frames, 15);
  EXPECT_EQ(kick_spec(Kick::UpennRight).length_frames, 15);
  EXPECT_EQ(kick_spec(Kick::Release).length_frames, 90);
  EXPECT_EQ(kick_spec(Kick::PawKick).length_frames, 11);
  EXPECT_EQ(kick_spec(Kick::GapKick).length_frames, 20);
  EXPECT_EQ(kick_spec(Kick::None).length_frames, 0);
  for (Kick kick : kAllKicks) {
    const KickSpec& spec = kick_spec(kick);
    EXPECT_EQ(spec.kick, kick);
    EXPECT_GE(spec.strike_frame, 1);
    EXPECT_LE(spec.strike_frame, spec.length_frames);
  }
}

TEST(BallHandling, KickMotionRunsItsLengthAndIsBusy) {
  for (Kick kick : kAllKicks) {
    BallHandler handler(1);
    BallHandlingInput in = input_for(kPose, 0.0, 60.0);  // no ball near
    in.kick_request = kick;
    const BallHandlingOutput first = handler.update(in);
    EXPECT_TRUE(first.kick_started);
    EXPECT_EQ(handler.active_kick(), kick);
    const int length = kick_spec(kick).length_frames;
    EXPECT_EQ(handler.kick_frames_left(), length - 1);
    int updates = 1;
    in.kick_request = Kick::SoftTap;  // requested every frame: ignored while busy
    while (handler.active_kick() != Kick::None) {
      const BallHandlingOutput out = handler.update(in);
      ++updates;
      if (handler.active_kick() != Kick::None || updates < length) {
        EXPECT_TRUE(out.kick_rejected) << kick_spec(kick).name;
      }
      ASSERT_LE(updates, length);
    }
    EXPECT_EQ(updates, length) << kick_spec(kick).name;
    EXPECT_EQ(handler.kick_frames_left(), 0);
    EXPECT_EQ(handler.kicks_rejected(), static_cast<uint64_t>(length - 1));
    // Free again: the next request starts a kick.
    EXPECT_TRUE(handler.update(in).kick_started);
  }
}

// Where each kick's strike region is (its middle).
Eigen::Vector2d region_centre(const KickSpec& spec) {
  return {(spec.min_x_cm + spec.max_x_cm) / 2.0, (spec.min_y_cm + spec.max_y_cm) / 2.0};
}

struct Strike {
  int frame = 0;
  BallHandlingOutput out;
};

// Runs the kick to its end over a still ball; returns the frame (1-based) it acted on the ball.
std::vector<Strike> run_kick(BallHandler& handler, BallHandlingInput in, Kick kick) {
  std::vector<Strike> strikes;
  in.kick_request = kick;
  for (int frame = 1; frame <= kick_spec(kick).length_frames; ++frame) {
    const BallHandlingOutput out = handler.update(in);
    in.kick_request = Kick::None;
    if (out.action == Action::SetVelocity || out.action == Action::Release) strikes.push_back({frame, out});
  }
  return strikes;
}

void expect_in_band(const KickSpec& spec, const league::Pose& pose, const BallHandlingOutput& out) {
  const double speed = out.ball_velocity_cm_s.head<2>().norm();
  EXPECT_GE(speed, spec.speed_cm_s * (1 - spec.speed_noise_fraction) - 1e-9) << spec.name;
  EXPECT_LE(speed, spec.speed_cm_s * (1 + spec.speed_noise_fraction) + 1e-9) << spec.name;
  const double error =
      league::normaliseAngle_180(relative_heading_of(pose, out.ball_velocity_cm_s) - spec.direction_deg);
  EXPECT_LE(std::abs(error), spec.direction_noise_deg + 1e-9) << spec.name;
}

TEST(BallHandling, EachKickStrikesAFreeBallInItsRegionAtItsStrikeFrame) {
  for (Kick kick : kAllKicks) {
    const KickSpec& spec = kick_spec(kick);
    if (!spec.strikes_free_ball) continue;
    for (double heading : {0.0, 90.0, 135.0, 270.0}) {
      const league::Pose pose{150.0, 250.0, heading};
      for (int seed = 0; seed < 20; ++seed) {
        BallHandler handler(static_cast<uint32_t>(seed));
        const Eigen::Vector2d c = region_centre(spec);
        const std::vector<Strike> strikes = run_kick(handler, input_for(pose, c.x(), c.y()), kick);
        ASSERT_EQ(strikes.size(), 1u) << spec.name;
        EXPECT_EQ(strikes[0].frame, spec.strike_frame) << spec.name;
        EXPECT_EQ(strikes[0].out.action, Action::SetVelocity);
        EXPECT_EQ(strikes[0].out.event, Event::Kicked);
        expect_in_band(spec, pose, strikes[0].out);
      }
    }
  }
}

TEST(BallHandling, TheRealityGapsKickVariabilitySpreadsTheShotsAndLeavesTheIdealStreamAlone) {
  // The head tap's own spread is 0 +- 5 degrees; the reality gap's 8-degree normal spread on top
  // sends about a third of the shots beyond it (the misses of Tables 4.1 and 4.2). Off, the
  // same seeds give exactly the catalogue's kicks.
  const KickSpec& spec = kick_spec(Kick::HeadTap);
  const Eigen::Vector2d c = region_centre(spec);
  KickGap spread;
  spread.direction_sd_deg = 8.0;
  spread.speed_sd_fraction = 0.15;
  int beyond_catalogue = 0;
  double sum_sq_deg = 0.0;
  constexpr int kShots = 400;
  for (int seed = 0; seed < kShots; ++seed) {
    BallHandler ideal(static_cast<uint32_t>(seed));
    BallHandler off(static_cast<uint32_t>(seed), KickGap{});
    const auto a = run_kick(ideal, input_for(kPose, c.x(), c.y()), Kick::HeadTap);
    const auto b = run_kick(off, input_for(kPose, c.x(), c.y()), Kick::HeadTap);
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(a[0].out.ball_velocity_cm_s, b[0].out.ball_velocity_cm_s);
    BallHandler spread_handler(static_cast<uint32_t>(seed), spread);
    const auto s = run_kick(spread_handler, input_for(kPose, c.x(), c.y()), Kick::HeadTap);
    ASSERT_EQ(s.size(), 1u);
    const double error = league::normaliseAngle_180(relative_heading_of(kPose, s[0].out.ball_velocity_cm_s));
    sum_sq_deg += error * error;
    if (std::abs(error) > spec.direction_noise_deg) ++beyond_catalogue;
    EXPECT_GT(s[0].out.ball_velocity_cm_s.head<2>().norm(), 0.0);
  }
  // Uniform 5 (sd 2.9) and normal 8 together: sd about 8.5 degrees.
  const double sd_deg = std::sqrt(sum_sq_deg / kShots);
  EXPECT_GT(sd_deg, 7.0);
  EXPECT_LT(sd_deg, 10.5);
  EXPECT_GT(beyond_catalogue, kShots / 4);
}

TEST(BallHandling, KicksMissABallOutsideTheirRegion) {
  for (Kick kick : kAllKicks) {
    const KickSpec& spec = kick_spec(kick);
    for (const Eigen::Vector2d& where :
         {Eigen::Vector2d(0.0, 40.0), Eigen::Vector2d(spec.max_x_cm + 3.0, 8.0), Eigen::Vector2d(0.0, -15.0)}) {
      BallHandler handler(1);
      EXPECT_TRUE(run_kick(handler, input_for(kPose, where.x(), where.y()), kick).empty()) << spec.name;
    }
  }
  // The paw kick does not reach a ball between the paws, the chin kicks not one before a paw.
  BallHandler paw(1);
  EXPECT_TRUE(run_kick(paw, input_for(kPose, 0.0, 6.0), Kick::PawKick).empty());
  BallHandler tap(1);
  EXPECT_TRUE(run_kick(tap, input_for(kPose, 8.0, 6.0), Kick::HeadTap).empty());
}

TEST(BallHandling, KickDoesNotMoveABallAnotherRobotHolds) {
  BallHandler handler(1);
  BallHandlingInput in = input_for(kPose, 0.0, 8.0);
  in.ball_held_by_other = true;
  EXPECT_TRUE(run_kick(handler, in, Kick::NubotForward).empty());
}

TEST(BallHandling, KicksFromAGrabReleaseTheBall) {
  for (Kick kick : kAllKicks) {
    const KickSpec& spec = kick_spec(kick);
    BallHandler handler(21);
    const BallHandlingInput in = grabbed(handler);
    const std::vector<Strike> strikes = run_kick(handler, in, kick);
    if (!spec.strikes_held_ball) {
      // The paw kick does not reach the ball between the paws: still held.
      EXPECT_TRUE(strikes.empty()) << spec.name;
      EXPECT_TRUE(handler.holding()) << spec.name;
      continue;
    }
    ASSERT_EQ(strikes.size(), 1u) << spec.name;
    EXPECT_EQ(strikes[0].frame, spec.strike_frame) << spec.name;
    EXPECT_EQ(strikes[0].out.action, Action::Release) << spec.name;
    EXPECT_FALSE(handler.holding());
    expect_in_band(spec, in.robot_pose, strikes[0].out);
  }
}

TEST(BallHandling, UpennSwipesTurnTheBallAsTheThesisSelectsThem) {
  // Algorithms 4.8 and 5.2-5.10 choose UPENN_RIGHT for a target on the robot's left and
  // UPENN_LEFT for one on its right, about 50 degrees off the heading.
  for (double heading : {0.0, 45.0, 90.0, 180.0, 270.0, 330.0}) {
    const league::Pose pose{181.5, 271.0, heading};
    const Eigen::Vector2d left_of_robot = robot_to_world_vector(pose, {-1.0, 0.0});
    for (int seed = 0; seed < 10; ++seed) {
      BallHandler right(static_cast<uint32_t>(seed));
      const auto r = run_kick(right, input_for(pose, 0.0, 8.0), Kick::UpennRight);
      ASSERT_EQ(r.size(), 1u);
      EXPECT_GT(r[0].out.ball_velocity_cm_s.head<2>().dot(left_of_robot), 0.0) << heading;
      EXPECT_NEAR(relative_heading_of(pose, r[0].out.ball_velocity_cm_s), 50.0, 8.0 + 1e-9);
      BallHandler left(static_cast<uint32_t>(seed));
      const auto l = run_kick(left, input_for(pose, 0.0, 8.0), Kick::UpennLeft);
      ASSERT_EQ(l.size(), 1u);
      EXPECT_LT(l[0].out.ball_velocity_cm_s.head<2>().dot(left_of_robot), 0.0) << heading;
      EXPECT_NEAR(relative_heading_of(pose, l[0].out.ball_velocity_cm_s), -50.0, 8.0 + 1e-9);
    }
  }
}

TEST(BallHandling, StrongAndGentleKicks) {
  EXPECT_GT(kick_spec(Kick::NubotForward).speed_cm_s, kick_spec(Kick::GapKick).speed_cm_s);
  EXPECT_GT(kick_spec(Kick::GapKick).speed_cm_s, kick_spec(Kick::HeadTap).speed_cm_s);
  EXPECT_LT(kick_spec(Kick::SoftTap).speed_cm_s, kick_spec(Kick::PawKick).speed_cm_s);
  for (Kick kick : {Kick::PawKick, Kick::HeadTap, Kick::NubotForward, Kick::SoftTap, Kick::GapKick, Kick::Release}) {
    EXPECT_EQ(kick_spec(kick).direction_deg, 0.0) << kick_spec(kick).name;
  }
}

TEST(BallHandling, PawKickWhileWalkingAddsTheWalk) {
  BallHandler handler(4);
  BallHandlingInput in = input_for(kPose, 7.0, 6.0);  // before the right paw
  in.robot_velocity_cm_s = {0.0, 40.0};               // walking forward (+y)
  const auto strikes = run_kick(handler, in, Kick::PawKick);
  ASSERT_EQ(strikes.size(), 1u);
  const Eigen::Vector2d relative = strikes[0].out.ball_velocity_cm_s.head<2>() - in.robot_velocity_cm_s;
  const KickSpec& spec = kick_spec(Kick::PawKick);
  EXPECT_GE(relative.norm(), spec.speed_cm_s * (1 - spec.speed_noise_fraction) - 1e-9);
  EXPECT_LE(relative.norm(), spec.speed_cm_s * (1 + spec.speed_noise_fraction) + 1e-9);
}

TEST(BallHandling, NoGrabWhileAKickRuns) {
  BallHandler handler(1);
  BallHandlingInput in = input_for(kPose, 0.0, 8.0);
  in.kick_request = Kick::Release;  // nothing held: the motion runs for 90 frames
  in.head_actual = {-45.0, 0.0, 50.0, 0.0};
  for (int frame = 0; frame < 90; ++frame) {
    handler.update(in);
    in.kick_request = Kick::None;
  }
  EXPECT_FALSE(handler.holding());
  EXPECT_EQ(handler.grab_attempts(), 0u);
}

// --- determinism and bad input -----------------------------------------------------------------

std::vector<BallHandlingOutput> scripted_game(uint32_t seed) {
  BallHandler handler(seed);
  std::vector<BallHandlingOutput> outs;
  BallHandlingInput in = input_for(kPose, 1.0, 9.0);
  in.ball_velocity_cm_s = {10.0, -5.0, 0.0};
  for (int round = 0; round < 20; ++round) {
    for (int counter = 1; counter <= 26; ++counter) {
      in.head_actual = grab_ball_target(counter);
      outs.push_back(handler.update(in));
    }
    in.robot_turn_deg_s = 230.0;
    in.pushed = round % 2 == 0;
    for (int frame = 0; frame < 20; ++frame) outs.push_back(handler.update(in));
    in.robot_turn_deg_s = 0.0;
    in.pushed = false;
    in.kick_request = round % 3 == 0 ? Kick::NubotForward : Kick::UpennLeft;
    for (int frame = 0; frame < 30; ++frame) {
      outs.push_back(handler.update(in));
      in.kick_request = Kick::None;
    }
    in.head_actual = {0.0, 0.0, 0.0, 0.0};
    outs.push_back(handler.update(in));
  }
  return outs;
}

bool same(const BallHandlingOutput& a, const BallHandlingOutput& b) {
  return a.action == b.action && a.event == b.event && a.chin_offset_cm == b.chin_offset_cm &&
         a.ball_velocity_cm_s == b.ball_velocity_cm_s && a.reason == b.reason;
}

TEST(BallHandling, DeterministicForASeed) {
  const auto a = scripted_game(42);
  const auto b = scripted_game(42);
  const auto c = scripted_game(43);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(same(a[i], b[i])) << i;
    differs = differs || !same(a[i], c[i]);
  }
  EXPECT_TRUE(differs);
}

TEST(BallHandling, InvalidInputIsCountedAndIgnored) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  BallHandler handler(1);
  BallHandlingInput in = grabbed(handler);
  in.kick_request = Kick::HeadTap;
  handler.update(in);
  const int left = handler.kick_frames_left();
  std::vector<BallHandlingInput> bad(8, in);
  bad[0].robot_pose.x_cm = nan;
  bad[1].robot_pose.heading_deg = inf;
  bad[2].robot_velocity_cm_s.x() = nan;
  bad[3].robot_turn_deg_s = nan;
  bad[4].head_actual.tilt_deg = nan;
  bad[5].ball_cm.z() = nan;
  bad[6].ball_velocity_cm_s.y() = -inf;
  bad[7].kick_request = static_cast<Kick>(200);
  for (const auto& b : bad) {
    const BallHandlingOutput out = handler.update(b);
    EXPECT_EQ(out.action, Action::None);
    EXPECT_EQ(out.event, Event::InvalidInput);
  }
  EXPECT_EQ(handler.invalid_inputs(), bad.size());
  EXPECT_EQ(handler.kick_frames_left(), left);  // the motion did not advance
  EXPECT_TRUE(handler.holding());
  EXPECT_EQ(handler.kicks_rejected(), 0u);
}

TEST(BallHandling, RobotFrameHelpersAgreeWithLeagueFrames) {
  for (double heading : {0.0, 33.0, 90.0, 200.0}) {
    const league::Pose pose{10.0, 20.0, heading};
    const Eigen::Vector2d v = robot_to_world_vector(pose, {3.0, 4.0});
    const league::Point p = league::local_to_global(pose, {3.0, 4.0});
    EXPECT_NEAR(v.x(), p.x_cm - pose.x_cm, 1e-9);
    EXPECT_NEAR(v.y(), p.y_cm - pose.y_cm, 1e-9);
  }
  EXPECT_NEAR(kHeldBallForwardCm, kChestFrontForwardCm + kBallRadiusCm, 1e-12);
}

}  // namespace
}  // namespace fourlegs::world_sim
