// The robot's IDL adapter (stack/robot_idl.hpp) with the real generated types: sensor frames,
// gc/state and teammates' messages in; commands and the team message out; round trips and the
// clipping of each value to its IDL field.

#include <fourlegs/stack/robot_idl.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace fourlegs::stack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

::fourlegs::SensorFrame sensor_frame() {
  ::fourlegs::SensorFrame frame;
  frame.team(1);
  frame.player(3);
  frame.header().frame(77);
  frame.image_width(::fourlegs::CAMERA_WIDTH);
  frame.image_height(::fourlegs::CAMERA_HEIGHT);
  frame.image_yuv422().assign(::fourlegs::CAMERA_IMAGE_BYTES, 0x80);
  frame.image_yuv422()[5] = 17;
  frame.head().tilt_deg(-45.0f);
  frame.head().pan_deg(12.5f);
  frame.head().crane_deg(50.0f);
  frame.head().mouth_deg(40.0f);
  frame.paw_left(true);
  frame.chest_ir_cm(18.25f);
  frame.rear_leg_effort(0.75f);
  frame.turn_effort(0.5f);
  frame.odometry().forward_cm(1.5f);
  frame.odometry().left_cm(-0.25f);
  frame.odometry().turn_ccw_deg(3.0f);
  return frame;
}

TEST(RobotIdl, SensorFrameIsTheStacksInput) {
  const ::fourlegs::SensorFrame frame = sensor_frame();
  const StackInput input = stack_input_from(frame);
  EXPECT_EQ(input.frame, 77u);
  EXPECT_EQ(input.image_width, 208);
  EXPECT_EQ(input.image_height, 160);
  ASSERT_EQ(input.image_yuyv.size(), ::fourlegs::CAMERA_IMAGE_BYTES);
  EXPECT_EQ(input.image_yuyv.data(), frame.image_yuv422().data()) << "a view, not a copy";
  EXPECT_EQ(input.image_yuyv[5], 17);
  EXPECT_EQ(input.body.head.tilt_deg, -45.0);
  EXPECT_EQ(input.body.head.pan_deg, 12.5);
  EXPECT_EQ(input.body.head.crane_deg, 50.0);
  EXPECT_EQ(input.body.head.mouth_deg, 40.0);
  EXPECT_TRUE(input.body.paw_left);
  EXPECT_FALSE(input.body.paw_right);
  EXPECT_EQ(input.body.chest_ir_cm, 18.25);
  EXPECT_EQ(input.body.rear_leg_effort, 0.75);
  EXPECT_EQ(input.body.turn_effort, 0.5);
  EXPECT_EQ(input.body.odometry_forward_cm, 1.5);
  EXPECT_EQ(input.body.odometry_left_cm, -0.25);
  EXPECT_EQ(input.body.odometry_turn_ccw_deg, 3.0);
  // Team inbox, game state and lost teammates are the shell's.
  EXPECT_TRUE(input.new_reports.empty());
  EXPECT_TRUE(input.teammates_lost.empty());
  EXPECT_FALSE(input.game.heard);
}

::fourlegs::GameState game_state() {
  ::fourlegs::GameState state;
  state.state(::fourlegs::STATE_PLAYING);
  state.first_half(false);
  state.kick_off_team(::fourlegs::TEAM_RED);
  state.secs_remaining(321);
  state.drop_in_team(kNoDropInTeam);
  state.drop_in_time(12);
  state.teams()[0].score(2);
  state.teams()[1].score(5);
  state.teams()[1].formation(3);
  state.teams()[1].players()[2].penalty(1);  // red 3: ball holding
  state.teams()[1].players()[2].secs_till_unpenalised(25);
  state.teams()[1].players()[0].penalty(4);  // red 1
  state.teams()[0].players()[1].penalty(3);  // blue 2: not red's
  return state;
}

TEST(RobotIdl, GameStateInTheRobotsTerms) {
  const localisation::GameInfo red3 = game_info_from(game_state(), league::Team::Red, 3, 900);
  EXPECT_TRUE(red3.heard);
  EXPECT_EQ(red3.last_heard_frame, 900u);
  EXPECT_EQ(red3.state, static_cast<int>(::fourlegs::STATE_PLAYING));
  EXPECT_FALSE(red3.first_half);
  EXPECT_TRUE(red3.own_kick_off);
  EXPECT_EQ(red3.secs_remaining, 321);
  EXPECT_TRUE(red3.penalised);
  EXPECT_EQ(red3.secs_till_unpenalised, 25);
  EXPECT_EQ(red3.player_penalised, (std::array<bool, 4>{true, false, true, false}));
  EXPECT_EQ(red3.formation, 3);
  EXPECT_FALSE(red3.drop_in_by_own_team) << "no ball out yet";
  EXPECT_EQ(red3.drop_in_time_s, 12);
  EXPECT_EQ(red3.own_score, 5);
  EXPECT_EQ(red3.opponent_score, 2);

  const localisation::GameInfo blue2 = game_info_from(game_state(), league::Team::Blue, 2, 900);
  EXPECT_FALSE(blue2.own_kick_off);
  EXPECT_TRUE(blue2.penalised);
  EXPECT_EQ(blue2.player_penalised, (std::array<bool, 4>{false, true, false, false}));
  EXPECT_EQ(blue2.own_score, 2);
  EXPECT_EQ(blue2.opponent_score, 5);
}

TEST(RobotIdl, DropInTeamSaysWhoKickedTheBallOut) {
  ::fourlegs::GameState state = game_state();
  state.drop_in_team(::fourlegs::TEAM_BLUE);
  EXPECT_EQ(game_info_from(state, league::Team::Blue, 1, 0).drop_in_by_own_team, true);
  EXPECT_EQ(game_info_from(state, league::Team::Red, 1, 0).drop_in_by_own_team, false);
}

player::TeamShare share() {
  player::TeamShare share;
  share.pose = {120.5, 310.25, 87.5};
  share.position_variance_cm2 = 150.0;
  share.heading_variance_deg2 = 30.0;
  share.time_to_reach_ball_ms = 2500.0;
  share.has_grabbed_ball = true;
  share.has_seen_ball = true;
  share.has_lost_ball = false;
  share.role = league::Role::Attacker;
  share.role_counter = 12;
  share.formation = 2;
  share.wireless_down = true;
  share.missing_teammates = {true, false, false, true};
  share.game_state = 3;
  share.ball_valid = true;
  share.ball = {200.0, 400.5};
  share.ball_variance_cm2 = 64.0;
  share.activity = "grab dribble to the target goal";
  return share;
}

TEST(RobotIdl, TeamMessageCarriesTheShareUnderItsKey) {
  const ::fourlegs::TeamMessage message = team_message_from(share(), league::Team::Red, 2, 455);
  EXPECT_EQ(message.team(), 1);
  EXPECT_EQ(message.player(), 2);
  EXPECT_EQ(message.header().frame(), 455u);
  EXPECT_EQ(message.header().sender().kind(), ::fourlegs::PROCESS_ROBOT_AGENT);
  EXPECT_EQ(message.header().sender().team(), 1);
  EXPECT_EQ(message.header().sender().player(), 2);
  EXPECT_EQ(message.time_to_reach_ball_ms(), 2500);
  EXPECT_EQ(message.role(), static_cast<std::uint8_t>(league::Role::Attacker));
  EXPECT_EQ(message.formation(), 2);
  EXPECT_FALSE(message.penalised());
  EXPECT_TRUE(message.wireless_down());
  EXPECT_EQ(message.missing_players(), 0b1001);  // bit p - 1: players 1 and 4
  EXPECT_EQ(message.game_state(), 3);
  EXPECT_EQ(message.activity().to_string(), "grab dribble to the target goal");
}

TEST(RobotIdl, TeamMessageRoundTripsToTheTeammatesReport) {
  const ::fourlegs::TeamMessage message = team_message_from(share(), league::Team::Red, 2, 455);
  const auto report = teammate_report_from(message, league::Team::Red, 4, 460);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->player, 2);
  EXPECT_EQ(report->received_frame, 460u);
  EXPECT_EQ(report->pose.x_cm, 120.5);
  EXPECT_EQ(report->pose.y_cm, 310.25);
  EXPECT_EQ(report->pose.heading_deg, 87.5);
  EXPECT_EQ(report->position_variance_cm2, 150.0);
  EXPECT_EQ(report->heading_variance_deg2, 30.0);
  EXPECT_EQ(report->time_to_reach_ball_ms, 2500.0);
  EXPECT_TRUE(report->has_grabbed_ball);
  EXPECT_TRUE(report->has_seen_ball);
  EXPECT_FALSE(report->has_lost_ball);
  EXPECT_EQ(report->role, static_cast<int>(league::Role::Attacker));
  EXPECT_EQ(report->role_counter, 12);
  EXPECT_FALSE(report->penalised);
  EXPECT_TRUE(report->ball_valid);
  EXPECT_EQ(report->ball.x_cm, 200.0);
  EXPECT_EQ(report->ball.y_cm, 400.5);
  EXPECT_EQ(report->ball_variance_cm2, 64.0);
}

TEST(RobotIdl, OwnMessagesAndOtherTeamsAreNotTeammates) {
  const ::fourlegs::TeamMessage message = team_message_from(share(), league::Team::Red, 2, 455);
  EXPECT_FALSE(teammate_report_from(message, league::Team::Red, 2, 460)) << "its own, looped back";
  EXPECT_FALSE(teammate_report_from(message, league::Team::Blue, 3, 460));
}

TEST(RobotIdl, PlayerOutOfRangeReachesTheWorldModelWhichDropsIt) {
  // The adapter keeps the number as sent; team_comms' validation and the world model's teammate
  // table (players 1..4) reject it.
  ::fourlegs::TeamMessage message = team_message_from(share(), league::Team::Red, 2, 455);
  message.player(9);
  const auto report = teammate_report_from(message, league::Team::Red, 2, 460);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->player, 9);
}

TEST(RobotIdl, TeamMessageValuesAreClippedToTheirFields) {
  player::TeamShare big = share();
  big.time_to_reach_ball_ms = 1e9;
  big.role_counter = 1'000'000;
  big.game_state = 300;
  big.activity = std::string(100, 'a');
  const ::fourlegs::TeamMessage high = team_message_from(big, league::Team::Blue, 1, 0);
  EXPECT_EQ(high.time_to_reach_ball_ms(), 32767);
  EXPECT_EQ(high.role_counter(), 65535);
  EXPECT_EQ(high.game_state(), 254);
  EXPECT_EQ(high.activity().to_string().size(), kActivityLimit);

  player::TeamShare small = share();
  small.time_to_reach_ball_ms = -1e9;  // the grabbing bonus can drive it far below zero
  small.role_counter = -3;
  small.game_state = -1;
  const ::fourlegs::TeamMessage low = team_message_from(small, league::Team::Blue, 1, 0);
  EXPECT_EQ(low.time_to_reach_ball_ms(), -32767);
  EXPECT_EQ(low.role_counter(), 0);
  EXPECT_EQ(low.game_state(), 0);

  player::TeamShare unheard = share();
  unheard.game_state.reset();
  EXPECT_EQ(team_message_from(unheard, league::Team::Blue, 1, 0).game_state(), ::fourlegs::GAME_STATE_NOT_HEARD);
}

TEST(RobotIdl, NonFinitePosesPassToTheReceiversValidation) {
  // The adapter does not judge a NaN pose; team_comms' validation of the receiving robot
  // rejects the sample (a range check on every field, DESIGN.md "Security and trust").
  player::TeamShare lost = share();
  lost.pose.x_cm = kNaN;
  const ::fourlegs::TeamMessage message = team_message_from(lost, league::Team::Blue, 1, 0);
  EXPECT_TRUE(std::isnan(message.self().pose().x_cm()));
  const auto report = teammate_report_from(message, league::Team::Blue, 3, 0);
  ASSERT_TRUE(report);
  EXPECT_TRUE(std::isnan(report->pose.x_cm));
}

TEST(RobotIdl, CommandAnswersItsFrameUnderTheRobotsKey) {
  actuation::Actuator actuator;
  ASSERT_EQ(actuator.walk(actuation::WalkCommand::grab_dribble(8.0, -3.25, 12.0, actuation::kAllStepSizes)),
            actuation::WalkVerdict::Accepted);
  actuator.head_joints(-45, 0, 50);
  actuator.kick(actuation::Kick::GapKick);
  const ::fourlegs::ActuatorCommand command = actuator_command_from(actuator.end_frame(), league::Team::Blue, 4, 1201);
  EXPECT_EQ(command.team(), 0);
  EXPECT_EQ(command.player(), 4);
  EXPECT_EQ(command.answers_frame(), 1201u);
  EXPECT_EQ(command.header().frame(), 1201u);
  EXPECT_EQ(command.header().sender().kind(), ::fourlegs::PROCESS_ROBOT_AGENT);
  EXPECT_EQ(command.header().sender().team(), 0);
  EXPECT_EQ(command.header().sender().player(), 4);
  EXPECT_EQ(command.walk().forward(), 8.0f);
  EXPECT_EQ(command.walk().cmd_type().to_string(), "ddd");
  EXPECT_EQ(command.walk().walk_type(), static_cast<std::uint8_t>(actuation::WalkType::GrabDribble));
  EXPECT_EQ(command.head().tilt_deg(), -45.0f);
  EXPECT_EQ(command.kick(), static_cast<std::uint8_t>(actuation::Kick::GapKick));
}

}  // namespace
}  // namespace fourlegs::stack
