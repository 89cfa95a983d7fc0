// The robot slot every process indexes per-robot data by (league/robot_id.hpp).

#include <fourlegs/league/robot_id.hpp>

#include <gtest/gtest.h>

namespace fourlegs::league {
namespace {

TEST(RobotId, SlotsRunBlueOneToRedFour) {
  EXPECT_EQ(slot_of(Team::Blue, 1), 0);
  EXPECT_EQ(slot_of(Team::Blue, 4), 3);
  EXPECT_EQ(slot_of(Team::Red, 1), 4);
  EXPECT_EQ(slot_of(Team::Red, 4), 7);
  EXPECT_EQ(kRobotSlots, 8);
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    EXPECT_EQ(slot_of(team_of_slot(slot), player_of_slot(slot)), slot);
    EXPECT_EQ(slot_of(team_code_of_slot(slot), player_of_slot(slot)), slot);
    EXPECT_EQ(static_cast<int>(team_of_slot(slot)), team_code_of_slot(slot));
    EXPECT_TRUE(is_slot(slot));
    EXPECT_TRUE(is_player(player_of_slot(slot)));
  }
  EXPECT_FALSE(is_slot(-1));
  EXPECT_FALSE(is_slot(kRobotSlots));
  EXPECT_FALSE(is_player(0));
  EXPECT_FALSE(is_player(kPlayersPerTeam + 1));
}

}  // namespace
}  // namespace fourlegs::league
