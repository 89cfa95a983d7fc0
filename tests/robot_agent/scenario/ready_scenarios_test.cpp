// READY as in 2005 (thesis 6.5: the ready state's behaviour walks to the kick-off position and
// backs off from leg locks): after a goal, eight full robot stacks on the simulator walk from
// where play left them to their kick-off positions (league/kickoff.hpp) by themselves, within
// the READY limit. The referee's side (calling SET, placing the rest) is the rules' tests.

#include <fourlegs/experiments/sim_team.hpp>

#include <fourlegs/league/field.hpp>
#include <fourlegs/league/game_phase.hpp>
#include <fourlegs/league/kickoff.hpp>
#include <fourlegs/league/robot_id.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <random>

namespace {

using namespace fourlegs;
using fourlegs::experiments::SimTeam;

constexpr int kSeeds = 10;
constexpr int kFramesPerSecond = 30;

bool in_place(const SimTeam& team, int slot, league::Team kicking_off) {
  const league::Team colour = league::team_of_slot(slot);
  return league::in_kick_off_position(league::world_to_team(team.pose_world(slot), colour),
                                      league::player_of_slot(slot), colour == kicking_off);
}

// Blue has just scored in the yellow goal (world y = L): blue's field players are in red's half,
// near that goal, and red's robots around their own goal; red kicks off. Positions vary with the
// seed; both teams must cross paths on the way.
void place_after_a_blue_goal(SimTeam& team, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-25.0, 25.0);
  std::uniform_real_distribution<double> heading(0.0, 360.0);
  constexpr std::array<league::Point, 8> kWhere{{{181.5, 30.0},   // blue 1, its goalie, at home
                                                 {175.0, 440.0},  // blue 2, the scorer
                                                 {110.0, 400.0},
                                                 {260.0, 360.0},
                                                 {181.5, 520.0},  // red 1 in its goal mouth
                                                 {140.0, 470.0},
                                                 {230.0, 480.0},
                                                 {300.0, 420.0}}};
  for (int slot = 0; slot < league::kRobotSlots; ++slot) {
    const league::Point at = kWhere[static_cast<std::size_t>(slot)];
    team.place_robot(slot, {at.x_cm + jitter(rng), at.y_cm + jitter(rng) / 2.0, heading(rng)});
  }
  team.place_ball({league::kFieldCentre.x_cm, league::kFieldCentre.y_cm});
}

TEST(ReadyScenario, AfterAGoalTheRobotsWalkToTheirKickOffPositions) {
  constexpr auto kKickingOff = league::Team::Red;
  int robots = 0;
  int arrived = 0;
  double slowest_s = 0.0;
  for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
    SimTeam team(seed, {0, 1, 2, 3, 4, 5, 6, 7}, player::BehaviourKind::Thesis, player::BehaviourKind::Baseline);
    team.set_game_source([&](league::Team colour, int) {
      localisation::GameInfo game;
      game.heard = true;
      game.state = static_cast<int>(league::GamePhase::Ready);
      game.own_kick_off = colour == kKickingOff;
      game.own_score = colour == league::Team::Blue ? 1 : 0;
      game.opponent_score = colour == league::Team::Blue ? 0 : 1;
      return game;
    });
    place_after_a_blue_goal(team, seed);
    // As the referee judges it: every robot in place for half a second ends READY.
    int all_in_place_frames = 0;
    int frame = 0;
    for (; frame < league::kReadyLimitS * kFramesPerSecond && all_in_place_frames < kFramesPerSecond / 2; ++frame) {
      team.step();
      bool all = true;
      for (int slot = 0; slot < league::kRobotSlots; ++slot) all = all && in_place(team, slot, kKickingOff);
      all_in_place_frames = all ? all_in_place_frames + 1 : 0;
    }
    int here = 0;
    for (int slot = 0; slot < league::kRobotSlots; ++slot) {
      const bool ok = in_place(team, slot, kKickingOff);
      here += ok ? 1 : 0;
      if (!ok) {
        const league::Pose at = team.pose_world(slot);
        const league::Pose believed = team.robot(slot).stack->world_model().self.pose;
        std::printf(
            "[scenario] seed %u: %s %d not in place, at (%.0f, %.0f), believing itself at (%.0f, %.0f) in its frame\n",
            seed, league::team_of_slot(slot) == league::Team::Blue ? "blue" : "red", league::player_of_slot(slot),
            at.x_cm, at.y_cm, believed.x_cm, believed.y_cm);
      }
    }
    const double seconds = static_cast<double>(frame) / kFramesPerSecond;
    std::printf("[scenario] seed %u: %d of 8 robots in their kick-off positions after %.1f s\n", seed, here, seconds);
    robots += league::kRobotSlots;
    arrived += here;
    if (here == league::kRobotSlots) slowest_s = std::max(slowest_s, seconds);
  }
  std::printf("[scenario] READY after a goal: %d of %d robots in place by themselves (%.0f %%); slowest READY %.1f s\n",
              arrived, robots, 100.0 * arrived / robots, slowest_s);
  // The target: at least 90 % of the robots in place by themselves within the READY limit.
  EXPECT_GE(arrived * 10, robots * 9);
}

}  // namespace
