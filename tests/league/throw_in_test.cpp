#include "fourlegs/league/throw_in.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "expect_near.hpp"

namespace fourlegs::league {
namespace {

using testing::expect_near;
using testing::kTolCm;

TEST(ThrowInPoints, AreTheSixOfReferenceFacts) {
  const std::array<Point, 6> expected{
      {{40.0, 100.0}, {40.0, 271.0}, {40.0, 442.0}, {323.0, 100.0}, {323.0, 271.0}, {323.0, 442.0}}};
  EXPECT_EQ(kThrowInPoints, expected);
}

TEST(ThrowInPoints, AreSymmetricUnderTheHalfTurn) {
  for (Point point : kThrowInPoints) {
    const Point turned = world_to_team(point, Team::Red);
    EXPECT_TRUE(std::find(kThrowInPoints.begin(), kThrowInPoints.end(), turned) != kThrowInPoints.end());
  }
}

struct ThrowInCase {
  const char* what;
  Point exit_world;
  Team kicker;
  Point expected_world;
};

// Every row of the rule for both teams. Blue's frame is the world. Red's frame is the world
// turned half around, so red's attacking half is world y < 271, its left is world x > 181.5,
// its "100 cm from the own goal line" is world y = 442 and its left point is world x = 323.
const ThrowInCase kCases[] = {
    // Blue, over the touch lines.
    {"blue, left touch line, attacking half", {0.0, 400.0}, Team::Blue, {40.0, 271.0}},
    {"blue, right touch line, attacking half", {363.0, 400.0}, Team::Blue, {323.0, 271.0}},
    {"blue, left touch line, defending half", {0.0, 100.0}, Team::Blue, {40.0, 100.0}},
    {"blue, right touch line, defending half", {363.0, 50.0}, Team::Blue, {323.0, 100.0}},
    // Blue, over the goal lines (outside the goal): side from x, half from y.
    {"blue, over target goal line, left", {100.0, 547.0}, Team::Blue, {40.0, 271.0}},
    {"blue, over target goal line, right", {300.0, 547.0}, Team::Blue, {323.0, 271.0}},
    {"blue, over own goal line, left", {60.0, -5.0}, Team::Blue, {40.0, 100.0}},
    {"blue, over own goal line, right", {300.0, -5.0}, Team::Blue, {323.0, 100.0}},
    // Red, over the touch lines.
    {"red, world left touch line, red's defending half", {0.0, 400.0}, Team::Red, {40.0, 442.0}},
    {"red, world right touch line, red's defending half", {363.0, 400.0}, Team::Red, {323.0, 442.0}},
    {"red, world left touch line, red's attacking half", {0.0, 100.0}, Team::Red, {40.0, 271.0}},
    {"red, world right touch line, red's attacking half", {363.0, 50.0}, Team::Red, {323.0, 271.0}},
    // Red, over the goal lines (outside the goal).
    {"red, over red's target goal line (world y = 0)", {100.0, -5.0}, Team::Red, {40.0, 271.0}},
    {"red, over red's target goal line, world right", {300.0, -5.0}, Team::Red, {323.0, 271.0}},
    {"red, over red's own goal line (world y = L)", {300.0, 547.0}, Team::Red, {323.0, 442.0}},
    {"red, over red's own goal line, world left", {60.0, 547.0}, Team::Red, {40.0, 442.0}},
    // Exits far beyond the line, as a ball detected late would be.
    {"blue, well past the left line", {-15.0, 500.0}, Team::Blue, {40.0, 271.0}},
    {"red, well past the right line", {378.0, 530.0}, Team::Red, {323.0, 442.0}},
};

TEST(ThrowInPoint, EveryRowOfTheRuleForBothTeams) {
  for (const ThrowInCase& c : kCases) {
    SCOPED_TRACE(c.what);
    expect_near(throw_in_point(c.exit_world, c.kicker), c.expected_world);
  }
}

// The same exit point sends the ball toward whichever team kicked it out.
TEST(ThrowInPoint, MovesTowardTheKickersGoal) {
  const Point exit_world{0.0, 200.0};  // blue's defending half, red's attacking half
  expect_near(throw_in_point(exit_world, Team::Blue), {40.0, 100.0});
  expect_near(throw_in_point(exit_world, Team::Red), {40.0, 271.0});
  const Point far_exit_world{363.0, 350.0};  // blue's attacking half, red's defending half
  expect_near(throw_in_point(far_exit_world, Team::Blue), {323.0, 271.0});
  expect_near(throw_in_point(far_exit_world, Team::Red), {323.0, 442.0});
}

TEST(ThrowInPoint, HalfwayLineCountsAsTheAttackingHalf) {
  expect_near(throw_in_point({0.0, 271.0}, Team::Blue), {40.0, 271.0});
  expect_near(throw_in_point({0.0, 270.9}, Team::Blue), {40.0, 100.0});
  expect_near(throw_in_point({0.0, 271.0}, Team::Red), {40.0, 271.0});
  expect_near(throw_in_point({0.0, 271.1}, Team::Red), {40.0, 442.0});
}

// Exactly on x = W/2 the kicker's right is chosen, in the kicker's frame.
TEST(ThrowInPoint, CentreOfTheWidthCountsAsTheKickersRight) {
  expect_near(throw_in_point({181.5, 547.0}, Team::Blue), {323.0, 271.0});
  expect_near(throw_in_point({181.4, 547.0}, Team::Blue), {40.0, 271.0});
  expect_near(throw_in_point({181.5, 547.0}, Team::Red), {40.0, 442.0});
}

TEST(ThrowInPoint, InTheKickersFrameIsTheRuleAsWritten) {
  expect_near(throw_in_point_in_kicker_frame({0.0, 400.0}), {40.0, 271.0});
  expect_near(throw_in_point_in_kicker_frame({363.0, 10.0}), {323.0, 100.0});
}

TEST(ThrowInPoint, AlwaysLandsOnOneOfTheSixPoints) {
  for (Team kicker : {Team::Blue, Team::Red}) {
    for (double x_cm : {-10.0, 0.0, 90.0, 181.5, 250.0, 363.0, 370.0}) {
      for (double y_cm : {-6.0, 0.0, 135.5, 271.0, 400.0, 542.0, 548.0}) {
        const Point placed = throw_in_point({x_cm, y_cm}, kicker);
        const bool on_a_point = std::any_of(kThrowInPoints.begin(), kThrowInPoints.end(), [&](Point p) {
          return std::abs(p.x_cm - placed.x_cm) < kTolCm && std::abs(p.y_cm - placed.y_cm) < kTolCm;
        });
        EXPECT_TRUE(on_a_point) << x_cm << ", " << y_cm;
      }
    }
  }
}

}  // namespace
}  // namespace fourlegs::league
