// The walk engine model: thesis 3.2.1 (half-step latching, short step walk) and 3.2.3 (the
// walk command interface), with the speed limits of reference-facts "Walk types".

#include <fourlegs/world_sim/walk_model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fourlegs::world_sim {
namespace {

WalkRequest speeds(double forward, double left, double turn, WalkType walk_type = WalkType::SkellipticalFast) {
  WalkRequest request;
  request.forward = forward;
  request.left = left;
  request.turn_ccw = turn;
  request.cmd_type = "sss";
  request.walk_type = static_cast<int>(walk_type);
  return request;
}

struct Limits {
  WalkType walk_type;
  double forward, back, left, right, ccw, cw;
};

class WalkLimitsTest : public ::testing::TestWithParam<Limits> {};

TEST_P(WalkLimitsTest, ReachesAndDoesNotExceedEachMaximum) {
  const Limits l = GetParam();
  const auto velocity = [&](double f, double s, double t) {
    return convert_walk_request(speeds(f, s, t, l.walk_type)).target.velocity;
  };
  // Exactly the maximum is accepted as given.
  EXPECT_DOUBLE_EQ(velocity(l.forward, 0, 0).forward_cm_s, l.forward);
  EXPECT_EQ(convert_walk_request(speeds(l.forward, 0, 0, l.walk_type)).verdict, CommandVerdict::Accepted);
  // Beyond it is clamped to it, in every direction.
  EXPECT_DOUBLE_EQ(velocity(500, 0, 0).forward_cm_s, l.forward);
  EXPECT_DOUBLE_EQ(velocity(-500, 0, 0).forward_cm_s, -l.back);
  EXPECT_DOUBLE_EQ(velocity(0, 500, 0).left_cm_s, l.left);
  EXPECT_DOUBLE_EQ(velocity(0, -500, 0).left_cm_s, -l.right);
  EXPECT_DOUBLE_EQ(velocity(0, 0, 1000).turn_ccw_deg_s, l.ccw);
  EXPECT_DOUBLE_EQ(velocity(0, 0, -1000).turn_ccw_deg_s, -l.cw);
  EXPECT_EQ(convert_walk_request(speeds(500, 0, 0, l.walk_type)).verdict, CommandVerdict::Clamped);
  EXPECT_EQ(convert_walk_request(speeds(l.forward, 0, 0, l.walk_type)).target.walk_type, l.walk_type);
}

INSTANTIATE_TEST_SUITE_P(ReferenceFacts, WalkLimitsTest,
                         ::testing::Values(Limits{WalkType::SkellipticalFast, 40.6, 29.0, 19.9, 19.5, 212, 221},
                                           Limits{WalkType::GrabDribble, 33.2, 0.0, 21.2, 22.3, 209, 222},
                                           Limits{WalkType::ShortStep, 40.6, 29.0, 19.9, 19.5, 212, 221}));

TEST(WalkModel, TurningWhileWalkingFastIsLimitedTo85DegS) {
  const WalkVelocity v = convert_walk_request(speeds(40.6, 0, 200)).target.velocity;
  EXPECT_DOUBLE_EQ(v.turn_ccw_deg_s, kTurnWhileWalkingFastDegS);
  const WalkVelocity back = convert_walk_request(speeds(-29.0, 0, -200)).target.velocity;
  EXPECT_DOUBLE_EQ(back.turn_ccw_deg_s, -kTurnWhileWalkingFastDegS);
  // Standing, the full turn speed is available.
  EXPECT_DOUBLE_EQ(convert_walk_request(speeds(0, 0, 200)).target.velocity.turn_ccw_deg_s, 200.0);
}

TEST(WalkModel, StepSizesArePerFullStepOfPeriodTimes16Ms) {
  WalkRequest request;
  request.forward = 7.04;  // cm per full step
  request.left = 3.0;
  request.turn_ccw = 10.0;  // deg per full step
  request.cmd_type = "ddd";
  // Skelliptical: period 22 -> full step 352 ms.
  WalkVelocity v = convert_walk_request(request).target.velocity;
  EXPECT_NEAR(v.forward_cm_s, 7.04 / 0.352, 1e-9);
  EXPECT_NEAR(v.left_cm_s, 3.0 / 0.352, 1e-9);
  EXPECT_NEAR(v.turn_ccw_deg_s, 10.0 / 0.352, 1e-9);
  // Grab dribble: period 18 -> 288 ms.
  request.walk_type = static_cast<int>(WalkType::GrabDribble);
  v = convert_walk_request(request).target.velocity;
  EXPECT_NEAR(v.forward_cm_s, 7.04 / 0.288, 1e-9);
  // The default "ssd": forward and left are speeds, turn a step size.
  request = WalkRequest{};
  request.forward = 20;
  request.turn_ccw = 10;
  v = convert_walk_request(request).target.velocity;
  EXPECT_DOUBLE_EQ(v.forward_cm_s, 20);
  EXPECT_NEAR(v.turn_ccw_deg_s, 10.0 / 0.352, 1e-9);
}

TEST(WalkModel, PeriodsAndHalfSteps) {
  EXPECT_NEAR(walk_type_parameters(WalkType::SkellipticalFast).half_step_s(), 0.176, 1e-12);
  EXPECT_NEAR(walk_type_parameters(WalkType::GrabDribble).half_step_s(), 0.144, 1e-12);
  EXPECT_NEAR(walk_type_parameters(WalkType::ShortStep).half_step_s(), 0.088, 1e-12);
  EXPECT_NEAR(walk_type_parameters(WalkType::SkellipticalFast).full_step_s(), 0.352, 1e-12);
}

TEST(WalkModel, NonFiniteAndMalformedCommandsAreRejectedAndCounted) {
  WalkModel walk;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  walk.command(speeds(nan, 0, 0));
  walk.command(speeds(0, inf, 0));
  walk.command(speeds(0, 0, -inf));
  WalkRequest bad_type = speeds(10, 0, 0);
  bad_type.cmd_type = "sx";
  walk.command(bad_type);
  WalkRequest bad_walk = speeds(10, 0, 0);
  bad_walk.walk_type = 7;
  walk.command(bad_walk);
  EXPECT_EQ(walk.rejected_commands(), 5u);
  EXPECT_EQ(walk.clamped_commands(), 0u);
  walk.command(speeds(1e300, 0, 0));
  walk.command(speeds(-1e12, 1e12, 1e12));
  EXPECT_EQ(walk.clamped_commands(), 2u);
  // A rejected command stands the robot still.
  walk.command(speeds(nan, 0, 0));
  walk.advance(0.2);
  EXPECT_EQ(walk.active().velocity, WalkVelocity{});
}

TEST(WalkModel, CommandsTakeEffectOnlyAtHalfStepBoundaries) {
  WalkModel walk;
  const double dt = 1.0 / 180.0;  // a physics substep
  walk.command(speeds(30, 0, 0));
  double t = 0;
  while (walk.active().velocity.forward_cm_s == 0) {
    walk.advance(dt);
    t += dt;
    ASSERT_LT(t, 1.0);
  }
  EXPECT_NEAR(t, 0.176, dt);
  EXPECT_EQ(walk.half_steps_completed(), 1u);
  // A new command in the middle of a half step waits for its end.
  walk.advance(0.05);
  walk.command(speeds(10, 0, 0));
  walk.advance(0.1);
  EXPECT_DOUBLE_EQ(walk.active().velocity.forward_cm_s, 30);
  walk.advance(0.03);
  EXPECT_DOUBLE_EQ(walk.active().velocity.forward_cm_s, 10);
  // Only the newest pending command is latched.
  walk.command(speeds(20, 0, 0));
  walk.command(speeds(25, 0, 0));
  walk.advance(0.176);
  EXPECT_DOUBLE_EQ(walk.active().velocity.forward_cm_s, 25);
}

TEST(WalkModel, ShortStepWalkAnswersSooner) {
  // Worst-case latency of a change = one half step of the active walk (thesis 3.2.1).
  const auto latency_s = [](WalkType walk_type) {
    WalkModel walk;
    walk.command(speeds(0, 0, 0, walk_type));
    walk.advance(0.2);                                                       // now walking with walk_type
    walk.advance(walk.half_step_s() - walk.time_into_half_step_s() + 1e-6);  // just past a boundary
    walk.command(speeds(20, 0, 0, walk_type));
    double t = 0;
    while (walk.active().velocity.forward_cm_s == 0) {
      walk.advance(0.001);
      t += 0.001;
    }
    return t;
  };
  EXPECT_NEAR(latency_s(WalkType::SkellipticalFast), 0.176, 0.002);
  EXPECT_NEAR(latency_s(WalkType::ShortStep), 0.088, 0.002);
  EXPECT_NEAR(latency_s(WalkType::GrabDribble), 0.144, 0.002);
}

TEST(WalkModel, EmptyCmdTypeIsTheDefaultSsd) {
  WalkRequest request;
  request.cmd_type.clear();
  request.forward = 20;
  request.turn_ccw = 3.52;
  const ConvertedWalk converted = convert_walk_request(request);
  EXPECT_EQ(converted.verdict, CommandVerdict::Accepted);
  EXPECT_NEAR(converted.target.velocity.turn_ccw_deg_s, 10.0, 1e-9);
}

}  // namespace
}  // namespace fourlegs::world_sim
