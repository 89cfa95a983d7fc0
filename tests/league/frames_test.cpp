#include "fourlegs/league/frames.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "expect_near.hpp"

#include "fourlegs/league/field.hpp"

namespace fourlegs::league {
namespace {

using testing::expect_near;
using testing::kTolDeg;

TEST(Team, CodesMatchThe2005Header) {
  EXPECT_EQ(static_cast<int>(Team::Blue), 0);
  EXPECT_EQ(static_cast<int>(Team::Red), 1);
  EXPECT_EQ(team_from_code(0), Team::Blue);
  EXPECT_EQ(team_from_code(1), Team::Red);
  EXPECT_EQ(team_from_code(2), std::nullopt);
  EXPECT_EQ(team_from_code(255), std::nullopt);
}

TEST(Team, NamesParseInAnyCase) {
  EXPECT_EQ(team_name(Team::Blue), "blue");
  EXPECT_EQ(team_name(Team::Red), "red");
  EXPECT_EQ(parse_team("blue"), Team::Blue);
  EXPECT_EQ(parse_team("RED"), Team::Red);
  EXPECT_EQ(parse_team("Blue"), Team::Blue);
  EXPECT_EQ(parse_team(""), std::nullopt);
  EXPECT_EQ(parse_team("bleu"), std::nullopt);
  EXPECT_EQ(parse_team("red "), std::nullopt);
  EXPECT_EQ(parse_team(team_name(Team::Red)), Team::Red);
}

TEST(Team, OpponentSwaps) {
  EXPECT_EQ(opponent(Team::Blue), Team::Red);
  EXPECT_EQ(opponent(Team::Red), Team::Blue);
}

TEST(WorldTeamFrames, BlueFrameIsTheWorldFrame) {
  EXPECT_EQ(world_to_team(Point{12.5, 300.0}, Team::Blue), (Point{12.5, 300.0}));
  EXPECT_EQ(team_to_world(Point{12.5, 300.0}, Team::Blue), (Point{12.5, 300.0}));
  expect_near(world_to_team(Pose{10.0, 20.0, 45.0}, Team::Blue), Pose{10.0, 20.0, 45.0});
}

TEST(WorldTeamFrames, RedsGoalsSitAtTheWorldsOppositeEnds) {
  // Red's own goal (W/2, 0) in its frame is the world's (W/2, L), its target goal the world's
  // (W/2, 0).
  expect_near(team_to_world(Point{OWN_GOAL_X, OWN_GOAL_Y}, Team::Red), Point{181.5, 542.0});
  expect_near(team_to_world(Point{TARGET_GOAL_X, TARGET_GOAL_Y}, Team::Red), Point{181.5, 0.0});
  expect_near(world_to_team(Point{0.0, 0.0}, Team::Red), Point{363.0, 542.0});
  expect_near(world_to_team(kFieldCentre, Team::Red), kFieldCentre);
}

TEST(WorldTeamFrames, RedPoseIsTurnedHalfAround) {
  expect_near(world_to_team(Pose{100.0, 50.0, 90.0}, Team::Red), Pose{263.0, 492.0, 270.0});
  expect_near(world_to_team(Pose{100.0, 50.0, 270.0}, Team::Red), Pose{263.0, 492.0, 90.0});
  expect_near(team_to_world(Pose{0.0, 0.0, 0.0}, Team::Red), Pose{363.0, 542.0, 180.0});
}

TEST(WorldTeamFrames, HeadingsComeOutInZeroTo360) {
  expect_near(world_to_team(Pose{0.0, 0.0, -90.0}, Team::Blue), Pose{0.0, 0.0, 270.0});
  expect_near(world_to_team(Pose{0.0, 0.0, 200.0}, Team::Red), Pose{363.0, 542.0, 20.0});
  expect_near(world_to_team(Pose{0.0, 0.0, 180.0}, Team::Red), Pose{363.0, 542.0, 0.0});
}

TEST(WorldTeamFrames, RoundTripsForBothTeams) {
  for (Team team : {Team::Blue, Team::Red}) {
    for (double x_cm : {-19.0, 0.0, 77.7, 181.5, 363.0, 380.0}) {
      for (double y_cm : {-29.0, 0.0, 123.4, 271.0, 542.0}) {
        for (double heading_deg : {0.0, 45.0, 179.0, 271.5, 359.0}) {
          const Pose world{x_cm, y_cm, heading_deg};
          expect_near(team_to_world(world_to_team(world, team), team), world);
          expect_near(world_to_team(team_to_world(world, team), team), world);
        }
      }
    }
  }
}

TEST(LocalFrame, RobotFacingTheTargetGoal) {
  const Pose robot{100.0, 100.0, 90.0};
  expect_near(global_to_local(robot, Point{100.0, 150.0}), Point{0.0, 50.0});  // ahead
  expect_near(global_to_local(robot, Point{130.0, 100.0}), Point{30.0, 0.0});  // right
  expect_near(global_to_local(robot, Point{70.0, 100.0}), Point{-30.0, 0.0});  // left
  expect_near(global_to_local(robot, Point{110.0, 80.0}), Point{10.0, -20.0});
}

TEST(LocalFrame, RobotFacingPlusX) {
  const Pose robot{0.0, 0.0, 0.0};
  expect_near(global_to_local(robot, Point{10.0, 0.0}), Point{0.0, 10.0});
  expect_near(global_to_local(robot, Point{0.0, 10.0}), Point{-10.0, 0.0});
  expect_near(global_to_local(robot, Point{0.0, -10.0}), Point{10.0, 0.0});
}

TEST(LocalFrame, RobotFacingDiagonallyAndBackwards) {
  expect_near(global_to_local(Pose{0.0, 0.0, 45.0}, Point{1.0, 1.0}), Point{0.0, std::sqrt(2.0)});
  expect_near(global_to_local(Pose{0.0, 0.0, 45.0}, Point{1.0, -1.0}), Point{std::sqrt(2.0), 0.0});
  expect_near(global_to_local(Pose{50.0, 50.0, 180.0}, Point{40.0, 50.0}), Point{0.0, 10.0});
  expect_near(global_to_local(Pose{50.0, 50.0, 180.0}, Point{50.0, 60.0}), Point{10.0, 0.0});
  expect_near(global_to_local(Pose{50.0, 50.0, -90.0}, Point{50.0, 20.0}), Point{0.0, 30.0});
}

TEST(LocalFrame, LocalToGlobalInvertsGlobalToLocal) {
  expect_near(local_to_global(Pose{100.0, 100.0, 90.0}, Point{30.0, 0.0}), Point{130.0, 100.0});
  expect_near(local_to_global(Pose{0.0, 0.0, 0.0}, Point{-10.0, 0.0}), Point{0.0, 10.0});
  for (double heading_deg : {0.0, 33.0, 90.0, 180.0, 251.0, 359.0}) {
    const Pose robot{120.0, 240.0, heading_deg};
    for (Point global : {Point{0.0, 0.0}, Point{363.0, 17.0}, Point{121.0, 500.0}}) {
      expect_near(local_to_global(robot, global_to_local(robot, global)), global);
    }
  }
}

TEST(RelativeHeading, IsPositiveToTheLeft) {
  const Pose robot{100.0, 100.0, 90.0};
  EXPECT_NEAR(relative_heading_deg(robot, Point{100.0, 200.0}), 0.0, kTolDeg);
  EXPECT_NEAR(relative_heading_deg(robot, Point{0.0, 100.0}), 90.0, kTolDeg);
  EXPECT_NEAR(relative_heading_deg(robot, Point{200.0, 100.0}), -90.0, kTolDeg);
  EXPECT_NEAR(relative_heading_deg(robot, Point{0.0, 200.0}), 45.0, kTolDeg);
  EXPECT_NEAR(relative_heading_deg(robot, Point{100.0, 0.0}), 180.0, kTolDeg);
  EXPECT_NEAR(relative_heading_deg(Pose{0.0, 0.0, 350.0}, Point{10.0, 10.0}), 55.0, kTolDeg);
}

TEST(RelativeHeading, OfALocalPoint) {
  EXPECT_NEAR(local_heading_deg(Point{0.0, 10.0}), 0.0, kTolDeg);
  EXPECT_NEAR(local_heading_deg(Point{-10.0, 10.0}), 45.0, kTolDeg);
  EXPECT_NEAR(local_heading_deg(Point{10.0, 0.0}), -90.0, kTolDeg);
  EXPECT_NEAR(local_heading_deg(Point{0.0, -10.0}), 180.0, kTolDeg);
}

TEST(Distance, IsEuclidean) { EXPECT_DOUBLE_EQ(distance_cm(Point{1.0, 2.0}, Point{4.0, 6.0}), 5.0); }

}  // namespace
}  // namespace fourlegs::league
