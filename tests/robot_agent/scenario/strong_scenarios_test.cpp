// The strong opponent (league/behaviour.hpp) against a grab, with the full stacks on the
// simulator: blue 2, the thesis's attacker, grabs the ball in its own half and grab dribbles
// toward red's goal; red 2 stands in its way. The strong attacker charges the holder (the push
// squeezes the ball out of the grab, the paw kick sends it away), stands in the way of blue's
// turn and kick, and grabs the ball itself.

#include <fourlegs/experiments/sim_team.hpp>

#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/robot_id.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>

namespace {

using namespace fourlegs;
using fourlegs::experiments::SimTeam;

constexpr int kSeeds = 10;
constexpr int kFramesPerSecond = 30;
constexpr int kBlue2 = league::slot_of(league::Team::Blue, 2);
constexpr int kRed2 = league::slot_of(league::Team::Red, 2);
constexpr double kRedStartYCm = 260.0;
constexpr std::uint64_t kRedWaitsFrames = 3 * kFramesPerSecond;  // at most, for blue's grab

struct Duel {
  bool blue_grabbed = false;
  bool red_took_ball = false;  // red held it, after blue had
  double seconds = 0.0;        // from blue's grab to red's
};

// One run: 12 s from the set-up, positions in blue's team frame.
Duel duel(std::uint32_t seed) {
  SimTeam team(seed, {kBlue2, kRed2}, player::BehaviourKind::Thesis, player::BehaviourKind::Strong);
  const auto world = [](league::Pose pose) { return league::team_to_world(pose, league::Team::Blue); };
  // Blue 2 faces the touch line with the ball ahead: it grabs to turn the ball up the field.
  // Red 2 stands (penalised) until blue has the ball, then comes for it.
  team.place_robot(kBlue2, world({150.0, 150.0, 0.0}));
  team.place_ball(league::team_to_world(league::Point{176.0, 150.0}, league::Team::Blue));
  team.place_robot(kRed2, world({170.0, kRedStartYCm, 270.0}));
  std::optional<std::uint64_t> grab_frame;
  team.set_game_source([&team, &grab_frame](league::Team colour, int) {
    localisation::GameInfo game = team.game();
    game.penalised = colour == league::Team::Red && !grab_frame && team.frame() < kRedWaitsFrames;
    return game;
  });
  Duel result;
  for (int frame = 0; frame < 12 * kFramesPerSecond; ++frame) {
    team.step();
    const std::optional<int> holder = team.sim().physics().ball_holder();
    if (holder == kBlue2 && !grab_frame) grab_frame = team.frame();
    if (holder == kRed2 && grab_frame && !result.red_took_ball) {
      result.red_took_ball = true;
      result.seconds = static_cast<double>(team.frame() - *grab_frame) / kFramesPerSecond;
    }
  }
  result.blue_grabbed = grab_frame.has_value();
  return result;
}

TEST(StrongScenario, TheStrongAttackerTakesTheBallFromAThesisGrab) {
  int grabbed = 0;
  int taken = 0;
  double slowest_s = 0.0;
  for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
    const Duel result = duel(seed);
    grabbed += result.blue_grabbed ? 1 : 0;
    taken += result.red_took_ball ? 1 : 0;
    if (result.red_took_ball) slowest_s = std::max(slowest_s, result.seconds);
    std::printf("[scenario] seed %u: blue %s; strong red %s (%.1f s after blue's grab)\n", seed,
                result.blue_grabbed ? "grabbed" : "did not grab",
                result.red_took_ball ? "took the ball" : "did not take the ball", result.seconds);
  }
  std::printf(
      "[scenario] a thesis grab against the strong attacker: blue grabbed %d of %d, red took the ball %d "
      "times, the slowest %.1f s after the grab\n",
      grabbed, kSeeds, taken, slowest_s);
  EXPECT_GE(grabbed, kSeeds - 1) << "the set-up: blue grabs the ball in front of it";
  EXPECT_GE(taken, kSeeds / 2);
}

}  // namespace
