#include <fourlegs/skill/grab.hpp>

#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/frame_clock.hpp>

#include <algorithm>
#include <cmath>

namespace fourlegs::skill {

namespace {

using localisation::WorldModel;

bool within(std::optional<std::uint64_t> since, std::uint64_t frame, int frames) {
  return since.has_value() && frame >= *since && frame - *since < static_cast<std::uint64_t>(frames);
}

void set_head(actuation::Actuator& actuator, const GrabHeadPose& pose) {
  actuator.head_joints(pose.tilt_deg, pose.pan_deg, pose.crane_deg);
}

}  // namespace

NeckBall neck_relative(league::Point robot_local) {
  NeckBall ball;
  ball.x_cm = robot_local.x_cm;
  ball.y_cm = robot_local.y_cm - ers7::kNeckBaseForwardOfCentreCm;
  ball.distance_cm = std::hypot(ball.x_cm, ball.y_cm);
  ball.heading_deg = league::rad_to_deg(std::atan2(-ball.x_cm, ball.y_cm));
  return ball;
}

NeckBall grab_ball_position(const WorldModel& world) {
  return neck_relative(world.ball.visible ? world.ball.last_visual.local : world.ball.local);
}

std::string_view grab_status_name(GrabStatus status) {
  switch (status) {
    case GrabStatus::Executing: return "executing";
    case GrabStatus::Success: return "success";
    case GrabStatus::Failed: return "failed";
  }
  return "?";
}

std::string_view approach_phase_name(ApproachPhase phase) {
  switch (phase) {
    case ApproachPhase::TrackAndFindBall: return "PerformTrackAndFindBall";
    case ApproachPhase::WalkTowardsBall: return "walk towards the ball";
    case ApproachPhase::SideStep: return "side step";
    case ApproachPhase::TurnToLineUp: return "turn to line up";
  }
  return "?";
}

// 3.2.7 Grabbing Criteria.
GrabCriteria grabbing_criteria(const WorldModel& world, bool recently_made_big_turn) {
  if (!world.ball.visible || recently_made_big_turn) return GrabCriteria::None;
  const NeckBall ball = neck_relative(world.ball.last_visual.local);
  if (!std::isfinite(ball.distance_cm) || ball.distance_cm > GRAB_DIST) return GrabCriteria::None;
  if (std::abs(ball.x_cm) <= kGrabLinedUpMaxAbsXCm && ball.y_cm < kGrabLinedUpMaxYCm) return GrabCriteria::LinedUp;
  if (!world.ball.weighted_valid) return GrabCriteria::None;
  const double weighted_heading_deg = neck_relative(world.ball.weighted_local).heading_deg;
  if (std::abs(ball.heading_deg) <= kGrabMaxAbsHeadingDeg &&
      std::abs(weighted_heading_deg) <= kGrabMaxAbsWeightedHeadingDeg &&
      std::abs(ball.heading_deg - weighted_heading_deg) <= kGrabMaxAbsHeadingDifferenceDeg) {
    return GrabCriteria::Heading;
  }
  return GrabCriteria::None;
}

void Grabber::observe_turn(const WorldModel& world) {
  if (std::abs(world.body.odometry_turn_ccw_deg) >= kBigTurnDegPerFrame) last_big_turn_frame_ = world.frame;
}

bool Grabber::recently_made_big_turn(std::uint64_t frame) const {
  return within(last_big_turn_frame_, frame, kBigTurnRecentFrames);
}

double Grabber::grabbing_timer_ms(std::uint64_t frame) const {
  if (!grab_start_frame_ || frame < *grab_start_frame_) return 0.0;
  return league::frames_to_ms(static_cast<double>(frame - *grab_start_frame_));
}

void Grabber::release() {
  is_grabbed_ = false;
  grabbing_counter_ = 0;
  grab_start_frame_.reset();
  closure_frame_.reset();
}

// Algorithm 3.1 PerformGrab.
GrabStatus Grabber::perform_grab(const WorldModel& world, BallTracker& tracker, actuation::Actuator& actuator) {
  observe_turn(world);
  if (is_grabbed_) return GrabStatus::Success;  // "continue what we were doing": grab dribbling
  // A kick motion owns the head and the ball until it ends; no new grab meanwhile.
  const bool kick_running = actuator.kick_busy();
  if (!kick_running &&
      (grabbing_counter_ > 0 || grabbing_criteria(world, recently_made_big_turn(world.frame)) != GrabCriteria::None)) {
    if (grab_ball(world, actuator) == GrabStatus::Failed) return GrabStatus::Failed;
  } else {
    approach_ball(world, tracker, actuator);
  }
  return is_grabbed_ ? GrabStatus::Success : GrabStatus::Executing;
}

// Algorithm 3.2 GrabBall.
GrabStatus Grabber::grab_ball(const WorldModel& world, actuation::Actuator& actuator) {
  ++grabbing_counter_;
  if (grabbing_counter_ == 1) grab_start_frame_ = world.frame;
  if (grabbing_counter_ == GRAB_FORWARD_TIME) closure_frame_ = world.frame;
  actuator.walk(actuation::WalkCommand::grab_dribble(kGrabWalkForwardCmS, 0.0, 0.0));
  if (grabbing_counter_ < GRAB_FORWARD_TIME) {
    set_head(actuator, kGrabForwardHead);
    actuator.close_mouth();
  } else if (grabbing_counter_ < GRAB_CHECK_TIME) {
    set_head(actuator, kGrabSlideHead);
    actuator.close_mouth();
  } else if (grabbing_counter_ < GRAB_COMPLETE_TIME) {
    set_head(actuator, kGrabCheckHead);
    actuator.open_mouth();
    if (world.ball.visible) {
      // A ball still in view is not under the chin. The counter restarts, so the next
      // PerformGrab does not carry on with a failed grab.
      grabbing_counter_ = 0;
      grab_start_frame_.reset();
      closure_frame_.reset();
      return GrabStatus::Failed;
    }
  } else {
    set_head(actuator, kGrabbedHead);
    actuator.open_mouth();
    is_grabbed_ = true;
    grabbing_counter_ = 0;
    return GrabStatus::Success;
  }
  return GrabStatus::Executing;
}

// Algorithm 3.3 ApproachBall.
ApproachPhase Grabber::approach_ball(const WorldModel& world, BallTracker& tracker, actuation::Actuator& actuator) {
  const NeckBall ball = grab_ball_position(world);
  const double ball_d = ball.distance_cm;
  if (ball_d < CLOSE_DISTANCE && world.ball.lost_frames < LOST_BALL_GPS) last_close_frame_ = world.frame;

  if (within(last_close_frame_, world.frame, kApproachHysteresisFrames)) {
    if (ball_d < REALLY_CLOSE_DISTANCE) last_really_close_frame_ = world.frame;
    ApproachPhase phase;
    actuation::WalkCommand walk;
    if (within(last_really_close_frame_, world.frame, kApproachHysteresisFrames)) {
      if (std::abs(ball.x_cm) < kSideStepMaxAbsXCm) {
        // 3.2.2: a side step keeps the robot lined up with its attack direction.
        phase = ApproachPhase::SideStep;
        walk = actuation::WalkCommand::short_step(kSideStepForwardStepCm, -ball.x_cm * kSideStepStepPerCm, 0.0,
                                                  actuation::kAllStepSizes);
      } else {
        phase = ApproachPhase::TurnToLineUp;
        walk = actuation::WalkCommand::short_step(0.0, 0.0, ball.heading_deg, actuation::kAllStepSizes);
      }
    } else {
      phase = ApproachPhase::WalkTowardsBall;
      walk = actuation::WalkCommand::walk(kApproachCloseForwardCmS, 0.0, ball.heading_deg);
    }
    TrackOptions options;
    options.head_forward = true;  // 3.2.4
    const TrackResult track = tracker.perform_track_and_find_ball(world, actuator, options);
    if (!track.body_controlled) actuator.walk(walk);
    return phase;
  }
  const TrackResult track = tracker.perform_track_and_find_ball(world, actuator);
  // The far phase only names PerformTrackAndFindBall; a robot that is to grab the ball also
  // walks to it while the tracker leaves the body free.
  if (!track.body_controlled && (world.ball.visible || world.ball.gps_valid)) {
    const league::Point local = world.ball.visible ? world.ball.last_visual.local : world.ball.local;
    const double heading_deg = league::local_heading_deg(local);
    const double forward_cm_s =
        std::abs(heading_deg) > kApproachSlowTurnHeadingDeg ? kApproachForwardCmS / 2.0 : kApproachForwardCmS;
    actuator.walk(actuation::WalkCommand::walk(forward_cm_s, 0.0, heading_deg));
  }
  return ApproachPhase::TrackAndFindBall;
}

}  // namespace fourlegs::skill
