// The simulator's IDL adapter (world_sim/sim_idl.hpp) with the real generated types: commands
// and referee requests in, sensor frames and ground truth out, and their edge cases.

#include <fourlegs/world_sim/sim_idl.hpp>
#include <fourlegs/world_sim/walk_model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace fourlegs::world_sim {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(SimIdl, SlotsOfBlueAndRedPlayersAndNothingElse) {
  EXPECT_EQ(slot_of_robot(0, 1), 0);
  EXPECT_EQ(slot_of_robot(0, 4), 3);
  EXPECT_EQ(slot_of_robot(1, 1), 4);
  EXPECT_EQ(slot_of_robot(1, 4), 7);
  EXPECT_FALSE(slot_of_robot(2, 1));
  EXPECT_FALSE(slot_of_robot(255, 1));
  EXPECT_FALSE(slot_of_robot(0, 0));
  EXPECT_FALSE(slot_of_robot(0, 5));  // not red 1: slot 4 belongs to (1, 1) only
  EXPECT_FALSE(slot_of_robot(1, 255));
}

TEST(SimIdl, HeaderNamesTheSimulator) {
  const ::fourlegs::Header header = sim_header(1234);
  EXPECT_EQ(header.frame(), 1234u);
  EXPECT_EQ(header.sender().kind(), ::fourlegs::PROCESS_WORLD_SIM);
}

::fourlegs::ActuatorCommand command_of(float forward, float left, float turn, const std::string& cmd_type,
                                       std::uint8_t walk_type, std::uint8_t kick) {
  ::fourlegs::ActuatorCommand command;
  command.walk().forward(forward);
  command.walk().left(left);
  command.walk().turn_ccw(turn);
  command.walk().cmd_type(cmd_type);
  command.walk().walk_type(walk_type);
  command.walk().minor_walk_type(0);
  command.head().tilt_deg(-45.0f);
  command.head().pan_deg(12.5f);
  command.head().crane_deg(50.0f);
  command.head().mouth_deg(40.0f);
  command.kick(kick);
  return command;
}

TEST(SimIdl, CommandCarriesWalkHeadAndKick) {
  const RobotCommand out = robot_command_from(command_of(8.0f, -3.25f, 12.0f, "dds", 1, 4));
  EXPECT_EQ(out.walk.forward, 8.0);
  EXPECT_EQ(out.walk.left, -3.25);
  EXPECT_EQ(out.walk.turn_ccw, 12.0);
  EXPECT_EQ(out.walk.cmd_type, "dds");
  EXPECT_EQ(out.walk.walk_type, 1);
  EXPECT_EQ(out.walk.minor_walk_type, 0);
  EXPECT_EQ(out.head.tilt_deg, -45.0);
  EXPECT_EQ(out.head.pan_deg, 12.5);
  EXPECT_EQ(out.head.crane_deg, 50.0);
  EXPECT_EQ(out.head.mouth_deg, 40.0);
  EXPECT_EQ(out.kick, Kick::HeadTap);
  EXPECT_EQ(convert_walk_request(out.walk).target.walk_type, WalkType::GrabDribble);
}

TEST(SimIdl, UnknownKickCodesAreNoKick) {
  EXPECT_EQ(robot_command_from(command_of(0, 0, 0, "ssd", 0, 8)).kick, Kick::Release);
  EXPECT_EQ(robot_command_from(command_of(0, 0, 0, "ssd", 0, 9)).kick, Kick::None);
  EXPECT_EQ(robot_command_from(command_of(0, 0, 0, "ssd", 0, 255)).kick, Kick::None);
}

TEST(SimIdl, BadWalkValuesPassToTheWalkModelWhichRejectsOrClampsThem) {
  // The adapter does not judge: NaN, an unknown walk type and an over-fast walk reach the walk
  // model as sent, which stands the robot still or clamps (and counts it).
  const RobotCommand nan = robot_command_from(command_of(kNaN, 0, 0, "ssd", 0, 0));
  EXPECT_TRUE(std::isnan(nan.walk.forward));
  EXPECT_EQ(convert_walk_request(nan.walk).verdict, CommandVerdict::Rejected);
  const RobotCommand unknown_walk = robot_command_from(command_of(10, 0, 0, "ssd", 7, 0));
  EXPECT_EQ(unknown_walk.walk.walk_type, 7);
  EXPECT_EQ(convert_walk_request(unknown_walk.walk).verdict, CommandVerdict::Rejected);
  const RobotCommand too_fast = robot_command_from(command_of(500, 0, 0, "ssd", 0, 0));
  const ConvertedWalk clamped = convert_walk_request(too_fast.walk);
  EXPECT_EQ(clamped.verdict, CommandVerdict::Clamped);
  EXPECT_EQ(clamped.target.velocity.forward_cm_s, ers7::kSkellipticalFastLimits.forward_cm_s);
}

::fourlegs::SimControl control_of(::fourlegs::SimCommandKind kind, std::uint8_t team, std::uint8_t player) {
  ::fourlegs::SimControl control;
  control.command(kind);
  control.team(team);
  control.player(player);
  control.place().x_cm(120.0f);
  control.place().y_cm(-30.5f);
  control.place().heading_deg(270.0f);
  return control;
}

TEST(SimIdl, ControlRequestsOfEveryKind) {
  using Kind = ControlRequest::Kind;
  const std::pair<::fourlegs::SimCommandKind, Kind> kinds[] = {{::fourlegs::SIM_PLACE_BALL, Kind::PlaceBall},
                                                               {::fourlegs::SIM_PLACE_ROBOT, Kind::PlaceRobot},
                                                               {::fourlegs::SIM_REMOVE_ROBOT, Kind::RemoveRobot},
                                                               {::fourlegs::SIM_RETURN_ROBOT, Kind::ReturnRobot},
                                                               {::fourlegs::SIM_PAUSE, Kind::Pause},
                                                               {::fourlegs::SIM_RESUME, Kind::Resume},
                                                               {::fourlegs::SIM_RESET_KICKOFF, Kind::ResetKickoff}};
  for (const auto& [idl, kind] : kinds) {
    const auto request = control_request_from(control_of(idl, 1, 2));
    ASSERT_TRUE(request);
    EXPECT_EQ(request->kind, kind);
    EXPECT_EQ(request->slot, 5);
    EXPECT_EQ(request->place.x_cm, 120.0);
    EXPECT_EQ(request->place.y_cm, -30.5);
    EXPECT_EQ(request->place.heading_deg, 270.0);
  }
  EXPECT_EQ(control_request_from(control_of(::fourlegs::SIM_RESET_KICKOFF, 1, 0))->kicking_off, league::Team::Red);
  EXPECT_EQ(control_request_from(control_of(::fourlegs::SIM_RESET_KICKOFF, 0, 0))->kicking_off, league::Team::Blue);
  EXPECT_FALSE(control_request_from(control_of(static_cast<::fourlegs::SimCommandKind>(42), 0, 1)));
}

TEST(SimIdl, ControlRequestsForRobotsOutOfRangeNameNoSlotAndAreRefused) {
  Simulation sim(2, {0, 5});
  for (const auto& [team, player] : {std::pair<int, int>{2, 1}, {0, 0}, {0, 5}, {1, 9}, {255, 255}}) {
    const auto request = control_request_from(
        control_of(::fourlegs::SIM_REMOVE_ROBOT, static_cast<std::uint8_t>(team), static_cast<std::uint8_t>(player)));
    ASSERT_TRUE(request);
    EXPECT_EQ(request->slot, -1) << team << " " << player;
    EXPECT_TRUE(sim.control(*request)) << "refused";
  }
  EXPECT_TRUE(sim.robot(0).on_field);
  EXPECT_TRUE(sim.robot(5).on_field);
}

TEST(SimIdl, SensorFrameOfEachRobot) {
  Simulation sim(3, {0, 5});
  for (int frame = 0; frame < 10; ++frame) {
    RobotCommand command;
    command.walk.forward = 30;
    command.head = {-20, 30, 10, 0};
    sim.command(5, command);
    sim.step();
  }
  std::vector<std::uint8_t> image;
  sim.render_camera(5, image);
  const RobotState state = sim.robot(5);
  ::fourlegs::SensorFrame sensor;
  fill_sensor_frame(sim_header(10), sim.physics().sim_time_ms(), 5, state, image, sensor);
  EXPECT_EQ(sensor.header().frame(), 10u);
  EXPECT_EQ(sensor.header().sender().kind(), ::fourlegs::PROCESS_WORLD_SIM);
  EXPECT_EQ(sensor.sim_time_ms(), sim.physics().sim_time_ms());
  EXPECT_EQ(sensor.team(), 1);
  EXPECT_EQ(sensor.player(), 2);
  EXPECT_TRUE(sensor.active());
  EXPECT_EQ(sensor.image_width(), ::fourlegs::CAMERA_WIDTH);
  EXPECT_EQ(sensor.image_height(), ::fourlegs::CAMERA_HEIGHT);
  ASSERT_EQ(sensor.image_yuv422().size(), ::fourlegs::CAMERA_IMAGE_BYTES);
  EXPECT_EQ(sensor.image_yuv422(), image);
  EXPECT_EQ(sensor.head().tilt_deg(), static_cast<float>(state.head.tilt_deg));
  EXPECT_EQ(sensor.head().pan_deg(), static_cast<float>(state.head.pan_deg));
  EXPECT_EQ(sensor.head().crane_deg(), static_cast<float>(state.head.crane_deg));
  EXPECT_NE(sensor.head().pan_deg(), 0.0f) << "the head has turned";
  EXPECT_EQ(sensor.chest_ir_cm(), static_cast<float>(state.chest_ir_cm));
  EXPECT_EQ(sensor.rear_leg_effort(), static_cast<float>(state.rear_leg_effort));
  EXPECT_EQ(sensor.turn_effort(), static_cast<float>(state.turn_effort));
  EXPECT_EQ(sensor.paw_left(), state.paw_left);
  EXPECT_EQ(sensor.odometry().forward_cm(), static_cast<float>(state.odometry_since_last_frame.forward_cm));
  EXPECT_GT(sensor.odometry().forward_cm(), 0.0f) << "walking forward";

  // The same sample, reused for the next robot, is that robot's throughout.
  sim.render_camera(0, image);
  fill_sensor_frame(sim_header(10), sim.physics().sim_time_ms(), 0, sim.robot(0), image, sensor);
  EXPECT_EQ(sensor.team(), 0);
  EXPECT_EQ(sensor.player(), 1);
  EXPECT_EQ(sensor.odometry().forward_cm(), static_cast<float>(sim.robot(0).odometry_since_last_frame.forward_cm));
}

TEST(SimIdl, WorldStateIsTheGroundTruth) {
  Simulation sim(4, {0, 5});
  sim.step();
  const ::fourlegs::WorldState world = world_state_from(sim, sim_header(1), 17, "");
  EXPECT_EQ(world.header().frame(), 1u);
  EXPECT_EQ(world.sim_time_ms(), sim.physics().sim_time_ms());
  EXPECT_EQ(world.ball().x_cm(), static_cast<float>(sim.physics().ball_position_cm().x()));
  EXPECT_EQ(world.ball().y_cm(), static_cast<float>(sim.physics().ball_position_cm().y()));
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const auto& truth = world.robots()[static_cast<std::size_t>(slot)];
    EXPECT_EQ(truth.team(), slot / 4) << slot;
    EXPECT_EQ(truth.player(), slot % 4 + 1) << slot;
    EXPECT_EQ(truth.active(), slot == 0 || slot == 5) << slot;
  }
  EXPECT_EQ(world.robots()[5].pose().x_cm(), static_cast<float>(sim.robot(5).pose.x_cm));
  EXPECT_EQ(world.robots()[5].pose().heading_deg(), static_cast<float>(sim.robot(5).pose.heading_deg));
  // Nobody has touched or holds the ball at the kick-off.
  EXPECT_EQ(world.last_touch_team(), kNobodyTeam);
  EXPECT_EQ(world.last_touch_player(), 0);
  EXPECT_EQ(world.holder_team(), kNobodyTeam);
  EXPECT_EQ(world.holder_player(), 0);
  EXPECT_EQ(world.holding_ms(), 0u);
  EXPECT_EQ(world.control_revision(), 17u);
  EXPECT_TRUE(world.control_error().to_string().empty());
}

TEST(SimIdl, ControlErrorIsCutToItsField) {
  Simulation sim(4, {0});
  const std::string long_error(300, 'x');
  EXPECT_EQ(world_state_from(sim, sim_header(0), 3, long_error).control_error().to_string().size(), kControlErrorLimit);
  EXPECT_EQ(world_state_from(sim, sim_header(0), 3, "unknown robot").control_error().to_string(), "unknown robot");
}

TEST(SimIdl, ContactsNameBothRobots) {
  // Red 2 walks into blue 1, placed face to face.
  Simulation sim(5, {0, 5});
  ControlRequest place;
  place.kind = ControlRequest::Kind::PlaceRobot;
  place.slot = 0;
  place.place = {200, 200, 90};
  ASSERT_FALSE(sim.control(place));
  place.slot = 5;
  place.place = {200, 232, 270};
  ASSERT_FALSE(sim.control(place));
  RobotCommand forward;
  forward.walk.forward = 40;
  bool touched = false;
  for (int frame = 0; frame < 60 && !touched; ++frame) {
    sim.command(5, forward);
    sim.step();
    const ::fourlegs::WorldState world = world_state_from(sim, sim_header(static_cast<std::uint32_t>(frame)), 0, "");
    if (world.contacts().empty()) continue;
    touched = true;
    ASSERT_EQ(world.contacts().size(), 1u);
    EXPECT_EQ(world.contacts()[0].team_a(), 0);
    EXPECT_EQ(world.contacts()[0].player_a(), 1);
    EXPECT_EQ(world.contacts()[0].team_b(), 1);
    EXPECT_EQ(world.contacts()[0].player_b(), 2);
  }
  EXPECT_TRUE(touched);
}

}  // namespace
}  // namespace fourlegs::world_sim
