// The ODE physics core: walking, pushing, the ball on the carpet and in the goals, sensors,
// the referee's controls, the ball-handling seam and determinism.

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/world_sim/ball_handling.hpp>
#include <fourlegs/world_sim/physics.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace fourlegs::world_sim {
namespace {

constexpr double kCentreX = league::kFieldCentre.x_cm;
constexpr double kCentreY = league::kFieldCentre.y_cm;

WalkRequest walk_speed(double forward, double left = 0, double turn = 0, WalkType type = WalkType::SkellipticalFast) {
  WalkRequest request;
  request.forward = forward;
  request.left = left;
  request.turn_ccw = turn;
  request.cmd_type = "sss";
  request.walk_type = static_cast<int>(type);
  return request;
}

// All robots off the field but the given ones, so tests see only what they set up.
void clear_field_except(Physics& physics, std::initializer_list<int> keep) {
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    if (std::find(keep.begin(), keep.end(), slot) == keep.end()) physics.remove_robot(slot);
  }
}

void run_frames(Physics& physics, int frames) {
  for (int i = 0; i < frames; ++i) physics.step_frame();
}

TEST(Physics, KickoffPutsEveryoneInTheirOwnHalfAndTheBallInTheCentre) {
  Physics physics(1);
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const RobotState robot = physics.robot(slot);
    EXPECT_TRUE(robot.on_field);
    if (team_of_slot(slot) == 0) {
      EXPECT_LT(robot.pose.y_cm, kCentreY) << slot;
      EXPECT_NEAR(robot.pose.heading_deg, 90, 1e-9);
    } else {
      EXPECT_GT(robot.pose.y_cm, kCentreY) << slot;
      EXPECT_NEAR(robot.pose.heading_deg, 270, 1e-9);
    }
  }
  EXPECT_NEAR(physics.ball_position_cm().x(), kCentreX, 1e-9);
  EXPECT_NEAR(physics.ball_position_cm().y(), kCentreY, 1e-9);
  EXPECT_FALSE(physics.last_touch());
  // Everyone stands still: after a second nothing has moved.
  run_frames(physics, 30);
  EXPECT_NEAR(physics.robot(1).pose.y_cm, kickoff_pose(league::Team::Blue, 2, true).y_cm, 1e-6);
  EXPECT_NEAR(physics.ball_position_cm().z(), league::kBallRadiusCm, 0.1);
  EXPECT_TRUE(physics.contacts().empty());
}

TEST(Physics, WalkingForwardThreeSecondsCoversTheExpectedDistance) {
  Physics physics(2);
  clear_field_except(physics, {0});
  physics.place_robot(0, {100, 100, 90});
  for (int frame = 0; frame < 90; ++frame) {
    physics.set_walk(0, walk_speed(40.6));
    physics.step_frame();
  }
  const RobotState robot = physics.robot(0);
  // 40.6 cm/s x 3 s = 121.8 cm, less the wait for the first half-step boundary (<= 176 ms)
  // and the legs' 0.1 s response.
  const double distance = robot.pose.y_cm - 100;
  std::printf("walked %.1f cm in 3 s\n", distance);
  EXPECT_GT(distance, 105);
  EXPECT_LE(distance, 121.8);
  EXPECT_NEAR(robot.pose.x_cm, 100, 0.5);
  EXPECT_NEAR(robot.velocity_cm_s.y(), 40.6, 0.5);
  EXPECT_NEAR(robot.odometry_since_last_frame.forward_cm, 40.6 / 30, 0.6);
  EXPECT_LT(robot.rear_leg_effort, 0.1);
}

TEST(Physics, AWalkCommandWaitsForTheHalfStepBoundary) {
  Physics physics(21);
  clear_field_except(physics, {0});
  physics.place_robot(0, {100, 100, 90});  // a placed robot starts a half step
  physics.set_walk(0, walk_speed(40.6));
  run_frames(physics, 5);  // 167 ms < 176 ms: still standing
  EXPECT_EQ(physics.robot(0).velocity_cm_s.norm(), 0.0);
  physics.step_frame();
  EXPECT_GT(physics.robot(0).velocity_cm_s.y(), 0.5);

  // In the short step walk (thesis 3.2.1) a change waits at most 88 ms, under 3 frames.
  physics.place_robot(0, {100, 100, 90});
  physics.set_walk(0, walk_speed(0, 0, 0, WalkType::ShortStep));
  run_frames(physics, 6);  // the short step walk is active from 176 ms
  int worst_frames = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const double speed = trial % 2 == 0 ? 30.0 : 0.0;
    physics.set_walk(0, walk_speed(speed, 0, 0, WalkType::ShortStep));
    int frames = 0;
    do {
      physics.step_frame();
      ++frames;
    } while (std::abs(physics.robot(0).velocity_cm_s.y() - speed) > 25 && frames < 30);
    worst_frames = std::max(worst_frames, frames);
    run_frames(physics, trial + 1);  // vary the phase at which the next command arrives
  }
  EXPECT_LE(worst_frames, 4);  // <= 88 ms latch plus the legs' response
}

TEST(Physics, TurningAndSideSteppingFollowTheCommand) {
  Physics physics(3);
  clear_field_except(physics, {2});
  physics.place_robot(2, {100, 100, 0});
  for (int frame = 0; frame < 60; ++frame) {
    physics.set_walk(2, walk_speed(0, 0, 500));  // clamped to 212
    physics.step_frame();
  }
  EXPECT_NEAR(physics.robot(2).turn_deg_s, 212, 3);
  EXPECT_GT(physics.command_counters(2).walk_clamped, 0u);

  physics.place_robot(2, {100, 100, 90});
  for (int frame = 0; frame < 60; ++frame) {
    physics.set_walk(2, walk_speed(0, 19.9));
    physics.step_frame();
  }
  EXPECT_NEAR(physics.robot(2).velocity_cm_s.x(), -19.9, 0.5);  // left of +y is -x
}

TEST(Physics, PushingAStandingRobotSlowsThePusherAndMovesThePushed) {
  Physics physics(4);
  clear_field_except(physics, {0, 4});
  physics.place_robot(0, {150, 200, 90});
  physics.place_robot(4, {150, 231, 90});  // 1 cm ahead of the pusher's front
  const double start_y = 231;
  double effort_sum = 0;
  int effort_frames = 0;
  bool paws = false;
  bool contact = false;
  for (int frame = 0; frame < 90; ++frame) {
    physics.set_walk(0, walk_speed(40.6));
    physics.step_frame();
    if (frame >= 45) {
      effort_sum += physics.robot(0).rear_leg_effort;
      ++effort_frames;
      paws = paws || (physics.robot(0).paw_left && physics.robot(0).paw_right);
      contact = contact || (!physics.contacts().empty() && physics.contacts()[0] == RobotContact{0, 4});
    }
  }
  const RobotState pusher = physics.robot(0);
  const RobotState pushed = physics.robot(4);
  std::printf("pushing at %.1f cm/s, effort %.2f, pushed moved %.1f cm, IR %.1f cm\n", pusher.velocity_cm_s.y(),
              effort_sum / effort_frames, pushed.pose.y_cm - start_y, pusher.chest_ir_cm);
  EXPECT_LT(pusher.velocity_cm_s.y(), 0.6 * 40.6);
  EXPECT_GT(pusher.velocity_cm_s.y(), 5);
  EXPECT_GT(effort_sum / effort_frames, 0.5);
  EXPECT_GT(pushed.pose.y_cm - start_y, 10);
  EXPECT_TRUE(paws);
  EXPECT_TRUE(contact);
  EXPECT_LT(pusher.chest_ir_cm, 1);
}

TEST(Physics, AFreeTurnLeavesTheLegsUnloaded) {
  Physics physics(22);
  clear_field_except(physics, {0});
  physics.place_robot(0, {150, 200, 90});
  double max_effort = 0;
  for (int frame = 0; frame < 90; ++frame) {
    physics.set_walk(0, walk_speed(0, 0, 60));
    physics.step_frame();
    if (frame >= 30) max_effort = std::max(max_effort, physics.robot(0).turn_effort);
  }
  EXPECT_GT(physics.robot(0).turn_deg_s, 50);
  EXPECT_LT(max_effort, 0.1);
}

TEST(Physics, ATurnAnotherRobotHoldsShowsInTheTurnEffort) {
  // Robot 1 turns on the spot while robot 5 walks into its flank: the body does not turn as
  // the walk engine reports, and the turn effort says so (the localisation trusts the reported
  // turn less, localisation/self_localisation.hpp). The rear legs, told no forward walk, do not.
  Physics physics(23);
  clear_field_except(physics, {1, 5});
  physics.place_robot(1, {150, 200, 90});
  physics.place_robot(5, {175, 210, 180});
  double effort_sum = 0;
  double rear_max = 0;
  double reported_deg = 0;
  double true_deg = 0;
  int frames = 0;
  for (int frame = 0; frame < 90; ++frame) {
    physics.set_walk(1, walk_speed(0, 0, -60));
    physics.set_walk(5, walk_speed(40.6));
    physics.step_frame();
    if (frame >= 30) {
      effort_sum += physics.robot(1).turn_effort;
      rear_max = std::max(rear_max, physics.robot(1).rear_leg_effort);
      reported_deg += physics.robot(1).odometry_since_last_frame.turn_ccw_deg;
      true_deg += physics.robot(1).turn_deg_s / 30.0;
      ++frames;
    }
  }
  std::printf("turn reported %.0f deg, made %.0f deg, effort %.2f\n", reported_deg, true_deg, effort_sum / frames);
  EXPECT_GT(std::abs(reported_deg - true_deg), 20);
  EXPECT_GT(effort_sum / frames, 0.5);
  EXPECT_LT(rear_max, 0.1);
}

TEST(Physics, TwoRobotsWalkingIntoEachOtherLockUp) {
  Physics physics(5);
  clear_field_except(physics, {1, 5});
  physics.place_robot(1, {150, 200, 90});
  physics.place_robot(5, {150, 240, 270});
  for (int frame = 0; frame < 90; ++frame) {
    physics.set_walk(1, walk_speed(40.6));
    physics.set_walk(5, walk_speed(40.6));
    physics.step_frame();
  }
  EXPECT_NEAR(physics.robot(1).velocity_cm_s.norm(), 0, 2);
  EXPECT_NEAR(physics.robot(5).velocity_cm_s.norm(), 0, 2);
  EXPECT_GT(physics.robot(1).rear_leg_effort, 0.8);
  EXPECT_GT(physics.robot(5).rear_leg_effort, 0.8);
  ASSERT_EQ(physics.contacts().size(), 1u);
  EXPECT_EQ(physics.contacts()[0], (RobotContact{1, 5}));
}

TEST(Physics, RollingDistance) {
  for (const double speed : {100.0, 200.0, 300.0}) {
    Physics physics(6);
    clear_field_except(physics, {});
    physics.place_ball({kCentreX, 30});
    run_frames(physics, 3);
    physics.set_ball_velocity({0, speed, 0});
    int frames = 0;
    while (physics.ball_velocity_cm_s().head<2>().norm() > 0.01 && frames < 600) {
      physics.step_frame();
      ++frames;
    }
    const double distance = physics.ball_position_cm().y() - 30;
    std::printf("kicked at %.0f cm/s: rolled %.1f cm, stopped after %.2f s\n", speed, distance, frames / 30.0);
    EXPECT_LT(frames, 600);
    EXPECT_NEAR(physics.ball_position_cm().x(), kCentreX, 0.5);
    if (speed == 200.0) {
      EXPECT_GT(distance, 120);
      EXPECT_LT(distance, 300);
    }
  }
}

TEST(Physics, ABallLeavingTheFieldKeepsMovingUntilPlaced) {
  Physics physics(7);
  clear_field_except(physics, {});
  physics.place_ball({300, 200});
  physics.set_ball_velocity({300, 0, 0});
  run_frames(physics, 30);
  // No walls: past the touch line and the carpet's edge.
  EXPECT_GT(physics.ball_position_cm().x(), league::kFieldWidthCm + league::kCarpetSideMarginCm);
  EXPECT_GT(physics.ball_velocity_cm_s().x(), 50);
  physics.place_ball({40, 100});
  EXPECT_NEAR(physics.ball_position_cm().x(), 40, 1e-9);
  run_frames(physics, 10);
  EXPECT_NEAR(physics.ball_position_cm().x(), 40, 1e-6);
  EXPECT_NEAR(physics.ball_position_cm().y(), 100, 1e-6);
}

TEST(Physics, ABallEnteringAGoalStaysIn) {
  for (const double end_y : {0.0, league::kFieldLengthCm}) {
    for (const double angle_deg : {0.0, 25.0}) {
      Physics physics(8);
      clear_field_except(physics, {});
      const double towards = end_y == 0.0 ? -1.0 : 1.0;
      physics.place_ball({kCentreX, end_y - towards * 60});
      const double speed = 400;
      physics.set_ball_velocity({speed * std::sin(league::deg_to_rad(angle_deg)),
                                 towards * speed * std::cos(league::deg_to_rad(angle_deg)), 0});
      run_frames(physics, 150);
      const Eigen::Vector3d ball = physics.ball_position_cm();
      const auto in_goal = league::ball_in_goal({ball.x(), ball.y()});
      ASSERT_TRUE(in_goal) << "ball at " << ball.x() << ", " << ball.y();
      EXPECT_EQ(*in_goal, end_y == 0.0 ? league::FieldEnd::Own : league::FieldEnd::Target);
      EXPECT_LT(physics.ball_velocity_cm_s().norm(), 1);
    }
  }
}

TEST(Physics, BeaconsAndGoalWallsAreSolid) {
  Physics physics(9);
  clear_field_except(physics, {});
  // A ball rolled at a beacon stops at it.
  physics.place_ball({-13, 60});
  physics.set_ball_velocity({0, 200, 0});
  run_frames(physics, 90);
  EXPECT_LT(physics.ball_position_cm().y(), 136 - league::kBeaconRadiusCm - league::kBallRadiusCm + 0.5);
}

TEST(Physics, ChestIrSeesAGoalWallAndReadsRangeWhenClear) {
  Physics physics(10);
  clear_field_except(physics, {3});
  physics.place_robot(3, {kCentreX, 60, 270});  // facing the own goal's back wall at y = -30
  physics.step_frame();
  EXPECT_NEAR(physics.robot(3).chest_ir_cm, 60 - kRobotChestFrontCm + 30, 0.1);
  physics.place_robot(3, {kCentreX, 300, 0});  // along the field, nothing within 90 cm
  physics.step_frame();
  EXPECT_DOUBLE_EQ(physics.robot(3).chest_ir_cm, kChestIrRangeCm);
}

TEST(Physics, PawsPressOnTheSideOfTheObstacle) {
  Physics physics(11);
  clear_field_except(physics, {0, 4});
  physics.place_robot(0, {150, 200, 90});
  // The obstacle's edge sits in front of the pusher's left half only (left of +y is -x).
  physics.place_robot(4, {150 - 14, 231, 90});
  bool left = false;
  bool right = false;
  for (int frame = 0; frame < 30; ++frame) {
    physics.set_walk(0, walk_speed(20));
    physics.step_frame();
    left = left || physics.robot(0).paw_left;
    right = right || physics.robot(0).paw_right;
  }
  EXPECT_TRUE(left);
  EXPECT_FALSE(right);
}

TEST(Physics, RemoveAndReturnRobot) {
  Physics physics(12);
  const league::Pose before = physics.robot(6).pose;
  physics.remove_robot(6);
  EXPECT_FALSE(physics.robot(6).on_field);
  EXPECT_FALSE(physics.scene().robots[6].on_field);
  // A removed robot does not walk and nothing collides with it.
  physics.set_walk(6, walk_speed(40));
  run_frames(physics, 30);
  physics.return_robot(6);
  EXPECT_TRUE(physics.robot(6).on_field);
  EXPECT_NEAR(physics.robot(6).pose.x_cm, before.x_cm, 1e-9);
  EXPECT_NEAR(physics.robot(6).pose.y_cm, before.y_cm, 1e-9);
  physics.remove_robot(6);
  physics.return_robot(6, league::Pose{40, 300, 0});
  EXPECT_NEAR(physics.robot(6).pose.x_cm, 40, 1e-9);
  EXPECT_NEAR(physics.robot(6).pose.heading_deg, 0, 1e-9);
  run_frames(physics, 5);
  EXPECT_NEAR(physics.robot(6).pose.x_cm, 40, 1e-6);
}

TEST(Physics, UnknownSlotsAreErrors) {
  Physics physics(13);
  EXPECT_THROW(physics.robot(8), std::out_of_range);
  EXPECT_THROW(physics.robot(-1), std::out_of_range);
  EXPECT_THROW(physics.set_walk(9, {}), std::out_of_range);
  EXPECT_THROW(physics.set_head(8, {}), std::out_of_range);
  EXPECT_THROW(physics.place_robot(8, {}), std::out_of_range);
  EXPECT_THROW(physics.remove_robot(100), std::out_of_range);
  EXPECT_THROW(physics.return_robot(8), std::out_of_range);
  EXPECT_THROW(physics.hold_ball(8, {0, 20, 4.2}), std::out_of_range);
  EXPECT_THROW(physics.camera_pose(8), std::out_of_range);
  EXPECT_THROW(physics.command_counters(8), std::out_of_range);
}

TEST(Physics, NonFinitePlacementsAreErrorsAndChangeNothing) {
  Physics physics(20);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const league::Pose before = physics.robot(2).pose;
  EXPECT_THROW(physics.place_ball({nan, 10}), std::invalid_argument);
  EXPECT_THROW(physics.place_robot(2, {10, nan, 0}), std::invalid_argument);
  EXPECT_THROW(physics.return_robot(2, league::Pose{0, 0, nan}), std::invalid_argument);
  EXPECT_THROW(physics.set_ball_velocity({0, nan, 0}), std::invalid_argument);
  EXPECT_THROW(physics.hold_ball(2, {0, nan, 4.2}), std::invalid_argument);
  EXPECT_EQ(physics.robot(2).pose, before);
  EXPECT_NEAR(physics.ball_position_cm().x(), kCentreX, 1e-9);
  EXPECT_FALSE(physics.ball_holder());
  physics.remove_robot(2);
  EXPECT_THROW(physics.hold_ball(2, {0, 19, 4.2}), std::invalid_argument);
}

TEST(Physics, BadCommandsAreCountedAndDoNotHurtTheWorld) {
  Physics physics(14);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  physics.set_walk(0, walk_speed(nan));
  physics.set_walk(0, walk_speed(1e308, -1e308, 1e308));
  physics.set_head(0, {nan, 0, 0, 0});
  physics.set_head(0, {0, 1e9, 0, 0});
  run_frames(physics, 30);
  const CommandCounters counters = physics.command_counters();
  EXPECT_EQ(counters.walk_rejected, 1u);
  EXPECT_EQ(counters.walk_clamped, 1u);
  EXPECT_EQ(counters.head_rejected, 1u);
  EXPECT_EQ(counters.head_clamped, 1u);
  const RobotState robot = physics.robot(0);
  EXPECT_TRUE(std::isfinite(robot.pose.x_cm));
  // Slot 0 faces +y: forward is +y, right is +x.
  EXPECT_LE(robot.velocity_cm_s.y(), 40.6 + 0.1);
  EXPECT_LE(robot.velocity_cm_s.x(), 19.5 + 0.1);
  EXPECT_DOUBLE_EQ(robot.head.pan_deg, 93);
}

TEST(Physics, CameraPoseFollowsTheLaggingHeadJoints) {
  Physics physics(15, ideal_world().head);  // the speed limit alone: 12 degrees a frame
  const CameraPose before = physics.camera_pose(0);
  physics.set_head(0, {0, 90, 0, 0});
  physics.step_frame();
  EXPECT_NEAR(physics.robot(0).head.pan_deg, 12, 1e-9);
  const CameraPose after_one = physics.camera_pose(0);
  const RobotState robot = physics.robot(0);
  const CameraPose expected = camera_pose_from_head(robot.pose, robot.head);
  EXPECT_TRUE(after_one.world_from_camera.isApprox(expected.world_from_camera));
  EXPECT_FALSE(after_one.world_from_camera.isApprox(before.world_from_camera));
  // 12 degrees of pan, not 90.
  const double turned_deg = league::rad_to_deg(std::acos(before.world_from_camera.col(2).head<2>().normalized().dot(
      after_one.world_from_camera.col(2).head<2>().normalized())));
  EXPECT_NEAR(turned_deg, 12, 1.0);
  run_frames(physics, 7);
  EXPECT_DOUBLE_EQ(physics.robot(0).head.pan_deg, 90);
}

TEST(Physics, TheLastRobotToTouchTheBallIsKnown) {
  Physics physics(16);
  clear_field_except(physics, {0});
  physics.place_robot(0, {kCentreX, kCentreY - 40, 90});
  for (int frame = 0; frame < 60; ++frame) {
    physics.set_walk(0, walk_speed(30));
    physics.step_frame();
  }
  ASSERT_TRUE(physics.last_touch());
  EXPECT_EQ(*physics.last_touch(), 0);
  EXPECT_GT(physics.ball_position_cm().y(), kCentreY + 5);  // pushed ahead
}

TEST(Physics, HoldReleaseAndKickSeam) {
  Physics physics(17);
  clear_field_except(physics, {4});
  physics.place_robot(4, {100, 300, 0});
  physics.hold_ball(4, {0, 19, 4.2});
  EXPECT_EQ(physics.ball_holder(), 4);
  for (int frame = 0; frame < 30; ++frame) {
    physics.set_walk(4, walk_speed(30, 0, 60));
    physics.step_frame();
  }
  EXPECT_NEAR(physics.holding_ms(), 1000, 1);
  const RobotState robot = physics.robot(4);
  const double heading = league::deg_to_rad(robot.pose.heading_deg);
  const Eigen::Vector3d chin(robot.pose.x_cm + 19 * std::cos(heading), robot.pose.y_cm + 19 * std::sin(heading), 4.2);
  EXPECT_LT((physics.ball_position_cm() - chin).norm(), 1e-6);
  EXPECT_EQ(physics.last_touch(), 4);

  physics.release_ball();
  EXPECT_FALSE(physics.ball_holder());
  EXPECT_EQ(physics.holding_ms(), 0u);
  physics.hold_ball(4, {0, 19, 4.2});
  physics.set_ball_velocity({200 * std::cos(heading), 200 * std::sin(heading), 0});  // a kick
  EXPECT_FALSE(physics.ball_holder());
  physics.set_walk(4, walk_speed(0));
  run_frames(physics, 15);
  EXPECT_GT((physics.ball_position_cm() - chin).norm(), 50);
}

TEST(Physics, SameSeedAndCommandsGiveABitIdenticalWorld) {
  const auto play = [](Physics& physics, int frame) {
    for (int slot = 0; slot < kRobotSlots; ++slot) {
      const double phase = 0.05 * frame + slot;
      physics.set_walk(slot, walk_speed(40 * std::sin(phase), 20 * std::cos(phase), 150 * std::sin(0.3 * phase),
                                        static_cast<WalkType>(slot % 3)));
      physics.set_head(slot, {-40 * std::sin(phase), 80 * std::cos(phase), 10, 0});
    }
    if (frame == 100) physics.set_ball_velocity({150, 250, 0});
    physics.step_frame();
  };
  Physics a(42);
  Physics b(42);
  Physics c(43);
  for (int frame = 0; frame < 300; ++frame) {
    play(a, frame);
    play(b, frame);  // interleaved: the worlds must not share hidden state
    play(c, frame);
  }
  bool odometry_differs = false;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const RobotState ra = a.robot(slot);
    const RobotState rb = b.robot(slot);
    EXPECT_EQ(ra.pose, rb.pose) << slot;
    EXPECT_EQ(ra.velocity_cm_s, rb.velocity_cm_s) << slot;
    EXPECT_EQ(ra.odometry_since_last_frame.forward_cm, rb.odometry_since_last_frame.forward_cm);
    EXPECT_EQ(ra.odometry_since_last_frame.turn_ccw_deg, rb.odometry_since_last_frame.turn_ccw_deg);
    const RobotState rc = c.robot(slot);
    odometry_differs =
        odometry_differs || rc.odometry_since_last_frame.forward_cm != ra.odometry_since_last_frame.forward_cm;
  }
  EXPECT_EQ(a.ball_position_cm(), b.ball_position_cm());
  EXPECT_EQ(a.last_touch(), b.last_touch());
  EXPECT_EQ(a.contacts(), b.contacts());
  EXPECT_TRUE(odometry_differs);
  EXPECT_EQ(a.sim_time_ms(), 10000u);
}

TEST(Physics, AScrumOfEightStaysPhysical) {
  Physics physics(19);
  double fastest_cm_s = 0;
  size_t most_contacts = 0;
  for (int frame = 0; frame < 300; ++frame) {
    const Eigen::Vector3d ball = physics.ball_position_cm();
    for (int slot = 0; slot < kRobotSlots; ++slot) {
      const RobotState robot = physics.robot(slot);
      const double to_ball_deg = league::rad_to_deg(std::atan2(ball.y() - robot.pose.y_cm, ball.x() - robot.pose.x_cm));
      physics.set_walk(slot, walk_speed(40, 0, 3 * league::normaliseAngle_180(to_ball_deg - robot.pose.heading_deg)));
    }
    physics.step_frame();
    for (int slot = 0; slot < kRobotSlots; ++slot)
      fastest_cm_s = std::max(fastest_cm_s, physics.robot(slot).velocity_cm_s.norm());
    most_contacts = std::max(most_contacts, physics.contacts().size());
  }
  std::printf("scrum: fastest robot %.1f cm/s, up to %zu robot contacts\n", fastest_cm_s, most_contacts);
  EXPECT_LT(fastest_cm_s, 60);  // bounded forces: nobody is shot out of the scrum
  EXPECT_GE(most_contacts, 2u);
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const RobotState robot = physics.robot(slot);
    EXPECT_TRUE(league::kCarpetRect.contains({robot.pose.x_cm, robot.pose.y_cm})) << slot;
  }
  EXPECT_LT(physics.ball_position_cm().z(), 10);
}

TEST(Physics, BeforeStepHookRunsEveryFrame) {
  Physics physics(18);
  int calls = 0;
  physics.set_before_step_hook([&calls](Physics& p) {
    ++calls;
    EXPECT_EQ(p.frame(), static_cast<uint64_t>(calls - 1));
  });
  run_frames(physics, 5);
  EXPECT_EQ(calls, 5);
}

}  // namespace
}  // namespace fourlegs::world_sim

namespace {

// The ball guard: a solver fault must never send the ball off into the distance (where the
// world sample fails validation and the referee, blind, stops the game clock).
TEST(PhysicsBallGuard, ABallFasterThanAnyKickIsSlowedAndCounted) {
  fourlegs::world_sim::Physics physics(3);
  physics.place_ball({180.0, 270.0});
  physics.set_ball_velocity({0.0, 5000.0, 0.0});
  physics.step_frame();
  EXPECT_LE(physics.ball_velocity_cm_s().norm(), 600.0 + 1e-6);
  EXPECT_GT(physics.ball_speed_clamps(), 0u);
  EXPECT_EQ(physics.ball_escapes(), 0u);
}

TEST(PhysicsBallGuard, ABallFarBeyondTheCarpetIsPutBackOnItsEdgeAtRest) {
  fourlegs::world_sim::Physics physics(4);
  physics.place_ball({30.0, 3000.0});  // 24 m beyond the far goal line
  physics.step_frame();
  const Eigen::Vector3d ball = physics.ball_position_cm();
  EXPECT_EQ(physics.ball_escapes(), 1u);
  EXPECT_NEAR(ball.x(), 30.0, 1.0);
  EXPECT_NEAR(ball.y(), fourlegs::league::kFieldLengthCm - fourlegs::league::kBallRadiusCm, 1.0);
  EXPECT_LT(physics.ball_velocity_cm_s().norm(), 1.0);
  // A normal kick is left alone.
  physics.place_ball({180.0, 200.0});
  physics.set_ball_velocity({0.0, 250.0, 0.0});
  for (int i = 0; i < 30; ++i) physics.step_frame();
  EXPECT_EQ(physics.ball_speed_clamps(), 0u);
  EXPECT_EQ(physics.ball_escapes(), 1u);
}

}  // namespace

namespace {

// The robot guard: two robots put onto each other (a placement onto a robot that stands there)
// are pushed apart no faster than kRobotMaxSpeedCmS allows, so neither is shot off the carpet
// (beyond the stated area sim/world is refused, and a lock-step match would wait for a world
// frame that never comes).
TEST(PhysicsRobotGuard, TwoRobotsPlacedOntoEachOtherAreNotShotAway) {
  fourlegs::world_sim::Physics physics(5);
  physics.place_robot(1, {181.5, 200.0, 90.0});
  physics.place_robot(6, {182.0, 201.0, 270.0});
  double fastest_cm_s = 0.0;
  for (int i = 0; i < 60; ++i) {
    physics.step_frame();
    for (int slot : {1, 6}) fastest_cm_s = std::max(fastest_cm_s, physics.robot(slot).velocity_cm_s.norm());
  }
  EXPECT_LE(fastest_cm_s, 150.0 + 1e-6);
  for (int slot : {1, 6}) {
    const auto pose = physics.robot(slot).pose;
    EXPECT_LT(std::hypot(pose.x_cm - 181.5, pose.y_cm - 200.0), 100.0) << "slot " << slot << " flew off";
  }
  EXPECT_EQ(physics.robot_escapes(), 0u);
}

TEST(PhysicsRobotGuard, ARobotFarBeyondTheCarpetIsPutBackOnItsEdge) {
  fourlegs::world_sim::Physics physics(6);
  physics.place_robot(2, {100.0, -900.0, 90.0});
  physics.step_frame();
  EXPECT_EQ(physics.robot_escapes(), 1u);
  EXPECT_NEAR(physics.robot(2).pose.y_cm, fourlegs::league::kCarpetRect.min_y_cm, 1.0);
  EXPECT_NEAR(physics.robot(2).pose.x_cm, 100.0, 1.0);
  // Walking about the field is left alone.
  for (int i = 0; i < 60; ++i) physics.step_frame();
  EXPECT_EQ(physics.robot_escapes(), 1u);
  EXPECT_EQ(physics.robot_speed_clamps(), 0u);
}

}  // namespace
