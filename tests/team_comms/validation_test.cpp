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

// A valid world: eight robots in their slots, nobody has touched or holds the ball.
WorldState world_of_eight() {
  WorldState world;
  for (size_t slot = 0; slot < 8; ++slot) {
    world.robots()[slot].team(static_cast<uint8_t>(slot / 4));
    world.robots()[slot].player(static_cast<uint8_t>(slot % 4 + 1));
  }
  world.last_touch_team(255);
  world.holder_team(255);
  return world;
}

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
  WorldState world = world_of_eight();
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

// The forged fields measured against a live match (docs/security.md): each is dropped, and the
// reason names its field, which is how status.json counts it.
TEST(Validation, EveryDeclaredTeamMessageRangeIsEnforced) {
  struct Case {
    const char* field;
    void (*spoil)(TeamMessage&);
  };
  const Case cases[] = {
      {"role", [](TeamMessage& m) { m.role(200); }},
      {"role", [](TeamMessage& m) { m.role(6); }},
      {"time_to_reach_ball_ms", [](TeamMessage& m) { m.time_to_reach_ball_ms(-32768); }},
      {"time_to_reach_ball_ms", [](TeamMessage& m) { m.time_to_reach_ball_ms(-10801); }},
      {"self.position_variance", [](TeamMessage& m) { m.self().position_variance(-1); }},
      {"self.heading_variance", [](TeamMessage& m) { m.self().heading_variance(-0.5f); }},
      {"ball.variance", [](TeamMessage& m) { m.ball().variance(-3); }},
      {"self.pose", [](TeamMessage& m) { m.self().pose().x_cm(1500); }},
      {"self.pose", [](TeamMessage& m) { m.self().pose().y_cm(-400); }},
      {"ball", [](TeamMessage& m) { m.ball().y_cm(900); }},
      {"formation", [](TeamMessage& m) { m.formation(2); }},
      {"missing_players", [](TeamMessage& m) { m.missing_players(0x10); }},
      {"game_state", [](TeamMessage& m) { m.game_state(7); }},
  };
  for (const auto& c : cases) {
    auto message = team_message(0, 2);
    c.spoil(message);
    const auto reason = validate(message);
    ASSERT_TRUE(reason) << c.field;
    EXPECT_EQ(rejection_field(*reason), c.field) << *reason;
  }
}

TEST(Validation, WhatARealRobotSaysIsAccepted) {
  auto grabbing = team_message(1, 3);
  grabbing.time_to_reach_ball_ms(-10800);  // attacker and grabbing bonuses, nothing else (7.4.1)
  grabbing.role(static_cast<uint8_t>(5));
  grabbing.formation(1);
  grabbing.missing_players(0x0F);
  grabbing.game_state(GAME_STATE_NOT_HEARD);
  grabbing.self().pose().x_cm(-19);  // on the carpet beside a touch line
  grabbing.ball().x_cm(650);         // a ball rolled off the carpet, as far as the simulator lets it
  grabbing.time_to_reach_ball_ms(32767);
  EXPECT_FALSE(validate(grabbing)) << *validate(grabbing);
}

TEST(Validation, GameStateFormationsAndWorldPosesHaveTheirRanges) {
  auto state = game_state(1);
  state.teams()[1].formation(3);
  const auto reason = validate(state);
  ASSERT_TRUE(reason);
  EXPECT_EQ(rejection_field(*reason), "teams[].formation");

  WorldState world = world_of_eight();
  world.robots()[2].pose().x_cm(-700);  // a removed robot is parked off the carpet
  EXPECT_FALSE(validate(world));
  world.robots()[2].active(true);
  ASSERT_TRUE(validate(world));
  EXPECT_EQ(rejection_field(*validate(world)), "robots[].pose");
  world.robots()[2].active(false);
  world.ball().x_cm(1200);
  ASSERT_TRUE(validate(world));
  EXPECT_EQ(rejection_field(*validate(world)), "ball");
}

TEST(Validation, TheReasonsFieldIsItsFirstWord) {
  EXPECT_EQ(rejection_field("role is 200.000000, outside [0, 5]"), "role");
  EXPECT_EQ(rejection_field("refused to send: self.pose is not a finite number"), "self.pose");
  EXPECT_EQ(rejection_field("sender is not 'robot_agent/blue/2'"), "sender");
}

// gc/event: the controller's decisions and its requests of the launcher.
TEST(Validation, GameEventsHaveTheirCodesAndARobotForARobotRequest) {
  GameEvent event;
  event.team(255);
  EXPECT_FALSE(validate(event));
  const auto field_of = [](const GameEvent& e) { return std::string(rejection_field(*validate(e))); };
  auto bad = event;
  bad.kind(static_cast<GameEventKind>(40));
  EXPECT_EQ(field_of(bad), "kind");
  bad = event;
  bad.penalty(50);
  EXPECT_EQ(field_of(bad), "penalty");
  bad = event;
  bad.place().x_cm(kNaN);
  EXPECT_EQ(field_of(bad), "place");
  bad = event;
  bad.team(3);
  EXPECT_EQ(field_of(bad), "team");
  bad = event;
  bad.process().kind(PROCESS_KILL);
  bad.process().target(TARGET_ROBOT);
  bad.process().team(0);
  bad.process().player(7);  // kill robot blue 7
  EXPECT_EQ(field_of(bad), "player");
  bad.process().player(2);
  EXPECT_FALSE(validate(bad));
}

}  // namespace
}  // namespace fourlegs::comms
