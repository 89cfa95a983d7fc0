// A kidnapped robot (thesis 6.2.3's mislocalised robot at its worst): during play the robot is
// picked up and put down elsewhere without being told, as a collision or a referee's hand can
// do. Its localisation must notice that the landmarks contradict a confident pose and recover,
// with the full stack on the simulator.

#include <fourlegs/experiments/sim_team.hpp>

#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/robot_id.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using namespace fourlegs;
using fourlegs::experiments::SimTeam;

constexpr int kSeeds = 10;
constexpr int kFramesPerSecond = 30;
constexpr double kRecoveredCm = 30.0;

double error_cm(SimTeam& team, int slot) {
  const league::Pose truth = team.pose_world(slot);
  const league::Team colour = league::team_of_slot(slot);
  const league::Pose believed = league::team_to_world(team.robot(slot).stack->world_model().self.pose, colour);
  return std::hypot(believed.x_cm - truth.x_cm, believed.y_cm - truth.y_cm);
}

// Each run: the robot plays for 5 s, is moved 120-200 cm and turned, and plays on. It has
// recovered once its error stays under kRecoveredCm for a second.
TEST(KidnapScenario, AMovedRobotNoticesAndRelocalises) {
  constexpr int kSlot = 1;  // blue 2, with the ball to play
  int recovered = 0;
  double slowest_s = 0.0;
  for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
    SimTeam team(seed, {kSlot});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(60.0, 300.0);
    std::uniform_real_distribution<double> y(80.0, 460.0);
    std::uniform_real_distribution<double> heading(0.0, 360.0);
    team.place_robot(kSlot, {x(rng), y(rng), heading(rng)});
    team.place_ball({x(rng), y(rng)});
    team.run(5 * kFramesPerSecond);
    const double before_cm = error_cm(team, kSlot);
    // The kidnap: the simulator moves the body; the robot is not told.
    const league::Pose from = team.pose_world(kSlot);
    league::Pose to{x(rng), y(rng), heading(rng)};
    while (std::hypot(to.x_cm - from.x_cm, to.y_cm - from.y_cm) < 120.0) to = {x(rng), y(rng), heading(rng)};
    world_sim::ControlRequest move;
    move.kind = world_sim::ControlRequest::Kind::PlaceRobot;
    move.slot = kSlot;
    move.place = to;
    ASSERT_FALSE(team.sim().control(move));
    int good_frames = 0;
    int frame = 0;
    for (; frame < 15 * kFramesPerSecond && good_frames < kFramesPerSecond; ++frame) {
      team.step();
      good_frames = error_cm(team, kSlot) < kRecoveredCm ? good_frames + 1 : 0;
    }
    const bool ok = good_frames >= kFramesPerSecond;
    const double seconds = static_cast<double>(frame - good_frames) / kFramesPerSecond;
    std::printf("[scenario] seed %u: error %.0f cm before, moved %.0f cm: %s after %.1f s (error now %.0f cm)\n", seed,
                before_cm, std::hypot(to.x_cm - from.x_cm, to.y_cm - from.y_cm), ok ? "recovered" : "NOT recovered",
                seconds, error_cm(team, kSlot));
    if (ok) {
      ++recovered;
      slowest_s = std::max(slowest_s, seconds);
    }
  }
  std::printf("[scenario] kidnapped robot: %d of %d recovered, the slowest in %.1f s\n", recovered, kSeeds, slowest_s);
  EXPECT_GE(recovered, kSeeds - 1);
  EXPECT_LE(slowest_s, 5.0);
}

}  // namespace

namespace {

// The goalie's case (seen in READY after a goal: 80 cm off along its goal line for the rest of
// the READY, confidently): far landmarks only, the head on the ball at the centre; the
// heading error explains the bearings away. Moved 60-90 cm along its goal line, unaware.
TEST(KidnapScenario, AGoalieMovedAlongItsGoalLineNoticesAndRelocalises) {
  constexpr int kGoalie = 0;  // blue 1
  int recovered = 0;
  double slowest_s = 0.0;
  for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
    SimTeam team(seed, {kGoalie});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> shift(60.0, 90.0);
    team.place_robot(kGoalie, {181.5, 30.0, 90.0});
    team.place_ball({181.5, 300.0});
    team.run(5 * kFramesPerSecond);
    const double before_cm = error_cm(team, kGoalie);
    const league::Pose from = team.pose_world(kGoalie);
    const double dx = (seed % 2 == 0 ? 1.0 : -1.0) * shift(rng);
    world_sim::ControlRequest move;
    move.kind = world_sim::ControlRequest::Kind::PlaceRobot;
    move.slot = kGoalie;
    move.place = {from.x_cm + dx, from.y_cm, from.heading_deg};
    ASSERT_FALSE(team.sim().control(move));
    int good_frames = 0;
    int frame = 0;
    for (; frame < 15 * kFramesPerSecond && good_frames < kFramesPerSecond; ++frame) {
      team.step();
      good_frames = error_cm(team, kGoalie) < kRecoveredCm ? good_frames + 1 : 0;
    }
    const bool ok = good_frames >= kFramesPerSecond;
    const double seconds = static_cast<double>(frame - good_frames) / kFramesPerSecond;
    std::printf("[scenario] goalie seed %u: error %.0f cm before, moved %.0f cm: %s after %.1f s (error now %.0f cm)\n",
                seed, before_cm, std::abs(dx), ok ? "recovered" : "NOT recovered", seconds, error_cm(team, kGoalie));
    if (ok) {
      ++recovered;
      slowest_s = std::max(slowest_s, seconds);
    }
  }
  std::printf("[scenario] kidnapped goalie: %d of %d recovered, the slowest in %.1f s\n", recovered, kSeeds, slowest_s);
  EXPECT_GE(recovered, kSeeds - 1);
  EXPECT_LE(slowest_s, 5.0);
}

}  // namespace
