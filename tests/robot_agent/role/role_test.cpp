// Chapter 6 role behaviours against the thesis: the zones and formulas of Algorithms 6.1-6.4,
// the criteria lists of 6.2.1-6.2.5, 6.3.2 and 6.5.2, and our goalie.
#include <gtest/gtest.h>

#include <cmath>

#include "fourlegs/league/angles.hpp"
#include "fourlegs/league/field.hpp"
#include "fourlegs/role/attacker.hpp"
#include "fourlegs/role/back_off.hpp"
#include "fourlegs/role/bird_of_prey.hpp"
#include "fourlegs/role/defender.hpp"
#include "fourlegs/role/goalie.hpp"
#include "fourlegs/role/role.hpp"
#include "fourlegs/role/striker.hpp"
#include "fourlegs/role/supporter.hpp"

namespace fourlegs::role {
namespace {

using league::FIELD_LENGTH;
using league::FIELD_WIDTH;
using league::Point;
using league::Pose;

constexpr double kTol = 1e-9;

void expect_point(Point actual, double x_cm, double y_cm) {
  EXPECT_NEAR(actual.x_cm, x_cm, kTol);
  EXPECT_NEAR(actual.y_cm, y_cm, kTol);
}

TEST(Role, NamesAndCodes) {
  EXPECT_EQ(role_name(Role::Supporter), "supporter");
  EXPECT_EQ(role_from_code(4), Role::Defender);
  EXPECT_EQ(role_from_code(5), Role::Goalie);
  EXPECT_EQ(role_from_code(6), std::nullopt);
}

// 6.3.1: Zone 1 > 0.75 L (406.5); Zone 2 up to 0.5 L + 15 (286); Zone 3 down to 0.22 L + 80
// (199.24); Zone 4 below.
TEST(SupporterZones, BoundariesOfSection631) {
  EXPECT_EQ(supporter_zone(406.6), SupporterZone::Zone1);
  EXPECT_EQ(supporter_zone(406.5), SupporterZone::Zone2);
  EXPECT_EQ(supporter_zone(286.1), SupporterZone::Zone2);
  EXPECT_EQ(supporter_zone(286.0), SupporterZone::Zone3);
  EXPECT_EQ(supporter_zone(199.24), SupporterZone::Zone3);
  EXPECT_EQ(supporter_zone(199.2), SupporterZone::Zone4);
}

TEST(GetSupporterPos, Zone1BacksUp64WithWideOffset) {
  const SupporterBasePosition base = get_supporter_pos({200.0, 450.0});
  EXPECT_EQ(base.zone, SupporterZone::Zone1);
  EXPECT_NEAR(base.sup_x_cm, 200.0, kTol);
  EXPECT_NEAR(base.sup_y_cm, 450.0 - 64.0, kTol);
  EXPECT_NEAR(base.offset_x_cm, 60.0, kTol);
  EXPECT_NEAR(get_supporter_pos({20.0, 500.0}).sup_x_cm, 60.0, kTol);  // clamped to offsetX * 1.5
  EXPECT_NEAR(get_supporter_pos({350.0, 500.0}).sup_x_cm, FIELD_WIDTH - 60.0, kTol);
}

TEST(GetSupporterPos, Zone2BacksUp80) {
  const SupporterBasePosition base = get_supporter_pos({200.0, 350.0});
  EXPECT_EQ(base.zone, SupporterZone::Zone2);
  EXPECT_NEAR(base.sup_x_cm, 200.0, kTol);
  EXPECT_NEAR(base.sup_y_cm, 270.0, kTol);
  EXPECT_NEAR(base.offset_x_cm, 40.0, kTol);
  EXPECT_NEAR(get_supporter_pos({350.0, 350.0}).sup_x_cm, FIELD_WIDTH - 40.0, kTol);
  EXPECT_NEAR(get_supporter_pos({10.0, 350.0}).sup_x_cm, 40.0, kTol);
}

TEST(GetSupporterPos, Zone3BacksUp40WithDoubleOffset) {
  const SupporterBasePosition base = get_supporter_pos({200.0, 250.0});
  EXPECT_EQ(base.zone, SupporterZone::Zone3);
  EXPECT_NEAR(base.sup_x_cm, 200.0, kTol);
  EXPECT_NEAR(base.sup_y_cm, 210.0, kTol);
  EXPECT_NEAR(base.offset_x_cm, 80.0, kTol);
}

TEST(GetSupporterPos, Zone4IsTheFixedPointShortOfHalfway) {
  const SupporterBasePosition base = get_supporter_pos({50.0, 100.0});
  EXPECT_EQ(base.zone, SupporterZone::Zone4);
  EXPECT_NEAR(base.sup_x_cm, FIELD_WIDTH * 0.5, kTol);
  EXPECT_NEAR(base.sup_y_cm, FIELD_LENGTH * 0.45, kTol);
  EXPECT_NEAR(base.offset_x_cm, 0.0, kTol);
}

SupporterPositionInput supporter_input(Point ball, std::optional<AttackerMate> mate, bool seen = true) {
  SupporterPositionInput input;
  input.ball = ball;
  input.can_see_ball = seen;
  input.attacker_mate = mate;
  return input;
}

// Algorithm 6.2 lines 5-10: a base x near a touch line supports on the inside.
TEST(AdjustedSupporterPosition, NearTheEdgeSupportsOnTheInside) {
  const AttackerMate mate_on_right{{300.0, 360.0}, false};  // would otherwise send it left
  expect_point(adjusted_supporter_position(supporter_input({20.0, 350.0}, mate_on_right)), 80.0, 270.0);
  const AttackerMate mate_on_left{{300.0, 360.0}, false};
  expect_point(adjusted_supporter_position(supporter_input({350.0, 350.0}, mate_on_left)), 283.0, 270.0);
}

// Lines 11-16: in Zone 1 it also supports on the inside, near the goal box when the ball is in
// a corner (the wide offset of 60).
TEST(AdjustedSupporterPosition, Zone1SupportsOnTheInsideWhateverTheAttacker) {
  const AttackerMate mate_left_of_ball{{250.0, 440.0}, false};
  expect_point(adjusted_supporter_position(supporter_input({300.0, 450.0}, mate_left_of_ball)), 240.0, 386.0);
  expect_point(adjusted_supporter_position(supporter_input({100.0, 450.0}, std::nullopt)), 160.0, 386.0);
  // The right-hand corner: the supporter waits beside the target goal box for the cross.
  const Point corner = adjusted_supporter_position(supporter_input({350.0, 530.0}, std::nullopt));
  EXPECT_NEAR(corner.x_cm, FIELD_WIDTH - 60.0 - 60.0, kTol);
  EXPECT_LT(corner.x_cm, league::MAX_GOALBOX_EDGE_X);
}

// Lines 18-23: a grabbing attacker mate -> the inside.
TEST(AdjustedSupporterPosition, GrabbingAttackerMateSendsItInside) {
  expect_point(adjusted_supporter_position(supporter_input({200.0, 350.0}, AttackerMate{{150.0, 350.0}, true})), 160.0,
               270.0);
  expect_point(adjusted_supporter_position(supporter_input({150.0, 350.0}, AttackerMate{{200.0, 350.0}, true})), 190.0,
               270.0);
}

// Lines 24-28: the side opposite the attacker mate.
TEST(AdjustedSupporterPosition, OppositeSideOfTheAttackerMate) {
  expect_point(adjusted_supporter_position(supporter_input({200.0, 350.0}, AttackerMate{{150.0, 350.0}, false})), 240.0,
               270.0);
  expect_point(adjusted_supporter_position(supporter_input({200.0, 350.0}, AttackerMate{{250.0, 350.0}, false})), 160.0,
               270.0);
  expect_point(adjusted_supporter_position(supporter_input({200.0, 350.0}, std::nullopt)), 160.0, 270.0);
}

// Lines 2-4: an unseen ball drops the supporter 20 back and widens the offset by 1.2.
TEST(AdjustedSupporterPosition, UnseenBallDropsBackAndWidens) {
  expect_point(adjusted_supporter_position(supporter_input({200.0, 350.0}, AttackerMate{{150.0, 350.0}, false}, false)),
               200.0 + 48.0, 250.0);
}

TEST(AdjustedSupporterPosition, StaysOnTheField) {
  // Zone 3 base x 65 is not near the edge; minus the offset of 80 it would be off the field.
  const Point p = adjusted_supporter_position(supporter_input({65.0, 250.0}, AttackerMate{{100.0, 250.0}, false}));
  EXPECT_NEAR(p.x_cm, kSupporterFieldMarginCm, kTol);
}

// 6.4.1: Zone 1 > 0.6 L (325.2); Zone 2 down to L / 2 (271); Zone 3 below.
TEST(StrikerZones, BoundariesOfSection641) {
  EXPECT_EQ(striker_zone(325.3), StrikerZone::Zone1);
  EXPECT_EQ(striker_zone(325.2), StrikerZone::Zone2);
  EXPECT_EQ(striker_zone(271.0), StrikerZone::Zone2);
  EXPECT_EQ(striker_zone(270.9), StrikerZone::Zone3);
}

TEST(StrikerPosition, Zone1CentralBehindTheBall) {
  expect_point(striker_position({100.0, 400.0}), FIELD_WIDTH / 2, 360.0);
  expect_point(striker_position({100.0, 530.0}), FIELD_WIDTH / 2, FIELD_LENGTH - 80.0);
}

// Zone 2 with max (reference-facts): the pseudo-code's min would give y 260, in the own half.
TEST(StrikerPosition, Zone2OppositeSideNeverInOwnHalf) {
  expect_point(striker_position({250.0, 300.0}), 60.0, FIELD_LENGTH / 2);
  expect_point(striker_position({100.0, 320.0}), FIELD_WIDTH - 60.0, 280.0);
}

TEST(StrikerPosition, Zone3WaitsUpfieldOnTheOppositeSide) {
  expect_point(striker_position({250.0, 100.0}), 60.0, FIELD_LENGTH / 2 + 80.0);
  expect_point(striker_position({100.0, 100.0}), FIELD_WIDTH - 60.0, FIELD_LENGTH / 2 + 80.0);
}

// Figure 7.4 / 6.4.1: "the striker is not designed to come back in the defensive half".
TEST(StrikerPosition, NeverInTheDefensiveHalf) {
  for (double x = 0.0; x <= FIELD_WIDTH; x += 11.0) {
    for (double y = 0.0; y <= FIELD_LENGTH; y += 7.0) {
      EXPECT_GE(striker_position({x, y}).y_cm, FIELD_LENGTH / 2) << x << "," << y;
    }
  }
}

// 6.5.1: Zone 1 > 0.6 L; Zone 2 down to 0.22 L (119.24); Zone 3 below.
TEST(DefenderZones, BoundariesOfSection651) {
  EXPECT_EQ(defender_zone(325.3), DefenderZone::Zone1);
  EXPECT_EQ(defender_zone(325.2), DefenderZone::Zone2);
  EXPECT_EQ(defender_zone(119.24), DefenderZone::Zone2);
  EXPECT_EQ(defender_zone(119.2), DefenderZone::Zone3);
}

TEST(DefenderPosition, Zone1HalfwayToTheBallsSide) {
  expect_point(defender_position({300.0, 400.0}), 181.5 + 118.5 / 2, FIELD_LENGTH * 0.32);
}

TEST(DefenderPosition, Zone2BetweenBallAndCentre) {
  expect_point(defender_position({300.0, 200.0}), (300.0 + 181.5) / 2, 65.0 + 27.0);
  expect_point(defender_position({100.0, 300.0}), (100.0 + 181.5) / 2, 120.0);
}

TEST(DefenderPosition, Zone3BesideTheBallTowardsTheCentre) {
  expect_point(defender_position({300.0, 50.0}), 230.0, 85.0);
  expect_point(defender_position({350.0, 100.0}), FIELD_WIDTH / 2 + 80.0, 100.0);
  expect_point(defender_position({50.0, 50.0}), 120.0, 85.0);
  expect_point(defender_position({150.0, 100.0}), 220.0, 100.0);
}

// 6.5.1: "the defender never moves out of the defensive half".
TEST(DefenderPosition, NeverLeavesTheDefensiveHalfNorEntersTheGoalBox) {
  for (double x = 0.0; x <= FIELD_WIDTH; x += 11.0) {
    for (double y = 0.0; y <= FIELD_LENGTH; y += 7.0) {
      const Point p = defender_position({x, y});
      EXPECT_LE(p.y_cm, FIELD_LENGTH / 2) << x << "," << y;
      EXPECT_FALSE(league::is_in_own_goal_box(p)) << x << "," << y;
    }
  }
}

BallBlockInput blocking_defender() {
  BallBlockInput input;
  input.defending_position = defender_position({300.0, 400.0});
  input.self = {input.defending_position.x_cm, input.defending_position.y_cm, 90.0};
  input.own_goal_visible = false;
  input.ball_visible = true;
  input.ball_local = {0.0, 50.0};
  input.ball_velocity_local_cm_per_frame = {0.0, -5.0};
  return input;
}

TEST(DefenderBlock, AllSevenCriteriaMet) { EXPECT_TRUE(should_defender_block(blocking_defender())); }

TEST(DefenderBlock, EachCriterionOnItsOwnPreventsTheBlock) {
  BallBlockInput input = blocking_defender();
  input.self.x_cm += kDefenderInPositionCm + 1.0;
  EXPECT_FALSE(should_defender_block(input)) << "not in its defending position";
  input = blocking_defender();
  input.self.heading_deg = 270.0;
  EXPECT_FALSE(should_defender_block(input)) << "facing down the field";
  input = blocking_defender();
  input.own_goal_visible = true;
  EXPECT_FALSE(should_defender_block(input)) << "sees its own goal";
  input = blocking_defender();
  input.ball_visible = false;
  EXPECT_FALSE(should_defender_block(input)) << "cannot see the ball";
  input = blocking_defender();
  input.ball_velocity_local_cm_per_frame = {5.0, -5.0};  // crosses 50 cm to the right
  EXPECT_FALSE(should_defender_block(input)) << "cannot reach the block in time";
  input = blocking_defender();
  input.ball_velocity_local_cm_per_frame = {0.0, 5.0};
  EXPECT_FALSE(should_defender_block(input)) << "ball going away";
  input = blocking_defender();
  input.ball_local = {0.0, 29.0};
  EXPECT_FALSE(should_defender_block(input)) << "ball closer than 30 cm";
  input.ball_local = {0.0, 81.0};
  EXPECT_FALSE(should_defender_block(input)) << "ball further than 80 cm";
  input = blocking_defender();
  input.ball_velocity_local_cm_per_frame = {0.0, -1.9};
  EXPECT_FALSE(should_defender_block(input)) << "slower than 2 cm/frame";
  input.ball_velocity_local_cm_per_frame = {0.0, -10.1};
  EXPECT_FALSE(should_defender_block(input)) << "faster than 10 cm/frame";
}

TEST(DefenderBlock, WindowsIncludeTheirEdges) {
  BallBlockInput input = blocking_defender();
  input.ball_local = {0.0, 30.0};
  input.ball_velocity_local_cm_per_frame = {0.0, -2.0};
  EXPECT_TRUE(should_defender_block(input));
  input.ball_local = {0.0, 80.0};
  input.ball_velocity_local_cm_per_frame = {0.0, -10.0};
  EXPECT_TRUE(should_defender_block(input));
}

TEST(FacingDownTheField, HeadingsFrom180To360) {
  EXPECT_FALSE(facing_down_the_field(90.0));
  EXPECT_FALSE(facing_down_the_field(179.9));
  EXPECT_TRUE(facing_down_the_field(180.0));
  EXPECT_TRUE(facing_down_the_field(-10.0));
}

TEST(GoaliePosition, BetweenBallAndGoalCentreInsideTheBox) {
  const Pose centre = goalie_position({181.5, 300.0});
  EXPECT_NEAR(centre.x_cm, 181.5, kTol);
  EXPECT_NEAR(centre.y_cm, kGoalieGuardRadiusCm, kTol);
  EXPECT_NEAR(centre.heading_deg, 90.0, kTol);
  const Point ball{300.0, 200.0};
  const Pose p = goalie_position(ball);
  // On the goal-centre-to-ball line: the cross product vanishes.
  EXPECT_NEAR((p.x_cm - 181.5) * ball.y_cm - p.y_cm * (ball.x_cm - 181.5), 0.0, 1e-6);
  for (double x = -19.0; x <= FIELD_WIDTH + 19.0; x += 9.0) {
    for (double y = -29.0; y <= FIELD_LENGTH; y += 9.0) {
      const Pose g = goalie_position({x, y});
      EXPECT_TRUE(league::kOwnGoalBox.contains({g.x_cm, g.y_cm})) << x << "," << y;
    }
  }
  const Pose nan_ball = goalie_position({std::nan(""), 100.0});
  EXPECT_TRUE(league::kOwnGoalBox.contains({nan_ball.x_cm, nan_ball.y_cm}));
}

TEST(GoaliePosition, BallBesideTheGoalIsGuardedAtThePostSide) {
  const Pose p = goalie_position({363.0, 0.0});
  EXPECT_GT(p.x_cm, league::kRightPostXCm - 10.0);
  EXPECT_NEAR(p.y_cm, kGoalieBoxMarginCm, kTol);
}

GoalieInput goalie_seeing(Point ball_global, Point ball_local, Point velocity) {
  GoalieInput input;
  input.self = {181.5, 35.0, 90.0};
  input.ball_visible = true;
  input.ball_global = ball_global;
  input.ball_local = ball_local;
  input.ball_velocity_local_cm_per_frame = velocity;
  return input;
}

TEST(GoalieAction, ClearsASlowBallInTheBox) {
  EXPECT_EQ(decide_goalie_action(goalie_seeing({200.0, 50.0}, {18.5, 15.0}, {0.0, 0.0})), GoalieAction::Clear);
  EXPECT_EQ(decide_goalie_action(goalie_seeing({200.0, 65.0 + 14.0}, {18.5, 44.0}, {0.0, 0.0})), GoalieAction::Clear);
}

TEST(GoalieAction, ClearsABallSeenInItsGoalWhilePlayGoesOn) {
  // Believed 21 cm inside the goal: a goal would have stopped play, so it lies on the line.
  EXPECT_EQ(decide_goalie_action(goalie_seeing({160.0, -21.0}, {-21.5, 30.0}, {0.0, 0.0})), GoalieAction::Clear);
  EXPECT_EQ(ball_in_play({160.0, -21.0}).y_cm, 0.0);
  EXPECT_EQ(ball_in_play({160.0, -21.0}).x_cm, 160.0);
  // Behind the line beside the goal, or in the field, the ball is where it is seen.
  EXPECT_EQ(ball_in_play({100.0, -10.0}).y_cm, -10.0);
  EXPECT_EQ(ball_in_play({160.0, 30.0}).y_cm, 30.0);
  // The clear plays it from the line: the goalie never stands in its own goal.
  const GoalieClear clear = goalie_clear({160.0, -21.0});
  EXPECT_GE(clear.stand.y_cm, kGoalieSwipeMinStandYCm - kTol);
}

TEST(GoalieAction, BlocksAShotAtIt) {
  EXPECT_EQ(decide_goalie_action(goalie_seeing({181.5, 160.0}, {0.0, 125.0}, {1.0, -8.0})), GoalieAction::Block);
}

TEST(GoalieAction, PositionsOtherwise) {
  EXPECT_EQ(decide_goalie_action(goalie_seeing({181.5, 300.0}, {0.0, 265.0}, {0.0, -8.0})), GoalieAction::Position);
  EXPECT_EQ(decide_goalie_action(goalie_seeing({181.5, 120.0}, {0.0, 85.0}, {0.0, -1.0})), GoalieAction::Position);
  EXPECT_EQ(decide_goalie_action(goalie_seeing({181.5, 120.0}, {0.0, 85.0}, {5.0, -3.0})), GoalieAction::Position);
  GoalieInput unseen = goalie_seeing({200.0, 50.0}, {18.5, 15.0}, {0.0, 0.0});
  unseen.ball_visible = false;
  EXPECT_EQ(decide_goalie_action(unseen), GoalieAction::Position);
}

// The clear: away from the goal, kicked from the goal side of the ball, the goalie never
// standing over its goal line.
TEST(GoalieClear, AnOpenBallIsPawKickedStraightUpfieldFromBehind) {
  const GoalieClear clear = goalie_clear({181.5, 50.0});
  EXPECT_EQ(clear.kick, GoalieClearKick::PawKick);
  EXPECT_NEAR(clear.clear_heading_deg, 90.0, kTol);
  EXPECT_NEAR(clear.stand.x_cm, 181.5, kTol);
  EXPECT_NEAR(clear.stand.y_cm, 50.0 - kGoalieClearStandOffCm, kTol);
  EXPECT_NEAR(clear.stand.heading_deg, 90.0, kTol);
}

TEST(GoalieClear, ABallOutToTheSideGoesOutToThatSide) {
  const GoalieClear left = goalie_clear({130.0, 60.0});
  EXPECT_EQ(left.kick, GoalieClearKick::PawKick);
  EXPECT_GT(left.clear_heading_deg, 90.0);
  EXPECT_LT(left.clear_heading_deg, 180.0);
  const GoalieClear right = goalie_clear({233.0, 60.0});
  EXPECT_NEAR(right.clear_heading_deg, 180.0 - left.clear_heading_deg, kTol) << "mirror images";
  EXPECT_GE(left.stand.y_cm, kGoalieClearMinApproachYCm);
}

TEST(GoalieClear, ABallByTheGoalLineIsSweptUpfieldFromTheGoalSide) {
  // Left of the goal: the goalie faces along the line, out to the left, on the ball's goal side;
  // the left leg's swipe sends the ball 50 degrees to its right, onto the clear heading.
  const Point ball{120.0, 10.0};
  const GoalieClear clear = goalie_clear(ball);
  EXPECT_EQ(clear.kick, GoalieClearKick::SwipeToTheRight);
  EXPECT_GT(clear.stand.x_cm, ball.x_cm) << "on the goal side";
  EXPECT_GE(clear.stand.y_cm, kGoalieSwipeMinStandYCm - kTol) << "in front of the goal line";
  EXPECT_NEAR(league::distance_cm({clear.stand.x_cm, clear.stand.y_cm}, ball), kGoalieClearStandOffCm, kTol);
  const double facing_ball = league::getHeadingBetween(clear.stand.x_cm, clear.stand.y_cm, ball.x_cm, ball.y_cm);
  EXPECT_NEAR(league::normaliseAngle_180(facing_ball - clear.stand.heading_deg), 0.0, kTol) << "the ball dead ahead";
  const double swept = clear.stand.heading_deg - kGoalieSwipeTurnDeg;
  EXPECT_GT(league::normaliseAngle_0_360(swept), 90.0) << "out to the left";
  EXPECT_LT(league::normaliseAngle_0_360(swept), 180.0) << "and upfield";

  const GoalieClear right = goalie_clear({243.0, 10.0});
  EXPECT_EQ(right.kick, GoalieClearKick::SwipeToTheLeft);
  EXPECT_LT(right.stand.x_cm, 243.0);
  EXPECT_GE(right.stand.y_cm, kGoalieSwipeMinStandYCm - kTol);
}

TEST(GoalieClear, ABallOnTheLineIsSweptFromTheLowestAllowedStand) {
  const Point ball{236.0, 4.0};  // 4 cm: the plain swipe stand would be behind the line
  const GoalieClear clear = goalie_clear(ball);
  EXPECT_EQ(clear.kick, GoalieClearKick::SwipeToTheLeft);
  EXPECT_NEAR(clear.stand.y_cm, kGoalieSwipeMinStandYCm, kTol);
  EXPECT_NEAR(league::distance_cm({clear.stand.x_cm, clear.stand.y_cm}, ball), kGoalieClearStandOffCm, kTol);
  EXPECT_GT(league::normaliseAngle_180(clear.stand.heading_deg), -90.0);
  EXPECT_LT(league::normaliseAngle_180(clear.stand.heading_deg), 0.0) << "facing a little down, onto the ball";
}

TEST(GoalieClear, ABallWithNoPositionGivesAFinitePlan) {
  const GoalieClear clear = goalie_clear({std::nan(""), 30.0});
  EXPECT_TRUE(std::isfinite(clear.stand.x_cm) && std::isfinite(clear.stand.y_cm) &&
              std::isfinite(clear.stand.heading_deg) && std::isfinite(clear.clear_heading_deg));
}

AttackerBackOffInput stuck_far_from_ball() {
  AttackerBackOffInput input;
  input.stuck = true;
  input.visual_ball_distance_cm = 250.0;
  input.gps_ball_distance_cm = 250.0;
  input.has_grabbed_ball = false;
  input.frames_since_grab_attempt = 100;
  return input;
}

TEST(AttackerBackOff, AllFiveCriteria) {
  EXPECT_TRUE(should_attacker_back_off(stuck_far_from_ball()));
  AttackerBackOffInput input = stuck_far_from_ball();
  input.visual_ball_distance_cm.reset();
  input.frames_since_grab_attempt.reset();
  EXPECT_TRUE(should_attacker_back_off(input)) << "an unseen ball and no grab attempt ever";
}

TEST(AttackerBackOff, EachCriterionOnItsOwnPreventsIt) {
  AttackerBackOffInput input = stuck_far_from_ball();
  input.stuck = false;
  EXPECT_FALSE(should_attacker_back_off(input));
  input = stuck_far_from_ball();
  input.visual_ball_distance_cm = 200.0;
  EXPECT_FALSE(should_attacker_back_off(input));
  input = stuck_far_from_ball();
  input.gps_ball_distance_cm = 200.0;
  EXPECT_FALSE(should_attacker_back_off(input));
  input = stuck_far_from_ball();
  input.has_grabbed_ball = true;
  EXPECT_FALSE(should_attacker_back_off(input));
  input = stuck_far_from_ball();
  input.frames_since_grab_attempt = 5;
  EXPECT_FALSE(should_attacker_back_off(input));
  input.frames_since_grab_attempt = 6;
  EXPECT_TRUE(should_attacker_back_off(input));
}

GoalBoxAvoidance avoid(Point self, Point ball, bool grabbed = false) {
  return own_goal_box_avoidance({self, ball, grabbed});
}

TEST(OwnGoalBoxAvoidance, NotTriggeredUnlessTheBallIsInTheBoxAndNotGrabbed) {
  EXPECT_EQ(avoid({181.5, 120.0}, {181.5, 90.0}).avoidance_case, GoalBoxAvoidanceCase::None);
  EXPECT_EQ(avoid({181.5, 120.0}, {181.5, 30.0}, true).avoidance_case, GoalBoxAvoidanceCase::None);
}

TEST(OwnGoalBoxAvoidance, Case1FarAwayWalksToTheBall) {
  const GoalBoxAvoidance a = avoid({181.5, 300.0}, {181.5, 30.0});
  EXPECT_EQ(a.avoidance_case, GoalBoxAvoidanceCase::FarAway);
  expect_point(a.target, 181.5, 30.0);
  EXPECT_EQ(avoid({20.0, 40.0}, {181.5, 30.0}).avoidance_case, GoalBoxAvoidanceCase::FarAway);
}

TEST(OwnGoalBoxAvoidance, Case2NextToTheBoxWalksToItsCorner) {
  GoalBoxAvoidance a = avoid({100.0, 40.0}, {181.5, 30.0});
  EXPECT_EQ(a.avoidance_case, GoalBoxAvoidanceCase::NextToBox);
  expect_point(a.target, league::MIN_GOALBOX_EDGE_X - 15.0, 80.0);
  a = avoid({260.0, 20.0}, {181.5, 30.0});
  EXPECT_EQ(a.avoidance_case, GoalBoxAvoidanceCase::NextToBox);
  expect_point(a.target, league::MAX_GOALBOX_EDGE_X + 15.0, 80.0);
  EXPECT_FALSE(league::is_in_own_goal_box(a.target));
}

TEST(OwnGoalBoxAvoidance, Case3InFrontMovesToTheSideOfTheBall) {
  GoalBoxAvoidance a = avoid({200.0, 100.0}, {181.5, 30.0});
  EXPECT_EQ(a.avoidance_case, GoalBoxAvoidanceCase::InFrontOfBox);
  expect_point(a.target, 181.5 + 35.0, 80.0);
  a = avoid({150.0, 90.0}, {181.5, 30.0});
  expect_point(a.target, 181.5 - 35.0, 80.0);
  EXPECT_FALSE(league::is_in_own_goal_box(a.target));
  EXPECT_EQ(avoid({181.5, 40.0}, {181.5, 30.0}).avoidance_case, GoalBoxAvoidanceCase::InFrontOfBox)
      << "inside the box: walks out forwards";
}

ActiveLocalisationInput localisation_chance() {
  ActiveLocalisationInput input;
  input.self = {181.5, 100.0, 90.0};
  input.ball_seen_frames_in_row = 3;
  input.ball_distance_cm = 150.0;
  input.ball_heading_deg = 0.0;
  input.ball_speed_cm_s = 10.0;
  input.obstacle_points_to_ball = 2;
  for (std::size_t i = 0; i < 4; ++i) input.beacons[i] = league::kBeaconsWorld[i].position;
  return input;
}

TEST(ActiveLocalisation, AllSixTriggers) {
  EXPECT_TRUE(should_actively_localise(localisation_chance()));
  ActiveLocalisationInput input = localisation_chance();
  input.frames_since_active_localisation = kActiveLocaliseMinFramesSinceLast;
  EXPECT_TRUE(should_actively_localise(input));
}

TEST(ActiveLocalisation, EachTriggerOnItsOwnPreventsIt) {
  ActiveLocalisationInput input = localisation_chance();
  input.ball_seen_frames_in_row = 2;
  EXPECT_FALSE(should_actively_localise(input)) << "ball not seen for 3 frames";
  input = localisation_chance();
  input.frames_since_active_localisation = kActiveLocaliseMinFramesSinceLast - 1;
  EXPECT_FALSE(should_actively_localise(input)) << "localised recently";
  input = localisation_chance();
  input.ball_distance_cm = kActiveLocaliseMinBallDistanceCm;
  EXPECT_FALSE(should_actively_localise(input)) << "ball not far";
  input = localisation_chance();
  input.ball_heading_deg = -25.0;
  EXPECT_FALSE(should_actively_localise(input)) << "ball not straight ahead";
  input = localisation_chance();
  input.ball_speed_cm_s = kActiveLocaliseMaxBallSpeedCmS;
  EXPECT_FALSE(should_actively_localise(input)) << "ball moving fast";
  input = localisation_chance();
  input.obstacle_points_to_ball = kActiveLocaliseMaxObstaclePoints;
  EXPECT_FALSE(should_actively_localise(input)) << "obstacles in the way";
  input = localisation_chance();
  input.self.heading_deg = 270.0;  // facing the own goal line from y = 100: every beacon over 90 degrees off
  EXPECT_FALSE(lookable_beacon(input).has_value());
  EXPECT_FALSE(should_actively_localise(input)) << "no beacon to look at";
}

ActionReselectionInput mid_action() {
  ActionReselectionInput input;
  input.action_finished = false;
  input.ball_distance_cm = 100.0;
  input.grab_activate_distance_cm = 70.0;
  return input;
}

TEST(ActionReselection, ReselectsEveryFrameWithoutAnException) {
  EXPECT_FALSE(reselection_exception_holds(mid_action()));
  EXPECT_TRUE(should_reselect_action(mid_action()));
  ActionReselectionInput input = mid_action();
  input.ball_distance_cm = 60.0;  // inside the activate distance, but the action needs no grab
  EXPECT_TRUE(should_reselect_action(input));
}

TEST(ActionReselection, EachExceptionKeepsTheActionUntilItFinishes) {
  ActionReselectionInput input = mid_action();
  input.ball_distance_cm = kReselectCloseBallCm - 1.0;
  EXPECT_FALSE(should_reselect_action(input)) << "ball close";
  input.action_finished = true;
  EXPECT_TRUE(should_reselect_action(input)) << "finished";
  input = mid_action();
  input.action_requires_grab = true;
  input.ball_distance_cm = 60.0;
  EXPECT_FALSE(should_reselect_action(input)) << "grab action, ball within its activate distance";
  input = mid_action();
  input.has_grabbed_ball = true;
  EXPECT_FALSE(should_reselect_action(input)) << "grabbed";
  input = mid_action();
  input.started_kicking = true;
  EXPECT_FALSE(should_reselect_action(input)) << "kicking";
}

DodgyDogTriggerInput chasing_at_speed() {
  DodgyDogTriggerInput input;
  input.ball_distance_cm = 100.0;
  input.grab_activate_distance_cm = 40.0;
  input.forward_cm_s = 35.0;
  input.left_cm_s = 5.0;
  return input;
}

TEST(DodgyDogTriggers, AllFiveCriteria) { EXPECT_TRUE(should_attacker_dodgy_dog(chasing_at_speed())); }

TEST(DodgyDogTriggers, EachCriterionOnItsOwnPreventsIt) {
  DodgyDogTriggerInput input = chasing_at_speed();
  input.has_grabbed_ball = true;
  EXPECT_FALSE(should_attacker_dodgy_dog(input)) << "1 grabbed";
  input = chasing_at_speed();
  input.started_grab_motion = true;
  EXPECT_FALSE(should_attacker_dodgy_dog(input)) << "2 grab motion";
  input = chasing_at_speed();
  input.ball_distance_cm = 40.0;
  EXPECT_FALSE(should_attacker_dodgy_dog(input)) << "3 within grab activation distance";
  input = chasing_at_speed();
  input.forward_cm_s = 30.0;
  input.left_cm_s = -31.0;
  EXPECT_FALSE(should_attacker_dodgy_dog(input)) << "4 side speed larger";
  input = chasing_at_speed();
  input.forward_cm_s = 20.0;
  input.left_cm_s = 0.0;
  EXPECT_FALSE(should_attacker_dodgy_dog(input)) << "5 under half of 40.6";
}

TEST(PawBackOff, ThreeReactionsEachRunForEightFrames) {
  EXPECT_EQ(update_paw_back_off({}, true, true).move, BackOffMove::StepBack);
  EXPECT_EQ(update_paw_back_off({}, false, true).move, BackOffMove::StepBackLeft);
  EXPECT_EQ(update_paw_back_off({}, false, false).move, BackOffMove::None);
  PawBackOff state = update_paw_back_off({}, true, false);
  int frames = 0;
  while (state.move == BackOffMove::StepBackRight) {
    ++frames;
    state = update_paw_back_off(state, false, false);
  }
  EXPECT_EQ(frames, kPawBackOffFrames);
  EXPECT_EQ(state.move, BackOffMove::None);
}

TEST(PawBackOff, AFreshTouchRestarts) {
  PawBackOff state = update_paw_back_off({}, true, false);
  state = update_paw_back_off(state, false, false);
  state = update_paw_back_off(state, false, true);
  EXPECT_EQ(state.move, BackOffMove::StepBackLeft);
  EXPECT_EQ(state.frames_left, kPawBackOffFrames - 1);
}

TeammateBackOffInput near_teammate(Point mate, Point ball = {100.0, 160.0}) {
  TeammateBackOffInput input;
  input.self = {100.0, 100.0, 90.0};
  input.ball = ball;
  input.teammates = {mate};
  return input;
}

TEST(TeammateBackOff, StepsAwayFromACloseTeammateNearerTheBall) {
  EXPECT_EQ(world_model_teammate_back_off(near_teammate({130.0, 130.0})), BackOffMove::StepBackLeft);
  EXPECT_EQ(world_model_teammate_back_off(near_teammate({70.0, 130.0})), BackOffMove::StepBackRight);
}

TEST(TeammateBackOff, NoBackOffOtherwise) {
  EXPECT_EQ(world_model_teammate_back_off(near_teammate({100.0, 200.0})), BackOffMove::None) << "teammate far";
  EXPECT_EQ(world_model_teammate_back_off(near_teammate({100.0, 60.0})), BackOffMove::None) << "I am nearer the ball";
  EXPECT_EQ(world_model_teammate_back_off(near_teammate({130.0, 130.0}, {100.0, 250.0})), BackOffMove::None)
      << "ball far";
}

TEST(NoGreenBackOff, StepsBackTwentyFramesThenTurnsUntilGreenReturns) {
  NoGreenBackOff state;
  for (int frame = 1; frame <= kNoGreenStepBackFrames; ++frame) {
    state = update_no_green_back_off(state, {3.0, false, 0.0});
    EXPECT_EQ(state.move, BackOffMove::StepBack) << frame;
  }
  state = update_no_green_back_off(state, {3.0, false, 0.0});
  EXPECT_EQ(state.move, BackOffMove::TurnAround);
  state = update_no_green_back_off(state, {kNoGreenAverageThreshold, false, 0.0});
  EXPECT_EQ(state.move, BackOffMove::TurnAround) << "exits only above the threshold";
  state = update_no_green_back_off(state, {kNoGreenAverageThreshold + 1.0, false, 0.0});
  EXPECT_FALSE(state.active);
  EXPECT_EQ(state.move, BackOffMove::None);
}

TEST(NoGreenBackOff, NotWhenPenalisedLookingDownOrSeeingGreen) {
  EXPECT_FALSE(update_no_green_back_off({}, {3.0, true, 0.0}).active);
  EXPECT_FALSE(update_no_green_back_off({}, {3.0, false, -60.0}).active);
  EXPECT_FALSE(update_no_green_back_off({}, {kNoGreenAverageThreshold, false, 0.0}).active);
  const NoGreenBackOff running{true, 25, BackOffMove::TurnAround};
  EXPECT_FALSE(update_no_green_back_off(running, {3.0, true, 0.0}).active) << "penalised mid back-off";
}

TEST(BirdOfPrey, SwoopsAroundABallOnThePath) {
  BirdOfPreyTarget t = bird_of_prey_target({200.0, 400.0}, {181.5, 100.0}, {181.5, 250.0});
  EXPECT_TRUE(t.swooping);
  expect_point(t.target, 231.5, 250.0);
  t = bird_of_prey_target({150.0, 400.0}, {181.5, 100.0}, {181.5, 250.0});
  expect_point(t.target, 131.5, 250.0);
  t = bird_of_prey_target({5.0, 400.0}, {10.0, 100.0}, {10.0, 250.0});
  expect_point(t.target, 60.0, 250.0);  // the inside of a ball on the touch line
}

TEST(BirdOfPrey, StraightToTheDestinationOtherwise) {
  BirdOfPreyTarget t = bird_of_prey_target({200.0, 400.0}, {181.5, 100.0}, {300.0, 250.0});
  EXPECT_FALSE(t.swooping);
  expect_point(t.target, 181.5, 100.0);
  EXPECT_FALSE(bird_of_prey_target({200.0, 400.0}, {181.5, 100.0}, {181.5, 50.0}).swooping) << "ball beyond";
  EXPECT_FALSE(bird_of_prey_target({200.0, 400.0}, {181.5, 100.0}, {200.0, 450.0}).swooping) << "ball behind";
}

}  // namespace
}  // namespace fourlegs::role
