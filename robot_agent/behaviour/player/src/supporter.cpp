// The supporter (thesis 6.3): Algorithm 6.2's position, and what every non-attacker does to
// reach its position: walk there facing the ball, after the back-off mechanisms of 6.3.2.
#include <fourlegs/league/angles.hpp>
#include <fourlegs/player/behaviour_inputs.hpp>
#include <fourlegs/player/locomotion.hpp>
#include <fourlegs/role/supporter.hpp>
#include "player_state.hpp"

namespace fourlegs::player {

namespace {

using league::Point;
using localisation::WorldModel;

// A backing-off robot walks back at this speed, and a turning one turns at this rate.
constexpr double kBackOffSpeedCmS = 15.0;
constexpr double kBackOffTurnDegS = 90.0;

}  // namespace

actuation::WalkCommand back_off_walk(role::BackOffMove move) {
  using actuation::WalkCommand;
  switch (move) {
    case role::BackOffMove::None: return WalkCommand::stand();
    case role::BackOffMove::StepBack: return WalkCommand::walk(-kBackOffSpeedCmS, 0, 0, actuation::kAllSpeeds);
    case role::BackOffMove::StepBackLeft:
      return WalkCommand::walk(-kBackOffSpeedCmS, kBackOffSpeedCmS, 0, actuation::kAllSpeeds);
    case role::BackOffMove::StepBackRight:
      return WalkCommand::walk(-kBackOffSpeedCmS, -kBackOffSpeedCmS, 0, actuation::kAllSpeeds);
    case role::BackOffMove::TurnAround: return WalkCommand::walk(0, 0, kBackOffTurnDegS, actuation::kAllSpeeds);
  }
  return WalkCommand::stand();
}

bool Player::State::non_attacker_back_off(const WorldModel& model, actuation::Actuator& actuator) {
  // The three back-off mechanisms of 6.3.2, in the thesis's order.
  paw_back_off = role::update_paw_back_off(paw_back_off, model.body.paw_left, model.body.paw_right);
  if (paw_back_off.move != role::BackOffMove::None) {
    actuator.walk(back_off_walk(paw_back_off.move));
    return true;
  }
  role::TeammateBackOffInput mates{model.self.pose, best_ball(model), {}};
  for (const auto& mate : model.teammates) {
    if (mate) mates.teammates.push_back({mate->pose.x_cm, mate->pose.y_cm});
  }
  const role::BackOffMove teammate_move = role::world_model_teammate_back_off(mates);
  if (teammate_move != role::BackOffMove::None) {
    actuator.walk(back_off_walk(teammate_move));
    return true;
  }
  no_green_back_off = role::update_no_green_back_off(
      no_green_back_off, {model.green_feature_average, model.game.penalised, model.body.head.tilt_deg});
  if (no_green_back_off.active) {
    actuator.walk(back_off_walk(no_green_back_off.move));
    return true;
  }
  return false;
}

void Player::State::position_at(const WorldModel& model, actuation::Actuator& actuator, Point target) {
  track_head(model, actuator, false);
  if (non_attacker_back_off(model, actuator)) return;
  const Point ball = best_ball(model);
  target = out_of_own_goal_box(target);  // the guard keeps a field player out of it
  const double face_ball_deg = league::getHeadingBetween(target.x_cm, target.y_cm, ball.x_cm, ball.y_cm);
  const Point way = way_round_own_goal_box(self_point(model), target);
  if (!(way == target)) {
    // Round the own goal box first, facing the way.
    actuator.walk(walk_to_target(model.self.pose, {way, std::nullopt}));
    return;
  }
  actuator.walk(walk_to_target(model.self.pose, {target, face_ball_deg}));
}

void Player::State::supporter(const WorldModel& model, actuation::Actuator& actuator) {
  position_at(model, actuator,
              role::adjusted_supporter_position(supporter_position_input(model, role_input.teammates)));
}

}  // namespace fourlegs::player
