// When a robot's share goes out as a team message (robot_stack.hpp, sends_team_message).
#include <fourlegs/stack/robot_stack.hpp>

#include <gtest/gtest.h>

namespace {

using fourlegs::player::TeamShare;
using fourlegs::stack::kStateWaitFrames;
using fourlegs::stack::kTeamMessageEveryFrames;
using fourlegs::stack::sends_team_message;

TeamShare playing_share() {
  TeamShare share;
  share.game_state = 3;  // playing
  return share;
}

TEST(TeamMessage, GoesOutEveryFifthFrame) {
  const TeamShare share = playing_share();
  int sent = 0;
  for (std::uint64_t frame = 1; frame <= 10 * kTeamMessageEveryFrames; ++frame) {
    if (sends_team_message(frame, frame, share)) {
      ++sent;
      EXPECT_EQ(frame % kTeamMessageEveryFrames, 0U) << frame;
    }
  }
  EXPECT_EQ(sent, 10);
}

TEST(TeamMessage, PenalisedRobotSaysNothing) {
  TeamShare share = playing_share();
  share.penalised = true;
  EXPECT_FALSE(sends_team_message(kTeamMessageEveryFrames, 1000, share));
}

// A restarted robot's frame numbers are the simulator's (high), its own frame count starts at 0.
TEST(TeamMessage, RestartedRobotWaitsForTheGameState) {
  const TeamShare unheard;
  const std::uint64_t frame = 9000;
  EXPECT_FALSE(sends_team_message(frame, 1, unheard));
  EXPECT_FALSE(sends_team_message(frame, kStateWaitFrames - 1, unheard));
  EXPECT_TRUE(sends_team_message(frame, 1, playing_share())) << "the state heard, it speaks at once";
}

TEST(TeamMessage, WithoutAControllerItSpeaksAfterTheWait) {
  const TeamShare unheard;
  const std::uint64_t frame = 10 * kTeamMessageEveryFrames;
  static_assert(kStateWaitFrames % kTeamMessageEveryFrames == 0);
  EXPECT_TRUE(sends_team_message(frame, kStateWaitFrames, unheard));
}

}  // namespace
