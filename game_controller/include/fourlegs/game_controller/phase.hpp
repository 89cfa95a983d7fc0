#pragma once
// The game states of the 2005 game-controller header: the league's (league/game_phase.hpp).

#include <fourlegs/league/game_phase.hpp>

#include <cstdint>

namespace fourlegs::game_controller {

using Phase = league::GamePhase;

// "INITIAL", "READY", ... (league::game_phase_name), as a C string for the logs' printf.
const char* phase_name(Phase phase);

}  // namespace fourlegs::game_controller
