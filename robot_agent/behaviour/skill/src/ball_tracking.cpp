#include <fourlegs/skill/ball_tracking.hpp>

#include <fourlegs/ers7/camera_model.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frame_clock.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/throw_in.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace fourlegs::skill {

namespace {

using localisation::WorldModel;

// The robot-local frame as a "world" for the camera model: the body at the origin facing +y,
// so world +x is the robot's right.
constexpr league::Pose kBodyAtOrigin{0.0, 0.0, 90.0};
constexpr double kFrameS = league::kFrameSeconds;

league::Point ball_local_for_search(const WorldModel& world) {
  return world.ball.gps_valid ? world.ball.local : world.ball.last_visual_local;
}

}  // namespace

std::string_view reacquiring_direction_name(ReacquiringDirection direction) {
  switch (direction) {
    case ReacquiringDirection::TopLeft: return "top left";
    case ReacquiringDirection::TopRight: return "top right";
    case ReacquiringDirection::BottomLeft: return "bottom left";
    case ReacquiringDirection::BottomRight: return "bottom right";
  }
  return "?";
}

std::string_view find_action_name(FindAction action) {
  switch (action) {
    case FindAction::TrackVisualBall: return "trackVisualBall";
    case FindAction::ActionHintSpin: return "findByActionHint(spin)";
    case FindAction::ActionHintFollow: return "findByActionHint(follow)";
    case FindAction::ActionHintScan: return "findByActionHint(scan)";
    case FindAction::LastVisual: return "findByLastVisual";
    case FindAction::BallHint: return "findByBallHint";
    case FindAction::BallOutSignal: return "findByBallOutSignal";
    case FindAction::LookingDown: return "findByLookingDown";
    case FindAction::WeightedVisualBall: return "findByWeightedVisualBall";
    case FindAction::Gps: return "findByGps";
    case FindAction::ScanBackingOff: return "findByScanBackingOff";
    case FindAction::Scan: return "findByScan";
    case FindAction::WirelessBall: return "findByWirelessBall";
    case FindAction::Spin: return "findBySpin";
  }
  return "?";
}

// Algorithm 2.1 CalculateReacquiringDirection. The thesis rotates the robot's vertical by
// tilt, pan and crane into the camera and compares it, and the horizon's direction, with the
// vector from the image centre to the ball. Here the camera model does the rotation: the world's
// up, expressed in camera axes (x right, y down), is the image's vertical.
ReacquiringDirection calculate_reacquiring_direction(const ers7::HeadJoints& head, const perception::Horizon& horizon,
                                                     perception::ImagePoint ball_image) {
  const ers7::CameraPose camera = ers7::camera_pose_from_head(kBodyAtOrigin, head);
  const Eigen::Vector3d up_in_camera = camera.world_from_camera.transpose() * Eigen::Vector3d(0.0, 0.0, 1.0);
  Eigen::Vector2d vertical_rel_image(up_in_camera.x(), up_in_camera.y());
  if (vertical_rel_image.norm() < 1e-9) vertical_rel_image = {0.0, -1.0};  // looking straight down
  vertical_rel_image.normalize();

  Eigen::Vector2d horizontal_rel_image;
  if (horizon.valid && std::isfinite(horizon.left.x_px) && std::isfinite(horizon.right.x_px) &&
      std::isfinite(horizon.left.y_px) && std::isfinite(horizon.right.y_px) &&
      std::hypot(horizon.right.x_px - horizon.left.x_px, horizon.right.y_px - horizon.left.y_px) > 1e-9) {
    horizontal_rel_image = {horizon.right.x_px - horizon.left.x_px, horizon.right.y_px - horizon.left.y_px};
  } else {
    // The image's right is the vertical turned 90 degrees clockwise on screen (y down).
    horizontal_rel_image = {-vertical_rel_image.y(), vertical_rel_image.x()};
  }
  horizontal_rel_image.normalize();

  const ers7::CameraIntrinsics k = ers7::ers7_intrinsics();
  Eigen::Vector2d ball_rel_image(ball_image.x_px - k.cx_px, ball_image.y_px - k.cy_px);
  if (ball_rel_image.norm() < 1e-9) ball_rel_image = vertical_rel_image;  // dead centre: call it top
  ball_rel_image.normalize();

  const double vertical_angle_deg =
      league::rad_to_deg(std::acos(std::clamp(vertical_rel_image.dot(ball_rel_image), -1.0, 1.0)));
  const double horizontal_angle_deg =
      league::rad_to_deg(std::acos(std::clamp(horizontal_rel_image.dot(ball_rel_image), -1.0, 1.0)));
  if (vertical_angle_deg <= 90.0) {
    return horizontal_angle_deg <= 90.0 ? ReacquiringDirection::TopRight : ReacquiringDirection::TopLeft;
  }
  return horizontal_angle_deg <= 90.0 ? ReacquiringDirection::BottomRight : ReacquiringDirection::BottomLeft;
}

std::optional<league::Point> project_ball_top_to_ground(const perception::BallPercept& ball,
                                                        const ers7::HeadJoints& head) {
  if (!std::isfinite(ball.centre.x_px) || !std::isfinite(ball.centre.y_px) || !std::isfinite(ball.radius_px)) {
    return std::nullopt;
  }
  const ers7::CameraPose camera = ers7::camera_pose_from_head(kBodyAtOrigin, head);
  const Eigen::Vector2d top(ball.centre.x_px, ball.centre.y_px - ball.radius_px);  // image y runs down
  const auto ground = ers7::intersect_plane(ers7::ers7_intrinsics(), camera, top, 0.0);
  if (!ground) return std::nullopt;
  return league::Point{ground->x(), ground->y()};
}

league::Point half_velocity_adjustment(league::Point look_at_local, league::Point velocity_local_cm_s) {
  if (!league::is_finite(velocity_local_cm_s)) return look_at_local;
  return {look_at_local.x_cm + velocity_local_cm_s.x_cm * kFrameS,
          look_at_local.y_cm + velocity_local_cm_s.y_cm * kFrameS};
}

league::Point clip_look_at_heading(league::Point look_at_local, double max_abs_heading_deg) {
  const double lateral_cm = look_at_local.x_cm;
  const double forward_cm = look_at_local.y_cm - ers7::kNeckBaseForwardOfCentreCm;
  const double range_cm = std::hypot(lateral_cm, forward_cm);
  if (range_cm < 1e-9) return look_at_local;
  const double heading_deg = league::rad_to_deg(std::atan2(-lateral_cm, forward_cm));  // positive left
  if (std::abs(heading_deg) <= max_abs_heading_deg) return look_at_local;
  const double clipped_rad = league::deg_to_rad(std::copysign(max_abs_heading_deg, heading_deg));
  return {-range_cm * std::sin(clipped_rad), ers7::kNeckBaseForwardOfCentreCm + range_cm * std::cos(clipped_rad)};
}

// 2.2.5 "No Green" back off: the ball not seen, the head within 45 degrees of straight ahead,
// and no green in the image.
bool no_green_back_off(const WorldModel& world) {
  return !world.ball.visible && std::abs(world.body.head.pan_deg) <= kNoGreenMaxAbsPanDeg &&
         world.green_feature_count <= kNoGreenMaxGreenFeatures;
}

bool ball_out_signal_received(const WorldModel& world) {
  return world.game.heard && world.game.drop_in_by_own_team.has_value() &&
         world.game.drop_in_time_s <= kBallOutSignalValidS;
}

// 2.2.9: the ball left where it was last known; the throw-in rule, applied in the kicker's
// team frame, gives the point. The opponent's frame is this one turned by 180 degrees about
// the centre (reference-facts), the same map as world <-> red.
std::optional<league::Point> likely_throw_in_point(const WorldModel& world) {
  if (!ball_out_signal_received(world)) return std::nullopt;
  const league::Point exit = world.ball.gps_valid ? world.ball.global : world.ball.visual_global;
  if (!league::is_finite(exit)) return std::nullopt;
  if (*world.game.drop_in_by_own_team) return league::throw_in_point_in_kicker_frame(exit);
  const league::Point in_kicker = league::world_to_team(exit, league::Team::Red);
  return league::team_to_world(league::throw_in_point_in_kicker_frame(in_kicker), league::Team::Red);
}

ers7::HeadJoints lean_head_forward(const ers7::HeadJoints& joints) {
  ers7::HeadJoints leaned = joints;
  const double lean_deg = std::min(kHeadForwardLeanDeg, joints.tilt_deg - ers7::kTiltRangeDeg.min_deg);
  leaned.tilt_deg = joints.tilt_deg - lean_deg;
  leaned.crane_deg = std::min(joints.crane_deg + lean_deg, ers7::kCraneRangeDeg.max_deg);
  return leaned;
}

void BallTracker::set_ball_hint(league::Point global, std::uint64_t frame) {
  if (!league::is_finite(global)) return;
  ball_hint_global_ = global;
  ball_hint_frame_ = frame;
}

void BallTracker::set_action_hint(ActionHint hint, std::uint64_t frame) {
  pending_hint_ = hint;
  pending_hint_frame_ = frame;
}

// 2.2.7's three criteria; the third (lost for more than 3 but at most 10 frames) is the window
// LAST_VISUAL <= lostBallFrame < LOST_BALL_HINT.
bool BallTracker::ball_hint_valid(const WorldModel& world) const {
  return ball_hint_global_.has_value() && world.frame >= ball_hint_frame_ &&
         world.frame - ball_hint_frame_ <= static_cast<std::uint64_t>(kHintValidFrames) &&
         world.ball.lost_frames >= LAST_VISUAL && world.ball.lost_frames < LOST_BALL_HINT;
}

bool BallTracker::action_hint_startable(const WorldModel& world) const {
  return pending_hint_ != ActionHint::None && world.frame >= pending_hint_frame_ &&
         world.frame - pending_hint_frame_ <= static_cast<std::uint64_t>(kHintValidFrames);
}

BallTracker::VisualTrackPoint BallTracker::visual_track_point(const WorldModel& world, bool spinning,
                                                              bool heading_clip) {
  VisualTrackPoint point;
  // 2.2.1: the ground projection of the ball's top; the ball's own ground point only when the
  // ray misses the ground (the top above the horizon: a ball in the air or a bad fit).
  const auto projected = project_ball_top_to_ground(world.ball.last_visual, world.body.head);
  point.look_at_local = projected ? *projected : world.ball.last_visual.local;
  // 2.2.2: the half velocity adjustment, once the filter has a velocity.
  if (world.ball.gps_valid) {
    point.look_at_local = half_velocity_adjustment(point.look_at_local, world.ball.velocity_local_cm_s);
  }
  // 2.2.6: clip while spinning.
  if (spinning && heading_clip) {
    const league::Point clipped = clip_look_at_heading(point.look_at_local);
    point.heading_clipped = !(clipped == point.look_at_local);
    point.look_at_local = clipped;
  }
  return point;
}

TrackResult BallTracker::look_at_point(actuation::Actuator& actuator, league::Point local, const TrackOptions& options,
                                       bool clip, FindAction action) {
  TrackResult result;
  result.action = action;
  if (clip && options.heading_clip) {
    const league::Point clipped = clip_look_at_heading(local);
    result.heading_clipped = !(clipped == local);
    local = clipped;
  }
  result.look_at_local = local;
  if (options.head_forward) {
    const ers7::HeadJoints joints = lean_head_forward(ers7::look_at_ground(local));
    actuator.head_joints(joints.tilt_deg, joints.pan_deg, joints.crane_deg);
  } else {
    actuator.look_at_robot_local(local);
  }
  return result;
}

TrackResult BallTracker::track_visual_ball(const WorldModel& world, actuation::Actuator& actuator,
                                           const TrackOptions& options, bool spinning) {
  const VisualTrackPoint point = visual_track_point(world, spinning, options.heading_clip);
  TrackOptions no_second_clip = options;
  no_second_clip.heading_clip = false;
  TrackResult result = look_at_point(actuator, point.look_at_local, no_second_clip, false, FindAction::TrackVisualBall);
  result.heading_clipped = point.heading_clipped;
  return result;
}

void BallTracker::scan_head(actuation::Actuator& actuator) {
  scan_pan_deg_ += scan_direction_ * kScanPanStepDegPerFrame;
  if (std::abs(scan_pan_deg_) >= kScanPanLimitDeg) {
    scan_pan_deg_ = std::copysign(kScanPanLimitDeg, scan_pan_deg_);
    scan_direction_ = -scan_direction_;
    scan_low_row_ = !scan_low_row_;
  }
  actuator.head_joints(scan_low_row_ ? kScanLowTiltDeg : kScanHighTiltDeg, scan_pan_deg_, kScanCraneDeg);
}

// 2.2.8: the running action hint replaces the normal routine until the ball is seen. The follow
// and scan hints end where the normal routine would leave its head-only search
// (LOST_BALL_SCAN); the spin hint after one full turn, when Algorithm 2.2 line 22 keeps the
// robot spinning rather than going back to a scan.
TrackResult BallTracker::find_by_action_hint(const WorldModel& world, actuation::Actuator& actuator,
                                             const TrackOptions& options) {
  TrackResult result;
  switch (running_hint_) {
    case ActionHint::Spin:
      if (options.head_only) {
        scan_head(actuator);
      } else {
        result = find_by_spin(world, actuator, options);
      }
      result.action = FindAction::ActionHintSpin;
      return result;
    case ActionHint::Follow: {
      const bool first_phase = world.frame - running_hint_start_frame_ < static_cast<std::uint64_t>(kFollowLookFrames);
      if (first_phase) {
        result = look_at_point(actuator, ball_local_for_search(world), options, false, FindAction::ActionHintFollow);
      } else {
        scan_head(actuator);
        result.action = FindAction::ActionHintFollow;
      }
      if (!options.head_only) {
        actuator.walk(actuation::WalkCommand::walk(kFollowForwardCmS, 0.0, 0.0));
        result.body_controlled = true;
      }
      return result;
    }
    case ActionHint::Scan:
      scan_head(actuator);
      result.action = FindAction::ActionHintScan;
      return result;
    case ActionHint::None: break;
  }
  return result;
}

// 2.2.4 step 1 with Algorithm 2.1: look at the last visual ball, pushed further each lost frame
// towards the side of the image it was leaving.
TrackResult BallTracker::find_by_last_visual(const WorldModel& world, actuation::Actuator& actuator,
                                             const TrackOptions& options) {
  TrackResult result;
  result.action = FindAction::LastVisual;
  const league::Point local = world.ball.last_visual_local;
  result.look_at_local = local;
  ers7::HeadJoints joints = ers7::look_at_ground(local);
  if (options.head_forward) joints = lean_head_forward(joints);
  if (reacquiring_) {
    const double steps = static_cast<double>(world.ball.lost_frames);
    const bool left =
        *reacquiring_ == ReacquiringDirection::TopLeft || *reacquiring_ == ReacquiringDirection::BottomLeft;
    const bool top = *reacquiring_ == ReacquiringDirection::TopLeft || *reacquiring_ == ReacquiringDirection::TopRight;
    joints.pan_deg += (left ? 1.0 : -1.0) * kReacquirePanStepDeg * steps;  // pan positive = left
    joints.crane_deg += (top ? 1.0 : -1.0) * kReacquireCraneStepDeg * steps;
  }
  actuator.head_joints(joints.tilt_deg, joints.pan_deg, joints.crane_deg);
  return result;
}

// 2.2.7: the hint when valid; without one the 4..10-frame window falls through to the moves of
// Algorithm 2.2 lines 12-19 (with LOST_BALL_HINT = LOST_BALL_GPS their own branch is empty).
TrackResult BallTracker::find_by_ball_hint(const WorldModel& world, actuation::Actuator& actuator,
                                           const TrackOptions& options, bool spinning) {
  if (ball_hint_valid(world)) {
    return look_at_point(actuator, league::global_to_local(world.self.pose, *ball_hint_global_), options, spinning,
                         FindAction::BallHint);
  }
  if (ball_out_signal_received(world) && likely_throw_in_point(world)) {
    return find_by_ball_out_signal(world, actuator, options, spinning);
  }
  const league::Point last = world.ball.last_visual_local;
  const double last_distance_cm = std::hypot(last.x_cm, last.y_cm);
  if (last_distance_cm <= kRightInFrontMaxDistanceCm &&
      std::abs(league::local_heading_deg(last)) <= kRightInFrontMaxAbsHeadingDeg) {
    return find_by_looking_down(actuator);
  }
  if (last_distance_cm <= kCloseBallMaxDistanceCm) {
    return find_by_weighted_visual_ball(world, actuator, options, spinning);
  }
  return find_by_gps(world, actuator, options, spinning);
}

// 2.2.9: look towards the throw-in point; turn to it when the head cannot reach it.
TrackResult BallTracker::find_by_ball_out_signal(const WorldModel& world, actuation::Actuator& actuator,
                                                 const TrackOptions& options, bool spinning) {
  const league::Point target = league::global_to_local(world.self.pose, *likely_throw_in_point(world));
  const double heading_deg = league::local_heading_deg(target);
  const bool turn = !options.head_only && std::abs(heading_deg) > kSpinningHeadingClipDeg;
  TrackResult result = look_at_point(actuator, target, options, spinning || turn, FindAction::BallOutSignal);
  if (turn) {
    actuator.walk(actuation::WalkCommand::turn(heading_deg));
    result.body_controlled = true;
  }
  return result;
}

TrackResult BallTracker::find_by_looking_down(actuation::Actuator& actuator) {
  TrackResult result;
  result.action = FindAction::LookingDown;
  result.look_at_local = league::Point{0.0, kLookDownForwardCm};
  actuator.look_at_robot_local(*result.look_at_local);
  return result;
}

TrackResult BallTracker::find_by_weighted_visual_ball(const WorldModel& world, actuation::Actuator& actuator,
                                                      const TrackOptions& options, bool spinning) {
  const league::Point local = world.ball.weighted_valid ? world.ball.weighted_local : world.ball.last_visual_local;
  return look_at_point(actuator, local, options, spinning, FindAction::WeightedVisualBall);
}

TrackResult BallTracker::find_by_gps(const WorldModel& world, actuation::Actuator& actuator,
                                     const TrackOptions& options, bool spinning) {
  return look_at_point(actuator, ball_local_for_search(world), options, spinning, FindAction::Gps);
}

TrackResult BallTracker::find_by_scan(actuation::Actuator& actuator, bool backing_off, bool head_only) {
  scan_head(actuator);
  TrackResult result;
  if (head_only) {
    result.action = FindAction::Scan;
    return result;
  }
  result.action = backing_off ? FindAction::ScanBackingOff : FindAction::Scan;
  result.body_controlled = true;
  // "Scan its head around on the spot, or back off while scanning its head" (2.2.4 step 3).
  actuator.walk(backing_off ? actuation::WalkCommand::walk(-kBackOffSpeedCmS, 0.0, 0.0)
                            : actuation::WalkCommand::stand());
  return result;
}

// 2.2.4 step 4: look and turn to the wireless ball; the turn is large, so the heading clip
// applies.
TrackResult BallTracker::find_by_wireless_ball(const WorldModel& world, actuation::Actuator& actuator,
                                               const TrackOptions& options) {
  const league::Point target = league::global_to_local(world.self.pose, world.ball.wireless_global);
  const double heading_deg = league::local_heading_deg(target);
  TrackResult result =
      look_at_point(actuator, target, options, std::abs(heading_deg) >= kLargeTurnDeg, FindAction::WirelessBall);
  if (options.head_only) return result;
  actuator.walk(actuation::WalkCommand::turn(heading_deg));
  result.body_controlled = true;
  return result;
}

// 2.2.4 step 5: spin towards the side the ball was last known on, looking ahead into the turn.
TrackResult BallTracker::find_by_spin(const WorldModel& world, actuation::Actuator& actuator,
                                      const TrackOptions& options) {
  if (options.head_only) return find_by_scan(actuator, false, true);  // no spin: the head scans
  if (last_action_ != FindAction::Spin && last_action_ != FindAction::ActionHintSpin) {
    const double heading_deg =
        world.ball.gps_valid ? world.ball.heading_deg : league::local_heading_deg(world.ball.last_visual_local);
    spin_direction_ = heading_deg < 0.0 ? -1.0 : 1.0;
    spin_frames_ = 0;
  }
  // Far on the first turn, near on the second, and so on.
  const bool near_turn = (spin_frames_ / kSpinTurnFrames) % 2 == 1;
  ++spin_frames_;
  const double distance_cm = near_turn ? kSpinNearLookDistanceCm : kSpinLookDistanceCm;
  const double look_rad = league::deg_to_rad(spin_direction_ * kSpinLookHeadingDeg);
  const league::Point look{-distance_cm * std::sin(look_rad), distance_cm * std::cos(look_rad)};
  TrackResult result = look_at_point(actuator, look, options, true, FindAction::Spin);
  actuator.walk(actuation::WalkCommand::walk(0.0, 0.0, spin_direction_ * kSpinTurnDegS, actuation::kAllSpeeds));
  result.body_controlled = true;
  return result;
}

// Algorithm 2.2 PerformTrackAndFindBall.
TrackResult BallTracker::perform_track_and_find_ball(const WorldModel& world, actuation::Actuator& actuator,
                                                     const TrackOptions& options) {
  const int lost = world.ball.lost_frames;
  const bool was_spinning = last_action_ == FindAction::Spin || last_action_ == FindAction::ActionHintSpin;
  const bool spinning =
      options.spinning || was_spinning || std::abs(world.body.odometry_turn_ccw_deg) >= kSpinningOdometryDegPerFrame;
  TrackResult result;
  if (world.ball.visible) {
    running_hint_ = ActionHint::None;
    if (pending_hint_ != ActionHint::None && !action_hint_startable(world)) pending_hint_ = ActionHint::None;
    // What Algorithm 2.1 will need if the ball is lost after this frame.
    last_visual_head_ = world.body.head;
    last_visual_horizon_ = world.horizon;
    last_visual_image_ = world.ball.last_visual.centre;
    have_last_visual_ = true;
    reacquiring_.reset();
    result = track_visual_ball(world, actuator, options, spinning);
  } else {
    if (!reacquiring_ && have_last_visual_) {
      reacquiring_ = calculate_reacquiring_direction(last_visual_head_, last_visual_horizon_, last_visual_image_);
    }
    if (running_hint_ == ActionHint::None && action_hint_startable(world)) {
      running_hint_ = pending_hint_;
      running_hint_start_frame_ = world.frame;
      pending_hint_ = ActionHint::None;
    }
    const bool hint_ended = running_hint_ == ActionHint::Spin
                                ? world.frame - running_hint_start_frame_ >= static_cast<std::uint64_t>(kSpinHintFrames)
                                : lost >= LOST_BALL_SCAN;
    if (running_hint_ != ActionHint::None && hint_ended) running_hint_ = ActionHint::None;
    // A ball never seen has no last visual ball: the search starts at the scan.
    const int effective_lost = world.ball.ever_seen ? lost : std::max(lost, LOST_BALL_GPS);
    if (running_hint_ != ActionHint::None) {
      result = find_by_action_hint(world, actuator, options);
    } else if (effective_lost < LAST_VISUAL) {
      result = find_by_last_visual(world, actuator, options);
    } else if (effective_lost < LOST_BALL_HINT) {
      result = find_by_ball_hint(world, actuator, options, spinning);
    } else if (effective_lost < LOST_BALL_GPS) {
      // Lines 11-19; empty with the reference values (LOST_BALL_HINT = LOST_BALL_GPS), kept so
      // other thresholds behave as the thesis writes.
      if (ball_out_signal_received(world) && likely_throw_in_point(world)) {
        result = find_by_ball_out_signal(world, actuator, options, spinning);
      } else {
        result = find_by_ball_hint(world, actuator, options, spinning);
      }
    } else if (effective_lost < LOST_BALL_SCAN && !was_spinning) {
      result = find_by_scan(actuator, no_green_back_off(world), options.head_only);
    } else if (world.ball.wireless_valid && !(options.attacker && effective_lost >= kAttackerSpinAfterLostFrames)) {
      result = find_by_wireless_ball(world, actuator, options);
    } else {
      result = find_by_spin(world, actuator, options);
    }
  }
  last_action_ = result.action;
  return result;
}

}  // namespace fourlegs::skill
