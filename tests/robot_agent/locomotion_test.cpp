#include <fourlegs/actuation/walk_command.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/player/locomotion.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace fourlegs;
using player::WalkTarget;

// Integrates a walk command for one vision frame, as an ideal body would carry it out.
league::Pose advance(const league::Pose& pose, const actuation::WalkCommand& walk, double dt_s = 1.0 / 30.0) {
  const league::Point moved = league::local_to_global(pose, {-walk.left_cm_s() * dt_s, walk.forward_cm_s() * dt_s});
  return {moved.x_cm, moved.y_cm, league::normaliseAngle_0_360(pose.heading_deg + walk.turn_ccw_deg_s() * dt_s)};
}

TEST(WalkToTarget, ReachesTargetsAllAroundAndArrivesFacingTheHeading) {
  for (double start_heading : {0.0, 90.0, 200.0, 300.0}) {
    for (const league::Point target : {league::Point{100, 400}, league::Point{300, 50}, league::Point{181, 271}}) {
      league::Pose pose{180, 200, start_heading};
      const WalkTarget goal{target, 90.0};
      int frames = 0;
      while (!player::arrived(pose, goal) && frames < 30 * 30) {
        pose = advance(pose, player::walk_to_target(pose, goal));
        ++frames;
      }
      EXPECT_TRUE(player::arrived(pose, goal))
          << "from heading " << start_heading << " to (" << target.x_cm << ", " << target.y_cm << "): ended at ("
          << pose.x_cm << ", " << pose.y_cm << ", " << pose.heading_deg << ")";
    }
  }
}

TEST(WalkToTarget, TurnsOnTheSpotWhenTheTargetIsFarBehind) {
  const auto walk = player::walk_to_target({180, 200, 90}, {{180, 50}, std::nullopt});
  EXPECT_DOUBLE_EQ(walk.forward, 0.0);
  EXPECT_NE(walk.turn_ccw, 0.0);
}

TEST(WalkToTarget, StandsOnceArrived) {
  EXPECT_EQ(player::walk_to_target({100, 100, 90}, {{103, 102}, 95.0}), actuation::WalkCommand::stand());
}

TEST(WalkToTarget, NearTheTargetSideStepsInsteadOfTurningAway) {
  // 20 cm to the robot's left: it steps left, it does not turn to face the point.
  const auto walk = player::walk_to_target({100, 100, 90}, {{80, 100}, 90.0});
  EXPECT_GT(walk.left, 0.0);
  EXPECT_NEAR(walk.turn_ccw, 0.0, 1e-9);
}

TEST(DodgyDog, ClearWayNeedsNoDiversion) {
  const std::vector<league::Point> obstacles{{60, 50}, {-70, 80}};
  EXPECT_EQ(player::dodgy_dog_diversion_deg({0, 120}, obstacles), 0.0);
}

TEST(DodgyDog, ObstacleAheadBendsThePathToTheClearSide) {
  // A robot straight ahead, a little to the right of the line: the way left is clearer.
  const std::vector<league::Point> obstacles{{5, 60}, {10, 62}, {15, 64}, {0, 61}, {60, 100}};
  const auto diversion = player::dodgy_dog_diversion_deg({0, 140}, obstacles);
  ASSERT_TRUE(diversion.has_value());
  EXPECT_GT(*diversion, 0.0);
  EXPECT_LE(*diversion, player::kDodgyDogMaxDiversionDeg);
  const double heading = *diversion;
  EXPECT_LT(player::obstacles_in_corridor(heading, 140, obstacles), player::kDodgyDogMinPoints);
}

TEST(DodgyDog, ObstaclesBeyondTheDestinationDoNotCount) {
  const std::vector<league::Point> obstacles{{0, 90}, {3, 92}, {-3, 91}};
  EXPECT_EQ(player::dodgy_dog_diversion_deg({0, 60}, obstacles), 0.0);
}

TEST(DodgyDog, WalledInKeepsStraight) {
  std::vector<league::Point> wall;
  for (double x = -200; x <= 200; x += 5) wall.push_back({x, 50});
  EXPECT_FALSE(player::dodgy_dog_diversion_deg({0, 140}, wall).has_value());
}

TEST(DodgyDog, CorridorCountsOnlyPointsInsideItsWidthAndRange) {
  const std::vector<league::Point> obstacles{{19, 50}, {21, 50}, {0, -10}, {0, 151}};
  EXPECT_EQ(player::obstacles_in_corridor(0.0, 150.0, obstacles), 1);
  // Heading 90 is the robot's left (-x).
  EXPECT_EQ(player::obstacles_in_corridor(90.0, 150.0, std::vector<league::Point>{{-50, 5}}), 1);
}

}  // namespace
