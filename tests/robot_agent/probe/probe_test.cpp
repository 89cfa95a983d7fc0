// The behaviour probe against the thesis: each query on situations whose answer is worked out
// here by hand from the thesis's algorithms (6.1-6.4, 5.2-5.3, 7.1, 7.4.1, 7.5, 7.6, Table 2.1),
// bad requests (malformed JSON, unknown keys, wrong types, out-of-range values, "NaN" strings)
// and the recorded situations of data/probe_cases.jsonl through run_probe.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <streambuf>
#include <string>
#include <string_view>

#include "fourlegs/actuation/actuator.hpp"
#include "fourlegs/localisation/world_model.hpp"
#include "fourlegs/player/player.hpp"
#include "fourlegs/probe/probe.hpp"

namespace fourlegs::probe {
namespace {

using nlohmann::json;

// Field of reference-facts, restated so the expectations below are plain arithmetic.
constexpr double kW = 363.0;
constexpr double kL = 542.0;
constexpr double kTol = 1e-6;

// Each helper asks in a session of its own; the tests of the counts keep one session.
std::string answer_line(std::string_view line) { return ProbeSession().answer_line(line); }

json ask(const json& request) { return json::parse(answer_line(request.dump())); }

json result_of(const std::string& query, const json& world) {
  const json answer = ask({{"query", query}, {"world", world}});
  EXPECT_TRUE(answer.at("ok").get<bool>()) << answer.dump();
  return answer.value("result", json::object());
}

std::string error_of(const std::string& line) {
  const json answer = json::parse(answer_line(line));
  EXPECT_FALSE(answer.at("ok").get<bool>()) << line;
  return answer.value("error", "");
}

void expect_point(const json& point, double x_cm, double y_cm) {
  EXPECT_NEAR(point.at("x_cm").get<double>(), x_cm, kTol) << point.dump();
  EXPECT_NEAR(point.at("y_cm").get<double>(), y_cm, kTol) << point.dump();
}

double heading_between_deg(double from_x, double from_y, double to_x, double to_y) {
  const double deg = std::atan2(to_y - from_y, to_x - from_x) * 180.0 / M_PI;
  return deg < 0 ? deg + 360.0 : deg;
}

// Algorithm 6.1 Zone 2 (286 < ballY <= 406.5): base (ballX, ballY - 80), offset 40. Algorithm
// 6.2 with no attacker mate takes the last branch, supX - offsetX.
TEST(Probe, SupporterZone2FollowsAlgorithms61And62) {
  const json r = result_of("supporter_position", {{"ball", {{"x", 100}, {"y", 300}}}});
  EXPECT_EQ(r["zone"], 2);
  EXPECT_NEAR(r["base"]["sup_x_cm"].get<double>(), 100.0, kTol);
  EXPECT_NEAR(r["base"]["sup_y_cm"].get<double>(), 220.0, kTol);
  EXPECT_NEAR(r["base"]["offset_x_cm"].get<double>(), 40.0, kTol);
  expect_point(r["position"], 60.0, 220.0);
  EXPECT_FALSE(r["minimum_back_line_applied"].get<bool>());
}

// Algorithm 6.2 lines 24-25: an attacker left of the ball puts the supporter on its right.
TEST(Probe, SupporterBacksUpOppositeTheAttacker) {
  const json r =
      result_of("supporter_position", {{"ball", {{"x", 100}, {"y", 300}}},
                                       {"teammates", {{{"player", 3}, {"x", 50}, {"y", 280}, {"role", "attacker"}}}}});
  expect_point(r["position"], 140.0, 220.0);
  EXPECT_EQ(r["attacker_mate"]["player"], 3);
}

// Zone 1 (ballY > 406.5): supX = min(max(300, 60), 363 - 60) = 300, supY = 450 - 64 = 386,
// offset 60, and the side towards the inside of the field: 300 - 60.
TEST(Probe, SupporterZone1MovesTowardsTheInside) {
  const json r = result_of("supporter_position", {{"ball", {{"x", 300}, {"y", 450}}}});
  EXPECT_EQ(r["zone"], 1);
  expect_point(r["position"], 240.0, 386.0);
}

// Zone 3 near the left touch line: base (40, max(250 - 40, 100)) = (40, 210), offset 80; 40 is
// within 60 cm of the edge, so the inside side: 40 + 80.
TEST(Probe, SupporterZone3NearTheEdge) {
  const json r = result_of("supporter_position", {{"ball", {{"x", 20}, {"y", 250}}}});
  EXPECT_EQ(r["zone"], 3);
  expect_point(r["position"], 120.0, 210.0);
}

// Zone 4 with the ball unseen: 6.2 drops the base (W/2, 0.45 L) by 20 cm, but with the ball in
// the defensive third 7.2.3's back line at 0.45 L holds it.
TEST(Probe, SupporterZone4UnseenBallHeldOnTheBackLine) {
  const json r = result_of("supporter_position", {{"ball", {{"x", kW / 2}, {"y", 100}, {"seen", false}}}});
  EXPECT_EQ(r["zone"], 4);
  expect_point(r["adjusted"], kW / 2, 0.45 * kL - 20.0);
  expect_point(r["position"], kW / 2, 0.45 * kL);
  EXPECT_TRUE(r["minimum_back_line_applied"].get<bool>());
}

// Algorithm 6.3 in each zone (Zone 2 with reference-facts' max).
TEST(Probe, StrikerPositionPerZone) {
  json r = result_of("striker_position", {{"ball", {{"x", 250}, {"y", 500}}}});
  EXPECT_EQ(r["zone"], 1);
  expect_point(r["position"], kW / 2, 460.0);  // min(500 - 40, 542 - 80)
  r = result_of("striker_position", {{"ball", {{"x", 100}, {"y", 320}}}});
  EXPECT_EQ(r["zone"], 2);
  expect_point(r["position"], kW - 60.0, 280.0);  // ball left: right side; max(320 - 40, 271)
  r = result_of("striker_position", {{"ball", {{"x", 250}, {"y", 100}}}});
  EXPECT_EQ(r["zone"], 3);
  expect_point(r["position"], 60.0, kL / 2 + 80.0);
}

// Algorithm 6.4 in each zone.
TEST(Probe, DefenderPositionPerZone) {
  json r = result_of("defender_position", {{"ball", {{"x", 300}, {"y", 400}}}});
  EXPECT_EQ(r["zone"], 1);
  expect_point(r["position"], kW / 2 + (300 - kW / 2) / 2, 0.32 * kL);
  r = result_of("defender_position", {{"ball", {{"x", 100}, {"y", 300}}}});
  EXPECT_EQ(r["zone"], 2);
  expect_point(r["position"], (100 + kW / 2) / 2, 120.0);  // max(65 + 27, 300 * 0.4)
  r = result_of("defender_position", {{"ball", {{"x", 300}, {"y", 50}}}});
  EXPECT_EQ(r["zone"], 3);
  expect_point(r["position"], 230.0, 85.0);  // min(300 - 70, W/2 + 80), max(50, 65 + 20)
}

// 6.5.2: in position (8 cm from (W/2, 92)), facing up, a seen ball 70 cm ahead coming at
// 5 cm/frame straight at the robot: block. Seeing the own goal or a 12 cm/frame ball: no.
TEST(Probe, DefenderBlocksAFastBallComingAtIt) {
  json world = {{"self", {{"x", kW / 2}, {"y", 100}, {"heading", 90}}},
                {"ball", {{"x", kW / 2}, {"y", 170}, {"vx", 0}, {"vy", -5}}}};
  json r = result_of("defender_position", world);
  expect_point(r["position"], kW / 2, 92.0);
  EXPECT_TRUE(r["block"].get<bool>());
  world["own_goal_visible"] = true;
  EXPECT_FALSE(result_of("defender_position", world)["block"].get<bool>());
  world["own_goal_visible"] = false;
  world["ball"]["vy"] = -12;
  EXPECT_FALSE(result_of("defender_position", world)["block"].get<bool>());
}

// The goalie guards 35 cm out on the line from the goal centre to the ball, facing it; it
// blocks a shot and clears a still ball in its box.
TEST(Probe, GoaliePositionAndActions) {
  json r = result_of("goalie_position", {{"player", 1}, {"ball", {{"x", kW / 2}, {"y", 200}}}});
  EXPECT_NEAR(r["position"]["x_cm"].get<double>(), kW / 2, kTol);
  EXPECT_NEAR(r["position"]["y_cm"].get<double>(), 35.0, kTol);
  EXPECT_NEAR(r["position"]["heading_deg"].get<double>(), 90.0, kTol);
  EXPECT_EQ(r["action"], "position");
  const json self = {{"x", kW / 2}, {"y", 35}, {"heading", 90}};
  r = result_of("goalie_position", {{"self", self}, {"ball", {{"x", kW / 2}, {"y", 100}, {"vy", -5}}}});
  EXPECT_EQ(r["action"], "block");
  r = result_of("goalie_position", {{"self", self}, {"ball", {{"x", kW / 2}, {"y", 50}}}});
  EXPECT_EQ(r["action"], "clear");
  EXPECT_EQ(r["clear_plan"]["kick"], "paw_kick");
  EXPECT_NEAR(r["clear_plan"]["clear_heading_deg"].get<double>(), 90.0, kTol);
  EXPECT_NEAR(r["clear_plan"]["stand"]["y_cm"].get<double>(), 50.0 - 24.0, kTol);
  // By the goal line left of the goal: the side swipe from the goal side.
  r = result_of("goalie_position", {{"self", self}, {"ball", {{"x", 120}, {"y", 10}}}});
  EXPECT_EQ(r["clear_plan"]["kick"], "swipe_to_the_right");
  EXPECT_GT(r["clear_plan"]["stand"]["x_cm"].get<double>(), 120.0);
}

// Algorithm 5.2 line 3: a robot facing its own goal over a ball in the defensive third
// (selfH2OGoalH = 270 - 270 = 0 < 60) avoids its own goal, DAD ballH2CenterH = 90.
TEST(Probe, AttackerFacingOwnGoalInDefensiveThirdAvoidsIt) {
  const json r = result_of("attacker_action", {{"self", {{"x", kW / 2}, {"y", 120}, {"heading", 270}}},
                                               {"ball", {{"x", kW / 2}, {"y", 100}}}});
  EXPECT_EQ(r["action"], "AVOID_OWN_GOAL");
  EXPECT_NEAR(r["dad_deg"].get<double>(), 90.0, kTol);
  EXPECT_NEAR(r["activate_distance_cm"].get<double>(), 40.0, kTol);  // CLOSE_DISTANCE
  EXPECT_EQ(r["selected_by"], "Algorithm 5.2 line 6");
  EXPECT_EQ(r["field_third"], "defensive");
}

// Algorithm 5.2 line 2: a grabbed ball in the defensive third goes up the field towards the
// middle, ballH2CenterH = heading from the ball to (W/2, ballY + 200).
TEST(Probe, AttackerWithGrabbedBallInDefensiveThird) {
  const json r = result_of(
      "attacker_action",
      {{"self", {{"x", 100}, {"y", 80}, {"heading", 90}}}, {"ball", {{"x", 100}, {"y", 100}}}, {"grabbed", true}});
  EXPECT_EQ(r["action"], "GRAB_DRIBBLE_DAD");
  EXPECT_NEAR(r["dad_deg"].get<double>(), heading_between_deg(100, 100, kW / 2, 300), 1e-5);
  EXPECT_NEAR(r["activate_distance_cm"].get<double>(), 17.0, kTol);  // GRAB_DIST
  EXPECT_TRUE(r["requires_grab"].get<bool>());
}

// Algorithm 5.3 line 12: facing up the field straight at the ball (|selfH2CenterH| = 0 < 20).
TEST(Probe, AttackerFacingUpFieldDribbles) {
  const json r = result_of("attacker_action", {{"self", {{"x", kW / 2}, {"y", 80}, {"heading", 90}}},
                                               {"ball", {{"x", kW / 2}, {"y", 100}}}});
  EXPECT_EQ(r["action"], "DRIBBLE");
  EXPECT_NEAR(r["dad_deg"].get<double>(), 90.0, kTol);
  EXPECT_EQ(r["selected_by"], "Algorithm 5.3 line 12");
}

// Algorithm 5.3 lines 4-8: selfH2CenterH = 140 - 90 = 50, in [45, 60) and not negative.
TEST(Probe, AttackerSideSwipeInDefensiveThird) {
  const json r =
      result_of("attacker_action", {{"self", {{"x", kW / 2}, {"y", 80}, {"heading", 140}}},
                                    {"ball", {{"x", kW / 2}, {"y", 100}, {"heading", 0}, {"distance", 20}}}});
  EXPECT_EQ(r["action"], "UPENN_LEFT");
  EXPECT_NEAR(r["dad_deg"].get<double>(), 90.0, kTol);
  EXPECT_NEAR(r["ball_heading_deg"].get<double>(), 0.0, kTol);
}

// 5.2.5 criterion 1 from the obstacle list: two points between robot and ball (within 30 cm
// beyond it) and two behind the robot. Algorithm 5.2 line 21: contested, selfH < 180, not near
// an edge, selfH2TGoalH = 0: dribble towards ballH2TGoalH = 90.
TEST(Probe, AttackerContestedByObstaclesDribbles) {
  const json obstacles = {{{"x", kW / 2}, {"y", 110}},
                          {{"x", 185}, {"y", 115}},
                          {{"x", kW / 2}, {"y", 60}},
                          {{"x", 178}, {"y", 55}},
                          {{"x", 300}, {"y", 300}}};
  const json r = result_of("attacker_action", {{"self", {{"x", kW / 2}, {"y", 80}, {"heading", 90}}},
                                               {"ball", {{"x", kW / 2}, {"y", 100}}},
                                               {"obstacles", obstacles}});
  EXPECT_EQ(r["contested"]["gps_obstacles_between"], 2);
  EXPECT_EQ(r["contested"]["gps_obstacles_behind"], 2);
  EXPECT_TRUE(r["contested"]["by_gps_obstacles"].get<bool>());
  EXPECT_TRUE(r["contested"]["contested"].get<bool>());
  EXPECT_EQ(r["action"], "DRIBBLE");
  EXPECT_EQ(r["selected_by"], "Algorithm 5.2 line 21");
  // The same through the explicit inputs: a paw hit (criterion 3) contests the ball too.
  const json paws = result_of("attacker_action", {{"self", {{"x", kW / 2}, {"y", 80}, {"heading", 90}}},
                                                  {"ball", {{"x", kW / 2}, {"y", 100}}},
                                                  {"contested", {{"paw_left", true}}}});
  EXPECT_TRUE(paws["contested"]["by_front_paws"].get<bool>());
  EXPECT_EQ(paws["selected_by"], "Algorithm 5.2 line 21");
}

// 7.4.1 term by term: 100 cm at 0.035 cm/ms; a ball 90 degrees to the left at 0.12 deg/ms;
// arriving at 90 with DAD 0: 1.3 * 90 / 0.12; 7 obstacle points: 70 ms; the bonuses; 25 lost
// frames: 2 * (25 - 15)^2.
TEST(Probe, TimeToReachBallHasEveryTerm) {
  const json r = result_of("time_to_reach_ball", {{"self", {{"x", kW / 2}, {"y", 100}, {"heading", 0}}},
                                                  {"ball", {{"x", kW / 2}, {"y", 200}}},
                                                  {"dad", 0},
                                                  {"obstacle_points_to_ball", 7},
                                                  {"attacker_last_frame", true},
                                                  {"grabbed", true},
                                                  {"lost_ball_frames", 25}});
  EXPECT_NEAR(r["time_to_walk_to_ball_ms"].get<double>(), 100.0 / 0.035, 1e-5);
  EXPECT_NEAR(r["time_to_turn_towards_ball_ms"].get<double>(), 750.0, 1e-5);
  EXPECT_NEAR(r["time_to_turn_to_dad_ms"].get<double>(), 975.0, 1e-5);
  EXPECT_NEAR(r["obstacle_delay_ms"].get<double>(), 70.0, kTol);
  EXPECT_NEAR(r["attacker_bonus_ms"].get<double>(), -800.0, kTol);
  EXPECT_NEAR(r["grabbing_bonus_ms"].get<double>(), -10000.0, kTol);
  EXPECT_NEAR(r["lost_ball_delay_ms"].get<double>(), 200.0, kTol);
  EXPECT_NEAR(r["total_ms"].get<double>(), 100.0 / 0.035 + 750 + 975 + 70 - 800 - 10000 + 200, 1e-5);
  EXPECT_EQ(r["dad_source"], "world");
}

// Without a DAD the probe uses the Player's: 5.2.3's DAD of the ball's region (the attacker
// action's DAD is shown beside it). Obstacles are counted as the Player counts them, in dodgy
// dog's 40 cm corridor to the ball (6 points: 60 ms; the one 22 cm off the line, inside 5.2.5's
// 50 cm corridor but not this one, and the one 40 cm off are not).
TEST(Probe, TimeToReachBallDerivesDadAndObstacles) {
  json obstacles = json::array();
  for (int i = 0; i < 6; ++i) obstacles.push_back({{"x", kW / 2 + 10}, {"y", 120 + 10 * i}});
  obstacles.push_back({{"x", kW / 2 + 22}, {"y", 150}});
  obstacles.push_back({{"x", kW / 2 + 40}, {"y", 150}});
  const json world = {{"self", {{"x", kW / 2}, {"y", 100}, {"heading", 90}}},
                      {"ball", {{"x", kW / 2}, {"y", 200}}},
                      {"obstacles", obstacles}};
  const json r = result_of("time_to_reach_ball", world);
  EXPECT_EQ(r["obstacle_points_to_ball"], 6);
  EXPECT_NEAR(r["obstacle_delay_ms"].get<double>(), 60.0, kTol);
  EXPECT_EQ(r["dad_source"], "ball_region");
  const json action = result_of("attacker_action", world);
  EXPECT_NEAR(r["dad_deg"].get<double>(), action["region_dad_deg"].get<double>(), kTol);
  EXPECT_EQ(r["selected_action"], action["action"]);
  EXPECT_NEAR(r["selected_action_dad_deg"].get<double>(), action["dad_deg"].get<double>(), kTol);
}

// The probe's inputs are the Player's (player/behaviour_inputs.hpp): the time to reach ball a
// Player computes from a world model and sends its teammates is the probe's for the same world.
// The ball lies in the offensive third off the centre, where the region's DAD is not 90.
TEST(Probe, TimeToReachBallIsWhatThePlayerSends) {
  localisation::WorldModel model;
  model.frame = 1;
  model.player = 3;
  model.self.pose = {80.0, 150.0, 30.0};
  model.ball.gps_valid = true;
  model.ball.visible = true;
  model.ball.global = {300.0, 450.0};
  model.ball.lost_frames = 20;
  model.gps_obstacles = {{{150.0, 250.0}, 1.0}, {{190.0, 300.0}, 1.0}};
  player::Player robot(league::Team::Blue, 3, player::BehaviourKind::Thesis);
  actuation::Actuator actuator;
  robot.step(model, actuator);
  const double sent_ms = robot.share(model).time_to_reach_ball_ms;
  const json r = result_of("time_to_reach_ball", {{"player", 3},
                                                  {"self", {{"x", 80}, {"y", 150}, {"heading", 30}}},
                                                  {"ball", {{"x", 300}, {"y", 450}}},
                                                  {"lost_ball_frames", 20},
                                                  {"obstacles", {{{"x", 150}, {"y", 250}}, {{"x", 190}, {"y", 300}}}}});
  EXPECT_EQ(r["obstacle_points_to_ball"], 2);
  EXPECT_NE(r["dad_deg"].get<double>(), 90.0);
  EXPECT_NEAR(r["total_ms"].get<double>(), sent_ms, 1e-5);
}

// Algorithm 7.1: the robot nearest the ball attacks; the rest of the assignment has one robot
// per player number. Player 1 is the goalie whatever happens (7.5).
TEST(Probe, RoleDecisionNearestRobotAttacks) {
  const json teammates = {{{"player", 3}, {"x", 100}, {"y", 100}, {"time_to_reach_ball", 5000}},
                          {{"player", 4}, {"x", 250}, {"y", 60}, {"time_to_reach_ball", 6000}}};
  json r = result_of("role", {{"player", 2},
                              {"self", {{"x", kW / 2}, {"y", 200}, {"heading", 90}}},
                              {"ball", {{"x", kW / 2}, {"y", 250}}},
                              {"teammates", teammates}});
  EXPECT_EQ(r["role"], "attacker");
  ASSERT_EQ(r["team"].size(), 3u);
  EXPECT_EQ(r["team"][0]["player"], 2);
  EXPECT_NE(r["team"][1]["role"], "attacker");
  EXPECT_NE(r["team"][2]["role"], "attacker");
  // 50 cm straight ahead: 50 / 0.035 ms, no turn, DAD 90 from Algorithm 5.3.
  EXPECT_NEAR(r["self_time_to_reach_ball_ms"].get<double>(), 50.0 / 0.035, 0.5);
  r = result_of("role", {{"player", 1}, {"teammates", teammates}});
  EXPECT_EQ(r["role"], "goalie");
}

// Algorithm 7.1 line 7: under 1500 ms a robot attacks even when a teammate is faster.
TEST(Probe, RoleDecisionCloseRobotAttacksAlongsideAFasterOne) {
  const json r = result_of(
      "role",
      {{"player", 2}, {"time_to_reach_ball", 1000}, {"teammates", {{{"player", 3}, {"time_to_reach_ball", 800}}}}});
  EXPECT_EQ(r["role"], "attacker");
  EXPECT_EQ(r["team"][1]["role"], "attacker");
  EXPECT_EQ(r["self_time_to_reach_ball_source"], "world");
}

// 7.5: wireless down after 45 frames without teammates and 2 s without the controller: the
// fixed roles. A teammate report with this robot's number is refused and counted.
TEST(Probe, RoleDecisionWirelessDownAndRejectedReports) {
  json r =
      result_of("role", {{"player", 4}, {"frames_since_teammate_message", 45}, {"ms_since_game_controller", 2000}});
  EXPECT_TRUE(r["wireless_down"].get<bool>());
  EXPECT_EQ(r["role"], "defender");
  r = result_of("role", {{"player", 2}, {"teammates", {{{"player", 2}}}}});
  EXPECT_EQ(r["rejected_reports"], 1);
  EXPECT_NE(r["last_rejected_report"].get<std::string>().find("own number"), std::string::npos);
}

TEST(Probe, WirelessDownThresholds) {
  EXPECT_FALSE(result_of("wireless_down", json::object())["wireless_down"].get<bool>());
  EXPECT_FALSE(result_of("wireless_down",
                         {{"frames_since_teammate_message", 44}, {"ms_since_game_controller", 5000}})["wireless_down"]
                   .get<bool>());
  const json r =
      result_of("wireless_down",
                {{"player", 3}, {"frames_since_teammate_message", nullptr}, {"ms_since_game_controller", nullptr}});
  EXPECT_TRUE(r["wireless_down"].get<bool>());
  EXPECT_EQ(r["fixed_role"], "attacker");
}

// Table 2.1's rows at 60, -90 and 110 degrees, as robot-local points: the table's frame has x
// positive left and its origin below the neck base, 13.5 cm ahead of the body centre.
TEST(Probe, HeadAnglesReproduceTable21) {
  struct Row {
    double table_x, table_z, pan, tilt, crane;
    bool limited;
  };
  for (const Row& row :
       {Row{86.6025, 50, 59.4275, 0.272559, -3.46988, false}, Row{-100, 6.12303e-15, -83.8196, -80, -3.39664, false},
        Row{93.9693, -34.202, 82.3516, -80, -22.8756, true}}) {
    const json r = result_of("head_angles", {{"look_at", {{"x", -row.table_x}, {"y", row.table_z + 13.5}, {"z", 0}}}});
    EXPECT_NEAR(r["unlimited"]["pan_deg"].get<double>(), row.pan, 0.01) << row.table_x;
    EXPECT_NEAR(r["unlimited"]["tilt_deg"].get<double>(), row.tilt, 0.01) << row.table_x;
    EXPECT_NEAR(r["unlimited"]["crane_deg"].get<double>(), row.crane, 0.01) << row.table_x;
    EXPECT_EQ(r["limited"].get<bool>(), row.limited) << row.table_x;
    if (row.limited) {
      EXPECT_NEAR(r["joints"]["crane_deg"].get<double>(), -20.0, kTol);  // crane range -20..50
    }
  }
}

TEST(Probe, HeadAnglesDefaultToTheBall) {
  const json r = result_of("head_angles",
                           {{"self", {{"x", 100}, {"y", 100}, {"heading", 90}}}, {"ball", {{"x", 100}, {"y", 200}}}});
  EXPECT_EQ(r["look_at"]["source"], "ball");
  EXPECT_NEAR(r["look_at"]["y_cm"].get<double>(), 100.0, kTol);
  EXPECT_NEAR(r["joints"]["pan_deg"].get<double>(), 0.0, kTol);
}

// 7.6 and Figure 7.5: everyone has lost the ball; the rearmost goes to (W/2, 0.3 L), the
// leftmost other to (80, 0.7 L), the last to (W - 80, 0.7 L).
TEST(Probe, BallFindingAssignsFigure75Positions) {
  const json teammates = {{{"player", 3}, {"x", 50}, {"y", 300}, {"lost_ball", true}},
                          {{"player", 4}, {"x", 300}, {"y", 350}, {"lost_ball", true}}};
  json r = result_of("ball_finding", {{"player", 4},
                                      {"self", {{"x", 300}, {"y", 350}}},
                                      {"lost_ball_frames", 67},
                                      {"teammates",
                                       {{{"player", 2}, {"x", 180}, {"y", 100}, {"lost_ball", true}},
                                        {{"player", 3}, {"x", 50}, {"y", 300}, {"lost_ball", true}}}}});
  EXPECT_TRUE(r["trigger"].get<bool>());
  EXPECT_EQ(r["position_number"], 3);
  expect_point(r["position"], kW - 80.0, 0.7 * kL);
  // 66 frames is not "more than 66": no trigger.
  r = result_of("ball_finding", {{"lost_ball_frames", 66}, {"teammates", teammates}});
  EXPECT_FALSE(r["self_has_lost_ball"].get<bool>());
  EXPECT_FALSE(r["trigger"].get<bool>());
  // One teammate still sees it: no trigger.
  r = result_of("ball_finding",
                {{"lost_ball_frames", 100}, {"teammates", {{{"player", 3}, {"lost_ball", true}}, {{"player", 4}}}}});
  EXPECT_FALSE(r["trigger"].get<bool>());
}

TEST(Probe, IdIsEchoedAndDefaultsAreUsed) {
  const json answer = ask({{"query", "striker_position"}, {"id", {{"case", 7}}}});
  EXPECT_TRUE(answer["ok"].get<bool>());
  EXPECT_EQ(answer["id"], json({{"case", 7}}));
  EXPECT_EQ(answer["query"], "striker_position");
  // The default ball is the centre spot: striker Zone 2 (271 <= 271).
  EXPECT_EQ(answer["result"]["zone"], 2);
  EXPECT_EQ(answer_line(R"({"query":"role"})").find('\n'), std::string::npos);
}

TEST(Probe, MalformedJsonIsAnErrorAndCounted) {
  ProbeSession session;
  const auto error_in_session = [&](const std::string& line) {
    const json answer = json::parse(session.answer_line(line));
    EXPECT_FALSE(answer.at("ok").get<bool>()) << line;
    return answer.value("error", "");
  };
  EXPECT_NE(error_in_session("{not json").find("line is not JSON"), std::string::npos);
  EXPECT_NE(error_in_session(R"({"query": "role", "world": {"ball": {"x": NaN}}})").find("line is not JSON"),
            std::string::npos);
  EXPECT_NE(error_in_session(R"({"query": "role", "world": {"ball": {"x": 1e999}}})").find("line is not JSON"),
            std::string::npos);
  EXPECT_NE(error_in_session("[1, 2]").find("must be a JSON object"), std::string::npos);
  EXPECT_NE(error_in_session("\"role\"").find("must be a JSON object"), std::string::npos);
  EXPECT_EQ(session.errors(), 5u);
  EXPECT_EQ(session.expect_failures(), 0u);
  const json answer = json::parse(session.answer_line("{oops"));
  EXPECT_EQ(answer["errors"].get<std::uint64_t>(), 6u);
  EXPECT_EQ(session.errors(), 6u);
  // The counts are the session's own: another session starts from none.
  EXPECT_EQ(json::parse(ProbeSession().answer_line("{oops"))["errors"].get<std::uint64_t>(), 1u);
}

TEST(Probe, UnknownKeysAreNamedWithTheAllowedOnes) {
  std::string e = error_of(R"({"query": "role", "world": {"slef": {"x": 1}}})");
  EXPECT_NE(e.find("unknown key \"slef\" in world"), std::string::npos) << e;
  EXPECT_NE(e.find("self"), std::string::npos) << e;
  e = error_of(R"({"query": "role", "world": {"ball": {"x": 1, "sen": true}}})");
  EXPECT_NE(e.find("unknown key \"sen\" in world.ball; allowed keys: x, y, seen"), std::string::npos) << e;
  e = error_of(R"({"query": "role", "world": {"teammates": [{"player": 3, "time": 5}]}})");
  EXPECT_NE(e.find("world.teammates[0]"), std::string::npos) << e;
  e = error_of(R"({"query": "role", "wrold": {}})");
  EXPECT_NE(e.find("unknown key \"wrold\" in the request"), std::string::npos) << e;
  e = error_of(R"({"query": "supporter", "id": 3})");
  EXPECT_NE(e.find("unknown query \"supporter\"; one of: supporter_position"), std::string::npos) << e;
  EXPECT_EQ(json::parse(answer_line(R"({"query": "supporter", "id": 3})"))["id"], 3);
  e = error_of(R"({"world": {}})");
  EXPECT_NE(e.find("needs \"query\""), std::string::npos) << e;
}

TEST(Probe, WrongTypesAndRangesAreNamed) {
  const auto expect_error = [](const std::string& line, const std::string& part) {
    const std::string e = error_of(line);
    EXPECT_NE(e.find(part), std::string::npos) << line << " -> " << e;
  };
  expect_error(R"({"query": 5})", "\"query\" must be a string");
  expect_error(R"({"query": "role", "world": {"grabbed": "yes"}})", "world.grabbed must be true or false");
  expect_error(R"({"query": "role", "world": {"self": {"x": "NaN"}}})",
               "world.self.x must be a number, got string \"NaN\"");
  expect_error(R"({"query": "role", "world": {"ball": {"y": "inf"}}})", "world.ball.y must be a number");
  expect_error(R"({"query": "role", "world": {"player": 7}})", "world.player must be in 1..4, got 7");
  expect_error(R"({"query": "role", "world": {"player": 0}})", "world.player must be in 1..4");
  expect_error(R"({"query": "role", "world": {"player": 2.5}})", "world.player must be an integer");
  expect_error(R"({"query": "role", "world": {"teammates": [{"player": 9}]}})",
               "world.teammates[0].player must be in 1..4");
  expect_error(R"({"query": "role", "world": {"teammates": [{"x": 9}]}})", "needs \"player\"");
  expect_error(R"({"query": "role", "world": {"teammates": {}}})", "world.teammates must be an array");
  expect_error(R"({"query": "role", "world": {"obstacles": [{"x": 1}]}})", "world.obstacles[0] needs both");
  expect_error(R"({"query": "role", "world": {"formation": "winger"}})", "supporter_defender (0)");
  expect_error(R"({"query": "role", "world": {"formation": 2}})", "world.formation must be");
  expect_error(R"({"query": "role", "world": {"team": "green"}})", "world.team must be \"blue\" or \"red\"");
  expect_error(R"({"query": "role", "world": {"ball": {"distance": -5}}})", "world.ball.distance must be >= 0");
  expect_error(R"({"query": "role", "world": {"lost_ball_frames": -1}})", "world.lost_ball_frames must be in 0..");
  expect_error(R"({"query": "role", "world": {"teammates": [{"player": 3, "role": "winger"}]}})",
               "role name (none, attacker");
  expect_error(R"({"query": "role", "world": {"contested": "maybe"}})", "world.contested must be true/false");
  expect_error(R"({"query": "head_angles", "world": {"look_at": {"x": 1}}})", "world.look_at needs");
  expect_error(R"({"query": "role", "world": []})", "world must be an object");
  expect_error(R"({"query": "role", "expect": 3})", "\"expect\" must be an object");
}

TEST(Probe, FormationByNameOrNumberAndRoleByNameOrCode) {
  const json teammates = {{{"player", 3}, {"role", 1}, {"x", 50}}};
  EXPECT_EQ(result_of("role", {{"formation", 1}, {"teammates", teammates}})["formation"], "striker_defender");
  EXPECT_EQ(result_of("role", {{"formation", "striker_defender"}})["formation"], "striker_defender");
  EXPECT_EQ(result_of("supporter_position", {{"teammates", teammates}})["attacker_mate"]["player"], 3);
}

TEST(Probe, ExpectReportsMismatches) {
  ProbeSession session;
  const json answer =
      session.answer_request({{"query", "striker_position"},
                              {"world", {{"ball", {{"x", 250}, {"y", 500}}}}},
                              {"expect", {{"zone", 1}, {"position", {{"x_cm", 181.5}, {"y_cm", 400}}}, {"nope", 1}}}});
  ASSERT_TRUE(answer["ok"].get<bool>());
  EXPECT_FALSE(answer["expect"]["met"].get<bool>());
  ASSERT_EQ(answer["expect"]["mismatches"].size(), 2u) << answer.dump();
  EXPECT_EQ(answer["expect"]["mismatches"][0]["key"], "nope");
  EXPECT_EQ(answer["expect"]["mismatches"][1]["key"], "position.y_cm");
  EXPECT_EQ(session.expect_failures(), 1u);
  EXPECT_EQ(session.errors(), 0u);
  const json tolerant = ask({{"query", "striker_position"},
                             {"world", {{"ball", {{"x", 250}, {"y", 500}}}}},
                             {"tolerance", 0.5},
                             {"expect", {{"position", {{"y_cm", 460.4}}}}}});
  EXPECT_TRUE(tolerant["expect"]["met"].get<bool>());
}

// Counts the flushes of the answers' stream.
class CountingBuf : public std::stringbuf {
 public:
  int syncs = 0;

 protected:
  int sync() override {
    ++syncs;
    return std::stringbuf::sync();
  }
};

TEST(Probe, RunProbeAnswersEveryLineFlushesAndSurvivesBadInput) {
  std::istringstream in(
      "{\"query\": \"striker_position\", \"id\": 1}\n\n   \n{bad\n{\"query\": \"wireless_down\", \"id\": 3}\r\n");
  CountingBuf buf;
  std::ostream out(&buf);
  std::ostringstream err;
  EXPECT_EQ(run_probe(in, out, err), 0);
  std::istringstream lines(buf.str());
  std::string line;
  std::vector<json> answers;
  while (std::getline(lines, line)) answers.push_back(json::parse(line));
  ASSERT_EQ(answers.size(), 3u);
  EXPECT_TRUE(answers[0]["ok"].get<bool>());
  EXPECT_FALSE(answers[1]["ok"].get<bool>());
  EXPECT_TRUE(answers[2]["ok"].get<bool>());
  EXPECT_EQ(answers[2]["id"], 3);
  EXPECT_GE(buf.syncs, 3);
  EXPECT_NE(err.str().find("3 requests, 1 errors, 0 unmet expectations"), std::string::npos) << err.str();
}

// Every recorded situation, each with the key fields of its expected answer worked out by hand
// (the derivation is in docs/probe.md, "Recorded situations").
TEST(Probe, RecordedSituationsFile) {
  std::ifstream file(FOURLEGS_PROBE_CASES);
  ASSERT_TRUE(file) << FOURLEGS_PROBE_CASES;
  std::stringstream copy;
  copy << file.rdbuf();
  const std::string text = copy.str();
  std::size_t requests = 0;
  {
    std::istringstream count(text);
    std::string line;
    while (std::getline(count, line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      ++requests;
      ASSERT_TRUE(json::parse(line).contains("expect")) << line;
    }
  }
  ASSERT_GE(requests, 10u);
  std::istringstream in(text);
  std::ostringstream out, err;
  ASSERT_EQ(run_probe(in, out, err), 0);
  std::istringstream answers(out.str());
  std::string line;
  std::size_t answered = 0;
  while (std::getline(answers, line)) {
    ++answered;
    const json answer = json::parse(line);
    ASSERT_TRUE(answer["ok"].get<bool>()) << line;
    EXPECT_TRUE(answer["expect"]["met"].get<bool>()) << answer["id"] << ": " << answer["expect"]["mismatches"];
  }
  EXPECT_EQ(answered, requests);
  EXPECT_NE(err.str().find(" 0 errors, 0 unmet expectations"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace fourlegs::probe
