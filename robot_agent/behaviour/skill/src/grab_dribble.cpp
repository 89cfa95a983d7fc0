#include <fourlegs/skill/grab_dribble.hpp>

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frame_clock.hpp>

#include <algorithm>
#include <cmath>

namespace fourlegs::skill {

namespace {

using actuation::Kick;
using actuation::WalkCommand;
using localisation::WorldModel;

constexpr double kFrameMs = league::kFrameMs;

bool in_range(double value, double min_value, double max_value) { return value >= min_value && value <= max_value; }

double clamp_turn_step(double heading_deg) {
  return std::clamp(heading_deg, -kDribbleMaxTurnStepDeg, kDribbleMaxTurnStepDeg);
}

// The dribble towards a relative heading (4.2.3): forward and turn together, slower when the
// turn is large.
WalkCommand dribble_towards(double heading_deg) {
  const double forward_cm_s =
      std::abs(heading_deg) > kDribbleSlowHeadingDeg ? kDribbleForwardCmS / 2.0 : kDribbleForwardCmS;
  return WalkCommand::grab_dribble(forward_cm_s, 0.0, clamp_turn_step(heading_deg));
}

std::optional<Kick> kick_of(TimeElapsedAction action) {
  switch (action) {
    case TimeElapsedAction::HeadTap: return Kick::HeadTap;
    case TimeElapsedAction::UpennLeft: return Kick::UpennLeft;
    case TimeElapsedAction::UpennRight: return Kick::UpennRight;
    case TimeElapsedAction::Release: return Kick::Release;
    case TimeElapsedAction::GapKick: return Kick::GapKick;
    case TimeElapsedAction::NubotKick: return Kick::NubotForward;
    case TimeElapsedAction::AvoidOwnGoal: return std::nullopt;  // a grab turn, then the release
  }
  return std::nullopt;
}

}  // namespace

std::string_view line_up_name(LineUp line_up) {
  switch (line_up) {
    case LineUp::Dribble: return "dribble";
    case LineUp::TurnOnly: return "turn only";
  }
  return "dribble";
}

WalkCommand GrabDribbler::line_up_walk(double heading_deg) const {
  if (options_.line_up == LineUp::TurnOnly) {
    // The grab turn (2.2.8: "by the time it detects it had lost the ball from its chin, it has
    // turned past the ball already"): on the spot at the full turn step, towards the gap.
    return WalkCommand::grab_dribble(0.0, 0.0, std::copysign(kDribbleMaxTurnStepDeg, heading_deg));
  }
  return dribble_towards(heading_deg);
}

int kick_ball_free_frame(Kick kick) { return ers7::kick_motion(kick).strike_frame; }

std::string_view time_elapsed_action_name(TimeElapsedAction action) {
  switch (action) {
    case TimeElapsedAction::HeadTap: return "HEAD_TAP";
    case TimeElapsedAction::UpennLeft: return "UPENN_LEFT";
    case TimeElapsedAction::UpennRight: return "UPENN_RIGHT";
    case TimeElapsedAction::Release: return "RELEASE";
    case TimeElapsedAction::AvoidOwnGoal: return "AVOID_OWN_GOAL";
    case TimeElapsedAction::GapKick: return "GAP_KICK";
    case TimeElapsedAction::NubotKick: return "NUBOT_KICK";
  }
  return "?";
}

std::string_view dodge_direction_name(DodgeDirection direction) {
  switch (direction) {
    case DodgeDirection::Backward: return "backward";
    case DodgeDirection::Left: return "left";
    case DodgeDirection::Right: return "right";
    case DodgeDirection::ForwardLeft: return "forward left";
    case DodgeDirection::ForwardRight: return "forward right";
  }
  return "?";
}

std::string_view edge_step_name(EdgeStep step) {
  switch (step) {
    case EdgeStep::Back: return "back";
    case EdgeStep::Left: return "left";
    case EdgeStep::Right: return "right";
    case EdgeStep::DiagonalLeft: return "diagonal left";
    case EdgeStep::DiagonalRight: return "diagonal right";
  }
  return "?";
}

std::string_view dribble_status_name(DribbleStatus status) {
  switch (status) {
    case DribbleStatus::NotGrabbed: return "not grabbed";
    case DribbleStatus::Dribbling: return "dribbling";
    case DribbleStatus::ActionRunning: return "time elapsed action running";
    case DribbleStatus::BallReleased: return "ball released";
    case DribbleStatus::BallSlipped: return "ball slipped out";
    case DribbleStatus::BallOut: return "ball out";
  }
  return "?";
}

NearEdges near_edges(const league::Pose& self) {
  NearEdges edges;
  edges.left = self.x_cm < kEdgeNearDistanceCm;
  edges.right = self.x_cm > league::FIELD_WIDTH - kEdgeNearDistanceCm;
  edges.bottom = self.y_cm < kEdgeNearDistanceCm;
  edges.top = self.y_cm > league::FIELD_LENGTH - kEdgeNearDistanceCm;
  return edges;
}

// 4.2.5 Edge behaviour criteria. The heading windows are the thesis's; "selfH <= 310",
// "selfH <= 350" and "selfH <= 10" in its wrap-around windows read as the windows' other ends
// (>= 310, >= 350, and 0..10). The thesis's side steps would walk towards the edge in the team
// frame (near the left edge facing the target goal, the robot's left IS the edge): the
// behaviour's purpose, "moves away from the field edge", wins, so the windows the thesis lists
// under "steps left" step right and those under "steps right" step left.
std::optional<EdgeStep> edge_step_criteria(const league::Pose& self, bool target_goal_visible) {
  const NearEdges near = near_edges(self);
  const double h = league::normaliseAngle_0_360(self.heading_deg);
  const bool back =
      (near.left && in_range(h, 130.0, 230.0)) || (near.right && (in_range(h, 0.0, 50.0) || h >= 310.0)) ||
      (near.bottom && in_range(h, 220.0, 320.0)) || (near.top && in_range(h, 40.0, 140.0) && !target_goal_visible);
  if (back) return EdgeStep::Back;
  // The diagonal windows lie inside the side-step windows, so Algorithm 4.7's order (left,
  // right, then diagonal) would never reach them: checked first.
  if (self.y_cm < league::FIELD_LENGTH * kEdgeDiagonalMaxYFraction) {
    if (near.left && in_range(h, 80.0, 130.0)) return EdgeStep::DiagonalRight;
    if (near.right && in_range(h, 50.0, 100.0)) return EdgeStep::DiagonalLeft;
  }
  const bool thesis_left = (near.left && in_range(h, 80.0, 130.0)) || (near.right && in_range(h, 260.0, 310.0)) ||
                           (near.bottom && in_range(h, 170.0, 220.0)) ||
                           (near.top && (in_range(h, 0.0, 40.0) || h >= 350.0) && !target_goal_visible);
  if (thesis_left) return EdgeStep::Right;
  const bool thesis_right = (near.left && in_range(h, 220.0, 280.0)) || (near.right && in_range(h, 50.0, 100.0)) ||
                            (near.bottom && (h >= 320.0 || h <= 10.0)) ||
                            (near.top && in_range(h, 140.0, 190.0) && !target_goal_visible);
  if (thesis_right) return EdgeStep::Left;
  return std::nullopt;
}

int dodge_box_obstacle_features(const WorldModel& world) {
  int count = 0;
  for (const auto& obstacle : world.visual_obstacles) {
    const league::Point p = obstacle.local;
    if (in_range(p.x_cm, kDodgeBoxMinXCm, kDodgeBoxMaxXCm) && in_range(p.y_cm, kDodgeBoxMinYCm, kDodgeBoxMaxYCm)) {
      ++count;
    }
  }
  return count;
}

// 4.2.4 / Algorithm 4.6 lines 2-20. The gap rule compares the gap's two edge headings: the side
// with the larger absolute heading is the side the gap extends to (the thesis: "towards the
// side which the gap angle is bigger").
DodgeDirection visual_dodge_direction(const WorldModel& world) {
  if (world.target_goal.visible && world.target_goal.percept.best_gap) {
    const auto& gap = *world.target_goal.percept.best_gap;
    return std::abs(gap.left_heading_deg) > std::abs(gap.right_heading_deg) ? DodgeDirection::ForwardLeft
                                                                            : DodgeDirection::ForwardRight;
  }
  const bool left_side = world.self.pose.x_cm < league::FIELD_WIDTH / 2.0;
  if (world.self.pose.y_cm > league::FIELD_LENGTH / 2.0) {
    return left_side ? DodgeDirection::ForwardRight : DodgeDirection::ForwardLeft;  // towards the centre line
  }
  return left_side ? DodgeDirection::ForwardLeft : DodgeDirection::ForwardRight;  // away from it
}

std::optional<DodgeDirection> paw_dodge_direction(const localisation::BodySensors& body) {
  if (body.paw_left && body.paw_right) return DodgeDirection::Backward;
  if (body.paw_left) return DodgeDirection::Right;
  if (body.paw_right) return DodgeDirection::Left;
  return std::nullopt;
}

bool lined_up_to_best_gap(const WorldModel& world) {
  if (!world.target_goal.visible || !world.target_goal.percept.best_gap) return false;
  const auto& gap = *world.target_goal.percept.best_gap;
  const double margin_deg = std::min(kLinedUpGapEdgeMarginDeg, gap.width_deg() / 4.0);
  return gap.width_deg() > 0.0 && gap.right_heading_deg + margin_deg <= 0.0 && gap.left_heading_deg - margin_deg >= 0.0;
}

std::optional<double> target_gap_heading_deg(const WorldModel& world) {
  if (!world.target_goal.visible) return std::nullopt;
  if (world.target_goal.percept.best_gap) return world.target_goal.percept.best_gap->centre_heading_deg();
  return world.target_goal.percept.centre_heading_deg;
}

bool obstacles_in_front_with_gap(const WorldModel& world) {
  int in_front = 0;
  double nearest_left_deg = kObstacleSectorMaxAbsHeadingDeg;
  double nearest_right_deg = -kObstacleSectorMaxAbsHeadingDeg;
  for (const auto& obstacle : world.visual_obstacles) {
    const double distance_cm = std::hypot(obstacle.local.x_cm, obstacle.local.y_cm);
    const double heading_deg = league::local_heading_deg(obstacle.local);
    if (!std::isfinite(distance_cm) || distance_cm <= 0.0 || distance_cm > kObstacleSectorMaxDistanceCm ||
        std::abs(heading_deg) > kObstacleSectorMaxAbsHeadingDeg) {
      continue;
    }
    ++in_front;
    if (heading_deg >= 0.0) nearest_left_deg = std::min(nearest_left_deg, heading_deg);
    if (heading_deg <= 0.0) nearest_right_deg = std::max(nearest_right_deg, heading_deg);
  }
  return in_front >= kObstaclesInFrontMinFeatures && nearest_left_deg - nearest_right_deg >= kGapKickMinGapDeg;
}

// Algorithms 4.8 (OFFENSIVE) and 4.9 (MIDDLE, DEFENSIVE): the choice of the action.
TimeElapsedAction select_time_elapsed_action(const WorldModel& world, TimeElapsedArgument argument) {
  switch (argument) {
    case TimeElapsedArgument::Offensive: {
      const auto gap_heading_deg = target_gap_heading_deg(world);
      if (!gap_heading_deg) return TimeElapsedAction::Release;
      if (lined_up_to_best_gap(world)) return TimeElapsedAction::HeadTap;
      if (*gap_heading_deg >= kUpennGapHeadingDeg) return TimeElapsedAction::UpennRight;
      if (*gap_heading_deg <= -kUpennGapHeadingDeg) return TimeElapsedAction::UpennLeft;
      return TimeElapsedAction::Release;
    }
    case TimeElapsedArgument::Middle:
    case TimeElapsedArgument::Defensive:
      if (world.own_goal.visible) return TimeElapsedAction::AvoidOwnGoal;
      if (obstacles_in_front_with_gap(world)) return TimeElapsedAction::GapKick;
      return argument == TimeElapsedArgument::Middle ? TimeElapsedAction::Release : TimeElapsedAction::NubotKick;
    case TimeElapsedArgument::Release: return TimeElapsedAction::Release;
  }
  return TimeElapsedAction::Release;
}

void GrabDribbler::set_grab_context(std::optional<std::uint64_t> closure_frame, double grabbing_timer_ms) {
  closure_frame_ = closure_frame;
  grabbing_timer_ms_ = grabbing_timer_ms;
}

void GrabDribbler::observe(const WorldModel& world) {
  if (world.target_goal.visible) last_target_goal_seen_frame_ = world.frame;
  const bool signal = world.game.heard && world.game.drop_in_by_own_team.has_value();
  new_ball_out_ = signal && (!last_drop_in_time_s_ || world.game.drop_in_time_s < *last_drop_in_time_s_);
  last_drop_in_time_s_ = signal ? std::optional<int>(world.game.drop_in_time_s) : std::nullopt;
}

void GrabDribbler::start_new_grab(std::uint64_t frame) {
  force_time_elapsed_action_ = false;
  force_to_target_goal_ = false;
  edge_counter_ = 0;
  dodge_counter_ = 0;
  gap_aim_counter_ = 0;
  dodge_direction_.reset();
  edge_step_.reset();
  action_.reset();
  sent_kick_.reset();
  kick_sent_frame_.reset();
  ball_free_frame_.reset();
  kick_hint_global_.reset();
  last_turn_with_ball_frame_.reset();
  slipped_ball_frames_ = 0;
  dribble_start_frame_ = frame;
  // gLastEdgeFrame is kept: "the edge behaviour will only be triggered again after 90 frames".
}

bool GrabDribbler::turned_with_ball_recently(std::uint64_t frame) const {
  return last_turn_with_ball_frame_.has_value() && frame - *last_turn_with_ball_frame_ < kTurnedWithBallRecentFrames;
}

bool GrabDribbler::target_goal_seen_recently(std::uint64_t frame) const {
  return last_target_goal_seen_frame_.has_value() && frame >= *last_target_goal_seen_frame_ &&
         frame - *last_target_goal_seen_frame_ <= kTargetGoalRecentFrames;
}

bool GrabDribbler::step_completed(const WorldModel& world) const {
  if (step_completed_input_) return *step_completed_input_;
  if (!dribble_start_frame_ || world.frame <= *dribble_start_frame_) return true;
  // A half step of the grab dribble walk ended during the last frame.
  const double half_step_ms = actuation::full_step_ms(actuation::WalkType::GrabDribble) / 2.0;
  const double now_ms = static_cast<double>(world.frame - *dribble_start_frame_) * kFrameMs;
  return std::floor(now_ms / half_step_ms) != std::floor((now_ms - kFrameMs) / half_step_ms);
}

bool GrabDribbler::frees_ball_in_time(Kick kick, std::uint64_t frame) const {
  if (!closure_frame_ || frame < *closure_frame_) return true;
  const std::uint64_t held_frames = frame + static_cast<std::uint64_t>(kick_ball_free_frame(kick)) - *closure_frame_;
  return held_frames <= static_cast<std::uint64_t>(kBallHoldingLimitFrames - kBallHoldingMarginFrames);
}

void GrabDribbler::send_kick(Kick kick, const WorldModel& world, actuation::Actuator& actuator) {
  if (actuator.kick(kick) != actuation::KickVerdict::Started) return;
  sent_kick_ = kick;
  kick_sent_frame_ = world.frame;
  ball_free_frame_ = world.frame + static_cast<std::uint64_t>(kick_ball_free_frame(kick));
  const double direction_rad = league::deg_to_rad(ers7::kick_motion(kick).direction_deg);
  kick_hint_global_ = league::local_to_global(
      world.self.pose, {-kKickHintDistanceCm * std::sin(direction_rad), kKickHintDistanceCm * std::cos(direction_rad)});
}

void GrabDribbler::dribble_walk(actuation::Actuator& actuator, const WalkCommand& walk, std::uint64_t frame) {
  actuator.walk(walk);
  if (std::abs(walk.turn_ccw_deg_s()) >= kTurnedWithBallMinDegS) last_turn_with_ball_frame_ = frame;
}

void GrabDribbler::walk_dodge(actuation::Actuator& actuator, DodgeDirection direction, std::uint64_t frame) {
  switch (direction) {
    case DodgeDirection::Backward: dribble_walk(actuator, WalkCommand::walk(-kBackwardCmS, 0.0, 0.0), frame); break;
    case DodgeDirection::Left: dribble_walk(actuator, WalkCommand::grab_dribble(0.0, kDodgeSideCmS, 0.0), frame); break;
    case DodgeDirection::Right:
      dribble_walk(actuator, WalkCommand::grab_dribble(0.0, -kDodgeSideCmS, 0.0), frame);
      break;
    case DodgeDirection::ForwardLeft:
      dribble_walk(actuator, WalkCommand::grab_dribble(kDodgeForwardCmS, kDodgeSideCmS, 0.0), frame);
      break;
    case DodgeDirection::ForwardRight:
      dribble_walk(actuator, WalkCommand::grab_dribble(kDodgeForwardCmS, -kDodgeSideCmS, 0.0), frame);
      break;
  }
}

// 4.2.5: backward, side step or diagonal walks only, never a turn.
void GrabDribbler::walk_edge(actuation::Actuator& actuator, EdgeStep step, std::uint64_t frame) {
  switch (step) {
    case EdgeStep::Back: dribble_walk(actuator, WalkCommand::walk(-kBackwardCmS, 0.0, 0.0), frame); break;
    case EdgeStep::Left: dribble_walk(actuator, WalkCommand::grab_dribble(0.0, kEdgeSideCmS, 0.0), frame); break;
    case EdgeStep::Right: dribble_walk(actuator, WalkCommand::grab_dribble(0.0, -kEdgeSideCmS, 0.0), frame); break;
    case EdgeStep::DiagonalLeft:
      dribble_walk(actuator, WalkCommand::grab_dribble(kEdgeDiagonalForwardCmS, kEdgeSideCmS, 0.0), frame);
      break;
    case EdgeStep::DiagonalRight:
      dribble_walk(actuator, WalkCommand::grab_dribble(kEdgeDiagonalForwardCmS, -kEdgeSideCmS, 0.0), frame);
      break;
  }
}

// The head as Algorithm 3.2 left it: over the ball, mouth open.
void GrabDribbler::hold_ball_head(actuation::Actuator& actuator) {
  actuator.head_joints(kGrabbedHead.tilt_deg, kGrabbedHead.pan_deg, kGrabbedHead.crane_deg);
  actuator.open_mouth();
}

// Algorithm 4.7 PerformEdge.
bool GrabDribbler::perform_edge(const WorldModel& world, actuation::Actuator& actuator) {
  if (edge_counter_ > 0) {
    --edge_counter_;
    last_edge_frame_ = world.frame;
    walk_edge(actuator, *edge_step_, world.frame);
    return true;
  }
  if (last_edge_frame_ && world.frame - *last_edge_frame_ < kEdgeRetriggerFrames) return false;
  const auto step = edge_step_criteria(world.self.pose, world.target_goal.visible);
  if (!step) return false;
  edge_counter_ = kEdgeFrames;
  last_edge_frame_ = world.frame;
  edge_step_ = step;
  walk_edge(actuator, *step, world.frame);
  return true;
}

// Algorithm 4.5 PerformDodge.
bool GrabDribbler::perform_dodge(const WorldModel& world, actuation::Actuator& actuator, bool lined_up) {
  if (dodge_counter_ > 0) {
    --dodge_counter_;
    walk_dodge(actuator, *dodge_direction_, world.frame);
    return true;
  }
  if (const auto paw = paw_dodge_direction(world.body)) {
    dodge_direction_ = *paw;
    dodge_counter_ = kDodgeFrames;
    walk_dodge(actuator, *paw, world.frame);
    return true;
  }
  return perform_dodge_continue(world, actuator, lined_up);
}

// Algorithm 4.6 PerformDodge-Continue.
bool GrabDribbler::perform_dodge_continue(const WorldModel& world, actuation::Actuator& actuator, bool lined_up) {
  if (lined_up && dodge_box_obstacle_features(world) > kDodgeObstacleFeatureThreshold) {
    dodge_direction_ = visual_dodge_direction(world);
    dodge_counter_ = kDodgeFrames;
    walk_dodge(actuator, *dodge_direction_, world.frame);
    return true;
  }
  return false;
}

// Algorithms 4.8 and 4.9 PerformTimeElapsedAction.
bool GrabDribbler::perform_time_elapsed_action(const WorldModel& world, actuation::Actuator& actuator,
                                               std::optional<TimeElapsedArgument> argument) {
  if (action_) {
    // "Continue doing the same action until it finishes"; the reset of the grab status is done
    // by the entry point once the ball is free.
    if (sent_kick_) {
      // The motion owns the ball. A release lets the robot walk on after it (4.2.7).
      if (*sent_kick_ == Kick::Release)
        dribble_walk(actuator, WalkCommand::grab_dribble(kDribbleForwardCmS, 0, 0), world.frame);
      return true;
    }
    if (*action_ == TimeElapsedAction::AvoidOwnGoal &&
        world.frame - action_start_frame_ < static_cast<std::uint64_t>(kAvoidOwnGoalFrames)) {
      dribble_walk(
          actuator,
          WalkCommand::grab_dribble(0.0, 0.0, avoid_own_goal_turn_sign_ * kAvoidOwnGoalTurnDegS, actuation::kAllSpeeds),
          world.frame);
      return true;
    }
    send_kick(kick_of(*action_).value_or(Kick::Release), world, actuator);
    return true;
  }
  TimeElapsedAction action = select_time_elapsed_action(world, argument.value_or(TimeElapsedArgument::Release));
  const auto kick = kick_of(action);
  // The 3 s rule: a kick that would let the ball go too late becomes the release, which lets it
  // go soonest.
  if (kick && !frees_ball_in_time(*kick, world.frame)) action = TimeElapsedAction::Release;
  action_ = action;
  action_start_frame_ = world.frame;
  if (action == TimeElapsedAction::AvoidOwnGoal) {
    // Turn away from the own goal: clockwise when it is on the left.
    avoid_own_goal_turn_sign_ = world.own_goal.percept.centre_heading_deg > 0.0 ? -1.0 : 1.0;
    dribble_walk(
        actuator,
        WalkCommand::grab_dribble(0.0, 0.0, avoid_own_goal_turn_sign_ * kAvoidOwnGoalTurnDegS, actuation::kAllSpeeds),
        world.frame);
    return true;
  }
  send_kick(kick_of(action).value_or(Kick::Release), world, actuator);
  return true;
}

// Algorithm 4.1 PerformToTargetGoal.
bool GrabDribbler::perform_to_target_goal(const WorldModel& world, actuation::Actuator& actuator) {
  if (edge_counter_ > 0 && perform_edge(world, actuator)) return true;
  if (dodge_counter_ > 0 && perform_dodge(world, actuator, true)) return true;
  if (force_time_elapsed_action_) return perform_time_elapsed_action(world, actuator);
  if (grabbing_timer_ms_ >= MIN_TIME_TO_DRIBBLE_MS && !turned_with_ball_recently(world.frame)) {
    force_time_elapsed_action_ = true;
    return perform_time_elapsed_action(world, actuator, TimeElapsedArgument::Offensive);
  }
  if (grabbing_timer_ms_ >= MAX_TIME_TO_DRIBBLE_MS) {
    force_time_elapsed_action_ = true;
    return perform_time_elapsed_action(world, actuator, TimeElapsedArgument::Release);
  }
  if (perform_edge(world, actuator)) return true;
  return perform_to_target_goal_continue(world, actuator);
}

// Algorithm 4.2 PerformToTargetGoal-Continue.
bool GrabDribbler::perform_to_target_goal_continue(const WorldModel& world, actuation::Actuator& actuator) {
  if (world.target_goal.visible) {
    const bool lined_up = lined_up_to_best_gap(world);
    if (lined_up) ++gap_aim_counter_;
    const double gap_heading_deg = target_gap_heading_deg(world).value_or(0.0);
    if (lined_up && gap_aim_counter_ >= MIN_GAP_AIM && step_completed(world)) {
      force_time_elapsed_action_ = true;
      return perform_time_elapsed_action(world, actuator, TimeElapsedArgument::Offensive);
    }
    // A robot that lines up by turning on the spot has no forward move to dodge with.
    if (options_.line_up == LineUp::Dribble &&
        perform_dodge(world, actuator, std::abs(gap_heading_deg) <= kDodgeLinedUpMaxAbsHeadingDeg)) {
      return true;
    }
    dribble_walk(actuator, line_up_walk(gap_heading_deg), world.frame);
    return true;
  }
  if (options_.line_up == LineUp::Dribble && target_goal_seen_recently(world.frame)) {
    if (perform_dodge(world, actuator, true)) return true;
    dribble_walk(actuator, WalkCommand::grab_dribble(kDribbleForwardCmS, 0.0, 0.0), world.frame);
    return true;
  }
  const double goal_heading_deg =
      league::relative_heading_deg(world.self.pose, {league::TARGET_GOAL_X, league::TARGET_GOAL_Y});
  dribble_walk(actuator, WalkCommand::grab_dribble(0.0, 0.0, clamp_turn_step(goal_heading_deg)), world.frame);
  return true;
}

// Algorithm 4.3 PerformToDAD.
bool GrabDribbler::perform_to_dad(const WorldModel& world, actuation::Actuator& actuator, double dad_deg) {
  if (edge_counter_ > 0 && perform_edge(world, actuator)) return true;
  if (dodge_counter_ > 0 && perform_dodge(world, actuator, true)) return true;
  if (force_time_elapsed_action_) return perform_time_elapsed_action(world, actuator);
  if (force_to_target_goal_) return perform_to_target_goal(world, actuator);
  if (!force_time_elapsed_action_ && world.target_goal.visible &&
      world.self.pose.y_cm > league::FIELD_LENGTH * kToTargetGoalMinYFraction) {
    force_to_target_goal_ = true;
    return perform_to_target_goal(world, actuator);
  }
  if (grabbing_timer_ms_ >= MAX_TIME_TO_DRIBBLE_MS) {
    force_time_elapsed_action_ = true;
    return perform_time_elapsed_action(world, actuator, TimeElapsedArgument::Release);
  }
  if (perform_edge(world, actuator)) return true;
  return perform_to_dad_continue(world, actuator, dad_deg);
}

// Algorithm 4.4 PerformToDAD-Continue.
bool GrabDribbler::perform_to_dad_continue(const WorldModel& world, actuation::Actuator& actuator, double dad_deg) {
  const double turn_ccw_deg = league::normaliseAngle_180(dad_deg - world.self.pose.heading_deg);
  if (std::abs(turn_ccw_deg) <= kDadLinedUpMaxAbsTurnDeg) {
    if (perform_dodge(world, actuator, true)) return true;
    if (grabbing_timer_ms_ >= MIN_TIME_TO_DRIBBLE_MS) {
      force_time_elapsed_action_ = true;
      return perform_time_elapsed_action(world, actuator,
                                         world.self.pose.y_cm < league::FIELD_LENGTH * kDefensiveMaxYFraction
                                             ? TimeElapsedArgument::Defensive
                                             : TimeElapsedArgument::Middle);
    }
  }
  dribble_walk(actuator, dribble_towards(turn_ccw_deg), world.frame);
  return true;
}

DribbleStatus GrabDribbler::run(const WorldModel& world, Grabber& grabber, BallTracker& tracker,
                                actuation::Actuator& actuator, const DribbleInput& input,
                                std::optional<double> dad_deg) {
  observe(world);
  if (!grabber.is_grabbed()) return DribbleStatus::NotGrabbed;
  if (grabber.grab_start_frame() != current_grab_start_frame_ || !dribble_start_frame_) {
    current_grab_start_frame_ = grabber.grab_start_frame();
    start_new_grab(world.frame);
  }
  set_grab_context(grabber.closure_frame(), grabber.grabbing_timer_ms(world.frame));

  if (ball_free_frame_ && world.frame >= *ball_free_frame_) {
    // The action has let the ball go: "reset the grab status to not grabbed" (4.3.5), and the
    // tracker follows the kicked ball (2.2.8 follow hint, ball hint where it was sent).
    if (kick_hint_global_) tracker.set_ball_hint(*kick_hint_global_, world.frame);
    tracker.set_action_hint(ActionHint::Follow, world.frame);
    grabber.release();
    current_grab_start_frame_.reset();
    dribble_start_frame_.reset();
    return DribbleStatus::BallReleased;
  }

  if (new_ball_out_) {
    // The ball went out: the referee takes it to the throw-in point, and the tracker finds it
    // there by the signal (2.2.9).
    grabber.release();
    current_grab_start_frame_.reset();
    dribble_start_frame_.reset();
    return DribbleStatus::BallOut;
  }

  // A ball in view away from the chin has slipped out; after a grab turn it is behind or beside
  // the robot, so the tracker spins for it (2.2.8 spin hint).
  const bool slipped_in_view = world.ball.visible && !sent_kick_ &&
                               neck_relative(world.ball.last_visual.local).distance_cm >= kSlippedBallMinDistanceCm;
  slipped_ball_frames_ = slipped_in_view ? slipped_ball_frames_ + 1 : 0;
  if (slipped_ball_frames_ >= kSlippedBallFrames) {
    if (turned_with_ball_recently(world.frame)) tracker.set_action_hint(ActionHint::Spin, world.frame);
    slipped_ball_frames_ = 0;
    grabber.release();
    current_grab_start_frame_.reset();
    dribble_start_frame_.reset();
    return DribbleStatus::BallSlipped;
  }

  hold_ball_head(actuator);
  if (!sent_kick_ && !frees_ball_in_time(Kick::Release, world.frame + 1)) {
    // The 3 s guard: an edge step, a dodge or a grab turn of AVOID_OWN_GOAL still running
    // would otherwise keep the ball past the rule; a release next frame would be too late.
    ++holding_guard_releases_;
    force_time_elapsed_action_ = true;
    action_ = TimeElapsedAction::Release;
    action_start_frame_ = world.frame;
    send_kick(Kick::Release, world, actuator);
  } else {
    step_completed_input_ = input.step_completed;
    if (dad_deg) {
      perform_to_dad(world, actuator, *dad_deg);
    } else {
      perform_to_target_goal(world, actuator);
    }
  }
  return action_ ? DribbleStatus::ActionRunning : DribbleStatus::Dribbling;
}

DribbleStatus GrabDribbler::dribble_to_target_goal(const WorldModel& world, Grabber& grabber, BallTracker& tracker,
                                                   actuation::Actuator& actuator, const DribbleInput& input) {
  return run(world, grabber, tracker, actuator, input, std::nullopt);
}

DribbleStatus GrabDribbler::dribble_to_dad(const WorldModel& world, Grabber& grabber, BallTracker& tracker,
                                           actuation::Actuator& actuator, double dad_deg, const DribbleInput& input) {
  return run(world, grabber, tracker, actuator, input, dad_deg);
}

}  // namespace fourlegs::skill
