// The 2005 game states and their names (league/game_phase.hpp).

#include <fourlegs/league/game_phase.hpp>

#include <gtest/gtest.h>

namespace fourlegs::league {
namespace {

TEST(GamePhase, CodesAndNamesOfTheHeader) {
  EXPECT_EQ(static_cast<int>(GamePhase::Playing), 3);
  EXPECT_EQ(game_phase_name(GamePhase::Initial), "INITIAL");
  EXPECT_EQ(game_phase_name(GamePhase::Finished), "FINISHED");
  EXPECT_EQ(game_phase_word(GamePhase::Set), "set");
  for (int code = 0; code < kGamePhases; ++code) {
    const auto phase = game_phase_from_code(code);
    ASSERT_TRUE(phase.has_value());
    EXPECT_EQ(static_cast<int>(*phase), code);
    EXPECT_EQ(game_phase_from_word(game_phase_word(*phase)), phase);
  }
  EXPECT_EQ(game_phase_from_code(-1), std::nullopt);
  EXPECT_EQ(game_phase_from_code(5), std::nullopt);
  EXPECT_EQ(game_phase_from_word("PLAYING"), std::nullopt) << "words are lower case";
  EXPECT_EQ(game_phase_from_word("play"), std::nullopt) << "the script's synonym is the script's";
  EXPECT_EQ(game_phase_name(static_cast<GamePhase>(9)), "UNKNOWN");
}

}  // namespace
}  // namespace fourlegs::league
