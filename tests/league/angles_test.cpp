#include "fourlegs/league/angles.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "expect_near.hpp"

#include "fourlegs/league/field.hpp"

namespace fourlegs::league {
namespace {

using testing::kTolDeg;

TEST(NormaliseAngle180, KeepsTheHalfOpenRangeAtItsEdges) {
  EXPECT_DOUBLE_EQ(normaliseAngle_180(180.0), 180.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_180(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_180(540.0), 180.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_180(-540.0), 180.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_180(-179.5), -179.5);
  EXPECT_DOUBLE_EQ(normaliseAngle_180(179.5), 179.5);
}

TEST(NormaliseAngle180, WrapsWholeTurnsToZero) {
  EXPECT_DOUBLE_EQ(normaliseAngle_180(0.0), 0.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_180(360.0), 0.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_180(-360.0), 0.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_180(720.0), 0.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_180(-720.0), 0.0);
}

TEST(NormaliseAngle180, WrapsPastTheEdges) {
  EXPECT_NEAR(normaliseAngle_180(190.0), -170.0, kTolDeg);
  EXPECT_NEAR(normaliseAngle_180(-190.0), 170.0, kTolDeg);
  EXPECT_NEAR(normaliseAngle_180(270.0), -90.0, kTolDeg);
  EXPECT_NEAR(normaliseAngle_180(-270.0), 90.0, kTolDeg);
  EXPECT_NEAR(normaliseAngle_180(1000.0), -80.0, kTolDeg);
  EXPECT_NEAR(normaliseAngle_180(-1000.0), 80.0, kTolDeg);
}

TEST(NormaliseAngle0360, KeepsTheHalfOpenRangeAtItsEdges) {
  EXPECT_DOUBLE_EQ(normaliseAngle_0_360(0.0), 0.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_0_360(360.0), 0.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_0_360(-360.0), 0.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_0_360(-720.0), 0.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_0_360(720.0), 0.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_0_360(359.5), 359.5);
}

TEST(NormaliseAngle0360, WrapsNegativeAndLargeAngles) {
  EXPECT_DOUBLE_EQ(normaliseAngle_0_360(-1.0), 359.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_0_360(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_0_360(-90.0), 270.0);
  EXPECT_DOUBLE_EQ(normaliseAngle_0_360(720.5), 0.5);
  EXPECT_DOUBLE_EQ(normaliseAngle_0_360(-450.0), 270.0);
}

TEST(NormaliseAngle0360, ATinyNegativeAngleStaysBelow360) {
  const double wrapped_deg = normaliseAngle_0_360(-1e-20);
  EXPECT_GE(wrapped_deg, 0.0);
  EXPECT_LT(wrapped_deg, 360.0);
}

TEST(GetHeadingBetween, CoversAllQuadrantsInZeroTo360) {
  EXPECT_NEAR(getHeadingBetween(10, 10, 20, 10), 0.0, kTolDeg);
  EXPECT_NEAR(getHeadingBetween(10, 10, 20, 20), 45.0, kTolDeg);
  EXPECT_NEAR(getHeadingBetween(10, 10, 10, 20), 90.0, kTolDeg);
  EXPECT_NEAR(getHeadingBetween(10, 10, 0, 20), 135.0, kTolDeg);
  EXPECT_NEAR(getHeadingBetween(10, 10, 0, 10), 180.0, kTolDeg);
  EXPECT_NEAR(getHeadingBetween(10, 10, 0, 0), 225.0, kTolDeg);
  EXPECT_NEAR(getHeadingBetween(10, 10, 10, 0), 270.0, kTolDeg);
  EXPECT_NEAR(getHeadingBetween(10, 10, 20, 0), 315.0, kTolDeg);
  EXPECT_NEAR(getHeadingBetween(0, 0, 1, -1e-9), 360.0 - 5.7295779513e-8, 1e-12);
}

TEST(GetHeadingBetween, ZeroVectorIsZero) { EXPECT_EQ(getHeadingBetween(5, 5, 5, 5), 0.0); }

// Algorithm 5.2: `ballH2MinOGoalBoxH < selfH2BallH < ballH2MaxOGoalBoxH` must hold for a robot
// behind the ball facing straight at its own goal, which needs headings in [0, 360).
TEST(GetHeadingBetween, SupportsTheThesisGoalBoxTest) {
  const double ball_x = FIELD_WIDTH / 2.0;
  const double ball_y = 100.0;
  const double to_min_edge_deg = getHeadingBetween(ball_x, ball_y, MIN_GOALBOX_EDGE_X, OWN_GOAL_Y);
  const double to_max_edge_deg = getHeadingBetween(ball_x, ball_y, MAX_GOALBOX_EDGE_X, OWN_GOAL_Y);
  const double self_h2_ball_deg = normaliseAngle_0_360(270.0 + 0.0);  // facing down, ball ahead
  EXPECT_NEAR(to_min_edge_deg, 180.0 + rad_to_deg(std::atan2(100.0, 64.0)), kTolDeg);
  EXPECT_NEAR(to_max_edge_deg, 360.0 - rad_to_deg(std::atan2(100.0, 64.0)), kTolDeg);
  EXPECT_LT(to_min_edge_deg, self_h2_ball_deg);
  EXPECT_LT(self_h2_ball_deg, to_max_edge_deg);
}

// selfH2OGoalH of Algorithm 5.2: a robot heading 350 with the ball 10 to its left faces 0,
// and the own goal lies at 270 from a ball in front of it, so the goal is 90 to its right.
TEST(GetHeadingBetween, CombinesWithNormaliseAngle180AsTheThesisDoes) {
  const double self_h2_ball_deg = normaliseAngle_0_360(350.0 + 10.0);
  const double ball_h2_own_goal_deg = getHeadingBetween(OWN_GOAL_X, 100.0, OWN_GOAL_X, OWN_GOAL_Y);
  EXPECT_NEAR(normaliseAngle_180(self_h2_ball_deg - ball_h2_own_goal_deg), 90.0, kTolDeg);
  const double ball_h2_centre_deg = getHeadingBetween(50.0, 100.0, FIELD_WIDTH / 2.0, 300.0);
  EXPECT_GT(ball_h2_centre_deg, 0.0);
  EXPECT_LT(ball_h2_centre_deg, 90.0);
}

TEST(DegreesAndRadians, ConvertBothWays) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad_to_deg(kPi / 2.0), 90.0);
  EXPECT_DOUBLE_EQ(rad_to_deg(deg_to_rad(-37.5)), -37.5);
}

}  // namespace
}  // namespace fourlegs::league
