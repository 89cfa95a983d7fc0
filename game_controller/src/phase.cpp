#include <fourlegs/game_controller/phase.hpp>

namespace fourlegs::game_controller {

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::Initial: return "INITIAL";
    case Phase::Ready: return "READY";
    case Phase::Set: return "SET";
    case Phase::Playing: return "PLAYING";
    case Phase::Finished: return "FINISHED";
  }
  return "UNKNOWN";
}

}  // namespace fourlegs::game_controller
