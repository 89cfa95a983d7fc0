#include <fourlegs/game_controller/phase.hpp>

namespace fourlegs::game_controller {

// The league's names are string literals, so their data is a C string.
const char* phase_name(Phase phase) { return league::game_phase_name(phase).data(); }

}  // namespace fourlegs::game_controller
