// The striker (thesis 6.4): to Algorithm 6.3's position.
#include <fourlegs/player/behaviour_inputs.hpp>
#include <fourlegs/role/striker.hpp>
#include "player_state.hpp"

namespace fourlegs::player {

namespace {

using localisation::WorldModel;

}  // namespace

void Player::State::striker(const WorldModel& model, actuation::Actuator& actuator) {
  position_at(model, actuator, role::striker_position(best_ball(model)));
}

}  // namespace fourlegs::player
