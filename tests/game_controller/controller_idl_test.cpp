// The game controller's IDL conversions (controller_idl.hpp) with the real generated types.

#include <fourlegs/game_controller/controller_idl.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace fourlegs::game_controller {
namespace {

TEST(ControllerIdl, TheWorldViewTakesTheTruthAndNobodyIsNone) {
  WorldState world;
  world.sim_time_ms(123456);
  world.ball().x_cm(12.5f);
  world.ball().y_cm(-40.0f);
  world.ball().z_cm(4.2f);
  world.robots()[5].active(true);
  world.robots()[5].pose().x_cm(100.0f);
  world.robots()[5].pose().heading_deg(90.0f);
  world.last_touch_team(1);
  world.last_touch_player(2);
  world.holder_team(255);
  world.holder_player(0);
  world.holding_ms(700);
  const WorldView view = to_world_view(world);
  EXPECT_EQ(view.sim_time_ms, 123456u);
  EXPECT_DOUBLE_EQ(view.ball_cm.x_cm, 12.5);
  EXPECT_DOUBLE_EQ(view.ball_cm.y_cm, -40.0);
  EXPECT_NEAR(view.ball_z_cm, 4.2, 1e-6);
  EXPECT_TRUE(view.robots[5].active);
  EXPECT_FALSE(view.robots[4].active);
  EXPECT_DOUBLE_EQ(view.robots[5].pose.x_cm, 100.0);
  EXPECT_DOUBLE_EQ(view.robots[5].pose.heading_deg, 90.0);
  EXPECT_EQ(view.last_touch_slot, league::slot_of(league::Team::Red, 2));
  EXPECT_FALSE(view.holder_slot) << "team 255 holds nothing";
  world.holder_team(0);
  world.holder_player(9);
  EXPECT_FALSE(to_world_view(world).holder_slot) << "player 9 is no robot";
  EXPECT_EQ(view.holding_ms, 700u);
}

TEST(ControllerIdl, ATeamMessageIsHeardInTheControllersTerms) {
  TeamMessage message;
  message.team(1);
  message.player(4);
  message.role(static_cast<uint8_t>(league::Role::Defender));
  message.has_lost_ball(true);
  message.wireless_down(true);
  message.missing_players(0b0101);
  message.game_state(static_cast<uint8_t>(Phase::Playing));
  message.self().pose().x_cm(50.0f);  // red's team frame: red attacks the other way
  message.self().pose().y_cm(-100.0f);
  message.activity("grab dribble");
  const auto heard = to_heard_message(message);
  ASSERT_TRUE(heard);
  EXPECT_EQ(heard->slot, league::slot_of(league::Team::Red, 4));
  EXPECT_EQ(heard->view.role, league::Role::Defender);
  EXPECT_TRUE(heard->view.has_lost_ball);
  EXPECT_TRUE(heard->view.wireless_down);
  EXPECT_EQ(heard->view.missing_players, 0b0101);
  EXPECT_EQ(heard->view.game_state, Phase::Playing);
  const league::Pose world = league::team_to_world(league::Pose{50.0, -100.0, 0.0}, league::Team::Red);
  EXPECT_DOUBLE_EQ(heard->believed_world.x_cm, world.x_cm);
  EXPECT_DOUBLE_EQ(heard->believed_world.y_cm, world.y_cm);
  EXPECT_EQ(heard->activity, "grab dribble");

  message.role(77);
  message.game_state(GAME_STATE_NOT_HEARD);
  const auto odd = to_heard_message(message);
  ASSERT_TRUE(odd);
  EXPECT_FALSE(odd->view.role) << "77 is no role code";
  EXPECT_FALSE(odd->view.game_state) << "255: it has not heard the controller";
  message.game_state(42);
  EXPECT_FALSE(to_heard_message(message)->view.game_state) << "42 is no phase";

  message.team(2);
  EXPECT_FALSE(to_heard_message(message)) << "team 2 names no robot";
  message.team(0);
  message.player(0);
  EXPECT_FALSE(to_heard_message(message)) << "player 0 names no robot";
}

TEST(ControllerIdl, ProcessRequestsRoundTripThroughGameEvent) {
  const std::vector<ProcessRequest> requests = {
      {ProcessRequest::Kind::Kill, {script::ProcessTarget::Kind::Robot, {league::Team::Red, 3}}, 0},
      {ProcessRequest::Kind::Restart, {script::ProcessTarget::Kind::Controller, {}}, 2500},
      {ProcessRequest::Kind::Stall, {script::ProcessTarget::Kind::Simulator, {}}, 1000},
      {ProcessRequest::Kind::KillAndRestart, {script::ProcessTarget::Kind::Controller, {}}, 3000},
  };
  for (const auto& request : requests) {
    ControllerEvent event;
    event.kind = EventKind::RobotKill;
    event.process = request;
    const GameEvent sent = to_game_event(event, Header{});
    const auto received = process_request_of(sent);
    ASSERT_TRUE(received);
    EXPECT_EQ(received->kind, request.kind);
    EXPECT_EQ(received->target.kind, request.target.kind);
    if (request.target.kind == script::ProcessTarget::Kind::Robot) {
      EXPECT_EQ(received->target.robot, request.target.robot);
    }
    EXPECT_EQ(received->delay_ms, request.delay_ms);
  }
  ControllerEvent plain;
  plain.kind = EventKind::Goal;
  const GameEvent goal = to_game_event(plain, Header{});
  EXPECT_EQ(goal.process().kind(), PROCESS_NONE);
  EXPECT_FALSE(process_request_of(goal)) << "a goal asks nothing of the launcher";
}

TEST(ControllerIdl, ARequestNamingNoProcessIsRefused) {
  GameEvent event;
  event.process().kind(PROCESS_KILL);
  event.process().target(TARGET_ROBOT);
  event.process().team(3);
  event.process().player(1);
  EXPECT_FALSE(process_request_of(event));
  event.process().team(0);
  event.process().player(5);
  EXPECT_FALSE(process_request_of(event));
  event.process().player(4);
  EXPECT_TRUE(process_request_of(event));
}

TEST(ControllerIdl, AGameEventCarriesTheDecisionAndTheResult) {
  ControllerEvent event;
  event.kind = EventKind::Penalty;
  event.revision = 17;
  event.game_time_ms = 65432;
  event.team = league::Team::Red;
  event.player = 2;
  event.penalty = league::Penalty::BallHolding;
  event.place = {-120.0, 50.0, 180.0};
  event.line = 12;
  event.result = ScriptResult{Verdict::Fail, 12, "FAIL line 12: ..."};
  event.reason = std::string(300, 'x');
  const GameEvent out = to_game_event(event, Header{});
  EXPECT_EQ(out.kind(), EVENT_PENALTY);
  EXPECT_EQ(out.revision(), 17u);
  EXPECT_EQ(out.game_time_ms(), 65432u);
  EXPECT_EQ(out.team(), 1);
  EXPECT_EQ(out.player(), 2);
  EXPECT_EQ(out.penalty(), static_cast<uint16_t>(league::Penalty::BallHolding));
  EXPECT_FLOAT_EQ(out.place().x_cm(), -120.0f);
  EXPECT_FLOAT_EQ(out.place().heading_deg(), 180.0f);
  EXPECT_EQ(out.verdict(), VERDICT_FAIL);
  EXPECT_EQ(out.line(), 12u);
  EXPECT_EQ(out.reason().size(), 256u) << "cut to the IDL's string<256>";
  ControllerEvent nobody;
  nobody.kind = EventKind::StateChange;
  const GameEvent state = to_game_event(nobody, Header{});
  EXPECT_EQ(state.team(), 255) << "255: the event concerns no team";
  EXPECT_EQ(state.verdict(), VERDICT_NONE);
  EXPECT_EQ(state.kind(), EVENT_STATE_CHANGE);
  nobody.kind = EventKind::Console;
  EXPECT_EQ(to_game_event(nobody, Header{}).kind(), EVENT_CONSOLE);
}

TEST(ControllerIdl, TheGameStateIsTheRefereesStatus) {
  GameStatus status;
  status.phase = Phase::Set;
  status.first_half = false;
  status.kick_off_team = 1;
  status.secs_remaining = 321;
  status.score = {2, 3};
  status.formation = {4, 5};
  status.players[1][2] = {league::Penalty::PlayerPushing, 25};
  status.game_time_ms = 400000;
  status.revision = 99;
  const GameState state = to_game_state(status, Header{});
  EXPECT_EQ(state.state(), fourlegs::GamePhase::STATE_SET);
  EXPECT_FALSE(state.first_half());
  EXPECT_EQ(state.kick_off_team(), 1);
  EXPECT_EQ(state.secs_remaining(), 321u);
  EXPECT_EQ(state.teams()[0].score(), 2);
  EXPECT_EQ(state.teams()[1].score(), 3);
  EXPECT_EQ(state.teams()[1].team_colour(), 1);
  EXPECT_EQ(state.teams()[0].formation(), 4);
  EXPECT_EQ(state.teams()[1].players()[2].penalty(), static_cast<uint16_t>(league::Penalty::PlayerPushing));
  EXPECT_EQ(state.teams()[1].players()[2].secs_till_unpenalised(), 25);
  EXPECT_EQ(state.game_time_ms(), 400000u);
  EXPECT_EQ(state.revision(), 99u);
}

TEST(ControllerIdl, ASimRequestIsASimControl) {
  SimRequest request;
  request.kind = SimRequest::ReturnRobot;
  request.team = 1;
  request.player = 4;
  request.place = {10.0, -20.0, 90.0};
  const SimControl control = to_sim_control(request, 8, Header{});
  EXPECT_EQ(control.revision(), 8u);
  EXPECT_EQ(control.command(), SIM_RETURN_ROBOT);
  EXPECT_EQ(control.team(), 1);
  EXPECT_EQ(control.player(), 4);
  EXPECT_FLOAT_EQ(control.place().y_cm(), -20.0f);
  request.team = -1;  // a request that concerns no team
  EXPECT_EQ(to_sim_control(request, 9, Header{}).team(), 0);
}

}  // namespace
}  // namespace fourlegs::game_controller
