// The simulated world as world_sim runs it: physics, ball handling and cameras together.

#include <fourlegs/league/field.hpp>
#include <fourlegs/world_sim/simulation.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace fourlegs::world_sim {
namespace {

const std::vector<int> kAllSlots{0, 1, 2, 3, 4, 5, 6, 7};

RobotCommand walk_forward(double speed_cm_s) {
  RobotCommand command;
  command.walk.forward = speed_cm_s;
  return command;
}

// Robot slot 0 at `robot`, the ball at `ball`, as the referee's placements; false if either is
// refused.
bool place_robot_and_ball(Simulation& sim, const league::Pose& robot, league::Point ball) {
  ControlRequest place;
  place.kind = ControlRequest::Kind::PlaceRobot;
  place.slot = 0;
  place.place = robot;
  if (sim.control(place)) return false;
  place.kind = ControlRequest::Kind::PlaceBall;
  place.place = {ball.x_cm, ball.y_cm, 0};
  return !sim.control(place);
}

// Algorithm 3.2's head targets, frame by frame (pan 0): forward, lower, then close and hold.
HeadJoints grab_head(int grabbing_counter) {
  if (grabbing_counter < 7) return {-25, 0, 30, 0};
  if (grabbing_counter < 15) return {-45, 0, 50, 0};
  if (grabbing_counter < 25) return {-50, 0, 40, 40};
  return {-45, 0, 50, 40};
}

TEST(Simulation, SameSeedAndCommandsGiveTheSameWorldAndImages) {
  Simulation a(11, kAllSlots);
  Simulation b(11, kAllSlots);
  std::vector<uint8_t> image_a, image_b;
  for (int frame = 0; frame < 120; ++frame) {
    for (int slot : kAllSlots) {
      RobotCommand command = walk_forward(slot % 2 ? 30 : 20);
      command.walk.turn_ccw = frame < 60 ? 20 * (slot - 3.5) : 0;
      command.head.pan_deg = std::sin(frame * 0.1) * 60;
      a.command(slot, command);
      b.command(slot, command);
    }
    a.step();
    b.step();
  }
  for (int slot : kAllSlots) {
    const auto pa = a.robot(slot).pose;
    const auto pb = b.robot(slot).pose;
    EXPECT_EQ(pa.x_cm, pb.x_cm);
    EXPECT_EQ(pa.y_cm, pb.y_cm);
    EXPECT_EQ(pa.heading_deg, pb.heading_deg);
    a.render_camera(slot, image_a);
    b.render_camera(slot, image_b);
    EXPECT_EQ(image_a, image_b) << "camera of slot " << slot;
  }
  EXPECT_EQ(a.physics().ball_position_cm(), b.physics().ball_position_cm());
}

TEST(Simulation, DifferentSeedsGiveDifferentCameraNoise) {
  Simulation a(1, kAllSlots);
  Simulation b(2, kAllSlots);
  std::vector<uint8_t> image_a, image_b;
  a.render_camera(3, image_a);
  b.render_camera(3, image_b);
  ASSERT_EQ(image_a.size(), 66560u);
  EXPECT_NE(image_a, image_b);
}

TEST(Simulation, RobotsNotInTheMatchStayOffTheFieldAndHaveNoCamera) {
  Simulation sim(3, {0, 1, 4});
  EXPECT_TRUE(sim.takes_part(4));
  EXPECT_FALSE(sim.takes_part(5));
  EXPECT_FALSE(sim.robot(5).on_field);
  EXPECT_TRUE(sim.robot(4).on_field);
  std::vector<uint8_t> image;
  EXPECT_THROW(sim.render_camera(5, image), std::invalid_argument);
  sim.command(5, walk_forward(40));  // ignored, not a crash
  sim.step();
  EXPECT_FALSE(sim.robot(5).on_field);
  EXPECT_THROW(Simulation(3, {9}), std::invalid_argument);
}

TEST(Simulation, ControlRequestsForUnknownRobotsAreRefusedWithAReason) {
  Simulation sim(4, {0, 1});
  ControlRequest request;
  request.kind = ControlRequest::Kind::RemoveRobot;
  request.slot = 6;
  const auto error = sim.control(request);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("red 3"), std::string::npos) << *error;
  request.slot = 1;
  EXPECT_FALSE(sim.control(request));
  EXPECT_FALSE(sim.robot(1).on_field);
  request.kind = ControlRequest::Kind::ReturnRobot;
  request.place = {100, 200, 90};
  EXPECT_FALSE(sim.control(request));
  EXPECT_TRUE(sim.robot(1).on_field);
  EXPECT_NEAR(sim.robot(1).pose.y_cm, 200, 1e-6);
}

TEST(Simulation, ABadPlacementIsRefusedAndChangesNothing) {
  Simulation sim(5, kAllSlots);
  const auto ball_before = sim.physics().ball_position_cm();
  ControlRequest request;
  request.kind = ControlRequest::Kind::PlaceBall;
  request.place = {std::nan(""), 10, 0};
  EXPECT_TRUE(sim.control(request));
  EXPECT_EQ(sim.physics().ball_position_cm(), ball_before);
}

TEST(Simulation, PauseStopsTheClockAndResumeStartsIt) {
  Simulation sim(6, kAllSlots);
  sim.step();
  const auto t = sim.physics().sim_time_ms();
  ControlRequest pause;
  pause.kind = ControlRequest::Kind::Pause;
  ASSERT_FALSE(sim.control(pause));
  sim.step();
  EXPECT_EQ(sim.physics().sim_time_ms(), t);
  pause.kind = ControlRequest::Kind::Resume;
  ASSERT_FALSE(sim.control(pause));
  sim.step();
  EXPECT_GT(sim.physics().sim_time_ms(), t);
}

TEST(Simulation, TheGrabOfAlgorithm32HoldsABallInReach) {
  Simulation sim(7, {0});
  ASSERT_TRUE(place_robot_and_ball(sim, {150, 100, 90}, {150, 100 + 15 + 10}));  // 10 cm in front of the chest
  for (int counter = 0; counter < 40; ++counter) {
    RobotCommand command;
    command.head = grab_head(counter);
    sim.command(0, command);
    sim.step();
  }
  ASSERT_TRUE(sim.physics().ball_holder());
  EXPECT_EQ(*sim.physics().ball_holder(), 0);
  EXPECT_GT(sim.physics().holding_ms(), 0u);
  // A held ball moves with the robot.
  for (int frame = 0; frame < 30; ++frame) {
    RobotCommand command = walk_forward(20);
    command.walk.walk_type = static_cast<int>(WalkType::GrabDribble);
    command.head = grab_head(30);
    sim.command(0, command);
    sim.step();
  }
  const auto ball = sim.physics().ball_position_cm();
  const auto robot = sim.robot(0).pose;
  EXPECT_NEAR(ball.x(), robot.x_cm, 3.0);
  EXPECT_GT(ball.y(), robot.y_cm + 10);
  EXPECT_GT(robot.y_cm, 105);
  // Release lets it go (thesis 4.2.7).
  RobotCommand release;
  release.head = grab_head(30);
  release.kick = Kick::Release;
  sim.command(0, release);
  for (int frame = 0; frame < 10; ++frame) sim.step();
  EXPECT_FALSE(sim.physics().ball_holder());
}

// A side swipe reaches a ball 19 cm past the neck, where the body does not touch it: the
// kicker is the last touch all the same (the referee's ball-out calls name it).
TEST(Simulation, AKickThatReachesTheBallMakesTheKickerItsLastTouch) {
  Simulation sim(9, {0});
  ASSERT_TRUE(place_robot_and_ball(sim, {150, 100, 90}, {150, 100 + 13.5 + 15}));  // 15 cm past the neck base
  sim.step();
  ASSERT_FALSE(sim.physics().last_touch()) << "nothing touched the ball yet";
  RobotCommand command;
  command.kick = Kick::UpennLeft;
  sim.command(0, command);
  for (int frame = 0; frame < 15; ++frame) sim.step();
  const auto velocity = sim.physics().ball_velocity_cm_s();
  ASSERT_GT(std::hypot(velocity.x(), velocity.y()), 20.0) << "the swipe struck the ball";
  EXPECT_GT(velocity.x(), 0.0) << "the left leg sends it to the robot's right (+x when facing +y)";
  ASSERT_TRUE(sim.physics().last_touch());
  EXPECT_EQ(*sim.physics().last_touch(), 0);
}

TEST(Simulation, AKickRequestCountsOnce) {
  Simulation sim(8, {0});
  RobotCommand command;
  command.kick = Kick::SoftTap;
  sim.command(0, command);
  for (int frame = 0; frame < 5; ++frame) sim.step();  // the request is not repeated every frame
  EXPECT_EQ(sim.kicks_rejected(), 0u);
}

}  // namespace
}  // namespace fourlegs::world_sim
