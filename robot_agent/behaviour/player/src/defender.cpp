// The defender (thesis 6.5): to Algorithm 6.4's position, or a step into the ball's path
// (6.5.2, ball blocking).
#include <fourlegs/player/behaviour_inputs.hpp>
#include <fourlegs/role/defender.hpp>
#include "player_state.hpp"

#include <algorithm>

namespace fourlegs::player {

namespace {

using league::Point;
using localisation::WorldModel;

}  // namespace

void Player::State::defender(const WorldModel& model, actuation::Actuator& actuator) {
  const Point spot = role::defender_position(best_ball(model));
  if (behaviour == BehaviourKind::Strong && strong_defender_clears(model, actuator)) return;
  if (behaviour != BehaviourKind::Baseline && role::should_defender_block(defender_block_input(model, spot))) {
    // 6.5.2: step sideways into the ball's path.
    track_head(model, actuator, false);
    const auto& limits = actuation::walk_speed_limits(actuation::WalkType::SkellipticalFast);
    const double left = std::clamp(-2.0 * model.ball.local.x_cm, -limits.right_cm_s, limits.left_cm_s);
    actuator.walk(actuation::WalkCommand::walk(0.0, left, 0.0, actuation::kAllSpeeds));
    return;
  }
  position_at(model, actuator, spot);
}

}  // namespace fourlegs::player
