#include <fourlegs/formation/ball_finding.hpp>
#include <fourlegs/formation/formation.hpp>
#include <fourlegs/formation/role_decision.hpp>
#include <fourlegs/formation/time_to_reach.hpp>
#include <fourlegs/formation/wireless_down.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frame_clock.hpp>
#include <fourlegs/league/kickoff.hpp>
#include <fourlegs/player/behaviour_inputs.hpp>
#include <fourlegs/player/locomotion.hpp>
#include <fourlegs/player/player.hpp>
#include <fourlegs/role/attacker.hpp>
#include <fourlegs/role/back_off.hpp>
#include <fourlegs/role/defender.hpp>
#include <fourlegs/role/goalie.hpp>
#include <fourlegs/role/striker.hpp>
#include <fourlegs/role/supporter.hpp>
#include <fourlegs/skill/action_selection.hpp>
#include <fourlegs/skill/ball_tracking.hpp>
#include <fourlegs/skill/grab.hpp>
#include <fourlegs/skill/grab_dribble.hpp>

#include <algorithm>
#include <cmath>

namespace fourlegs::player {

namespace {

using league::Point;
using league::Pose;
using league::Role;
using localisation::WorldModel;

// GamePhase codes of gc/state.
constexpr int kStateInitial = 0;
constexpr int kStateReady = 1;
constexpr int kStateSet = 2;
constexpr int kStatePlaying = 3;

// A shared ball needs a well-localised robot (reference-facts: "only when seen and well
// localised"): position standard deviation under 30 cm.
constexpr double kShareBallMaxPositionVarianceCm2 = 30.0 * 30.0;
// "Stuck" for the back-off mechanisms (6.2.1, 6.3.2): the rear legs push against something
// (the simulator's effort is 0..1) or a paw is pressed, for this many frames in a row.
constexpr double kStuckRearLegEffort = 0.8;
constexpr int kStuckFrames = 10;
// Active localisation (6.2.3): look at the beacon for this many frames, then scan back.
constexpr int kActiveLocalisationFrames = 8;
constexpr double kBeaconLookHeightCm = 20.0;
// Avoid-own-goal action: get this far behind the ball, off the line to the own goal.
constexpr double kAvoidOwnGoalBehindCm = 35.0;
constexpr double kAvoidOwnGoalSideCm = 25.0;
// Dribble and the baseline's chase: turn gain per degree of ball heading, and the distance
// and heading within which the baseline kicks.
constexpr double kChaseTurnGain = 2.5;
// The field guard trusts a ball seen this near to correct the pose it judges by (guard_pose).
constexpr double kGuardTrustBallCm = 100.0;
constexpr double kChaseTurnOnlyHeadingDeg = 60.0;  // beyond it the chase turns on the spot
constexpr double kChaseSlowNearCm = 40.0;
constexpr double kChaseFullSpeedHeadingDeg = 30.0;
constexpr double kBaselineKickDistanceCm = 22.0;
constexpr double kBaselineKickHeadingDeg = 15.0;
// UPenn side swipes: the ball within the action's activate distance and this heading.
constexpr double kSwipeMaxAbsHeadingDeg = 20.0;
// The goalie's clear (role::goalie_clear): lined up when it faces the kick's way within this,
// and the ball is ahead of it on that line, within this lateral offset and distance.
constexpr double kGoalieLinedUpHeadingDeg = 25.0;
constexpr double kGoalieLinedUpLateralCm = 8.0;
constexpr double kGoalieLinedUpMaxAheadCm = 45.0;
// Issue 14, a pinned robot (thesis robots; not the goalie, not with the ball): pressed against
// something (a paw, or the rear legs pushing) on average this much of the time, and its believed
// position within kStillRadiusCm of one spot for kPinnedStillFrames, it walks for kEscapeFrames
// toward a point kEscapeDistanceCm away on the way to the field centre, turned kEscapeTurnDeg
// away from the pressed paw (else alternately left and right).
constexpr double kContactAverageWeight = 1.0 / 15.0;  // about half a second of memory
constexpr double kPinnedContactLevel = 0.5;
constexpr std::uint64_t kPinnedStillFrames = 60;  // 2 s
constexpr int kEscapeFrames = 45;                 // 1.5 s
constexpr double kEscapeDistanceCm = 40.0;
constexpr double kEscapeTurnDeg = 45.0;
// A backing-off robot walks back at this speed, and a turning one turns at this rate.
constexpr double kBackOffSpeedCmS = 15.0;
constexpr double kBackOffTurnDegS = 90.0;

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

std::vector<Point> obstacles_local(const WorldModel& model) {
  std::vector<Point> points;
  points.reserve(model.visual_obstacles.size() + model.gps_obstacles.size());
  for (const auto& obstacle : model.visual_obstacles) points.push_back(obstacle.local);
  for (const auto& obstacle : model.gps_obstacles) {
    if (obstacle.confidence >= 0.3) points.push_back(league::global_to_local(model.self.pose, obstacle.global));
  }
  return points;
}

// The pose the field guard judges by (issue 14): the believed pose, moved by what a near ball in
// sight says of its error. The ball in play is on the field, at most a radius past a line; seen
// near, it is placed by the pose, so a ball believed further out than that shows the pose that
// far out too. A robot mislocalised 35 cm past the goal line was guarded from walking to the ball
// it saw in front of it for 175 s.
league::Pose guard_pose(const WorldModel& model) {
  league::Pose pose = model.self.pose;
  if (!model.ball.visible || !(model.ball.distance_cm <= kGuardTrustBallCm)) return pose;
  const Point ball = model.ball.global;
  const double r = league::kBallRadiusCm;
  const Point on_field{std::clamp(ball.x_cm, -r, league::kFieldWidthCm + r),
                       std::clamp(ball.y_cm, -r, league::kFieldLengthCm + r)};
  if (!std::isfinite(on_field.x_cm) || !std::isfinite(on_field.y_cm)) return pose;
  pose.x_cm += on_field.x_cm - ball.x_cm;
  pose.y_cm += on_field.y_cm - ball.y_cm;
  return pose;
}

}  // namespace

std::optional<BehaviourKind> behaviour_from_name(std::string_view name) {
  if (name == "thesis") return BehaviourKind::Thesis;
  if (name == "baseline") return BehaviourKind::Baseline;
  return std::nullopt;
}

struct Player::State {
  league::Team team;
  int player;
  BehaviourKind behaviour;

  skill::BallTracker tracker;
  skill::Grabber grabber;
  skill::GrabDribbler dribbler;
  formation::WirelessDownMonitor wireless;

  Role role = Role::None;
  int role_counter = 0;  // frames in the current role
  std::string activity;
  std::uint64_t guarded_walks = 0;  // frames the field guard changed the walk
  std::uint64_t grab_attempts = 0;
  std::uint64_t grabs = 0;
  int last_grabbing_counter = 0;
  bool last_grabbed = false;
  std::string last_activity;
  std::uint64_t activity_since_frame = 0;
  // Issue 14, the freeze guards: a pinned robot escapes; an attacker without progress with the
  // ball does something else (6.2.4).
  double contact_level = 0.0;
  int escape_frames_left = 0;
  Point escape_target;
  bool escape_left_next = true;
  std::uint64_t escapes = 0;
  std::optional<Point> progress_ball_spot;
  std::uint64_t progress_since_frame = 0;
  std::optional<skill::AttackerAction> fallback_action;
  std::uint64_t fallback_until_frame = 0;
  std::uint64_t no_progress_reselections = 0;
  std::optional<Point> still_spot;
  std::uint64_t still_since_frame = 0;
  std::uint64_t last_step_frame = 0;
  bool wireless_down = false;
  std::array<bool, 4> missing{};
  formation::TimeToReachBall time_to_reach_ball;

  std::optional<skill::AttackerAction> action;
  std::optional<std::uint64_t> last_grab_attempt_frame;
  std::optional<std::uint64_t> last_active_localisation_frame;
  int active_localisation_frames_left = 0;
  std::optional<Point> active_localisation_beacon;
  int ball_seen_in_row = 0;
  int stuck_frames = 0;
  int ball_finding_rotation = 0;  // 7.6 with fewer than three finders: positions tried in vain
  int looking_around_frames = 0;  // at the current 7.6 position
  role::PawBackOff paw_back_off;
  role::NoGreenBackOff no_green_back_off;
  // The role decision's input (7.4), kept so its teammate list is refilled in place each frame;
  // its teammates are this frame's (fill_teammate_reports in step), ball finding reads them too.
  formation::RoleDecisionInput role_input;

  State(league::Team team_, int player_, BehaviourKind behaviour_)
      : team(team_), player(player_), behaviour(behaviour_) {}

  void step(const WorldModel& model, actuation::Actuator& actuator);

  void observe(const WorldModel& model);
  void decide_role(const WorldModel& model);
  void compute_time_to_reach_ball(const WorldModel& model);

  void stand_looking(const WorldModel& model, actuation::Actuator& actuator, bool track_ball);
  bool escape_pin(const WorldModel& model, actuation::Actuator& actuator);
  void watch_progress(const WorldModel& model, Point ball);
  void ready(const WorldModel& model, actuation::Actuator& actuator);
  void play(const WorldModel& model, actuation::Actuator& actuator);

  void attacker(const WorldModel& model, actuation::Actuator& actuator);
  bool attacker_sub_behaviours(const WorldModel& model, actuation::Actuator& actuator);
  void perform_action(const WorldModel& model, actuation::Actuator& actuator);
  void chase(const WorldModel& model, actuation::Actuator& actuator, bool kick_when_close);
  void chase_walk(const WorldModel& model, actuation::Actuator& actuator, bool kick_when_close);
  // Dodgy dog (6.2.5) while the attacker chases the ball: its five criteria for this walk, then
  // the skill's obstacle check toward the ball. The diversion (deg, positive left) to add to
  // the heading walked toward; 0 when it does not trigger or finds no clear way.
  double attacker_dodgy_dog_deg(const WorldModel& model, double forward_cm_s, double left_cm_s,
                                double ball_distance_cm) const;
  // The far phase of the grab approach (3.3) is a chase after the ball too (6.2.5: "we usually
  // specify the ball position for the destination point when the attacker is chasing after the
  // ball"): its walk gets dodgy dog's diversion (an attacker walked into an opponent
  // between it and the ball for seconds).
  void dodge_on_the_grab_approach(const WorldModel& model, actuation::Actuator& actuator);
  void position_at(const WorldModel& model, actuation::Actuator& actuator, Point target);
  void goalie(const WorldModel& model, actuation::Actuator& actuator);
  void goalie_clear(const WorldModel& model, actuation::Actuator& actuator);
  // A side swipe once the ball is in reach under the neck, else the approach (3.2); true when
  // the kick started.
  bool swipe(const WorldModel& model, actuation::Actuator& actuator, actuation::Kick kick, double activate_distance_cm);
  void defender(const WorldModel& model, actuation::Actuator& actuator);
  bool non_attacker_back_off(const WorldModel& model, actuation::Actuator& actuator);
  void track_head(const WorldModel& model, actuation::Actuator& actuator, bool attacker_role);
};

void Player::State::observe(const WorldModel& model) {
  bool teammate_heard = false;
  for (const auto& mate : model.teammates) {
    if (mate && mate->received_frame == model.frame) teammate_heard = true;
  }
  wireless.on_frame(teammate_heard, model.game.heard && model.game.last_heard_frame == model.frame);
  wireless_down = wireless.wireless_down();
  ball_seen_in_row = model.ball.visible ? ball_seen_in_row + 1 : 0;
  const bool pushing = model.body.rear_leg_effort >= kStuckRearLegEffort || model.body.paw_left || model.body.paw_right;
  stuck_frames = pushing ? stuck_frames + 1 : 0;
  contact_level += ((pushing ? 1.0 : 0.0) - contact_level) * kContactAverageWeight;
  // Missing: a teammate unheard although on the field. One the referee has penalised sends
  // nothing while off the field (reference-facts), and gc/state says so: it is not missing.
  for (int mate = 1; mate <= 4; ++mate) {
    missing[static_cast<std::size_t>(mate - 1)] = mate != player &&
                                                  !model.teammates[static_cast<std::size_t>(mate - 1)].has_value() &&
                                                  !teammate_penalised(model.game, mate);
  }
}

void Player::State::compute_time_to_reach_ball(const WorldModel& model) {
  time_to_reach_ball =
      formation::time_to_reach_ball(time_to_reach_ball_input(model, role == Role::Attacker, grabber.is_grabbed()));
}

void Player::State::decide_role(const WorldModel& model) {
  Role next = Role::None;
  if (player == role::kGoaliePlayer) {
    next = Role::Goalie;
  } else if (behaviour == BehaviourKind::Baseline) {
    // The baseline's fixed roles, like the thesis's wireless-down roles (7.5): 2 and 3 attack.
    next = formation::wireless_down_role(player).value_or(Role::Attacker);
  } else {
    fill_role_decision_input(model, {player, time_to_reach_ball.total_ms, grabber.is_grabbed(), wireless_down},
                             role_input);
    next = formation::decide_role(role_input).role;
  }
  if (next != role) {
    role = next;
    role_counter = 0;
    if (role != Role::Attacker) action.reset();
  } else {
    ++role_counter;
  }
}

void Player::State::track_head(const WorldModel& model, actuation::Actuator& actuator, bool attacker_role) {
  skill::TrackOptions options;
  options.attacker = attacker_role;
  options.head_only = true;  // every caller walks the body itself
  tracker.perform_track_and_find_ball(model, actuator, options);
}

void Player::State::stand_looking(const WorldModel& model, actuation::Actuator& actuator, bool track_ball) {
  if (track_ball) track_head(model, actuator, false);
  actuator.walk(actuation::WalkCommand::stand());
}

void Player::State::ready(const WorldModel& model, actuation::Actuator& actuator) {
  // Walk to the kick-off position; a robot pressed against another (a leg lock in the making)
  // backs off first (issue 7, game phases).
  paw_back_off = role::update_paw_back_off(paw_back_off, model.body.paw_left, model.body.paw_right);
  track_head(model, actuator, false);
  if (paw_back_off.move != role::BackOffMove::None) {
    actuator.walk(back_off_walk(paw_back_off.move));
    return;
  }
  const Pose kickoff = league::kickoff_position(player, model.game.own_kick_off);
  actuator.walk(walk_to_target(model.self.pose, {{kickoff.x_cm, kickoff.y_cm}, kickoff.heading_deg}));
}

bool Player::State::escape_pin(const WorldModel& model, actuation::Actuator& actuator) {
  if (escape_frames_left == 0) {
    const bool still = model.frame >= still_since_frame && model.frame - still_since_frame >= kPinnedStillFrames;
    if (grabber.is_grabbed() || contact_level < kPinnedContactLevel || !still) return false;
    // Out toward the open field: the way to the field centre, turned 45 degrees away from the
    // pressed side (else alternately left and right), kEscapeDistanceCm from here.
    const Point self = self_point(model);
    const double to_centre_deg =
        league::getHeadingBetween(self.x_cm, self.y_cm, league::kFieldCentre.x_cm, league::kFieldCentre.y_cm);
    bool turn_left = escape_left_next;
    if (model.body.paw_left != model.body.paw_right) turn_left = model.body.paw_right;
    escape_left_next = !escape_left_next;
    const double way_rad = league::deg_to_rad(to_centre_deg + (turn_left ? kEscapeTurnDeg : -kEscapeTurnDeg));
    escape_target =
        Point{self.x_cm + kEscapeDistanceCm * std::cos(way_rad), self.y_cm + kEscapeDistanceCm * std::sin(way_rad)};
    escape_frames_left = kEscapeFrames;
    ++escapes;
    // The stillness counts again from here: a robot still pinned after this try tries again.
    still_spot = self;
    still_since_frame = model.frame;
    action.reset();
  }
  --escape_frames_left;
  activity = "escape a pin: walk toward the open field";
  track_head(model, actuator, role == Role::Attacker);
  actuator.walk(walk_to_target(model.self.pose, {escape_target, std::nullopt}));
  return true;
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
  const double face_ball_deg = league::getHeadingBetween(target.x_cm, target.y_cm, ball.x_cm, ball.y_cm);
  actuator.walk(walk_to_target(model.self.pose, {target, face_ball_deg}));
}

double Player::State::attacker_dodgy_dog_deg(const WorldModel& model, double forward_cm_s, double left_cm_s,
                                             double ball_distance_cm) const {
  if (behaviour != BehaviourKind::Thesis) return 0.0;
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
  // Issue 14: near the ball the walk slows with the heading error, so the turn brings the ball
  // ahead instead of circling it (at full speed the turning circle is wider than the ball is
  // near: a chaser orbited a ball for seconds).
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
    const skill::AttackerSituation situation = attacker_situation(
        model, grabber.is_grabbed(), skill::is_ball_contested(contested_ball_inputs(model)).contested);
    if (!skill::validate(situation)) action = skill::select_action(situation);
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
      const Point target{ball.x_cm + side, std::max(0.0, ball.y_cm - kAvoidOwnGoalBehindCm)};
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

void Player::State::goalie_clear(const WorldModel& model, actuation::Actuator& actuator) {
  const Point ball = best_ball(model);
  const role::GoalieClear clear = role::goalie_clear(ball);
  const Pose& self = model.self.pose;
  // Where the ball is from the robot: seen, when it is (a few cm of pose error near the goal
  // line would otherwise keep it lining up); else from the world model.
  const Point local = model.ball.visible ? model.ball.local : league::global_to_local(self, ball);  // +y ahead
  const bool lined_up =
      std::abs(league::normaliseAngle_180(clear.stand.heading_deg - self.heading_deg)) <= kGoalieLinedUpHeadingDeg &&
      local.y_cm > 0.0 && local.y_cm <= kGoalieLinedUpMaxAheadCm && std::abs(local.x_cm) <= kGoalieLinedUpLateralCm;
  if (!lined_up && !actuator.kick_busy()) {
    activity = "goalie: clear: line up";
    track_head(model, actuator, false);
    actuator.walk(walk_to_target(self, {{clear.stand.x_cm, clear.stand.y_cm}, clear.stand.heading_deg}));
    return;
  }
  switch (clear.kick) {
    case role::GoalieClearKick::PawKick:
      activity = "goalie: clear: paw kick";
      chase(model, actuator, true);
      return;
    case role::GoalieClearKick::SwipeToTheRight:
    case role::GoalieClearKick::SwipeToTheLeft:
      activity = "goalie: clear: side swipe";
      // The leg on the far side from where the ball should go (UPenn left sends it right).
      swipe(model, actuator,
            clear.kick == role::GoalieClearKick::SwipeToTheRight ? actuation::Kick::UpennLeft
                                                                 : actuation::Kick::UpennRight,
            skill::kUpennKickActivateDistanceCm);
      return;
  }
}

void Player::State::goalie(const WorldModel& model, actuation::Actuator& actuator) {
  const role::GoalieInput input = goalie_input(model);
  switch (role::decide_goalie_action(input)) {
    case role::GoalieAction::Clear: goalie_clear(model, actuator); return;
    case role::GoalieAction::Block:
    case role::GoalieAction::Position: {
      // A lost ball is looked for with chapter 2's finding routine, but only with its moves on
      // the spot (scan, turn to the wireless ball, spin): the goalie keeps its place in the box.
      skill::TrackOptions options;
      options.attacker = false;
      const skill::TrackResult track = tracker.perform_track_and_find_ball(model, actuator, options);
      if (track.body_controlled &&
          (track.action == skill::FindAction::Scan || track.action == skill::FindAction::WirelessBall ||
           track.action == skill::FindAction::Spin)) {
        activity = "goalie: find ball";
        return;
      }
      const Pose spot = role::goalie_position(input.ball_global);
      actuator.walk(walk_to_target(model.self.pose, {{spot.x_cm, spot.y_cm}, spot.heading_deg}));
      return;
    }
  }
}

void Player::State::defender(const WorldModel& model, actuation::Actuator& actuator) {
  const Point spot = role::defender_position(best_ball(model));
  if (behaviour == BehaviourKind::Thesis && role::should_defender_block(defender_block_input(model, spot))) {
    // 6.5.2: step sideways into the ball's path.
    track_head(model, actuator, false);
    const auto& limits = actuation::walk_speed_limits(actuation::WalkType::SkellipticalFast);
    const double left = std::clamp(-2.0 * model.ball.local.x_cm, -limits.right_cm_s, limits.left_cm_s);
    actuator.walk(actuation::WalkCommand::walk(0.0, left, 0.0, actuation::kAllSpeeds));
    return;
  }
  position_at(model, actuator, spot);
}

void Player::State::play(const WorldModel& model, actuation::Actuator& actuator) {
  if (behaviour == BehaviourKind::Thesis && role != Role::Goalie && !grabber.is_grabbed()) {
    // 7.6 distributed ball finding: every valid teammate (and this robot) has lost the ball.
    const std::vector<formation::TeammateReport>& mates = role_input.teammates;
    const bool lost = formation::has_lost_ball(model.ball.lost_frames);
    if (!mates.empty() && formation::should_start_distributed_ball_finding(lost, mates)) {
      if (auto target = formation::ball_finding_position(player, self_point(model), mates, ball_finding_rotation)) {
        // At its position the robot looks for the ball (7.6: "to look for the ball quickly"):
        // the finding routine of chapter 2 with its spin, not only the head scan (issue 14: a
        // robot that stood at its position facing away from the ball froze a game).
        if (arrived(model.self.pose, {*target, std::nullopt})) {
          activity = "ball finding (7.6): look around";
          // Fewer than three finders: after looking around in vain, on to the next position.
          if (++looking_around_frames >= formation::kLookAroundFrames && formation::ball_finders(player, mates) < 3) {
            ++ball_finding_rotation;
            looking_around_frames = 0;
          }
          skill::TrackOptions options;
          options.attacker = true;
          const skill::TrackResult track = tracker.perform_track_and_find_ball(model, actuator, options);
          if (!track.body_controlled) actuator.walk(actuation::WalkCommand::stand());
          return;
        }
        activity = "ball finding (7.6): go to position";
        looking_around_frames = 0;
        position_at(model, actuator, *target);
        return;
      }
    }
  }
  ball_finding_rotation = 0;
  looking_around_frames = 0;
  switch (role) {
    case Role::Goalie: goalie(model, actuator); return;
    case Role::Attacker:
      if (behaviour == BehaviourKind::Baseline) {
        chase(model, actuator, true);
      } else {
        attacker(model, actuator);
      }
      return;
    case Role::Supporter:
      position_at(model, actuator,
                  role::adjusted_supporter_position(supporter_position_input(model, role_input.teammates)));
      return;
    case Role::Striker: position_at(model, actuator, role::striker_position(best_ball(model))); return;
    case Role::Defender: defender(model, actuator); return;
    case Role::None: stand_looking(model, actuator, true); return;
  }
}

void Player::State::step(const WorldModel& model, actuation::Actuator& actuator) {
  activity.assign(league::role_name(role));
  observe(model);
  fill_teammate_reports(model, role_input.teammates);
  compute_time_to_reach_ball(model);
  if (model.game.penalised) {
    // Off the field: stand, and forget the ball in the mouth (the referee took it).
    if (grabber.is_grabbed()) grabber.release();
    action.reset();
    actuator.open_mouth();
    stand_looking(model, actuator, false);
    return;
  }
  const int state = model.game.heard ? model.game.state : kStateInitial;
  if (state != kStatePlaying && grabber.is_grabbed()) grabber.release();
  switch (state) {
    case kStateReady: ready(model, actuator); return;
    case kStateSet: stand_looking(model, actuator, true); return;
    case kStatePlaying:
      decide_role(model);
      // A field player pinned (pressed and still for 2 s) walks out first, the baseline's too:
      // a baseline chaser stuck on a beacon beside the ball hid it from everyone for 40 s.
      if (role == Role::Goalie || !escape_pin(model, actuator)) play(model, actuator);
      if (behaviour == BehaviourKind::Thesis) {
        // Whatever the role chose, the walk stays on the field and out of the own goal box.
        const actuation::WalkCommand& chosen = actuator.walk_command();
        const actuation::WalkCommand guarded = guard_walk(guard_pose(model), chosen, player != role::kGoaliePlayer);
        if (!(guarded == chosen)) {
          ++guarded_walks;
          actuator.walk(guarded);
        }
      }
      return;
    default: stand_looking(model, actuator, state != kStateInitial); return;
  }
}

Player::Player(league::Team team, int player, BehaviourKind behaviour)
    : behaviour_(behaviour), state_(std::make_unique<State>(team, player, behaviour)) {}
Player::~Player() = default;
Player::Player(Player&&) noexcept = default;
Player& Player::operator=(Player&&) noexcept = default;

void Player::step(const WorldModel& model, actuation::Actuator& actuator) {
  state_->step(model, actuator);
  State& s = *state_;
  const int counter = s.grabber.grabbing_counter();
  if (counter > 0 && s.last_grabbing_counter == 0) ++s.grab_attempts;
  if (s.grabber.is_grabbed() && !s.last_grabbed) ++s.grabs;
  s.last_grabbing_counter = counter;
  s.last_grabbed = s.grabber.is_grabbed();
  s.last_step_frame = model.frame;
  if (s.activity != s.last_activity || model.frame < s.activity_since_frame) {
    s.last_activity = s.activity;
    s.activity_since_frame = model.frame;
  }
  const Point here = self_point(model);
  if (!s.still_spot || league::distance_cm(*s.still_spot, here) > kStillRadiusCm || model.frame < s.still_since_frame) {
    s.still_spot = here;
    s.still_since_frame = model.frame;
  }
}

std::uint64_t Player::escapes() const { return state_->escapes; }
std::uint64_t Player::no_progress_reselections() const { return state_->no_progress_reselections; }

std::uint64_t Player::activity_unchanged_frames() const {
  return state_->last_step_frame - state_->activity_since_frame;
}
std::uint64_t Player::still_frames() const { return state_->last_step_frame - state_->still_since_frame; }

std::uint64_t Player::grab_attempts() const { return state_->grab_attempts; }
std::uint64_t Player::guarded_walks() const { return state_->guarded_walks; }
std::uint64_t Player::grabs() const { return state_->grabs; }

league::Role Player::role() const { return state_->role; }

const std::string& Player::activity() const { return state_->activity; }

bool Player::holds_ball() const { return state_->grabber.is_grabbed(); }

TeamShare Player::share(const WorldModel& model) const {
  TeamShare share;
  share.pose = model.self.pose;
  share.position_variance_cm2 = model.self.position_variance_cm2;
  share.heading_variance_deg2 = model.self.heading_variance_deg2;
  share.time_to_reach_ball_ms = state_->time_to_reach_ball.total_ms;
  share.has_grabbed_ball = state_->grabber.is_grabbed();
  share.has_seen_ball = model.ball.visible;
  share.has_lost_ball = model.ball.lost_frames > kLostBallFrames;
  share.role = state_->role;
  share.role_counter = state_->role_counter;
  share.formation = model.game.formation;
  share.penalised = model.game.penalised;
  share.wireless_down = state_->wireless_down;
  share.missing_teammates = state_->missing;
  if (model.game.heard) share.game_state = model.game.state;
  share.ball_valid = model.ball.visible && model.self.position_variance_cm2 <= kShareBallMaxPositionVarianceCm2;
  share.ball = model.ball.global;
  share.ball_variance_cm2 = model.ball.variance_cm2;
  share.activity = state_->activity;
  for (const auto& obstacle : model.gps_obstacles) {
    if (share.obstacles.size() >= kSharedObstacleCells) break;
    share.obstacles.push_back({obstacle.global, obstacle.confidence});
  }
  return share;
}

}  // namespace fourlegs::player
