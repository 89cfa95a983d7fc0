// The strong opponent (league/behaviour.hpp, docs/evaluation.md "Who beats whom"): a team that
// plays back, built from the thesis's skills. Its roles are the wireless-down roles of 7.5
// (player.cpp); here are its attacker and its defender's clearing.
//
// - The attacker selects one action: grab the ball and dribble it along the desired attack
//   direction to the target goal (Algorithm 4.3 PerformToDAD), which turns with the ball and
//   kicks it away from the grab once lined up (Algorithm 4.4: the time elapsed action, in the
//   defensive third Algorithm 4.9's clearing kick), or shoots once the target goal is in sight
//   in the attacking part of the field. No supporting, no long dribbles past opponents.
// - An opponent at the ball (its uniform seen on the obstacle points right at the ball, or the
//   ball contested by the paws, 5.2.5) is charged instead of grabbed: a grab fails while another
//   robot holds the ball, but the push squeezes the ball out of the holder's grab, and the paw
//   kick sends it away.
// - The defender (6.5, its position and ball blocking) clears a ball that comes within reach in
//   its own half: it plays the attacker until the ball is gone.
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/player/behaviour_inputs.hpp>
#include "player_state.hpp"

#include <cmath>

namespace fourlegs::player {

namespace {

using league::Point;
using localisation::WorldModel;

// An opponent is at the ball when this many of the obstacle points under its uniform lie this
// near the ball (robot frame), and the ball is near enough to charge.
constexpr double kOpponentAtBallCm = 25.0;
constexpr int kOpponentAtBallPoints = 2;
constexpr double kChargeRangeCm = 70.0;
// The defender clears a ball in its own half this near to it.
constexpr double kClearReachCm = 120.0;

int opponent_points_near(const WorldModel& model, Point ball_local) {
  int points = 0;
  for (const auto& obstacle : model.visual_obstacles) {
    if (obstacle.opponent_colour && league::distance_cm(obstacle.local, ball_local) <= kOpponentAtBallCm) ++points;
  }
  return points;
}

bool teammate_holds_ball(const WorldModel& model) {
  for (const auto& mate : model.teammates) {
    if (mate && mate->has_grabbed_ball) return true;
  }
  return false;
}

// An opponent holds the ball or fights for it, and no teammate has it.
bool opponent_at_ball(const WorldModel& model) {
  if (!model.ball.visible || !(model.ball.distance_cm <= kChargeRangeCm) || teammate_holds_ball(model)) return false;
  return opponent_points_near(model, model.ball.local) >= kOpponentAtBallPoints || model.body.paw_left ||
         model.body.paw_right;
}

}  // namespace

skill::AttackerAction Player::State::strong_action(Point ball) {
  skill::AttackerAction chosen;
  chosen.type = skill::AttackerActionType::GrabDribbleToDad;
  chosen.dad_deg = league::normaliseAngle_0_360(
      league::getHeadingBetween(ball.x_cm, ball.y_cm, league::TARGET_GOAL_X, league::TARGET_GOAL_Y));
  chosen.activate_distance_auto = true;
  chosen.activate_distance_cm = skill::auto_activate_distance_cm(chosen.type);
  chosen.selected_by = "strong: grab, turn to the target goal and kick (4.3)";
  return chosen;
}

void Player::State::strong_attacker(const WorldModel& model, actuation::Actuator& actuator) {
  if (!grabber.is_grabbed() && opponent_at_ball(model)) {
    action.reset();
    activity = "strong attacker: charge the opponent's ball and paw kick";
    chase(model, actuator, true);
    return;
  }
  attacker(model, actuator);
}

bool Player::State::strong_defender_clears(const WorldModel& model, actuation::Actuator& actuator) {
  const Point ball = best_ball(model);
  const bool known = model.ball.visible || model.ball.gps_valid;
  const bool in_reach = known && ball.y_cm < league::FIELD_LENGTH / 2.0 && !league::is_in_own_goal_box(ball) &&
                        league::distance_cm(self_point(model), ball) <= kClearReachCm;
  if (!grabber.is_grabbed() && !in_reach) {
    action.reset();
    return false;
  }
  strong_attacker(model, actuator);
  activity = "strong defender: clear: " + activity;
  return true;
}

}  // namespace fourlegs::player
