#include <fourlegs/actuation/walk_command.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/player/locomotion.hpp>

#include <gtest/gtest.h>

#include <algorithm>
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

// The field guard: integrated frame by frame, a walk straight at a line it may not cross ends
// short of it, sliding along it.
league::Pose walk_guarded(league::Pose pose, const actuation::WalkCommand& walk, bool field_player, int frames) {
  for (int i = 0; i < frames; ++i) pose = advance(pose, player::guard_walk(pose, walk, field_player));
  return pose;
}

bool in_own_goal_box(const league::Pose& pose) { return league::is_in_own_goal_box({pose.x_cm, pose.y_cm}); }

TEST(FieldGuard, AWalkFarFromEveryLineIsUnchanged) {
  const auto walk = actuation::WalkCommand::walk(30.0, 5.0, 10.0);
  EXPECT_EQ(player::guard_walk({181.5, 271.0, 37.0}, walk, true), walk);
  const auto grab = actuation::WalkCommand::grab_dribble(4.0, 0.0, 2.0, actuation::kAllStepSizes);
  EXPECT_EQ(player::guard_walk({100.0, 300.0, 200.0}, grab, true), grab) << "step sizes kept as they are";
}

TEST(FieldGuard, AFieldPlayerWalkingIntoItsOwnGoalBoxSlidesAlongItsFront) {
  // From in front of the box, walking down and sideways (facing -y, its left is +x).
  const league::Pose end = walk_guarded({150.0, 110.0, 270.0}, actuation::WalkCommand::walk(30.0, 10.0, 0.0), true, 90);
  EXPECT_FALSE(in_own_goal_box(end));
  EXPECT_GE(end.y_cm, league::GOALBOX_DEPTH);
  EXPECT_GT(end.x_cm, 150.0 + 20.0) << "the sideways part goes on";
  // Beside the box, walking across toward the goal centre.
  const league::Pose side = walk_guarded({80.0, 30.0, 0.0}, actuation::WalkCommand::walk(30.0, 0.0, 0.0), true, 90);
  EXPECT_FALSE(in_own_goal_box(side));
  EXPECT_LE(side.x_cm, league::MIN_GOALBOX_EDGE_X);
  // Diagonally at the box's corner.
  const league::Pose corner = walk_guarded({90.0, 95.0, 315.0}, actuation::WalkCommand::walk(30.0, 0.0, 0.0), true, 90);
  EXPECT_FALSE(in_own_goal_box(corner));
}

TEST(FieldGuard, TheGoalieMayEnterItsBoxAndAFieldPlayerInsideWalksOut) {
  const league::Pose goalie =
      walk_guarded({150.0, 110.0, 270.0}, actuation::WalkCommand::walk(30.0, 0.0, 0.0), false, 60);
  EXPECT_TRUE(in_own_goal_box(goalie)) << "the box is the goalie's";
  const league::Pose out = walk_guarded({181.5, 55.0, 90.0}, actuation::WalkCommand::stand(), true, 60);
  EXPECT_FALSE(in_own_goal_box(out)) << "a field player found inside walks out the nearest side";
}

TEST(FieldGuard, NobodyWalksOverALine) {
  struct Case {
    league::Pose start;
    double forward;
    double left;
  };
  const Case cases[] = {
      {{20.0, 300.0, 180.0}, 30.0, 0.0},  // at the left touch line
      {{340.0, 300.0, 0.0}, 30.0, 10.0},  // the right touch line
      {{181.5, 520.0, 90.0}, 30.0, 0.0},  // the far goal line
      {{100.0, 20.0, 0.0}, 0.0, -20.0},   // side-stepping over the own goal line
      {{181.5, 30.0, 270.0}, 30.0, 0.0},  // the goalie into its own goal
  };
  for (const Case& c : cases) {
    const league::Pose end = walk_guarded(c.start, actuation::WalkCommand::walk(c.forward, c.left, 0.0), false, 120);
    EXPECT_GE(end.x_cm, -player::kGuardOutsideCm - 1.0);
    EXPECT_LE(end.x_cm, league::kFieldWidthCm + player::kGuardOutsideCm + 1.0);
    EXPECT_GE(end.y_cm, -player::kGuardOutsideCm - 1.0);
    EXPECT_LE(end.y_cm, league::kFieldLengthCm + player::kGuardOutsideCm + 1.0);
  }
  // Already past a line: it walks back.
  const auto back = player::guard_walk({-12.0, 300.0, 90.0}, actuation::WalkCommand::stand(), false);
  EXPECT_LT(back.left_cm_s(), 0.0) << "facing +y, the field is to its right";
}

TEST(FieldGuard, ANonFiniteWalkOrPoseIsLeftToTheActuatorToReject) {
  const auto bad = actuation::WalkCommand::walk(std::nan(""), 0.0, 0.0);
  const auto out = player::guard_walk({181.5, 271.0, 90.0}, bad, true);
  EXPECT_TRUE(std::isnan(out.forward));
  const auto walk = actuation::WalkCommand::walk(30.0, 0.0, 0.0);
  EXPECT_EQ(player::guard_walk({std::nan(""), 10.0, 90.0}, walk, true), walk);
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

namespace fourlegs::player {
namespace {

// Walks from `from` toward way_round_own_goal_box(., target) in 5 cm steps; whether it arrives
// within `max_steps` without its centre entering the own goal box.
bool walks_round_the_box(league::Point from, league::Point target, int max_steps = 200) {
  league::Point p = from;
  for (int step = 0; step < max_steps; ++step) {
    if (league::distance_cm(p, target) < 5.0) return true;
    const league::Point way = way_round_own_goal_box(p, target);
    const double d = league::distance_cm(p, way);
    const double s = std::min(5.0, d) / d;
    p = {p.x_cm + (way.x_cm - p.x_cm) * s, p.y_cm + (way.y_cm - p.y_cm) * s};
    if (league::is_in_own_goal_box(p)) return false;
  }
  return false;
}

TEST(WayRoundTheOwnGoalBox, AClearWayIsTheTargetItself) {
  EXPECT_EQ(way_round_own_goal_box({80.0, 200.0}, {280.0, 150.0}), (league::Point{280.0, 150.0}));
  EXPECT_EQ(way_round_own_goal_box({80.0, 30.0}, {60.0, 150.0}), (league::Point{60.0, 150.0}));
}

TEST(WayRoundTheOwnGoalBox, AWayAcrossTheBoxGoesByAFrontCorner) {
  // FieldGuardScenario seed 3: from beside the box's front to behind a ball beside its far side.
  const league::Point way = way_round_own_goal_box({80.0, 86.0}, {257.0, 0.0});
  EXPECT_GT(way.y_cm, league::GOALBOX_DEPTH + kGuardBoxMarginCm);
  EXPECT_GT(way.x_cm, league::MAX_GOALBOX_EDGE_X + kGuardBoxMarginCm);  // the shorter way: the far corner
  // Down beside the box, the near corner first (the far one is behind the box).
  const league::Point near = way_round_own_goal_box({105.0, 5.0}, {257.0, 0.0});
  EXPECT_LT(near.x_cm, league::MIN_GOALBOX_EDGE_X - kGuardBoxMarginCm);
  EXPECT_GT(near.y_cm, league::GOALBOX_DEPTH + kGuardBoxMarginCm);
}

TEST(WayRoundTheOwnGoalBox, ATargetInTheGuardedBoxMovesOutOfItsNearestSide) {
  const double right = league::MAX_GOALBOX_EDGE_X + kGuardBoxMarginCm;
  EXPECT_EQ(out_of_own_goal_box({246.0, 5.0}), (league::Point{right + 1.0, 5.0}));
  EXPECT_EQ(out_of_own_goal_box({181.5, 70.0}),
            (league::Point{181.5, league::GOALBOX_DEPTH + kGuardBoxMarginCm + 1.0}));
  EXPECT_EQ(out_of_own_goal_box({120.0, 10.0}).x_cm, league::MIN_GOALBOX_EDGE_X - kGuardBoxMarginCm - 1.0);
  EXPECT_EQ(out_of_own_goal_box({300.0, 5.0}), (league::Point{300.0, 5.0}));
  // From there the way round is found: FieldGuardScenario seed 7 stood at the near corner.
  const league::Point way = way_round_own_goal_box({89.0, 97.0}, out_of_own_goal_box({246.0, 5.0}));
  EXPECT_GT(way.x_cm, right);
}

TEST(WayRoundTheOwnGoalBox, FollowedItArrivesWithoutEnteringTheBox) {
  EXPECT_TRUE(walks_round_the_box({80.0, 86.0}, {257.0, 0.0}));
  EXPECT_TRUE(walks_round_the_box({105.0, 5.0}, {257.0, 0.0}));
  EXPECT_TRUE(walks_round_the_box({283.0, 95.0}, {100.0, 0.0}));
  EXPECT_TRUE(walks_round_the_box({260.0, 3.0}, {100.0, 3.0}));
  EXPECT_TRUE(walks_round_the_box({181.5, 150.0}, {100.0, 2.0}));
}

}  // namespace
}  // namespace fourlegs::player
