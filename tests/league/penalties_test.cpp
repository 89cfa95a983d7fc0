#include "fourlegs/league/penalties.hpp"

#include <gtest/gtest.h>

namespace fourlegs::league {
namespace {

TEST(Penalty, CodesMatchThe2005Header) {
  EXPECT_EQ(static_cast<int>(Penalty::None), 0);
  EXPECT_EQ(static_cast<int>(Penalty::BallHolding), 1);
  EXPECT_EQ(static_cast<int>(Penalty::GoaliePushing), 2);
  EXPECT_EQ(static_cast<int>(Penalty::PlayerPushing), 3);
  EXPECT_EQ(static_cast<int>(Penalty::IllegalDefender), 4);
  EXPECT_EQ(static_cast<int>(Penalty::IllegalDefense), 5);
  EXPECT_EQ(static_cast<int>(Penalty::Obstruction), 6);
  EXPECT_EQ(static_cast<int>(Penalty::ReqForPickup), 7);
  EXPECT_EQ(static_cast<int>(Penalty::Leaving), 8);
  EXPECT_EQ(static_cast<int>(Penalty::Damage), 9);
}

TEST(Penalty, NamesAreTheHeadersInLowerCase) {
  EXPECT_EQ(penalty_name(Penalty::None), "none");
  EXPECT_EQ(penalty_name(Penalty::BallHolding), "ball_holding");
  EXPECT_EQ(penalty_name(Penalty::IllegalDefense), "illegal_defense");
  EXPECT_EQ(penalty_name(Penalty::ReqForPickup), "req_for_pickup");
  EXPECT_EQ(penalty_name(Penalty::Damage), "damage");
}

TEST(Penalty, ParsesInAnyCase) {
  EXPECT_EQ(parse_penalty("ball_holding"), Penalty::BallHolding);
  EXPECT_EQ(parse_penalty("BALL_HOLDING"), Penalty::BallHolding);
  EXPECT_EQ(parse_penalty("Ball_Holding"), Penalty::BallHolding);
  EXPECT_EQ(parse_penalty("ILLEGAL_DEFENDER"), Penalty::IllegalDefender);
  EXPECT_EQ(parse_penalty("leaving"), Penalty::Leaving);
  EXPECT_EQ(parse_penalty("NONE"), Penalty::None);
}

TEST(Penalty, RejectsWhatIsNotAName) {
  EXPECT_EQ(parse_penalty(""), std::nullopt);
  EXPECT_EQ(parse_penalty("ballholding"), std::nullopt);
  EXPECT_EQ(parse_penalty("ball holding"), std::nullopt);
  EXPECT_EQ(parse_penalty("ball_holding "), std::nullopt);
  EXPECT_EQ(parse_penalty("1"), std::nullopt);
  EXPECT_EQ(parse_penalty("unknown"), std::nullopt);
}

TEST(Penalty, EveryNameRoundTrips) {
  for (Penalty penalty : kAllPenalties) {
    EXPECT_EQ(parse_penalty(penalty_name(penalty)), penalty);
  }
}

TEST(Penalty, DecodesOnlyKnownCodes) {
  for (std::uint16_t code = 0; code <= 9; ++code) {
    const auto penalty = penalty_from_code(code);
    ASSERT_TRUE(penalty.has_value());
    EXPECT_EQ(static_cast<std::uint16_t>(*penalty), code);
  }
  EXPECT_EQ(penalty_from_code(10), std::nullopt);
  EXPECT_EQ(penalty_from_code(65535), std::nullopt);
}

TEST(GameTiming, MatchesReferenceFacts) {
  EXPECT_EQ(kPenaltyDurationS, 30);
  EXPECT_EQ(kBallHoldingLimitMs, 3000);
  EXPECT_EQ(kHalfDurationS, 600);
  EXPECT_EQ(kPlayersPerTeam, 4);
  EXPECT_EQ(kGoaliePlayer, 1);
}

}  // namespace
}  // namespace fourlegs::league
