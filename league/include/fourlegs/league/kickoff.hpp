#pragma once
// Kick-off positions of thesis-era 2005 games, in the team frame: the goalie on its goal line,
// the kicking-off team's forward just outside the centre circle behind the ball, everyone in
// its own half, facing the target goal. The robots walk to them in READY; the simulator puts a
// robot there when the referee places it at the end of READY.

#include <fourlegs/league/frames.hpp>

namespace fourlegs::league {

// Throws std::out_of_range unless player is 1..4.
Pose kickoff_position(int player, bool kicking_off);

}  // namespace fourlegs::league
