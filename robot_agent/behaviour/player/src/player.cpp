// The Player's frame (player.hpp): the game phases, the role decision of 7.4 with its inputs,
// the freeze guards (a pinned robot escapes), the field guard, the dispatch to the role's
// behaviour, and the team message.
#include <fourlegs/formation/role_decision.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/kickoff.hpp>
#include <fourlegs/player/behaviour_inputs.hpp>
#include <fourlegs/player/locomotion.hpp>
#include <fourlegs/player/player.hpp>
#include <fourlegs/role/goalie.hpp>
#include "player_state.hpp"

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
// The field guard trusts a ball seen this near to correct the pose it judges by (guard_pose).
constexpr double kGuardTrustBallCm = 100.0;
// A freeze guard (docs/traceability_chapters6_7.md), a pinned robot (thesis robots; not the goalie, not with the ball):
// pressed against something (a paw, or the rear legs pushing) on average this much of the time, and its believed
// position within kStillRadiusCm of one spot for kPinnedStillFrames, it walks for kEscapeFrames
// toward a point kEscapeDistanceCm away on the way to the field centre, turned kEscapeTurnDeg
// away from the pressed paw (else alternately left and right).
constexpr double kContactAverageWeight = 1.0 / 15.0;  // about half a second of memory
constexpr double kPinnedContactLevel = 0.5;
constexpr std::uint64_t kPinnedStillFrames = 60;  // 2 s
constexpr int kEscapeFrames = 45;                 // 1.5 s
constexpr double kEscapeDistanceCm = 40.0;
constexpr double kEscapeTurnDeg = 45.0;

// The pose the field guard judges by (a freeze guard): the believed pose, moved by what a near ball in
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
  } else if (behaviour != BehaviourKind::Thesis) {
    // The baseline's and the strong opponent's fixed roles, the thesis's wireless-down roles
    // (7.5): 2 and 3 attack, 4 defends.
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
  // backs off first (the paw back off of 6.3.2).
  paw_back_off = role::update_paw_back_off(paw_back_off, model.body.paw_left, model.body.paw_right);
  track_head(model, actuator, false);
  // On the way, and once there, glances at the own half's beacons (the goalie's active
  // localisation, goalie.cpp): a robot confidently off does not stand off its position.
  if (localisation_glance(model, actuator)) activity = "ready: active localisation";
  if (paw_back_off.move != role::BackOffMove::None) {
    actuator.walk(back_off_walk(paw_back_off.move));
    return;
  }
  const Pose kickoff = league::kickoff_position(player, model.game.own_kick_off);
  // Every kick-off position is on the field: the walk there stays on it (the field guard; the
  // own goal box is no foul in READY). Two robots locked together walked off the carpet.
  actuator.walk(
      guard_walk(guard_pose(model), ready_walk(model, {{kickoff.x_cm, kickoff.y_cm}, kickoff.heading_deg}), false));
}

actuation::WalkCommand Player::State::ready_walk(const WorldModel& model, const WalkTarget& target) const {
  // Far from its position the robot walks around the robots in its way with dodgy dog (6.2.5):
  // on the way back from the other half after a goal, the robots standing at their kick-off
  // positions are in the middle of its path.
  const Point local = league::global_to_local(model.self.pose, target.position);
  const double distance_cm = std::hypot(local.x_cm, local.y_cm);
  if (distance_cm <= kNearTargetCm) return walk_to_target(model.self.pose, target);
  const std::vector<Point> obstacles = obstacles_local(model);
  const double diversion_deg = dodgy_dog_diversion_deg(local, obstacles).value_or(0.0);
  if (diversion_deg == 0.0) return walk_to_target(model.self.pose, target);
  // Walk toward the clear direction instead, a step of kNearTargetCm + 1 ahead so the far
  // branch of walk_to_target steers there.
  const double way_rad = league::deg_to_rad(league::local_heading_deg(local) + diversion_deg);
  const double step_cm = kNearTargetCm + 1.0;
  const Point step_local{-step_cm * std::sin(way_rad), step_cm * std::cos(way_rad)};
  return walk_to_target(model.self.pose, {league::local_to_global(model.self.pose, step_local), std::nullopt});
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

void Player::State::play(const WorldModel& model, actuation::Actuator& actuator) {
  if (behaviour == BehaviourKind::Thesis && role != Role::Goalie && !grabber.is_grabbed() &&
      distributed_ball_finding(model, actuator)) {
    return;
  }
  ball_finding_rotation = 0;
  looking_around_frames = 0;
  switch (role) {
    case Role::Goalie: goalie(model, actuator); return;
    case Role::Attacker:
      if (behaviour == BehaviourKind::Baseline) {
        chase(model, actuator, true);
      } else if (behaviour == BehaviourKind::Strong) {
        strong_attacker(model, actuator);
      } else {
        attacker(model, actuator);
      }
      return;
    case Role::Supporter: supporter(model, actuator); return;
    case Role::Striker: striker(model, actuator); return;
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
      if (behaviour != BehaviourKind::Baseline) {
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

Player::Player(league::Team team, int player, BehaviourKind behaviour, const BehaviourOptions& options)
    : behaviour_(behaviour), state_(std::make_unique<State>(team, player, behaviour, options)) {}
Player::~Player() = default;
Player::Player(Player&&) noexcept = default;
Player& Player::operator=(Player&&) noexcept = default;

void Player::step(const WorldModel& model, actuation::Actuator& actuator) {
  state_->step(model, actuator);
  State& s = *state_;
  const int counter = s.grabber.grabbing_counter();
  if (counter > 0 && s.last_grabbing_counter == 0) ++s.grab_attempts;
  if (s.grabber.is_grabbed() && !s.last_grabbed) ++s.grabs;
  if (s.dribbler.dodge_counter() > 0 && s.last_dodge_counter == 0) ++s.dodges;
  s.last_dodge_counter = s.dribbler.dodge_counter();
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
std::uint64_t Player::localisation_glances() const { return state_->localisation_glances; }
std::uint64_t Player::grabs() const { return state_->grabs; }
std::uint64_t Player::dodges() const { return state_->dodges; }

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
  return share;
}

}  // namespace fourlegs::player
