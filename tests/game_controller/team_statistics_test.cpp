#include <fourlegs/game_controller/team_statistics.hpp>

#include <gtest/gtest.h>

namespace fourlegs::game_controller {
namespace {

ScriptObservation with_attackers(int blue_attackers, int red_attackers, uint64_t age_ms = 100) {
  ScriptObservation observation;
  for (int player = 1; player <= 4; ++player) {
    const league::Role blue_role = player <= blue_attackers ? league::Role::Attacker : league::Role::Defender;
    const league::Role red_role = player <= red_attackers ? league::Role::Attacker : league::Role::Supporter;
    observation.team_messages[static_cast<size_t>(player - 1)] = TeamMessageView{blue_role, false, false, 0, age_ms};
    observation.team_messages[static_cast<size_t>(4 + player - 1)] = TeamMessageView{red_role, false, false, 0, age_ms};
  }
  return observation;
}

TEST(TeamStatistics, PlayingTimeIsSplitByTheNumberOfAttackers) {
  TeamStatistics stats;
  stats.add_play(with_attackers(1, 0), Phase::Playing, 300);
  stats.add_play(with_attackers(2, 1), Phase::Playing, 100);
  stats.add_play(with_attackers(0, 3), Phase::Playing, 100);
  stats.add_play(with_attackers(1, 1), Phase::Ready, 1000);  // not playing: not counted
  EXPECT_EQ(stats.playing_ms(), 500u);
  EXPECT_EQ(stats.attackers_ms(0, 1), 300u);
  EXPECT_EQ(stats.attackers_ms(0, 2), 100u);
  EXPECT_EQ(stats.attackers_ms(0, 0), 100u);
  EXPECT_EQ(stats.attackers_ms(1, 0), 300u);
  EXPECT_EQ(stats.attackers_ms(1, 1), 100u);
  EXPECT_EQ(stats.attackers_ms(1, 2), 100u);
  const auto json = stats.to_json();
  EXPECT_DOUBLE_EQ(json["blue"]["exactly_one_attacker_fraction"].get<double>(), 0.6);
}

TEST(TeamStatistics, StaleMessagesDoNotCountAsAttackers) {
  TeamStatistics stats;
  stats.add_play(with_attackers(1, 1, kTeamMessageFreshMs + 1), Phase::Playing, 100);
  EXPECT_EQ(stats.attackers_ms(0, 0), 100u);
  EXPECT_EQ(stats.attackers_ms(1, 0), 100u);
}

TEST(TeamStatistics, APenalisedRobotsLastMessageDoesNotCountAsAnAttacker) {
  TeamStatistics stats;
  ScriptObservation observation = with_attackers(2, 0);
  GameStatus status;
  status.players[0][1].penalty = league::Penalty::BallHolding;  // blue 2, one of the two attackers
  observation.status = &status;
  stats.add_play(observation, Phase::Playing, 100);
  EXPECT_EQ(stats.attackers_ms(0, 1), 100u);
  EXPECT_EQ(stats.attackers_ms(0, 2), 0u);
}

TEST(TeamStatistics, PenaltiesAreCountedPerTeamAndCode) {
  TeamStatistics stats;
  Decision holding;
  holding.kind = Decision::Penalty;
  holding.team = 1;
  holding.player = 2;
  holding.penalty = static_cast<uint16_t>(league::Penalty::BallHolding);
  stats.add_decision(holding);
  stats.add_decision(holding);
  Decision goal;
  goal.kind = Decision::Goal;
  goal.team = 0;
  stats.add_decision(goal);
  const auto json = stats.to_json();
  EXPECT_EQ(json["red"]["penalties"]["ball_holding"], 2);
  EXPECT_TRUE(json["blue"]["penalties"].empty());
}

}  // namespace
}  // namespace fourlegs::game_controller
