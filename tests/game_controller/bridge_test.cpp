// The referee's game through the journal (a restarted controller goes on with the same
// game) and into the 2005 RGme packet.

#include "referee_fixtures.hpp"
#include "support/temp_dir.hpp"

#include <fourlegs/game_controller/bridge.hpp>

#include <gtest/gtest.h>

#include <stdlib.h>

#include <filesystem>

namespace fourlegs::game_controller {
namespace {

namespace fs = std::filesystem;
using league::Penalty;
using league::Pose;
using league::Team;

using fixtures::calm_world;
using fixtures::short_game;
using fourlegs::testing::TempDir;

// A game in its second half with a goal, a penalty running and a formation signal.
Referee game_in_progress(WorldView& view) {
  Referee referee(short_game());
  referee.update(view);
  EXPECT_FALSE(referee.set_kick_off(1));
  EXPECT_FALSE(referee.set_phase(Phase::Playing));
  for (int frame = 0; frame < 400; ++frame) {  // past the first half
    view.sim_time_ms += 33;
    referee.update(view);
  }
  EXPECT_FALSE(referee.set_phase(Phase::Playing));
  EXPECT_FALSE(referee.goal(0));
  EXPECT_FALSE(referee.set_phase(Phase::Playing));
  EXPECT_FALSE(referee.penalise(1, 3, Penalty::PlayerPushing));
  EXPECT_FALSE(referee.set_formation(0, 1));
  view.sim_time_ms += 1234;
  referee.update(view);
  return referee;
}

TEST(Bridge, TheJournalCarriesTheWholeGameThroughARestart) {
  TempDir temp;
  WorldView view = calm_world();
  Referee original = game_in_progress(view);
  ASSERT_FALSE(original.status().first_half);
  ASSERT_EQ(original.status().score[0], 1);
  {
    auto journal = Journal::open(temp.path() / "gc.journal");
    journal.append_state(to_journal_state(original.snapshot()), original.status().game_time_ms);
  }
  const auto replayed = replay_journal(temp.path() / "gc.journal");
  ASSERT_TRUE(replayed.state);
  EXPECT_FALSE(replayed.damage);

  Referee restarted(short_game());
  restarted.restore(to_referee_snapshot(*replayed.state, restarted.config()));
  EXPECT_EQ(restarted.status(), original.status());
  const auto snapshot = restarted.snapshot();
  EXPECT_EQ(snapshot.penalty_remaining_ms, original.snapshot().penalty_remaining_ms);
  EXPECT_EQ(snapshot.half_elapsed_ms, original.snapshot().half_elapsed_ms);
  EXPECT_EQ(snapshot.first_kick_off_team, Team::Red);

  // Both go on to the same end: the restarted one only spends one frame setting its clock.
  restarted.update(view);
  for (int frame = 0; frame < 400; ++frame) {
    view.sim_time_ms += 33;
    original.update(view);
    restarted.update(view);
  }
  EXPECT_EQ(restarted.status().phase, Phase::Finished);
  EXPECT_EQ(original.status().phase, Phase::Finished);
  EXPECT_EQ(restarted.status().score, original.status().score);
  EXPECT_NEAR(static_cast<double>(restarted.status().game_time_ms), static_cast<double>(original.status().game_time_ms),
              34.0);
}

TEST(Bridge, TheRGmePacketMirrorsTheStatus) {
  WorldView view = calm_world();
  Referee referee = game_in_progress(view);
  const auto packet = to_gc_packet(referee.status());
  EXPECT_EQ(packet.state, 3u);
  EXPECT_EQ(packet.first_half, 0u);
  EXPECT_EQ(packet.teams[0].score, 1u);
  EXPECT_EQ(packet.teams[1].team_colour, 1u);
  EXPECT_EQ(packet.teams[1].team_number, 2u);
  EXPECT_EQ(packet.teams[1].players[2].penalty, static_cast<uint32_t>(Penalty::PlayerPushing));
  EXPECT_GT(packet.teams[1].players[2].secs_till_unpenalised, 0u);
  const auto decoded = decode(encode(packet));
  ASSERT_TRUE(decoded);
  EXPECT_EQ(*decoded, packet);
}

}  // namespace
}  // namespace fourlegs::game_controller
