// The validation hooks, without DDS: each rule rejects what it must and accepts the rest.

#include "dds_fixture.hpp"

#include <cmath>
#include <limits>

namespace fourlegs::comms {
namespace {

using testing::game_state;
using testing::sensor_frame;
using testing::team_message;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(Validation, AcceptsAWellFormedTeamMessage) { EXPECT_FALSE(validate(team_message(0, 3))); }

TEST(Validation, RejectsNaNPose) {
  auto message = team_message(1, 2);
  message.self().pose().x_cm(kNaN);
  const auto reason = validate(message);
  ASSERT_TRUE(reason);
  EXPECT_NE(reason->find("self.pose"), std::string::npos) << *reason;
}

TEST(Validation, RejectsInfiniteBallVariance) {
  auto message = team_message(0, 1);
  message.ball().variance(std::numeric_limits<float>::infinity());
  EXPECT_TRUE(validate(message));
}

TEST(Validation, RejectsOutOfRangeTeamAndPlayer) {
  EXPECT_TRUE(validate(team_message(2, 1)));
  EXPECT_TRUE(validate(team_message(0, 0)));
  EXPECT_TRUE(validate(team_message(0, 5)));
  EXPECT_FALSE(validate(team_message(1, 4)));
}

TEST(Validation, RejectsAPoseFarOffTheField) {
  auto message = team_message(0, 1);
  message.self().pose().y_cm(1e6f);
  EXPECT_TRUE(validate(message));
}

TEST(Validation, RejectsWrongImageSize) {
  auto frame = sensor_frame(0, 1);
  EXPECT_FALSE(validate(frame));
  frame.image_yuv422().resize(CAMERA_IMAGE_BYTES - 2);
  const auto reason = validate(frame);
  ASSERT_TRUE(reason);
  EXPECT_NE(reason->find("66560"), std::string::npos) << *reason;
  frame = sensor_frame(0, 1);
  frame.image_width(320);
  EXPECT_TRUE(validate(frame));
}

TEST(Validation, RejectsOutOfRangeGameStateEnumAndPenalty) {
  EXPECT_FALSE(validate(game_state(1)));
  auto state = game_state(1);
  state.state(static_cast<GamePhase>(7));
  EXPECT_TRUE(validate(state));
  state = game_state(1);
  state.teams()[1].players()[2].penalty(10);
  EXPECT_TRUE(validate(state));
  state = game_state(1);
  state.teams()[0].team_colour(1);
  EXPECT_TRUE(validate(state));
}

TEST(Validation, CommandNeedsThesisCmdTypeLetters) {
  ActuatorCommand command;
  command.team(0);
  command.player(1);
  command.walk().cmd_type("ssd");
  EXPECT_FALSE(validate(command));
  command.walk().cmd_type("sxd");
  EXPECT_TRUE(validate(command));
  command.walk().cmd_type("ss");
  EXPECT_TRUE(validate(command));
  command.walk().cmd_type("ddd");
  command.walk().turn_ccw(kNaN);
  EXPECT_TRUE(validate(command));
}

TEST(Validation, NetFaultsLossMustBeAProbability) {
  NetFaults faults;
  LinkFault link;
  link.from_team(ANY_TEAM);
  link.to_team(0);
  link.to_player(ANY_PLAYER);
  link.loss(0.3f);
  faults.links().push_back(link);
  EXPECT_FALSE(validate(faults));
  faults.links()[0].loss(1.5f);
  EXPECT_TRUE(validate(faults));
  faults.links()[0].loss(0.3f);
  faults.links()[0].to_player(7);
  EXPECT_TRUE(validate(faults));
  // `controller` in a net command: CONTROLLER_TEAM, with no player.
  faults.links()[0].to_player(ANY_PLAYER);
  faults.links()[0].from_team(CONTROLLER_TEAM);
  EXPECT_FALSE(validate(faults));
  faults.links()[0].from_player(2);
  EXPECT_TRUE(validate(faults));
  faults.links()[0].from_player(ANY_PLAYER);
  faults.links()[0].to_team(7);
  EXPECT_TRUE(validate(faults));
}

TEST(Validation, WorldStateAllowsNobodyHoldingTheBall) {
  WorldState world;
  for (size_t slot = 0; slot < 8; ++slot) {
    world.robots()[slot].team(static_cast<uint8_t>(slot / 4));
    world.robots()[slot].player(static_cast<uint8_t>(slot % 4 + 1));
  }
  world.last_touch_team(255);
  world.holder_team(255);
  EXPECT_FALSE(validate(world));
  world.holder_team(0);
  world.holder_player(9);
  EXPECT_TRUE(validate(world));
}

TEST(Validation, SimControlChecksTheRobotOnlyForRobotCommands) {
  SimControl control;
  control.command(SIM_PLACE_BALL);
  EXPECT_FALSE(validate(control));
  control.command(SIM_REMOVE_ROBOT);
  EXPECT_TRUE(validate(control));  // team 0 player 0 is nobody
  control.player(3);
  EXPECT_FALSE(validate(control));
}

}  // namespace
}  // namespace fourlegs::comms
