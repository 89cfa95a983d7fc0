#pragma once
// Kick-off positions of thesis-era 2005 games, in the team frame: the goalie on its goal line,
// the kicking-off team's forward just outside the centre circle behind the ball, everyone in
// its own half, facing the target goal. The robots walk to them in READY with the back-off
// behaviour (thesis 6.5); the referee places by hand only the robots not in place at the
// READY limit.
//
// Our readings (the thesis and reference-facts give neither number):
// - READY lasts at most kReadyLimitS, the READY limit of the league's rule books that kept the
//   2005 game states; the referee calls SET earlier once every robot on the field is in place.
// - A robot is in place when its centre is within kKickOffPositionToleranceCm of its position
//   (every position lies more than that inside its own half and outside the centre circle);
//   the heading is not judged (the rules judge where a robot stands).

#include <fourlegs/league/frames.hpp>

namespace fourlegs::league {

inline constexpr int kReadyLimitS = 45;
inline constexpr double kKickOffPositionToleranceCm = 30.0;

// Throws std::out_of_range unless player is 1..4.
Pose kickoff_position(int player, bool kicking_off);

// `pose` in the robot's team frame. False for a player outside 1..4 or a pose that is not finite.
bool in_kick_off_position(const Pose& pose, int player, bool kicking_off);

}  // namespace fourlegs::league
