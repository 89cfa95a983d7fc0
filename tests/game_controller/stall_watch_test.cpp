// Issue 14: stalls, PLAYING time with the ball within 20 cm of one spot.

#include "referee_fixtures.hpp"

#include <fourlegs/game_controller/stall_watch.hpp>
#include <fourlegs/league/field.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace fourlegs;
using namespace fourlegs::game_controller;

using fixtures::kFrameMs;

// Feeds `frames` frames of PLAYING with the ball at `ball`; returns how many stalls were named.
int feed(StallWatch& watch, league::Point ball, int frames, std::uint64_t& game_ms, Phase phase = Phase::Playing) {
  int named = 0;
  for (int i = 0; i < frames; ++i) {
    if (watch.add(phase, 0, ball, kFrameMs, game_ms, game_ms)) ++named;
    if (phase == Phase::Playing) game_ms += kFrameMs;
  }
  return named;
}

TEST(StallWatch, AMovingBallIsNoStall) {
  StallWatch watch;
  std::uint64_t game_ms = 0;
  // 30 s of play with the ball rolling 1 cm a frame: never 20 cm from one spot for long.
  for (int i = 0; i < 900; ++i) {
    EXPECT_FALSE(watch.add(Phase::Playing, 0, {50.0 + (i % 300), 100.0}, kFrameMs, game_ms, game_ms));
    game_ms += kFrameMs;
  }
  EXPECT_LT(watch.longest_ms(), 1000u);
  EXPECT_TRUE(watch.long_stalls().empty());
  EXPECT_EQ(watch.to_json()["stalls_over_10s"], 0);
}

TEST(StallWatch, NamesAStallOnceWhenItPassesTenSeconds) {
  StallWatch watch;
  std::uint64_t game_ms = 5000;
  // The ball jitters within 15 cm of (300, 400) for 20 s.
  int named = 0;
  for (int i = 0; i < 606; ++i) {
    const league::Point ball{300.0 + (i % 2 == 0 ? 7.0 : -7.0), 400.0 + (i % 3) * 3.0};
    if (auto stall = watch.add(Phase::Playing, 0, ball, kFrameMs, game_ms, game_ms + 100000)) {
      ++named;
      EXPECT_GE(stall->duration_ms, kStallReportMs);
      EXPECT_LT(stall->duration_ms, kStallReportMs + kFrameMs);
      EXPECT_EQ(stall->start_game_ms, 5000u);
      EXPECT_EQ(stall->start_sim_ms, 105000u);
      EXPECT_NEAR(stall->place.x_cm, 307.0, 1e-9);
      watch.name_robots({{"blue 4", 12.0, "attacker", "attacker: grab dribble"}});
    }
    game_ms += kFrameMs;
  }
  EXPECT_EQ(named, 1);
  const auto stalls = watch.long_stalls();
  ASSERT_EQ(stalls.size(), 1u);
  EXPECT_TRUE(stalls[0].ongoing);
  EXPECT_NEAR(static_cast<double>(stalls[0].duration_ms), 605.0 * kFrameMs, 1.0);
  ASSERT_EQ(stalls[0].robots.size(), 1u);
  EXPECT_EQ(stalls[0].robots[0].label, "blue 4");
  const auto json = watch.to_json();
  EXPECT_EQ(json["stalls_over_10s"], 1);
  EXPECT_NEAR(json["longest_still_ball_s"].get<double>(), 605.0 * 0.033, 0.01);
  EXPECT_EQ(json["stalls"][0]["half"], 1);
  EXPECT_NEAR(json["stalls"][0]["start_game_s"].get<double>(), 5.0, 1e-9);
  EXPECT_EQ(json["stalls"][0]["robots"][0]["activity"], "attacker: grab dribble");
}

TEST(StallWatch, TheBallLeavingTheSpotEndsTheStall) {
  StallWatch watch;
  std::uint64_t game_ms = 0;
  EXPECT_EQ(feed(watch, {100.0, 100.0}, 400, game_ms), 1);  // 13 s
  EXPECT_EQ(feed(watch, {125.0, 100.0}, 100, game_ms), 0);  // 25 cm away: a new spot, 3.3 s
  const auto stalls = watch.long_stalls();
  ASSERT_EQ(stalls.size(), 1u);
  EXPECT_FALSE(stalls[0].ongoing);
  EXPECT_NEAR(static_cast<double>(stalls[0].duration_ms), 399.0 * kFrameMs, 1.0);
  EXPECT_NEAR(static_cast<double>(watch.longest_ms()), 399.0 * kFrameMs, 1.0);
}

TEST(StallWatch, OnlyPlayingTimeCounts) {
  StallWatch watch;
  std::uint64_t game_ms = 0;
  // A minute of READY and SET with the ball on the centre spot is no stall.
  EXPECT_EQ(feed(watch, league::kFieldCentre, 1800, game_ms, Phase::Ready), 0);
  EXPECT_EQ(watch.longest_ms(), 0u);
  // 8 s of play, a stoppage, 8 s of play at the same spot: two short stalls, none named.
  EXPECT_EQ(feed(watch, league::kFieldCentre, 243, game_ms), 0);
  EXPECT_EQ(feed(watch, league::kFieldCentre, 30, game_ms, Phase::Set), 0);
  EXPECT_EQ(feed(watch, league::kFieldCentre, 243, game_ms), 0);
  EXPECT_TRUE(watch.long_stalls().empty());
  EXPECT_LT(watch.longest_ms(), kStallReportMs);
}

TEST(StallWatch, ABadBallEndsTheStallWithoutCountingIt) {
  StallWatch watch;
  std::uint64_t game_ms = 0;
  EXPECT_EQ(feed(watch, {100.0, 100.0}, 200, game_ms), 0);
  EXPECT_EQ(feed(watch, {std::nan(""), 100.0}, 10, game_ms), 0);
  EXPECT_EQ(feed(watch, {100.0, 100.0}, 200, game_ms), 0);
  EXPECT_LT(watch.longest_ms(), kStallReportMs);
}

TEST(StallWatch, DescribesAStallWithTheRobotsNearIt) {
  Stall stall;
  stall.half = 0;
  stall.start_game_ms = 240000;
  stall.place = {340.0, 420.0};
  stall.duration_ms = 10000;
  stall.robots = {{"blue 4", 9.0, "attacker", "attacker: grab dribble to target goal: dribbling"},
                  {"red 4", 41.0, "attacker", ""}};
  const std::string text = describe_stall(stall);
  EXPECT_NE(text.find("(340.0, 420.0) for 10.0 s"), std::string::npos) << text;
  EXPECT_NE(text.find("since 240.0 s"), std::string::npos) << text;
  EXPECT_NE(text.find("blue 4 (9 cm, attacker, attacker: grab dribble to target goal: dribbling)"), std::string::npos)
      << text;
  EXPECT_NE(text.find("red 4 (41 cm, attacker)"), std::string::npos) << text;
}

}  // namespace
