// The controller shell's timed walk through the game states, on simulator time.

#include <fourlegs/game_controller/phase_schedule.hpp>

#include <gtest/gtest.h>

namespace fourlegs::game_controller {
namespace {

runtime::MatchConfig short_match() {
  runtime::MatchConfig config;
  config.initial_s = 1;
  config.ready_s = 2;
  config.set_s = 1;
  config.half_duration_s = 10;
  config.halves = 2;
  return config;
}

TEST(PhaseSchedule, WalksThroughTheStatesOfBothHalves) {
  const auto config = short_match();
  EXPECT_EQ(scheduled_state(config, 0).phase, Phase::Initial);
  EXPECT_EQ(scheduled_state(config, 1000).phase, Phase::Ready);
  EXPECT_EQ(scheduled_state(config, 3000).phase, Phase::Set);
  EXPECT_EQ(scheduled_state(config, 4000).phase, Phase::Playing);
  EXPECT_TRUE(scheduled_state(config, 4000).first_half);
  const auto second_ready = scheduled_state(config, 14000);
  EXPECT_EQ(second_ready.phase, Phase::Ready);
  EXPECT_FALSE(second_ready.first_half);
  EXPECT_EQ(second_ready.playing_ms, 10000u);
  EXPECT_EQ(scheduled_state(config, 17000).phase, Phase::Playing);
  EXPECT_EQ(scheduled_state(config, 27000).phase, Phase::Finished);
}

TEST(PhaseSchedule, CountsDownTheHalf) {
  const auto config = short_match();
  EXPECT_EQ(scheduled_state(config, 4000).secs_remaining, 10u);
  EXPECT_EQ(scheduled_state(config, 4001).secs_remaining, 10u);
  EXPECT_EQ(scheduled_state(config, 9000).secs_remaining, 5u);
  EXPECT_EQ(scheduled_state(config, 9000).playing_ms, 5000u);
  EXPECT_EQ(scheduled_state(config, 26999).secs_remaining, 1u);
  EXPECT_EQ(scheduled_state(config, 27000).secs_remaining, 0u);
}

TEST(PhaseSchedule, OneHalfMatchFinishesAfterIt) {
  auto config = short_match();
  config.halves = 1;
  EXPECT_EQ(scheduled_state(config, 13999).phase, Phase::Playing);
  EXPECT_EQ(scheduled_state(config, 14000).phase, Phase::Finished);
  EXPECT_EQ(scheduled_state(config, 14000).playing_ms, 10000u);
}

}  // namespace
}  // namespace fourlegs::game_controller
