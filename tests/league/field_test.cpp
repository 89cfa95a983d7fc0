#include "fourlegs/league/field.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fourlegs::league {
namespace {

TEST(FieldConstants, MatchReferenceFacts) {
  EXPECT_EQ(kFieldWidthCm, 363.0);
  EXPECT_EQ(kFieldLengthCm, 542.0);
  EXPECT_EQ(kGoalWidthCm, 80.0);
  EXPECT_EQ(kGoalDepthCm, 30.0);
  EXPECT_EQ(kGoalHeightCm, 30.0);
  EXPECT_EQ(kGoalBoxWidthCm, 128.0);
  EXPECT_EQ(kGoalBoxDepthCm, 65.0);
  EXPECT_EQ(kCentreCircleDiameterCm, 36.0);
  EXPECT_EQ(kLineWidthCm, 2.5);
  EXPECT_EQ(kCarpetSideMarginCm, 19.0);
  EXPECT_EQ(kCarpetEndMarginCm, 29.0);
  EXPECT_EQ(kBallRadiusCm, 4.2);
  EXPECT_EQ(kBeaconRadiusCm, 5.0);
  EXPECT_EQ(kBeaconHeightCm, 30.0);
}

TEST(FieldConstants, ThesisNamesAgree) {
  EXPECT_EQ(FIELD_WIDTH, kFieldWidthCm);
  EXPECT_EQ(FIELD_LENGTH, kFieldLengthCm);
  EXPECT_EQ(FIELD_WIDTH / 2, 181.5);  // doubles: no integer division
  EXPECT_EQ(GOAL_WIDTH, 80.0);
  EXPECT_EQ(GOALBOX_DEPTH, 65.0);
  EXPECT_EQ(OWN_GOAL_X, 181.5);
  EXPECT_EQ(OWN_GOAL_Y, 0.0);
  EXPECT_EQ(TARGET_GOAL_X, 181.5);
  EXPECT_EQ(TARGET_GOAL_Y, 542.0);
  EXPECT_EQ(MIN_GOALBOX_EDGE_X, 117.5);
  EXPECT_EQ(MAX_GOALBOX_EDGE_X, 245.5);
}

TEST(FieldGeometry, GoalsAndBoxes) {
  EXPECT_EQ(kOwnGoalMouth.left_post_x_cm, 141.5);
  EXPECT_EQ(kOwnGoalMouth.right_post_x_cm, 221.5);
  EXPECT_EQ(kOwnGoalMouth.goal_line_y_cm, 0.0);
  EXPECT_EQ(kTargetGoalMouth.goal_line_y_cm, 542.0);
  EXPECT_EQ(kOwnGoalInterior, (Rect{141.5, -30.0, 221.5, 0.0}));
  EXPECT_EQ(kTargetGoalInterior, (Rect{141.5, 542.0, 221.5, 572.0}));
  EXPECT_EQ(kOwnGoalBox, (Rect{117.5, 0.0, 245.5, 65.0}));
  EXPECT_EQ(kTargetGoalBox, (Rect{117.5, 477.0, 245.5, 542.0}));
  EXPECT_EQ(kCarpetRect, (Rect{-19.0, -29.0, 382.0, 571.0}));
  EXPECT_EQ(kCentreCircle.centre, (Point{181.5, 271.0}));
  EXPECT_EQ(kCentreCircle.radius_cm, 18.0);
}

TEST(FieldGeometry, NearestFieldLineGivesTheDistanceAndTheNormalTowardThePoint) {
  // 5 cm on the target side of the halfway line, away from the centre circle.
  FieldLineMatch m = nearest_field_line({60.0, 276.0});
  EXPECT_NEAR(m.distance_cm, 5.0, 1e-9);
  EXPECT_NEAR(m.normal.x_cm, 0.0, 1e-9);
  EXPECT_NEAR(m.normal.y_cm, 1.0, 1e-9);
  // 3 cm inside the left touch line: the normal points into the field.
  m = nearest_field_line({3.0, 100.0});
  EXPECT_NEAR(m.distance_cm, 3.0, 1e-9);
  EXPECT_NEAR(m.normal.x_cm, 1.0, 1e-9);
  // Outside the own goal box's corner (117.5, 65), beyond both lines' ends: the corner is
  // nearest, and the normal points from it to the point.
  m = nearest_field_line({117.5 - 6.0, 65.0 + 8.0});
  EXPECT_NEAR(m.distance_cm, 10.0, 1e-9);
  EXPECT_NEAR(m.normal.x_cm, -0.6, 1e-9);
  EXPECT_NEAR(m.normal.y_cm, 0.8, 1e-9);
  // 15 cm from the centre: 3 cm inside the 18 cm centre circle (the halfway line is 9 cm
  // away), the normal toward the centre.
  m = nearest_field_line({kCentreCircle.centre.x_cm + 12.0, kCentreCircle.centre.y_cm + 9.0});
  EXPECT_NEAR(m.distance_cm, 3.0, 1e-9);
  EXPECT_NEAR(m.normal.x_cm, -0.8, 1e-9);
  EXPECT_NEAR(m.normal.y_cm, -0.6, 1e-9);
  // Moving a point by e along its normal moves it e away from the line.
  for (const Point p : {Point{60.0, 276.0}, Point{200.0, 40.0}, Point{300.0, 500.0}, Point{-10.0, -10.0}}) {
    const FieldLineMatch at = nearest_field_line(p);
    const FieldLineMatch moved = nearest_field_line({p.x_cm + 0.5 * at.normal.x_cm, p.y_cm + 0.5 * at.normal.y_cm});
    EXPECT_NEAR(moved.distance_cm, at.distance_cm + 0.5, 1e-6);
  }
}

TEST(FieldGeometry, LinesLieOnTheFieldAndIncludeTheMainOnes) {
  for (const LineSegment& line : kFieldLines) {
    EXPECT_TRUE(is_inside_field(line.from));
    EXPECT_TRUE(is_inside_field(line.to));
  }
  const auto has_line = [](Point a, Point b) {
    for (const LineSegment& line : kFieldLines) {
      if ((line.from == a && line.to == b) || (line.from == b && line.to == a)) {
        return true;
      }
    }
    return false;
  };
  EXPECT_TRUE(has_line({0.0, 0.0}, {0.0, 542.0}));
  EXPECT_TRUE(has_line({363.0, 0.0}, {363.0, 542.0}));
  EXPECT_TRUE(has_line({0.0, 0.0}, {363.0, 0.0}));
  EXPECT_TRUE(has_line({0.0, 542.0}, {363.0, 542.0}));
  EXPECT_TRUE(has_line({0.0, 271.0}, {363.0, 271.0}));
  EXPECT_TRUE(has_line({117.5, 65.0}, {245.5, 65.0}));
  EXPECT_TRUE(has_line({117.5, 0.0}, {117.5, 65.0}));
  EXPECT_TRUE(has_line({245.5, 477.0}, {245.5, 542.0}));
  EXPECT_TRUE(has_line({117.5, 477.0}, {245.5, 477.0}));
}

TEST(Beacons, WorldTableIsReferenceFacts) {
  ASSERT_EQ(kBeaconsWorld.size(), 4U);
  EXPECT_EQ(kBeaconsWorld[0], (Beacon{{-13.0, 136.0}, Colour::Pink, Colour::Blue}));
  EXPECT_EQ(kBeaconsWorld[1], (Beacon{{376.0, 136.0}, Colour::Blue, Colour::Pink}));
  EXPECT_EQ(kBeaconsWorld[2], (Beacon{{-13.0, 406.0}, Colour::Pink, Colour::Yellow}));
  EXPECT_EQ(kBeaconsWorld[3], (Beacon{{376.0, 406.0}, Colour::Yellow, Colour::Pink}));
}

TEST(Beacons, BlueSeesTheWorldTable) { EXPECT_EQ(beacons_in_team_frame(Team::Blue), kBeaconsWorld); }

// Red's frame is the world turned half around: the beacon at red's near left is the world's
// far right one, yellow over pink.
TEST(Beacons, RedSeesThemTurnedHalfAround) {
  const auto red = beacons_in_team_frame(Team::Red);
  EXPECT_EQ(red[0], (Beacon{{376.0, 406.0}, Colour::Pink, Colour::Blue}));
  EXPECT_EQ(red[3], (Beacon{{-13.0, 136.0}, Colour::Yellow, Colour::Pink}));
}

TEST(Goals, ColoursAndDefenders) {
  EXPECT_EQ(own_goal_colour(Team::Blue), Colour::Blue);
  EXPECT_EQ(target_goal_colour(Team::Blue), Colour::Yellow);
  EXPECT_EQ(own_goal_colour(Team::Red), Colour::Yellow);
  EXPECT_EQ(target_goal_colour(Team::Red), Colour::Blue);
  EXPECT_EQ(defending_team(FieldEnd::Own), Team::Blue);
  EXPECT_EQ(defending_team(FieldEnd::Target), Team::Red);
}

TEST(InsideField, IncludesTheLines) {
  EXPECT_TRUE(is_inside_field({0.0, 0.0}));
  EXPECT_TRUE(is_inside_field({363.0, 542.0}));
  EXPECT_TRUE(is_inside_field({181.5, 271.0}));
  EXPECT_FALSE(is_inside_field({-0.01, 100.0}));
  EXPECT_FALSE(is_inside_field({363.01, 100.0}));
  EXPECT_FALSE(is_inside_field({100.0, -0.01}));
  EXPECT_FALSE(is_inside_field({100.0, 542.01}));
}

// The ball is out only when wholly over the line: its centre beyond the line's outer edge
// (1.25 cm past its centre) by more than its radius (4.2 cm).
TEST(BallOut, NeedsTheWholeBallOverTheLine) {
  EXPECT_DOUBLE_EQ(kBallWhollyOverLineCm, 5.45);
  EXPECT_FALSE(is_ball_out_of_field({-5.45, 100.0}));
  EXPECT_TRUE(is_ball_out_of_field({-5.46, 100.0}));
  EXPECT_FALSE(is_ball_out_of_field({368.45, 100.0}));
  EXPECT_TRUE(is_ball_out_of_field({368.46, 100.0}));
  EXPECT_FALSE(is_ball_out_of_field({50.0, -5.45}));
  EXPECT_TRUE(is_ball_out_of_field({50.0, -5.46}));
  EXPECT_FALSE(is_ball_out_of_field({50.0, 547.45}));
  EXPECT_TRUE(is_ball_out_of_field({50.0, 547.46}));
  EXPECT_FALSE(is_ball_out_of_field({-4.0, -4.0}));  // on the corner, still touching lines
  EXPECT_FALSE(is_ball_out_of_field({181.5, 271.0}));
}

TEST(BallInGoal, WhollyOverTheGoalLineBetweenThePosts) {
  EXPECT_EQ(ball_in_goal({181.5, -10.0}), FieldEnd::Own);
  EXPECT_EQ(ball_in_goal({181.5, 552.0}), FieldEnd::Target);
  EXPECT_EQ(ball_in_goal({181.5, -5.45}), std::nullopt);
  EXPECT_EQ(ball_in_goal({181.5, -5.46}), FieldEnd::Own);
  EXPECT_EQ(ball_in_goal({181.5, 547.45}), std::nullopt);
  EXPECT_EQ(ball_in_goal({181.5, 547.46}), FieldEnd::Target);
  EXPECT_EQ(ball_in_goal({181.5, 0.0}), std::nullopt);
  EXPECT_EQ(ball_in_goal({181.5, 271.0}), std::nullopt);
}

TEST(BallInGoal, WithinTheMouthAndTheDepth) {
  EXPECT_EQ(ball_in_goal({141.5, -10.0}), FieldEnd::Own);
  EXPECT_EQ(ball_in_goal({221.5, -10.0}), FieldEnd::Own);
  EXPECT_EQ(ball_in_goal({141.4, -10.0}), std::nullopt);
  EXPECT_EQ(ball_in_goal({221.6, -10.0}), std::nullopt);
  EXPECT_EQ(ball_in_goal({181.5, -30.0}), FieldEnd::Own);
  EXPECT_EQ(ball_in_goal({181.5, -30.1}), std::nullopt);
  EXPECT_EQ(ball_in_goal({181.5, 572.0}), FieldEnd::Target);
  EXPECT_EQ(ball_in_goal({181.5, 572.1}), std::nullopt);
  EXPECT_EQ(ball_in_goal({100.0, -10.0}), std::nullopt);
}

TEST(BallInGoal, IsAlsoOutOfTheFieldSoRefereesAskItFirst) {
  EXPECT_TRUE(ball_in_goal({181.5, -10.0}).has_value());
  EXPECT_TRUE(is_ball_out_of_field({181.5, -10.0}));
}

TEST(GoalBoxes, IncludeTheirLines) {
  EXPECT_TRUE(is_in_own_goal_box({117.5, 0.0}));
  EXPECT_TRUE(is_in_own_goal_box({181.5, 65.0}));
  EXPECT_TRUE(is_in_own_goal_box({245.5, 30.0}));
  EXPECT_FALSE(is_in_own_goal_box({117.4, 10.0}));
  EXPECT_FALSE(is_in_own_goal_box({245.6, 10.0}));
  EXPECT_FALSE(is_in_own_goal_box({181.5, 65.1}));
  EXPECT_FALSE(is_in_own_goal_box({181.5, -0.1}));
  EXPECT_FALSE(is_in_own_goal_box({181.5, 500.0}));
  EXPECT_TRUE(is_in_target_goal_box({181.5, 477.0}));
  EXPECT_TRUE(is_in_target_goal_box({245.5, 542.0}));
  EXPECT_FALSE(is_in_target_goal_box({181.5, 476.9}));
  EXPECT_FALSE(is_in_target_goal_box({181.5, 30.0}));
}

}  // namespace
}  // namespace fourlegs::league
