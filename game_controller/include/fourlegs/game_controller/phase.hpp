#pragma once
// The game states of the 2005 game-controller header.

#include <cstdint>

namespace fourlegs::game_controller {

enum class Phase : uint8_t { Initial = 0, Ready = 1, Set = 2, Playing = 3, Finished = 4 };

const char* phase_name(Phase phase);  // "INITIAL", "READY", ...

}  // namespace fourlegs::game_controller
