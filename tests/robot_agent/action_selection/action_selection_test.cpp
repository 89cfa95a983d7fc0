// Attacker action selection (thesis chapter 5): one test per branch of Algorithms 5.1-5.10, the
// contested ball criteria of 5.2.5, the field division of 5.2.2 and the DAD of 5.2.3. The
// expected headings are computed here with atan2 from the aim points the thesis prints, not
// with the library's angle functions.

#include <fourlegs/skill/action_selection.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace {

using fourlegs::league::Point;
using namespace fourlegs::skill;
using Type = AttackerActionType;

constexpr double W = 363.0;  // FIELD_WIDTH (reference-facts)
constexpr double L = 542.0;  // FIELD_LENGTH

double wrap_0_360(double deg) {
  double wrapped = std::fmod(deg, 360.0);
  return wrapped < 0 ? wrapped + 360.0 : wrapped;
}
double wrap_180(double deg) {
  const double wrapped = wrap_0_360(deg);
  return wrapped > 180.0 ? wrapped - 360.0 : wrapped;
}
// Global heading from one point to another.
double aim(Point from, Point to) {
  return wrap_0_360(std::atan2(to.y_cm - from.y_cm, to.x_cm - from.x_cm) * 180.0 / std::numbers::pi);
}

// The aim points of the angle lists of 5.3.
Point own_goal() { return {W / 2, 0}; }
Point centre_ahead_of(Point ball) { return {W / 2, ball.y_cm + 200}; }  // ballH2CenterH
Point middle_target() { return {W / 2, L - 50}; }                       // 5.4's ballH2TGoalH
Point offensive_target() { return {W / 2, L + 20}; }                    // tGoalY of 5.6-5.9
Point crossing_point() { return {W / 2, L + 20 - 40}; }                 // ballH2CrossingH
Point edge_target() { return {W / 2, L}; }                              // 5.10's ballH2TGoalH

// A robot whose heading to the ball (selfH2BallH) is `to_ball_deg`, seeing the ball a little to
// its left, so selfH and ballH are both used.
constexpr double kBallSeenLeftDeg = 8.0;
AttackerSituation facing(Point ball, double to_ball_deg) {
  AttackerSituation s;
  s.ball = ball;
  s.ball_heading_deg = kBallSeenLeftDeg;
  s.self_heading_deg = wrap_0_360(to_ball_deg - kBallSeenLeftDeg);
  return s;
}
AttackerSituation contested(AttackerSituation s) {
  s.contested = true;
  return s;
}
AttackerSituation grabbed(AttackerSituation s) {
  s.grabbed = true;
  return s;
}

void expect_action(const AttackerAction& action, Type type, double dad_deg, std::string_view line) {
  EXPECT_EQ(action.selected_by, line);
  EXPECT_EQ(action.type, type) << "got " << attacker_action_name(action.type) << " from " << action.selected_by;
  EXPECT_NEAR(wrap_180(action.dad_deg - dad_deg), 0.0, 1e-9) << "DAD " << action.dad_deg << " from " << line;
  EXPECT_GE(action.dad_deg, 0.0);
  EXPECT_LT(action.dad_deg, 360.0);
  EXPECT_TRUE(action.activate_distance_auto);
}

// Thesis balls, each clear of the edges unless named so.
constexpr Point kDefensiveBall{120, 150};
constexpr Point kDefensiveLeftEdgeBall{40, 150};
constexpr Point kDefensiveRightEdgeBall{330, 150};
constexpr Point kMiddleBall{150, 270};
constexpr Point kMiddleLeftEdgeBall{40, 270};
constexpr Point kMiddleRightEdgeBall{320, 270};
constexpr Point kOffensiveBall{150, 400};  // beyond 0.65 L
constexpr Point kOffensiveLeftEdgeBall{80, 400};
constexpr Point kTopLeftCornerBall{30, 500};
constexpr Point kTopRightCornerBall{333, 500};

// 5.2.2 Field division

TEST(FieldDivision, ThirdsSplitAtFourAndSixTenthsOfTheLength) {
  EXPECT_EQ(field_third(0.0), FieldThird::Defensive);
  EXPECT_EQ(field_third(L * 0.4 - 0.01), FieldThird::Defensive);
  EXPECT_EQ(field_third(L * 0.4), FieldThird::Middle);
  EXPECT_EQ(field_third(L * 0.6 - 0.01), FieldThird::Middle);
  EXPECT_EQ(field_third(L * 0.6), FieldThird::Offensive);
  EXPECT_EQ(field_third(L), FieldThird::Offensive);
}

TEST(FieldDivision, EdgesAreSixtyCmWideInTheDefensiveAndMiddleThirds) {
  for (const double y : {10.0, 150.0, 300.0, L * 0.6 - 0.01}) {
    EXPECT_TRUE(ball_near_left_edge({60.0, y})) << y;
    EXPECT_FALSE(ball_near_left_edge({60.5, y})) << y;
    EXPECT_TRUE(ball_near_right_edge({W - 60.0, y})) << y;
    EXPECT_FALSE(ball_near_right_edge({W - 60.5, y})) << y;
    EXPECT_FALSE(ball_near_edge({W / 2, y})) << y;
  }
}

TEST(FieldDivision, EdgesWidenInTheOffensiveThird) {
  for (const double y : {L * 0.6, 400.0, 530.0}) {
    EXPECT_TRUE(ball_near_left_edge({100.0, y})) << y;
    EXPECT_FALSE(ball_near_left_edge({100.5, y})) << y;
    EXPECT_TRUE(ball_near_right_edge({W - 100.0, y})) << y;
    EXPECT_FALSE(ball_near_right_edge({W - 100.5, y})) << y;
  }
  EXPECT_FALSE(ball_near_left_edge({80.0, L * 0.6 - 0.01}));
  EXPECT_TRUE(ball_near_left_edge({80.0, L * 0.6}));
}

TEST(FieldDivision, TopCornersAreTrianglesWithHundredCmLegs) {
  EXPECT_TRUE(ball_in_top_left_corner({30, 500}));
  EXPECT_TRUE(ball_in_top_left_corner({1, L - 98}));
  EXPECT_TRUE(ball_in_top_left_corner({49.9, L - 50}));
  EXPECT_FALSE(ball_in_top_left_corner({50.1, L - 50}));
  EXPECT_FALSE(ball_in_top_left_corner({1, L - 100}));
  EXPECT_TRUE(ball_in_top_right_corner({W - 30, 500}));
  EXPECT_TRUE(ball_in_top_right_corner({W - 49.9, L - 50}));
  EXPECT_FALSE(ball_in_top_right_corner({W - 50.1, L - 50}));
  // The defect of the 2005 code (reference-facts): its top right test fired over most of the
  // upper field. The mirrored triangle stays in its corner.
  EXPECT_FALSE(ball_in_top_right_corner({W / 2, 500}));
  EXPECT_FALSE(ball_in_top_right_corner({30, 500}));
  EXPECT_FALSE(ball_in_top_left_corner({W - 30, 500}));
  EXPECT_FALSE(ball_in_top_corner({W / 2, L - 10}));
}

// The angle definitions of 5.3

TEST(Angles, SelfH2BallHAddsTheBallHeadingAndWraps) {
  EXPECT_DOUBLE_EQ(selfH2BallH(90.0, 20.0), 110.0);
  EXPECT_NEAR(selfH2BallH(350.0, 20.0), 10.0, 1e-12);
  EXPECT_NEAR(selfH2BallH(10.0, -20.0), 350.0, 1e-12);
}

TEST(Angles, HeadingsFromTheBallToTheThesisAimPoints) {
  const Point ball{100, 300};
  EXPECT_NEAR(ballH2OGoalH(ball), aim(ball, own_goal()), 1e-9);
  EXPECT_NEAR(ballH2MinOGoalBoxH(ball), aim(ball, {W / 2 - 64, 0}), 1e-9);
  EXPECT_NEAR(ballH2MaxOGoalBoxH(ball), aim(ball, {W / 2 + 64, 0}), 1e-9);
  EXPECT_NEAR(ballH2CenterH(ball), aim(ball, centre_ahead_of(ball)), 1e-9);
  EXPECT_NEAR(ballH2TGoalH_middle_third(ball), aim(ball, middle_target()), 1e-9);
  EXPECT_NEAR(ballH2TGoalH_offensive_third(ball), aim(ball, offensive_target()), 1e-9);
  EXPECT_NEAR(ballH2CrossingH(ball), aim(ball, crossing_point()), 1e-9);
  EXPECT_NEAR(ballH2TGoalH_in_edge(ball), aim(ball, edge_target()), 1e-9);
  // Straight ahead of the own goal: down is 270, up the field 90.
  EXPECT_NEAR(ballH2OGoalH({W / 2, 100}), 270.0, 1e-9);
  EXPECT_NEAR(ballH2CenterH({W / 2, 100}), 90.0, 1e-9);
}

TEST(Angles, GoalBoxEdgeHeadingsBracketTheOwnGoalFromInFrontOfIt) {
  // Algorithm 5.2 line 4 compares ballH2MinOGoalBoxH < selfH2BallH < ballH2MaxOGoalBoxH.
  for (const Point ball : {Point{W / 2, 100}, Point{20, 50}, Point{W - 20, 50}}) {
    EXPECT_LT(ballH2MinOGoalBoxH(ball), ballH2OGoalH(ball));
    EXPECT_LT(ballH2OGoalH(ball), ballH2MaxOGoalBoxH(ball));
  }
}

TEST(Angles, DifferenceIsNegativeWhenTheAimLiesToTheRobotsLeft) {
  EXPECT_DOUBLE_EQ(selfH2(40.0, 90.0), -50.0);  // heading 40, aim 90: the aim is to the left
  EXPECT_DOUBLE_EQ(selfH2(140.0, 90.0), 50.0);
  EXPECT_NEAR(selfH2(350.0, 10.0), -20.0, 1e-12);
  EXPECT_DOUBLE_EQ(selfH2(270.0, 90.0), 180.0);
}

TEST(Angles, ListsBeforeEachAlgorithmUseTheirOwnTargetGoalAim) {
  const AttackerSituation s = facing({100, 350}, 70.0);
  const DefensiveThirdAngles d = defensive_third_angles(s);
  const MiddleThirdAngles m = middle_third_angles(s);
  const OffensiveThirdAngles o = offensive_third_angles(s);
  const EdgeAngles e = edge_angles(s);
  EXPECT_NEAR(d.selfH2BallH, 70.0, 1e-9);
  EXPECT_NEAR(d.ballH2TGoalH, aim(s.ball, middle_target()), 1e-9);
  EXPECT_NEAR(m.selfH2TGoalH, wrap_180(70.0 - aim(s.ball, middle_target())), 1e-9);
  EXPECT_NEAR(o.selfH2TGoalH, wrap_180(70.0 - aim(s.ball, offensive_target())), 1e-9);
  EXPECT_NEAR(o.selfH2CrossingH, wrap_180(70.0 - aim(s.ball, crossing_point())), 1e-9);
  EXPECT_NEAR(e.selfH2TGoalH, wrap_180(70.0 - aim(s.ball, edge_target())), 1e-9);
  EXPECT_NEAR(d.selfH2OGoalH, wrap_180(70.0 - aim(s.ball, own_goal())), 1e-9);
  EXPECT_NEAR(m.selfH2CenterH, wrap_180(70.0 - aim(s.ball, centre_ahead_of(s.ball))), 1e-9);
}

// 5.2.3 Desired attack direction in each region

TEST(DesiredAttackDirection, EachRegionAimsWhereTheThesisSays) {
  const Point defensive{120, 150};
  EXPECT_NEAR(desired_attack_direction_deg(defensive), aim(defensive, centre_ahead_of(defensive)), 1e-9);
  EXPECT_NEAR(desired_attack_direction_deg(kDefensiveLeftEdgeBall), aim(kDefensiveLeftEdgeBall, edge_target()), 1e-9);
  EXPECT_NEAR(desired_attack_direction_deg(kMiddleBall), aim(kMiddleBall, middle_target()), 1e-9);
  EXPECT_NEAR(desired_attack_direction_deg(kMiddleRightEdgeBall), aim(kMiddleRightEdgeBall, edge_target()), 1e-9);
  EXPECT_NEAR(desired_attack_direction_deg(kOffensiveBall), aim(kOffensiveBall, offensive_target()), 1e-9);
  EXPECT_NEAR(desired_attack_direction_deg(kOffensiveLeftEdgeBall), aim(kOffensiveLeftEdgeBall, offensive_target()),
              1e-9);
  EXPECT_NEAR(desired_attack_direction_deg(kTopLeftCornerBall), aim(kTopLeftCornerBall, crossing_point()), 1e-9);
  EXPECT_NEAR(desired_attack_direction_deg(kTopRightCornerBall), aim(kTopRightCornerBall, crossing_point()), 1e-9);
}

TEST(DesiredAttackDirection, NearAnEdgeTheDadPointsIntoTheField) {
  // 5.2.3 item 4: keep the ball in. Left edge: the DAD has a +x component; right edge: -x.
  for (const Point ball : {kDefensiveLeftEdgeBall, kMiddleLeftEdgeBall, kOffensiveLeftEdgeBall}) {
    EXPECT_GT(std::cos(desired_attack_direction_deg(ball) * std::numbers::pi / 180.0), 0.0);
  }
  for (const Point ball : {kDefensiveRightEdgeBall, kMiddleRightEdgeBall, Point{W - 80, 400}}) {
    EXPECT_LT(std::cos(desired_attack_direction_deg(ball) * std::numbers::pi / 180.0), 0.0);
  }
}

TEST(DesiredAttackDirection, SelectionGivesTheRegionsDadForAFreeBallFacedUpField) {
  for (const Point ball : {Point{120, 150}, kDefensiveLeftEdgeBall, kMiddleBall, kMiddleRightEdgeBall, kOffensiveBall,
                           kOffensiveLeftEdgeBall, kTopLeftCornerBall, kTopRightCornerBall}) {
    const double dad = desired_attack_direction_deg(ball);
    const AttackerAction action = select_action(facing(ball, dad));
    EXPECT_NEAR(wrap_180(action.dad_deg - dad), 0.0, 1e-9)
        << ball.x_cm << "," << ball.y_cm << " " << action.selected_by;
  }
}

// Algorithm 5.1 SelectAction

TEST(SelectAction, DispatchesOnTheBallsThird) {
  EXPECT_EQ(select_action(grabbed(facing({150, L * 0.4 - 0.01}, 90))).selected_by, "Algorithm 5.2 line 2");
  EXPECT_EQ(select_action(grabbed(facing({150, L * 0.4}, 90))).selected_by, "Algorithm 5.4 line 5");
  EXPECT_EQ(select_action(grabbed(facing({150, L * 0.6 - 0.01}, 90))).selected_by, "Algorithm 5.4 line 5");
  EXPECT_EQ(select_action(grabbed(facing({150, L * 0.6}, 90))).selected_by, "Algorithm 5.6 line 7");
}

// Algorithm 5.2 SelectInDefensiveThird

TEST(SelectInDefensiveThird, GrabbedDribblesTowardTheCentreUpField) {
  const Point ball = kDefensiveBall;
  expect_action(select_action(grabbed(facing(ball, 270))), Type::GrabDribbleToDad, aim(ball, centre_ahead_of(ball)),
                "Algorithm 5.2 line 2");
}

TEST(SelectInDefensiveThird, FacingTheOwnGoalGetsBehindTheBall) {
  const Point ball = kDefensiveBall;
  const double centre = aim(ball, centre_ahead_of(ball));
  // Criterion 1: the heading to the ball within 60 degrees of the own goal.
  expect_action(select_action(facing(ball, aim(ball, own_goal()) - 55)), Type::AvoidOwnGoal, centre,
                "Algorithm 5.2 line 6");
  expect_action(select_action(facing(ball, aim(ball, own_goal()) + 59.9)), Type::AvoidOwnGoal, centre,
                "Algorithm 5.2 line 6");
  // Criterion 3: the own goal visible, even when facing up the field.
  AttackerSituation sees_goal = facing(ball, 90);
  sees_goal.own_goal_visible = true;
  expect_action(select_action(sees_goal), Type::AvoidOwnGoal, centre, "Algorithm 5.2 line 6");
}

TEST(SelectInDefensiveThird, HeadingBetweenTheOwnGoalBoxEdgesAloneMeansFacingTheOwnGoal) {
  // A ball in front of the own goal box: the box's edges span more than +-60 degrees about the
  // goal, so 65 degrees off the goal is still between them (criterion 2 alone).
  const Point ball{W / 2, 20};
  const double to_ball = aim(ball, own_goal()) + 65;
  ASSERT_LT(to_ball, aim(ball, {W / 2 + 64, 0}));
  expect_action(select_action(facing(ball, to_ball)), Type::AvoidOwnGoal, aim(ball, centre_ahead_of(ball)),
                "Algorithm 5.2 line 6");
  // Outside the box's edges and more than 60 degrees off the goal: not facing it.
  EXPECT_NE(select_action(facing(ball, aim(ball, own_goal()) + 75)).type, Type::AvoidOwnGoal);
}

TEST(SelectInDefensiveThird, ContestedALittleOffTheTargetGoalSideSwipes) {
  const Point ball = kDefensiveBall;
  const double target = aim(ball, middle_target());
  // The target goal to the robot's left: UPENN_RIGHT sends the ball to the left.
  expect_action(select_action(contested(facing(ball, target - 50))), Type::UpennRight, target, "Algorithm 5.2 line 10");
  expect_action(select_action(contested(facing(ball, target + 50))), Type::UpennLeft, target, "Algorithm 5.2 line 12");
  expect_action(select_action(contested(facing(ball, target - 45.01))), Type::UpennRight, target,
                "Algorithm 5.2 line 10");
  EXPECT_EQ(select_action(contested(facing(ball, target - 44.99))).selected_by, "Algorithm 5.2 line 21");
  EXPECT_EQ(select_action(contested(facing(ball, target + 59.99))).selected_by, "Algorithm 5.2 line 12");
  EXPECT_EQ(select_action(contested(facing(ball, target + 60.01))).selected_by, "Algorithm 5.2 line 21");
}

TEST(SelectInDefensiveThird, ContestedNearTheLeftEdgeNotFacingTheGoalGrabs) {
  const Point ball = kDefensiveLeftEdgeBall;
  const double target = aim(ball, middle_target());
  expect_action(select_action(contested(facing(ball, target + 20))), Type::GrabDribbleToDad, target,
                "Algorithm 5.2 line 19");
  // Facing the goal within 10 degrees: dribble, edge or not.
  expect_action(select_action(contested(facing(ball, target + 5))), Type::Dribble, target, "Algorithm 5.2 line 21");
}

TEST(SelectInDefensiveThird, ContestedNearTheRightEdgeNotFacingTheGoalGrabs) {
  const Point ball = kDefensiveRightEdgeBall;
  const double target = aim(ball, middle_target());
  expect_action(select_action(contested(facing(ball, target - 20))), Type::GrabDribbleToDad, target,
                "Algorithm 5.2 line 19");
}

TEST(SelectInDefensiveThird, ContestedFacingDownTheFieldGrabs) {
  const Point ball = kDefensiveBall;
  const AttackerSituation s = contested(facing(ball, 200));
  ASSERT_GE(s.self_heading_deg, 180.0);
  expect_action(select_action(s), Type::GrabDribbleToDad, aim(ball, middle_target()), "Algorithm 5.2 line 19");
}

TEST(SelectInDefensiveThird, ContestedFacingUpTheFieldDribbles) {
  const Point ball = kDefensiveBall;
  const double target = aim(ball, middle_target());
  expect_action(select_action(contested(facing(ball, target))), Type::Dribble, target, "Algorithm 5.2 line 21");
  // Near an edge, 20 degrees off the goal, but in the middle of the field: dribble.
  expect_action(select_action(contested(facing(ball, target + 20))), Type::Dribble, target, "Algorithm 5.2 line 21");
}

// Algorithm 5.3 SelectInDefensiveThird-Continue

TEST(SelectInDefensiveThirdContinue, BallNearAnEdgeGoesToSelectInEdge) {
  const Point ball = kDefensiveLeftEdgeBall;
  const double target = aim(ball, edge_target());
  expect_action(select_action(facing(ball, target + 17)), Type::GrabDribbleToDad, target, "Algorithm 5.10 line 8");
  EXPECT_EQ(select_action(facing(kDefensiveRightEdgeBall, 100)).selected_by, "Algorithm 5.10 line 8");
}

TEST(SelectInDefensiveThirdContinue, ALittleOffTheCentreDirectionSideSwipes) {
  const Point ball = kDefensiveBall;
  const double centre = aim(ball, centre_ahead_of(ball));
  expect_action(select_action(facing(ball, centre - 50)), Type::UpennRight, centre, "Algorithm 5.3 line 6");
  expect_action(select_action(facing(ball, centre + 50)), Type::UpennLeft, centre, "Algorithm 5.3 line 8");
}

TEST(SelectInDefensiveThirdContinue, FacingTheDadDribbles) {
  const Point ball = kDefensiveBall;
  const double centre = aim(ball, centre_ahead_of(ball));
  expect_action(select_action(facing(ball, centre)), Type::Dribble, centre, "Algorithm 5.3 line 12");
  expect_action(select_action(facing(ball, centre - 19.9)), Type::Dribble, centre, "Algorithm 5.3 line 12");
}

TEST(SelectInDefensiveThirdContinue, FacingOffTheDadGrabs) {
  const Point ball = kDefensiveBall;
  const double centre = aim(ball, centre_ahead_of(ball));
  expect_action(select_action(facing(ball, centre + 30)), Type::GrabDribbleToDad, centre, "Algorithm 5.3 line 14");
  expect_action(select_action(facing(ball, centre + 70)), Type::GrabDribbleToDad, centre, "Algorithm 5.3 line 14");
}

TEST(SelectInDefensiveThirdContinue, FacingCompletelyOffTheDadGrabsToTurn) {
  const Point ball = kDefensiveBall;
  const double centre = aim(ball, centre_ahead_of(ball));
  expect_action(select_action(facing(ball, centre + 100)), Type::GrabDribbleToDad, centre, "Algorithm 5.3 line 17");
}

// Algorithm 5.4 SelectInMiddleThird

TEST(SelectInMiddleThird, GrabbedNearAnEdgeDribblesTowardTheCentre) {
  for (const Point ball : {kMiddleLeftEdgeBall, kMiddleRightEdgeBall}) {
    expect_action(select_action(grabbed(facing(ball, 90))), Type::GrabDribbleToDad, aim(ball, centre_ahead_of(ball)),
                  "Algorithm 5.4 line 3");
  }
}

TEST(SelectInMiddleThird, GrabbedElsewhereDribblesTowardTheTargetGoal) {
  const Point ball = kMiddleBall;
  expect_action(select_action(grabbed(facing(ball, 90))), Type::GrabDribbleToDad, aim(ball, middle_target()),
                "Algorithm 5.4 line 5");
}

TEST(SelectInMiddleThird, FacingTheOwnGoalWithinFortyDegreesGetsBehindTheBall) {
  const Point ball = kMiddleBall;
  const double target = aim(ball, middle_target());
  expect_action(select_action(facing(ball, aim(ball, own_goal()) + 35)), Type::AvoidOwnGoal, target,
                "Algorithm 5.4 line 9");
  AttackerSituation sees_goal = facing(ball, 90);
  sees_goal.own_goal_visible = true;
  expect_action(select_action(sees_goal), Type::AvoidOwnGoal, target, "Algorithm 5.4 line 9");
}

TEST(SelectInMiddleThird, OwnGoalTestIsWeakerThanInTheDefensiveThird) {
  // 45 degrees off the own goal: facing it in the defensive third (< 60), not in the middle (< 40).
  const Point middle = kMiddleBall;
  const AttackerAction in_middle = select_action(facing(middle, aim(middle, own_goal()) + 45));
  EXPECT_NE(in_middle.type, Type::AvoidOwnGoal);
  EXPECT_EQ(in_middle.selected_by, "Algorithm 5.5 line 17");
  const Point defensive = kDefensiveBall;
  EXPECT_EQ(select_action(facing(defensive, aim(defensive, own_goal()) + 45)).type, Type::AvoidOwnGoal);
}

TEST(SelectInMiddleThird, ContestedALittleOffTheTargetGoalSideSwipes) {
  const Point ball = kMiddleBall;
  const double target = aim(ball, middle_target());
  expect_action(select_action(contested(facing(ball, target - 50))), Type::UpennRight, target, "Algorithm 5.4 line 13");
  expect_action(select_action(contested(facing(ball, target + 50))), Type::UpennLeft, target, "Algorithm 5.4 line 15");
}

TEST(SelectInMiddleThird, ContestedNearAnEdgeNotFacingTheGoalGrabs) {
  const Point left = kMiddleLeftEdgeBall;
  expect_action(select_action(contested(facing(left, aim(left, middle_target()) + 20))), Type::GrabDribbleToDad,
                aim(left, middle_target()), "Algorithm 5.4 line 22");
  const Point right = kMiddleRightEdgeBall;
  expect_action(select_action(contested(facing(right, aim(right, middle_target()) - 20))), Type::GrabDribbleToDad,
                aim(right, middle_target()), "Algorithm 5.4 line 22");
}

TEST(SelectInMiddleThird, ContestedFacingDownTheFieldGrabs) {
  const Point ball = kMiddleBall;
  expect_action(select_action(contested(facing(ball, 200))), Type::GrabDribbleToDad, aim(ball, middle_target()),
                "Algorithm 5.4 line 22");
}

TEST(SelectInMiddleThird, ContestedFacingTheGoalDribbles) {
  const Point ball = kMiddleBall;
  const double target = aim(ball, middle_target());
  expect_action(select_action(contested(facing(ball, target + 8))), Type::Dribble, target, "Algorithm 5.4 line 24");
  const Point left = kMiddleLeftEdgeBall;
  expect_action(select_action(contested(facing(left, aim(left, middle_target()) + 9.9))), Type::Dribble,
                aim(left, middle_target()), "Algorithm 5.4 line 24");
}

// Algorithm 5.5 SelectInMiddleThird-Continue

TEST(SelectInMiddleThirdContinue, BallNearAnEdgeGoesToSelectInEdge) {
  const Point ball = kMiddleLeftEdgeBall;
  const double target = aim(ball, edge_target());
  expect_action(select_action(facing(ball, target + 15)), Type::GrabDribbleToDad, target, "Algorithm 5.10 line 8");
}

TEST(SelectInMiddleThirdContinue, SideSwipesChosenByTheTargetGoalAimAtTheCentre) {
  const Point ball = kMiddleBall;
  const double target = aim(ball, middle_target());
  const double centre = aim(ball, centre_ahead_of(ball));
  ASSERT_GT(std::abs(target - centre), 0.5);  // the printed DAD is told apart from the target
  expect_action(select_action(facing(ball, target - 50)), Type::UpennRight, centre, "Algorithm 5.5 line 6");
  expect_action(select_action(facing(ball, target + 50)), Type::UpennLeft, centre, "Algorithm 5.5 line 8");
}

TEST(SelectInMiddleThirdContinue, FacingTheTargetGoalWithinTenDegreesDribbles) {
  const Point ball = kMiddleBall;
  const double target = aim(ball, middle_target());
  expect_action(select_action(facing(ball, target + 9.9)), Type::Dribble, target, "Algorithm 5.5 line 12");
  // 15 degrees: a dribble in the defensive third (< 20), a grab in the middle (< 10).
  expect_action(select_action(facing(ball, target + 15)), Type::GrabDribbleToDad, target, "Algorithm 5.5 line 14");
}

TEST(SelectInMiddleThirdContinue, FacingOffTheTargetGoalGrabs) {
  const Point ball = kMiddleBall;
  const double target = aim(ball, middle_target());
  expect_action(select_action(facing(ball, target - 30)), Type::GrabDribbleToDad, target, "Algorithm 5.5 line 14");
  expect_action(select_action(facing(ball, target + 120)), Type::GrabDribbleToDad, target, "Algorithm 5.5 line 17");
}

// Algorithm 5.6 SelectInOffensiveThird-Grabbed

TEST(SelectInOffensiveThirdGrabbed, InATopCornerCrossesIntoTheGoalBox) {
  for (const Point ball : {kTopLeftCornerBall, kTopRightCornerBall}) {
    expect_action(select_action(grabbed(facing(ball, 90))), Type::GrabDribbleToDad, aim(ball, crossing_point()),
                  "Algorithm 5.6 line 3");
  }
}

TEST(SelectInOffensiveThirdGrabbed, NearAnEdgeDribblesTowardTheCentre) {
  const Point ball = kOffensiveLeftEdgeBall;
  expect_action(select_action(grabbed(facing(ball, 90))), Type::GrabDribbleToDad, aim(ball, centre_ahead_of(ball)),
                "Algorithm 5.6 line 5");
}

TEST(SelectInOffensiveThirdGrabbed, ElsewhereAimsVisuallyAtTheTargetGoal) {
  const Point ball = kOffensiveBall;
  const AttackerAction action = select_action(grabbed(facing(ball, 90)));
  expect_action(action, Type::GrabDribbleToTargetGoal, aim(ball, offensive_target()), "Algorithm 5.6 line 7");
  EXPECT_TRUE(requires_grab(action.type));
}

// Algorithm 5.7 SelectInOffensiveThird-Contested

TEST(SelectInOffensiveThirdContested, ALittleOffTheDadSideSwipes) {
  const Point ball = kOffensiveBall;
  const double target = aim(ball, offensive_target());
  expect_action(select_action(contested(facing(ball, target - 50))), Type::UpennRight, target, "Algorithm 5.7 line 9");
  expect_action(select_action(contested(facing(ball, target + 50))), Type::UpennLeft, target, "Algorithm 5.7 line 11");
}

TEST(SelectInOffensiveThirdContested, InACornerTheDadIsTheCrossing) {
  const Point ball = kTopLeftCornerBall;
  const double crossing = aim(ball, crossing_point());
  expect_action(select_action(contested(facing(ball, crossing - 50))), Type::UpennRight, crossing,
                "Algorithm 5.7 line 9");
  expect_action(select_action(contested(facing(ball, crossing))), Type::GrabDribbleToDad, crossing,
                "Algorithm 5.7 line 16");
  const Point right = kTopRightCornerBall;
  expect_action(select_action(contested(facing(right, aim(right, crossing_point()) + 50))), Type::UpennLeft,
                aim(right, crossing_point()), "Algorithm 5.7 line 11");
}

TEST(SelectInOffensiveThirdContested, NearAnEdgeGrabs) {
  const Point ball = kOffensiveLeftEdgeBall;
  const double target = aim(ball, offensive_target());
  expect_action(select_action(contested(facing(ball, target))), Type::GrabDribbleToDad, target,
                "Algorithm 5.7 line 16");
}

TEST(SelectInOffensiveThirdContested, FacingDownTheFieldGrabs) {
  const Point ball = kOffensiveBall;
  expect_action(select_action(contested(facing(ball, 200))), Type::GrabDribbleToDad, aim(ball, offensive_target()),
                "Algorithm 5.7 line 16");
}

TEST(SelectInOffensiveThirdContested, OtherwiseDribbles) {
  const Point ball = kOffensiveBall;
  const double target = aim(ball, offensive_target());
  expect_action(select_action(contested(facing(ball, target + 30))), Type::Dribble, target, "Algorithm 5.7 line 18");
}

TEST(SelectInOffensiveThirdContested, GrabbedComesFirst) {
  EXPECT_EQ(select_action(grabbed(contested(facing(kOffensiveBall, 90)))).selected_by, "Algorithm 5.6 line 7");
}

// Algorithm 5.8 SelectInOffensiveThird-CornerAndEdge

TEST(SelectInOffensiveThirdCornerAndEdge, FacingTheCrossingDribblesIt) {
  const Point ball = kTopLeftCornerBall;
  const double crossing = aim(ball, crossing_point());
  expect_action(select_action(facing(ball, crossing + 5)), Type::Dribble, crossing, "Algorithm 5.8 line 3");
}

TEST(SelectInOffensiveThirdCornerAndEdge, ALittleOffTheCrossingSideSwipes) {
  const Point ball = kTopRightCornerBall;
  const double crossing = aim(ball, crossing_point());
  expect_action(select_action(facing(ball, crossing - 50)), Type::UpennRight, crossing, "Algorithm 5.8 line 6");
  expect_action(select_action(facing(ball, crossing + 50)), Type::UpennLeft, crossing, "Algorithm 5.8 line 8");
}

TEST(SelectInOffensiveThirdCornerAndEdge, OtherwiseInACornerGrabsToCross) {
  const Point ball = kTopLeftCornerBall;
  const double crossing = aim(ball, crossing_point());
  expect_action(select_action(facing(ball, crossing + 20)), Type::GrabDribbleToDad, crossing, "Algorithm 5.8 line 11");
  expect_action(select_action(facing(ball, crossing + 150)), Type::GrabDribbleToDad, crossing, "Algorithm 5.8 line 11");
}

TEST(SelectInOffensiveThirdCornerAndEdge, NearAnEdgeGrabsTowardTheTargetGoal) {
  const Point ball = kOffensiveLeftEdgeBall;
  const double target = aim(ball, offensive_target());
  expect_action(select_action(facing(ball, target)), Type::GrabDribbleToDad, target, "Algorithm 5.8 line 14");
  const Point right{W - 80, 450};
  expect_action(select_action(facing(right, 60)), Type::GrabDribbleToDad, aim(right, offensive_target()),
                "Algorithm 5.8 line 14");
}

// Algorithm 5.9 SelectInOffensiveThird-Other

TEST(SelectInOffensiveThirdOther, OnTheGoalMouthFacingTheGoalDribblesItIn) {
  const Point ball{W / 2 + 20, L - 20};
  const double target = aim(ball, offensive_target());
  expect_action(select_action(facing(ball, target + 40)), Type::Dribble, target, "Algorithm 5.9 line 6");
}

TEST(SelectInOffensiveThirdOther, NearTheTargetGoalBoxGrabs) {
  const Point mouth{W / 2 + 20, L - 20};
  const double target = aim(mouth, offensive_target());
  // On the goal mouth but 50 degrees off the goal.
  expect_action(select_action(facing(mouth, target + 50)), Type::GrabDribbleToDad, target, "Algorithm 5.9 line 8");
  // Beside the goal box, 30 cm outside a post (and clear of the widened edge).
  const Point beside{W / 2 - 40 - 30, L - 60};
  expect_action(select_action(facing(beside, aim(beside, offensive_target()))), Type::GrabDribbleToDad,
                aim(beside, offensive_target()), "Algorithm 5.9 line 8");
}

TEST(SelectInOffensiveThirdOther, FarFromTheGoalLinedUpDribbles) {
  const Point ball{150, 340};  // between 0.6 L and 0.65 L
  const double target = aim(ball, offensive_target());
  expect_action(select_action(facing(ball, target + 14)), Type::Dribble, target, "Algorithm 5.9 line 11");
}

TEST(SelectInOffensiveThirdOther, OtherwiseGrabsAndAimsVisually) {
  const Point near{150, 340};
  expect_action(select_action(facing(near, aim(near, offensive_target()) + 20)), Type::GrabDribbleToTargetGoal,
                aim(near, offensive_target()), "Algorithm 5.9 line 13");
  const Point just_beyond{150, L * 0.65 + 1};  // beyond 0.65 L: grab even when lined up
  expect_action(select_action(facing(just_beyond, aim(just_beyond, offensive_target()))), Type::GrabDribbleToTargetGoal,
                aim(just_beyond, offensive_target()), "Algorithm 5.9 line 13");
  const Point just_before{150, L * 0.65 - 1};
  EXPECT_EQ(select_action(facing(just_before, aim(just_before, offensive_target()))).selected_by,
            "Algorithm 5.9 line 11");
  const Point beyond = kOffensiveBall;
  expect_action(select_action(facing(beyond, aim(beyond, offensive_target()))), Type::GrabDribbleToTargetGoal,
                aim(beyond, offensive_target()), "Algorithm 5.9 line 13");
}

// Algorithm 5.10 SelectInEdge

TEST(SelectInEdge, ALittleOffTheTargetGoalSideSwipesIntoTheField) {
  const Point ball = kDefensiveLeftEdgeBall;
  const double target = aim(ball, edge_target());
  // Heading across the field, the goal 50 degrees to the left: UPENN_RIGHT sends the ball left,
  // up the field.
  expect_action(select_action(facing(ball, target - 50)), Type::UpennRight, target, "Algorithm 5.10 line 3");
  // Heading toward the touch line: UPENN_LEFT sends the ball right, back into the field.
  expect_action(select_action(facing(ball, target + 50)), Type::UpennLeft, target, "Algorithm 5.10 line 5");
}

TEST(SelectInEdge, OtherwiseGrabs) {
  const Point ball = kMiddleRightEdgeBall;
  const double target = aim(ball, edge_target());
  expect_action(select_in_edge(facing(ball, target)), Type::GrabDribbleToDad, target, "Algorithm 5.10 line 8");
  expect_action(select_in_edge(facing(ball, target + 60.01)), Type::GrabDribbleToDad, target, "Algorithm 5.10 line 8");
}

// Every side swipe sends the ball toward its DAD: UPENN_RIGHT to the robot's left, UPENN_LEFT to
// its right (world_sim Kick enum; Algorithms 4.8, 5.2-5.10).
TEST(SideSwipes, SendTheBallTowardTheDad) {
  int swipes = 0;
  for (double x = 10; x < W; x += 35) {
    for (double y = 10; y < L; y += 40) {
      for (double to_ball = 0; to_ball < 360; to_ball += 5) {
        for (const bool is_contested : {false, true}) {
          AttackerSituation s = facing({x, y}, to_ball);
          s.contested = is_contested;
          const AttackerAction action = select_action(s);
          if (action.type != Type::UpennLeft && action.type != Type::UpennRight) continue;
          ++swipes;
          const double dad_relative = wrap_180(action.dad_deg - to_ball);  // > 0: DAD to the left
          if (action.type == Type::UpennRight) {
            EXPECT_GT(dad_relative, 0.0) << x << "," << y << " " << to_ball << " " << action.selected_by;
          } else {
            EXPECT_LT(dad_relative, 0.0) << x << "," << y << " " << to_ball << " " << action.selected_by;
          }
        }
      }
    }
  }
  EXPECT_GT(swipes, 100);
}

// 5.2.5 Contested ball detection

TEST(ContestedBall, NoCriterionMeansNotContested) {
  const ContestedBall result = is_ball_contested({});
  EXPECT_FALSE(result.contested);
  EXPECT_FALSE(result.by_gps_obstacles);
  EXPECT_FALSE(result.by_rear_leg_effort);
  EXPECT_FALSE(result.by_front_paws);
}

TEST(ContestedBall, GpsObstaclesBetweenRobotAndBallAndBehindIt) {
  ContestedBallInputs inputs;
  inputs.gps_obstacles_between_robot_and_ball = kMinGpsObstaclesBetweenRobotAndBall;
  inputs.gps_obstacles_behind_robot = kMinGpsObstaclesBehindRobot;
  const ContestedBall result = is_ball_contested(inputs);
  EXPECT_TRUE(result.contested);
  EXPECT_TRUE(result.by_gps_obstacles);
  EXPECT_FALSE(result.by_rear_leg_effort);
  EXPECT_FALSE(result.by_front_paws);
}

TEST(ContestedBall, GpsObstaclesOnOneSideOnlyAreNotEnough) {
  ContestedBallInputs between_only;
  between_only.gps_obstacles_between_robot_and_ball = 10;
  between_only.gps_obstacles_behind_robot = kMinGpsObstaclesBehindRobot - 1;
  EXPECT_FALSE(is_ball_contested(between_only).contested);
  ContestedBallInputs behind_only;
  behind_only.gps_obstacles_between_robot_and_ball = kMinGpsObstaclesBetweenRobotAndBall - 1;
  behind_only.gps_obstacles_behind_robot = 10;
  EXPECT_FALSE(is_ball_contested(behind_only).contested);
}

TEST(ContestedBall, BothRearRotatorsAboveEightHundred) {
  ContestedBallInputs inputs;
  inputs.left_rear_rotator_max_step_pwm = 801;
  inputs.right_rear_rotator_max_step_pwm = 950;
  const ContestedBall result = is_ball_contested(inputs);
  EXPECT_TRUE(result.contested);
  EXPECT_TRUE(result.by_rear_leg_effort);
  EXPECT_FALSE(result.by_gps_obstacles);
  EXPECT_FALSE(result.by_front_paws);
}

TEST(ContestedBall, OneRearRotatorOrExactlyTheThresholdIsNotEnough) {
  ContestedBallInputs left_only;
  left_only.left_rear_rotator_max_step_pwm = 2000;
  left_only.right_rear_rotator_max_step_pwm = 100;
  EXPECT_FALSE(is_ball_contested(left_only).contested);
  ContestedBallInputs at_threshold;
  at_threshold.left_rear_rotator_max_step_pwm = kRearRotatorPwmThreshold;
  at_threshold.right_rear_rotator_max_step_pwm = kRearRotatorPwmThreshold;
  EXPECT_FALSE(is_ball_contested(at_threshold).contested);
}

TEST(ContestedBall, EitherFrontPawHittingAnObstacle) {
  ContestedBallInputs left;
  left.left_front_paw_hit = true;
  EXPECT_TRUE(is_ball_contested(left).contested);
  EXPECT_TRUE(is_ball_contested(left).by_front_paws);
  ContestedBallInputs right;
  right.right_front_paw_hit = true;
  EXPECT_TRUE(is_ball_contested(right).contested);
  EXPECT_FALSE(is_ball_contested(right).by_gps_obstacles);
  EXPECT_FALSE(is_ball_contested(right).by_rear_leg_effort);
}

TEST(ContestedBall, InvalidInputsAreNamedCountedAndNeverSatisfyTheirCriterion) {
  AttackerActionSelector selector;
  ContestedBallInputs negative;
  negative.gps_obstacles_between_robot_and_ball = -3;
  negative.gps_obstacles_behind_robot = 5;
  ASSERT_TRUE(validate(negative).has_value());
  EXPECT_NE(validate(negative)->find("GPS obstacle count"), std::string::npos);
  EXPECT_FALSE(selector.contested(negative).contested);
  EXPECT_EQ(selector.rejected_inputs(), 1u);

  ContestedBallInputs nan_pwm;
  nan_pwm.left_rear_rotator_max_step_pwm = std::numeric_limits<double>::quiet_NaN();
  nan_pwm.right_rear_rotator_max_step_pwm = 900;
  nan_pwm.right_front_paw_hit = true;
  const ContestedBall result = selector.contested(nan_pwm);
  EXPECT_FALSE(result.by_rear_leg_effort);
  EXPECT_TRUE(result.by_front_paws);  // the valid criterion still counts
  EXPECT_TRUE(result.contested);
  EXPECT_EQ(selector.rejected_inputs(), 2u);
  EXPECT_NE(selector.last_error().find("PWM"), std::string::npos);

  EXPECT_FALSE(validate(ContestedBallInputs{}).has_value());
  selector.contested({});
  EXPECT_EQ(selector.rejected_inputs(), 2u);
}

// The query (5.2.1) and its result

TEST(AttackerActionSelector, RefusesNonFiniteSituationsAndCountsThem) {
  AttackerActionSelector selector;
  AttackerSituation bad_ball = facing(kMiddleBall, 90);
  bad_ball.ball.x_cm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(selector.select(bad_ball).has_value());
  EXPECT_EQ(selector.rejected_inputs(), 1u);
  EXPECT_NE(selector.last_error().find("ball"), std::string::npos);

  AttackerSituation bad_heading = facing(kMiddleBall, 90);
  bad_heading.self_heading_deg = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(selector.select(bad_heading).has_value());
  EXPECT_NE(selector.last_error().find("self_heading_deg"), std::string::npos);

  AttackerSituation bad_ball_heading = facing(kMiddleBall, 90);
  bad_ball_heading.ball_heading_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(selector.select(bad_ball_heading).has_value());
  EXPECT_NE(selector.last_error().find("ball_heading_deg"), std::string::npos);
  EXPECT_EQ(selector.rejected_inputs(), 3u);

  const auto action = selector.select(facing(kMiddleBall, 90));
  ASSERT_TRUE(action.has_value());
  EXPECT_EQ(action->selected_by, select_action(facing(kMiddleBall, 90)).selected_by);
  EXPECT_EQ(selector.rejected_inputs(), 3u);
}

TEST(AttackerAction, SelfHeadingOutsideTheRangeIsNormalised) {
  AttackerSituation wrapped = contested(facing(kDefensiveBall, 200));
  wrapped.self_heading_deg -= 720.0;  // the same heading, two turns less
  EXPECT_EQ(select_action(wrapped).selected_by, "Algorithm 5.2 line 19");
}

TEST(AttackerAction, ActivateDistanceIsTheActionsOwn) {
  EXPECT_DOUBLE_EQ(auto_activate_distance_cm(Type::GrabDribbleToDad), 17.0);         // GRAB_DIST
  EXPECT_DOUBLE_EQ(auto_activate_distance_cm(Type::GrabDribbleToTargetGoal), 17.0);  // GRAB_DIST
  EXPECT_DOUBLE_EQ(auto_activate_distance_cm(Type::UpennLeft), 17.0);
  EXPECT_DOUBLE_EQ(auto_activate_distance_cm(Type::UpennRight), 17.0);
  EXPECT_DOUBLE_EQ(auto_activate_distance_cm(Type::Dribble), 40.0);  // CLOSE_DISTANCE
  EXPECT_DOUBLE_EQ(auto_activate_distance_cm(Type::AvoidOwnGoal), 40.0);
  const AttackerAction dribble =
      select_action(facing(kDefensiveBall, aim(kDefensiveBall, centre_ahead_of(kDefensiveBall))));
  ASSERT_EQ(dribble.type, Type::Dribble);
  EXPECT_DOUBLE_EQ(dribble.activate_distance_cm, 40.0);
  const AttackerAction grab = select_action(grabbed(facing(kOffensiveBall, 90)));
  EXPECT_DOUBLE_EQ(grab.activate_distance_cm, 17.0);
}

TEST(AttackerAction, NamesAreTheThesiss) {
  EXPECT_EQ(attacker_action_name(Type::Dribble), "DRIBBLE");
  EXPECT_EQ(attacker_action_name(Type::UpennLeft), "UPENN_LEFT");
  EXPECT_EQ(attacker_action_name(Type::UpennRight), "UPENN_RIGHT");
  EXPECT_EQ(attacker_action_name(Type::GrabDribbleToDad), "GRAB_DRIBBLE_DAD");
  EXPECT_EQ(attacker_action_name(Type::GrabDribbleToTargetGoal), "GRAB_DRIBBLE_TARGET_GOAL");
  EXPECT_EQ(attacker_action_name(Type::AvoidOwnGoal), "AVOID_OWN_GOAL");
  EXPECT_TRUE(requires_grab(Type::GrabDribbleToDad));
  EXPECT_FALSE(requires_grab(Type::Dribble));
  EXPECT_FALSE(requires_grab(Type::UpennLeft));
  EXPECT_FALSE(requires_grab(Type::AvoidOwnGoal));
}

// Issue 14 with 6.2.4: an action without progress gives way to another.
TEST(NoProgressAlternative, AGrabGivesWayToADribbleAndTheRestToAGrabDribble) {
  AttackerAction grab;
  grab.type = AttackerActionType::GrabDribbleToTargetGoal;
  grab.dad_deg = 75.0;
  const Point mid_field{181.5, 300.0};
  const auto dribble = no_progress_alternative(grab, mid_field);
  ASSERT_TRUE(dribble.has_value());
  EXPECT_EQ(dribble->type, AttackerActionType::Dribble);
  EXPECT_DOUBLE_EQ(dribble->dad_deg, 75.0);
  EXPECT_DOUBLE_EQ(dribble->activate_distance_cm, auto_activate_distance_cm(AttackerActionType::Dribble));
  EXPECT_FALSE(no_progress_alternative(grab, {20.0, 300.0}).has_value()) << "a dribble by a touch line walks it out";
  EXPECT_FALSE(no_progress_alternative(grab, {350.0, 200.0}).has_value());
  for (const auto type : {AttackerActionType::Dribble, AttackerActionType::UpennLeft, AttackerActionType::UpennRight,
                          AttackerActionType::AvoidOwnGoal}) {
    AttackerAction stuck;
    stuck.type = type;
    stuck.dad_deg = 300.0;
    for (const Point ball : {mid_field, Point{20.0, 300.0}}) {
      const auto other = no_progress_alternative(stuck, ball);
      ASSERT_TRUE(other.has_value());
      EXPECT_EQ(other->type, AttackerActionType::GrabDribbleToDad);
      EXPECT_DOUBLE_EQ(other->dad_deg, 300.0);
      EXPECT_NE(other->selected_by.find("no progress"), std::string_view::npos);
    }
  }
}

}  // namespace
