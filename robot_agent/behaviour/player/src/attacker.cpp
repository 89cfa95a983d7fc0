// The attacker (thesis 6.2): its sub-behaviours (6.2.1 back off, 6.2.2 own goal box
// avoidance, 6.2.3 active localisation), the action selection of 6.2.4 and chapter 5 with its
// no-progress guard, the actions themselves, and dodgy dog (6.2.5) on its chase. The baseline's
// chase and the goalie's kicks use the chase and the side swipe too.
#include <fourlegs/league/field.hpp>
#include <fourlegs/player/behaviour_inputs.hpp>
#include <fourlegs/player/locomotion.hpp>
#include <fourlegs/role/attacker.hpp>
#include "player_state.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fourlegs::player {

namespace {

using league::Point;
using league::Role;
using localisation::WorldModel;

// Active localisation (6.2.3): look at the beacon for this many frames, then scan back.
constexpr int kActiveLocalisationFrames = 8;
constexpr double kBeaconLookHeightCm = 20.0;
// Avoid-own-goal action: get this far behind the ball, off the line to the own goal.
constexpr double kAvoidOwnGoalBehindCm = 35.0;
constexpr double kAvoidOwnGoalSideCm = 25.0;
// Dribble and the baseline's chase: turn gain per degree of ball heading, and the distance
// and heading within which the baseline kicks.
constexpr double kChaseTurnGain = 2.5;
constexpr double kChaseTurnOnlyHeadingDeg = 60.0;  // beyond it the chase turns on the spot
constexpr double kChaseSlowNearCm = 40.0;
constexpr double kChaseFullSpeedHeadingDeg = 30.0;
constexpr double kBaselineKickDistanceCm = 22.0;
constexpr double kBaselineKickHeadingDeg = 15.0;
// UPenn side swipes: the ball within the action's activate distance and this heading.
constexpr double kSwipeMaxAbsHeadingDeg = 20.0;

}  // namespace

std::vector<Point> obstacles_local(const WorldModel& model) {
  std::vector<Point> points;
  points.reserve(model.visual_obstacles.size() + model.gps_obstacles.size());
  for (const auto& obstacle : model.visual_obstacles) points.push_back(obstacle.local);
  for (const auto& obstacle : model.gps_obstacles) {
    if (obstacle.confidence >= 0.3) points.push_back(league::global_to_local(model.self.pose, obstacle.global));
  }
  return points;
}

void Player::State::watch_progress(const WorldModel& model, Point ball) {
  const bool near = model.ball.distance_cm <= skill::kNoProgressBallDistanceCm;
  if (!progress_ball_spot || !near || grabber.is_grabbed() ||
      league::distance_cm(*progress_ball_spot, ball) > skill::kNoProgressRadiusCm ||
      model.frame < progress_since_frame) {
    progress_ball_spot = ball;
    progress_since_frame = model.frame;
  }
}

double Player::State::attacker_dodgy_dog_deg(const WorldModel& model, double forward_cm_s, double left_cm_s,
                                             double ball_distance_cm) const {
  if (behaviour == BehaviourKind::Baseline) return 0.0;
  role::DodgyDogTriggerInput trigger;
  trigger.has_grabbed_ball = grabber.is_grabbed();
  trigger.started_grab_motion = grabber.grabbing_counter() > 0;
  trigger.ball_distance_cm = ball_distance_cm;
  trigger.grab_activate_distance_cm = action ? action->activate_distance_cm : skill::GRAB_DIST;
  trigger.forward_cm_s = forward_cm_s;
  trigger.left_cm_s = left_cm_s;
  if (!role::should_attacker_dodgy_dog(trigger)) return 0.0;
  const std::vector<Point> obstacles = obstacles_local(model);
  return dodgy_dog_diversion_deg(model.ball.local, obstacles).value_or(0.0);
}

void Player::State::dodge_on_the_grab_approach(const WorldModel& model, actuation::Actuator& actuator) {
  const actuation::WalkCommand walk = actuator.walk_command();
  if (walk.walk_type != actuation::WalkType::SkellipticalFast) return;  // the close phases' short steps
  const double distance = model.ball.visible ? model.ball.weighted_distance_cm : model.ball.distance_cm;
  const double diversion_deg = attacker_dodgy_dog_deg(model, walk.forward_cm_s(), walk.left_cm_s(), distance);
  if (diversion_deg == 0.0) return;
  // The approach steers by the ball's heading (Algorithm 3.3: turn = heading); dodgy dog moves
  // the heading it steers by.
  actuator.walk(actuation::WalkCommand::walk(walk.forward_cm_s(), walk.left_cm_s(),
                                             walk.turn_ccw_deg_s() + diversion_deg, actuation::kAllSpeeds));
}

void Player::State::chase(const WorldModel& model, actuation::Actuator& actuator, bool kick_when_close) {
  skill::TrackOptions options;
  const skill::TrackResult track = tracker.perform_track_and_find_ball(model, actuator, options);
  if (track.body_controlled) return;  // the finding routine turns or spins the body itself
  chase_walk(model, actuator, kick_when_close);
}

void Player::State::chase_walk(const WorldModel& model, actuation::Actuator& actuator, bool kick_when_close) {
  const double heading = model.ball.visible ? model.ball.weighted_heading_deg : model.ball.heading_deg;
  const double distance = model.ball.visible ? model.ball.weighted_distance_cm : model.ball.distance_cm;
  if (kick_when_close && distance < kBaselineKickDistanceCm && std::abs(heading) < kBaselineKickHeadingDeg) {
    actuator.kick(actuation::Kick::PawKick);
  }
  const auto& limits = actuation::walk_speed_limits(actuation::WalkType::SkellipticalFast);
  const double turn = std::clamp(kChaseTurnGain * heading, -limits.turn_cw_deg_s, limits.turn_ccw_deg_s);
  // A freeze guard (docs/traceability_chapters6_7.md): near the ball the walk slows with the heading error, so the turn
  // brings the ball ahead instead of circling it (at full speed the turning circle is wider than the ball is near: a
  // chaser orbited a ball for seconds).
  double forward = std::abs(heading) > kChaseTurnOnlyHeadingDeg ? 0.0 : limits.forward_cm_s;
  if (distance < kChaseSlowNearCm) {
    forward *= std::clamp(
        (kChaseTurnOnlyHeadingDeg - std::abs(heading)) / (kChaseTurnOnlyHeadingDeg - kChaseFullSpeedHeadingDeg), 0.0,
        1.0);
  }
  const double diversion_deg = attacker_dodgy_dog_deg(model, forward, 0.0, distance);
  actuator.walk(actuation::WalkCommand::walk(
      forward, 0.0, std::clamp(turn + kChaseTurnGain * diversion_deg, -limits.turn_cw_deg_s, limits.turn_ccw_deg_s),
      actuation::kAllSpeeds));
}

bool Player::State::attacker_sub_behaviours(const WorldModel& model, actuation::Actuator& actuator) {
  const Point ball = best_ball(model);
  const std::uint64_t frame = model.frame;
  // 6.2.2 own goal box avoidance: only while the ball is in the own goal box.
  if (!grabber.is_grabbed() && league::is_in_own_goal_box(ball)) {
    const role::GoalBoxAvoidance avoidance = role::own_goal_box_avoidance({self_point(model), ball, false});
    if (avoidance.avoidance_case == role::GoalBoxAvoidanceCase::NextToBox ||
        avoidance.avoidance_case == role::GoalBoxAvoidanceCase::InFrontOfBox) {
      position_at(model, actuator, avoidance.target);
      return true;
    }
  }
  // 6.2.1 back off: far from the ball and stuck.
  role::AttackerBackOffInput back_off;
  back_off.stuck = stuck_frames >= kStuckFrames;
  if (model.ball.visible) back_off.visual_ball_distance_cm = model.ball.weighted_distance_cm;
  back_off.gps_ball_distance_cm = model.ball.distance_cm;
  back_off.has_grabbed_ball = grabber.is_grabbed();
  if (last_grab_attempt_frame) back_off.frames_since_grab_attempt = static_cast<int>(frame - *last_grab_attempt_frame);
  if (role::should_attacker_back_off(back_off)) {
    track_head(model, actuator, true);
    actuator.walk(back_off_walk(role::BackOffMove::StepBack));
    return true;
  }
  // 6.2.3 active localisation: a glance at a beacon while the ball is far and ahead.
  if (active_localisation_frames_left > 0 && active_localisation_beacon) {
    --active_localisation_frames_left;
    actuator.look_at_robot_local(league::global_to_local(model.self.pose, *active_localisation_beacon),
                                 kBeaconLookHeightCm);
    if (active_localisation_frames_left == 0) tracker.set_action_hint(skill::ActionHint::Scan, frame);
    chase_walk(model, actuator, false);
    return true;
  }
  role::ActiveLocalisationInput localise;
  localise.self = model.self.pose;
  localise.ball_seen_frames_in_row = ball_seen_in_row;
  if (last_active_localisation_frame) {
    localise.frames_since_active_localisation = static_cast<int>(frame - *last_active_localisation_frame);
  }
  localise.ball_distance_cm = model.ball.distance_cm;
  localise.ball_heading_deg = model.ball.heading_deg;
  localise.ball_speed_cm_s = std::hypot(model.ball.velocity_global_cm_s.x_cm, model.ball.velocity_global_cm_s.y_cm);
  localise.obstacle_points_to_ball = model.gps_obstacles_between(self_point(model), ball, kDodgyDogCorridorWidthCm);
  const auto beacons = league::beacons_in_team_frame(team);
  for (std::size_t i = 0; i < beacons.size(); ++i) localise.beacons[i] = beacons[i].position;
  if (!grabber.is_grabbed() && role::should_actively_localise(localise)) {
    active_localisation_beacon = role::lookable_beacon(localise);
    if (active_localisation_beacon) {
      last_active_localisation_frame = frame;
      active_localisation_frames_left = kActiveLocalisationFrames;
    }
  }
  return false;
}

void Player::State::attacker(const WorldModel& model, actuation::Actuator& actuator) {
  if (grabber.is_grabbed()) {
    // Chapter 4 with the ball under the chin, toward the target goal or the DAD of the action.
    const bool to_goal = !action || action->type == skill::AttackerActionType::GrabDribbleToTargetGoal;
    const skill::DribbleStatus status =
        to_goal ? dribbler.dribble_to_target_goal(model, grabber, tracker, actuator)
                : dribbler.dribble_to_dad(model, grabber, tracker, actuator, action->dad_deg);
    activity = std::string("attacker: grab dribble ") + (to_goal ? "to target goal: " : "to DAD: ") +
               std::string(skill::dribble_status_name(status));
    if (status == skill::DribbleStatus::Dribbling || status == skill::DribbleStatus::ActionRunning) return;
    // The ball left the chin this frame and nothing was commanded: go after it at once (the
    // dribbler already gave the tracker its follow or spin hint).
    action.reset();
  } else {
    dribbler.observe(model);
  }
  if (attacker_sub_behaviours(model, actuator)) return;
  perform_action(model, actuator);
}

void Player::State::perform_action(const WorldModel& model, actuation::Actuator& actuator) {
  const std::uint64_t frame = model.frame;
  if (!model.ball.gps_valid && !model.ball.visible) {
    // No ball to select an action for yet: the finding routine of chapter 2.
    action.reset();
    activity = "attacker: find ball";
    chase(model, actuator, false);
    return;
  }
  const Point ball = best_ball(model);
  // 6.2.4 with a freeze guard: an action that has made no progress with the ball for 3 s gives
  // way to another for 2 s (skill::no_progress_alternative).
  watch_progress(model, ball);
  if (fallback_action && frame >= fallback_until_frame) {
    // The fallback's time is over: the selection of 6.2.4 chooses afresh. Kept as the current
    // action, a dribble near the ball would hold the reselection exception (the ball close)
    // for ever and push the ball on out of the field. The new choice has its 3 s too.
    fallback_action.reset();
    action.reset();
    progress_since_frame = frame;
  }
  if (!fallback_action && action && frame - progress_since_frame >= skill::kNoProgressFrames) {
    fallback_action = skill::no_progress_alternative(*action, ball);
    fallback_until_frame = frame + skill::kNoProgressFallbackFrames;
    progress_since_frame = frame;
    if (fallback_action) ++no_progress_reselections;
  }
  if (fallback_action) action = fallback_action;
  // 6.2.4 action selection, every frame unless one of its exceptions holds.
  role::ActionReselectionInput reselect;
  reselect.action_finished = !action.has_value();
  reselect.ball_distance_cm = model.ball.distance_cm;
  reselect.action_requires_grab = action && skill::requires_grab(action->type);
  reselect.grab_activate_distance_cm = action ? action->activate_distance_cm : skill::GRAB_DIST;
  reselect.has_grabbed_ball = grabber.is_grabbed();
  reselect.started_kicking = actuator.kick_busy();
  if (!fallback_action && role::should_reselect_action(reselect)) {
    if (behaviour == BehaviourKind::Strong) {
      action = strong_action(ball);
    } else {
      const skill::AttackerSituation situation = attacker_situation(
          model, grabber.is_grabbed(), skill::is_ball_contested(contested_ball_inputs(model)).contested);
      if (!skill::validate(situation)) action = skill::select_action(situation);
    }
  }
  if (!action) {
    activity = "attacker: chase (no action)";
    chase(model, actuator, false);
    return;
  }
  activity = "attacker: " + std::string(skill::attacker_action_name(action->type)) + " (" +
             std::string(action->selected_by) + ")";
  switch (action->type) {
    case skill::AttackerActionType::GrabDribbleToDad:
    case skill::AttackerActionType::GrabDribbleToTargetGoal: {
      const skill::GrabStatus status = grabber.perform_grab(model, tracker, actuator);
      if (grabber.grabbing_counter() > 0) last_grab_attempt_frame = frame;
      dodge_on_the_grab_approach(model, actuator);
      if (status == skill::GrabStatus::Failed) action.reset();
      return;
    }
    case skill::AttackerActionType::UpennLeft:
    case skill::AttackerActionType::UpennRight: {
      const actuation::Kick kick = action->type == skill::AttackerActionType::UpennLeft ? actuation::Kick::UpennLeft
                                                                                        : actuation::Kick::UpennRight;
      if (swipe(model, actuator, kick, action->activate_distance_cm)) action.reset();
      return;
    }
    case skill::AttackerActionType::AvoidOwnGoal: {
      // Behind the ball as seen from the own goal, off the line between them, toward the
      // middle of the field.
      const double side = ball.x_cm < league::kFieldWidthCm / 2.0 ? kAvoidOwnGoalSideCm : -kAvoidOwnGoalSideCm;
      const Point target = out_of_own_goal_box({ball.x_cm + side, std::max(0.0, ball.y_cm - kAvoidOwnGoalBehindCm)});
      position_at(model, actuator, target);
      if (arrived(model.self.pose, {target, std::nullopt})) action.reset();
      return;
    }
    case skill::AttackerActionType::Dribble: chase(model, actuator, false); return;
  }
}

bool Player::State::swipe(const WorldModel& model, actuation::Actuator& actuator, actuation::Kick kick,
                          double activate_distance_cm) {
  const skill::NeckBall neck = skill::neck_relative(model.ball.local);
  if (model.ball.visible && neck.distance_cm <= activate_distance_cm &&
      std::abs(neck.heading_deg) <= kSwipeMaxAbsHeadingDeg && !actuator.kick_busy()) {
    actuator.kick(kick);
    tracker.set_action_hint(skill::ActionHint::Follow, model.frame);
    return true;
  }
  grabber.approach_ball(model, tracker, actuator);
  return false;
}

}  // namespace fourlegs::player
