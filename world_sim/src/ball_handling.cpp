#include "fourlegs/world_sim/ball_handling.hpp"

#include <fourlegs/league/angles.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace fourlegs::world_sim {

namespace {

using Action = BallHandlingOutput::Action;
using Event = BallHandlingOutput::Event;

// How the simulator strikes the ball in a kick; the motion (length, strike frame, direction) is
// the ERS-7 kick catalogue's (ers7/kicks.hpp).
struct KickStrike {
  double min_x_cm = 0, max_x_cm = 0;
  double min_y_cm = 0, max_y_cm = 0;
  bool either_side = false;
  bool strikes_free_ball = true;
  bool strikes_held_ball = true;
  double speed_cm_s = 0;
  double speed_noise_fraction = 0;
  double direction_noise_deg = 0;
};

constexpr KickSpec kick_spec_of(Kick kick, const KickStrike& strike) {
  const ers7::KickMotion& motion = ers7::kick_motion(kick);
  return {motion.kick,
          motion.name,
          motion.length_frames,
          motion.strike_frame,
          strike.min_x_cm,
          strike.max_x_cm,
          strike.min_y_cm,
          strike.max_y_cm,
          strike.either_side,
          strike.strikes_free_ball,
          strike.strikes_held_ball,
          strike.speed_cm_s,
          strike.speed_noise_fraction,
          motion.direction_deg,
          strike.direction_noise_deg};
}

// The kicks' strikes. Regions are ballX / ballY of the ball centre from the grab origin (a ball
// touching the chest has ballY = BALL_AGAINST_CHEST_DIST = 5.6, a held ball sits there at
// ballX = 0). "From a grab": thesis 4.2.6-4.2.7, Algorithms 4.8/4.9 choose these kicks while the
// ball is under the chin, so their region is the chin region and they strike a held ball.
//
// UPenn side swipes (thesis 5.2.1 "it can swipe the ball in both left and right directions"):
// named after the swiping leg, which sweeps the ball across to the OTHER side, by
// ers7::UPENN_OFFSET_ANGLE. Regions after isUpennLeftOk / isUpennRightOk of sUpennKick.py: the
// ball within 4.5 ball radii ahead and biased towards the swiping leg (-5..3 cm for the left leg
// in our +x-right frame, -3..5 for the right).
constexpr double kUpennReachCm = 4.5 * kBallRadiusCm;  // 18.9

// clang-format off
constexpr std::array<KickSpec, 9> kKickSpecs{{
    // kick, {x range, y range, either_side, free, held, speed, speed noise, direction noise}
    kick_spec_of(Kick::None, {0, 0, 0, 0, false, false, false, 0, 0, 0}),
    // Paw kick (thesis 5.2.1: "kicks the ball with its paw while walking"; sPawKick.py lines the
    // ball up 7 cm beside the centre line, in front of one paw, and charges at full speed). Ball
    // in front of either paw: |ballX| 2.5..11 (paw at ~7, +- ball radius), ballY up to 12 (a
    // paw's reach past the chest). Non-directional forward push, 100 cm/s +- 20%, 0 +- 12 deg;
    // not from a grab (a held ball sits between the paws).
    kick_spec_of(Kick::PawKick, {2.5, 11.0, 3.0, 12.0, true, true, false, 100.0, 0.2, 12.0}),
    kick_spec_of(Kick::UpennLeft, {-5.0, 3.0, 3.0, kUpennReachCm, false, true, true, 120.0, 0.15, 8.0}),
    kick_spec_of(Kick::UpennRight, {-3.0, 5.0, 3.0, kUpennReachCm, false, true, true, 120.0, 0.15, 8.0}),
    // Head tap (Algorithm 4.8: the shot when lined up with the best gap of the target goal): the
    // head swings down and forward onto the ball under the chin. A shot, and an accurate one:
    // 160 cm/s +- 15%, 0 +- 5 deg.
    kick_spec_of(Kick::HeadTap, {-5.0, 5.0, 3.0, 12.0, false, true, true, 160.0, 0.15, 5.0}),
    // NUBot forward kick (Algorithm 4.9: the clearing kick of the defensive third): the strong
    // forward kick, both front legs driving the ball from the chin: 250 cm/s +- 15%, 0 +- 8 deg.
    kick_spec_of(Kick::NubotForward, {-5.0, 5.0, 3.0, 12.0, false, true, true, 250.0, 0.15, 8.0}),
    // Soft tap: a gentle forward push of the ball from the chin: 60 cm/s +- 20%, 0 +- 10 deg.
    kick_spec_of(Kick::SoftTap, {-5.0, 5.0, 3.0, 12.0, false, true, true, 60.0, 0.2, 10.0}),
    // Gap kick (Algorithm 4.9: "kick the ball through the gap between obstacles"), aimed straight
    // ahead, so it is the most accurate: a medium-strong forward kick like the NUBot kick,
    // 200 cm/s +- 10%, 0 +- 4 deg.
    kick_spec_of(Kick::GapKick, {-5.0, 5.0, 3.0, 12.0, false, true, true, 200.0, 0.1, 4.0}),
    // Release (thesis 4.2.7: "roll the ball forward and still allow the robot to continue walking
    // towards it without stopping"): the ball rolls ahead at 40 cm/s +- 20% more than the robot's
    // own velocity (so the robot, walking on, follows it), 0 +- 10 deg. Only a held ball.
    kick_spec_of(Kick::Release, {-5.0, 5.0, 3.0, 12.0, false, false, true, 40.0, 0.2, 10.0}),
}};
// clang-format on

bool finite(double v) { return std::isfinite(v); }

bool valid(const BallHandlingInput& in) {
  const auto& h = in.head_actual;
  return finite(in.robot_pose.x_cm) && finite(in.robot_pose.y_cm) && finite(in.robot_pose.heading_deg) &&
         in.robot_velocity_cm_s.allFinite() && finite(in.robot_turn_deg_s) && finite(h.tilt_deg) && finite(h.pan_deg) &&
         finite(h.crane_deg) && finite(h.mouth_deg) && in.ball_cm.allFinite() && in.ball_velocity_cm_s.allFinite() &&
         static_cast<uint8_t>(in.kick_request) <= ers7::kLastKickCode;
}

Eigen::Vector3d with_z(const Eigen::Vector2d& v, double z) { return {v.x(), v.y(), z}; }

}  // namespace

// The ball seen from the robot.
struct BallHandler::Local {
  double ball_x_cm = 0;                                              // ballX: right of the centre line
  double ball_y_cm = 0;                                              // ballY: forward of the grab origin
  double ball_z_cm = 0;                                              // height of the centre
  Eigen::Vector2d relative_velocity_cm_s = Eigen::Vector2d::Zero();  // robot frame, x right
  double distance_to_chin_cm = 0;
};

const KickSpec& kick_spec(Kick kick) {
  const auto index = static_cast<std::size_t>(kick);
  return index < kKickSpecs.size() ? kKickSpecs[index] : kKickSpecs[0];
}

Eigen::Vector2d robot_to_world_vector(const league::Pose& pose, const Eigen::Vector2d& local) {
  // league::local_to_global of a point, minus the robot's position: local +y is the heading,
  // local +x 90 degrees clockwise of it.
  const double h = league::deg_to_rad(pose.heading_deg);
  const double s = std::sin(h);
  const double c = std::cos(h);
  return {local.x() * s + local.y() * c, -local.x() * c + local.y() * s};
}

Eigen::Vector2d robot_point_velocity_cm_s(const league::Pose& pose, const Eigen::Vector2d& robot_velocity_cm_s,
                                          double turn_deg_s, const Eigen::Vector2d& offset_cm) {
  const Eigen::Vector2d r = robot_to_world_vector(pose, offset_cm);
  const double omega = league::deg_to_rad(turn_deg_s);  // CCW about +z
  return robot_velocity_cm_s + omega * Eigen::Vector2d(-r.y(), r.x());
}

double grab_success_probability(const Eigen::Vector2d& relative_velocity_local_cm_s) {
  const double effective_cm_s =
      std::hypot(kGrabLateralSpeedWeight * relative_velocity_local_cm_s.x(), relative_velocity_local_cm_s.y());
  return kGrabStillSuccessProbability *
         std::exp(-std::max(0.0, effective_cm_s - kGrabEasySpeedCmS) / kGrabSpeedScaleCmS);
}

BallHandler::BallHandler(uint32_t seed, const KickGap& kick) : kick_gap_(kick), rng_(seed) {}

// 32 random bits scaled to [0, 1): unlike std::uniform_real_distribution, the same on every
// standard library, so a seed reproduces a game everywhere.
double BallHandler::uniform01() { return static_cast<double>(rng_()) / 4294967296.0; }

double BallHandler::normal01() {
  const double u1 = 1.0 - uniform01();  // (0, 1]: the logarithm is finite
  const double u2 = uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * league::kPi * u2);
}

void BallHandler::ball_taken_away() {
  holding_ = false;
  held_frames_ = 0;
}

void BallHandler::reset() {
  ball_taken_away();
  active_kick_ = Kick::None;
  kick_frame_ = 0;
  grab_armed_ = false;  // the head must come up before the next grab
}

uint32_t BallHandler::holding_ms() const {
  return holding_ ? static_cast<uint32_t>(std::lround(held_frames_ * kFrameMs)) : 0;
}

int BallHandler::kick_frames_left() const {
  return active_kick_ == Kick::None ? 0 : kick_spec(active_kick_).length_frames - kick_frame_;
}

BallHandlingOutput BallHandler::update(const BallHandlingInput& in) {
  BallHandlingOutput out;
  if (!valid(in)) {
    ++invalid_inputs_;
    out.event = Event::InvalidInput;
    out.reason = "invalid input (not finite or unknown kick): ignored";
    return out;
  }

  Local local;
  {
    const league::Point p = league::global_to_local(in.robot_pose, {in.ball_cm.x(), in.ball_cm.y()});
    local.ball_x_cm = p.x_cm;
    local.ball_y_cm = p.y_cm - kGrabOriginForwardCm;
    local.ball_z_cm = in.ball_cm.z();
    // The ball's velocity relative to the point it would be trapped at (the chin), in the robot
    // frame: a turning robot sweeps its chin across the ball too.
    const Eigen::Vector2d chin_velocity = robot_point_velocity_cm_s(in.robot_pose, in.robot_velocity_cm_s,
                                                                    in.robot_turn_deg_s, {0.0, kHeldBallForwardCm});
    const Eigen::Vector2d relative = in.ball_velocity_cm_s.head<2>() - chin_velocity;
    const double h = league::deg_to_rad(in.robot_pose.heading_deg);
    local.relative_velocity_cm_s = {relative.x() * std::sin(h) - relative.y() * std::cos(h),
                                    relative.x() * std::cos(h) + relative.y() * std::sin(h)};
    local.distance_to_chin_cm = std::hypot(p.x_cm, p.y_cm - kHeldBallForwardCm, in.ball_cm.z() - kBallRadiusCm);
  }

  // The head back up past the re-arm tilt: the next closure is a new grab (a new Algorithm 3.2).
  if (in.head_actual.tilt_deg > kGrabRearmTiltDeg) grab_armed_ = true;

  // 1. Kick requests. A kick motion runs to its end; requests meanwhile are ignored.
  if (in.kick_request != Kick::None) {
    if (active_kick_ != Kick::None) {
      ++kicks_rejected_;
      out.kick_rejected = true;
    } else {
      start_kick(in.kick_request, out);
    }
  }

  // 2. A running kick: the motion owns the ball (and the head) until it ends, so no grab, slip or
  // head-lift check applies meanwhile; a held ball stays held until the strike.
  if (active_kick_ != Kick::None) {
    ++kick_frame_;
    const KickSpec& spec = kick_spec(active_kick_);
    bool acted = false;
    if (kick_frame_ == spec.strike_frame) acted = strike(in, local, out);
    if (!acted && holding_) {
      ++held_frames_;
      hold(in, out, Event::Holding, std::string("held during ") + spec.name);
    }
    if (kick_frame_ >= spec.length_frames) {
      active_kick_ = Kick::None;
      kick_frame_ = 0;
    }
  } else if (holding_) {
    // 3. A held ball.
    update_held(in, local, out);
  } else {
    // 4. Grab.
    try_grab(in, local, out);
  }

  if (out.kick_rejected) {
    const std::string busy = "kick request ignored: a kick motion runs (busy)";
    out.reason = out.reason.empty() ? busy : out.reason + "; " + busy;
  }
  return out;
}

void BallHandler::start_kick(Kick kick, BallHandlingOutput& out) {
  const KickSpec& spec = kick_spec(kick);
  active_kick_ = kick;
  kick_frame_ = 0;
  // The motion moves the head; a grab after it needs a new Algorithm 3.2 (head up, then down).
  grab_armed_ = false;
  out.kick_started = true;
  out.reason = std::string(spec.name) + " started";
}

bool BallHandler::strike(const BallHandlingInput& in, const Local& local, BallHandlingOutput& out) {
  const KickSpec& spec = kick_spec(active_kick_);
  bool struck = false;
  if (holding_) {
    struck = spec.strikes_held_ball;
  } else if (spec.strikes_free_ball && !in.ball_held_by_other && local.ball_z_cm <= kGrabReachMaxHeightCm) {
    const double x = spec.either_side ? std::abs(local.ball_x_cm) : local.ball_x_cm;
    struck = x >= spec.min_x_cm && x <= spec.max_x_cm && local.ball_y_cm >= spec.min_y_cm &&
             local.ball_y_cm <= spec.max_y_cm;
  }
  if (!struck) {
    if (!holding_) {
      out.event = Event::KickMissed;
      std::string missed = !spec.strikes_free_ball ? std::string(spec.name) + ": no ball held, nothing to let go"
                           : in.ball_held_by_other
                               ? std::string(spec.name) + " missed: another robot holds the ball"
                               : std::string(spec.name) + " missed: the ball was not in its strike region";
      out.reason = out.reason.empty() ? missed : out.reason + "; " + missed;
    }
    return false;
  }
  double speed = spec.speed_cm_s * uniform(1.0 - spec.speed_noise_fraction, 1.0 + spec.speed_noise_fraction);
  double direction_deg = spec.direction_deg + uniform(-spec.direction_noise_deg, spec.direction_noise_deg);
  // The reality gap's kick variability; drawn only when it is on, so an idealised game's random
  // stream is the one it always was.
  if (kick_gap_.direction_sd_deg > 0.0) direction_deg += kick_gap_.direction_sd_deg * normal01();
  if (kick_gap_.speed_sd_fraction > 0.0) speed *= std::max(0.2, 1.0 + kick_gap_.speed_sd_fraction * normal01());
  const double d = league::deg_to_rad(direction_deg);
  // A relative heading: 0 ahead (+y), +90 to the left (-x).
  const Eigen::Vector2d local_velocity(-speed * std::sin(d), speed * std::cos(d));
  const Eigen::Vector2d velocity = in.robot_velocity_cm_s + robot_to_world_vector(in.robot_pose, local_velocity);
  const std::string what = std::string(spec.name) + " struck the ball";
  if (holding_) {
    release(out, active_kick_ == Kick::Release ? Event::Released : Event::Kicked, with_z(velocity, 0.0),
            active_kick_ == Kick::Release ? std::string("release: the ball is let go in front (thesis 4.2.7)")
                                          : what + " out of the grab");
  } else {
    out.action = Action::SetVelocity;
    out.event = Event::Kicked;
    out.ball_velocity_cm_s = with_z(velocity, 0.0);
    out.reason = out.reason.empty() ? what : out.reason + "; " + what;
  }
  return true;
}

void BallHandler::update_held(const BallHandlingInput& in, const Local& local, BallHandlingOutput& out) {
  const Eigen::Vector2d chin_velocity =
      robot_point_velocity_cm_s(in.robot_pose, in.robot_velocity_cm_s, in.robot_turn_deg_s, {0.0, kHeldBallForwardCm});
  if (in.ball_held_by_other) {
    release(out, Event::HeldByOther, in.ball_velocity_cm_s, "another robot holds the ball");
    return;
  }
  if (held_frames_ >= static_cast<uint32_t>(kHoldSettleFrames) && local.distance_to_chin_cm > kHoldLostDistanceCm) {
    release(out, Event::BallDisplaced, in.ball_velocity_cm_s, "the ball is no longer under the chin");
    return;
  }
  if (in.head_actual.tilt_deg > kHeadLiftTiltDeg) {
    const Eigen::Vector2d v = chin_velocity + robot_to_world_vector(in.robot_pose, {0.0, kHeadLiftDropSpeedCmS});
    release(out, Event::HeadLifted, with_z(v, 0.0), "head lifted off the ball (tilt above -20)");
    return;
  }
  const double excess_turn = std::abs(in.robot_turn_deg_s) - kGrabTurnSlipLimitDegS;
  if (excess_turn > 0 && chance(kTurnSlipProbabilityPerDegS * excess_turn)) {
    // The ball keeps the chin's velocity and drifts out on the outside of the turn: to the right
    // (+x) of a CCW turn.
    const double outward_x = in.robot_turn_deg_s > 0 ? kTurnSlipOutwardSpeedCmS : -kTurnSlipOutwardSpeedCmS;
    const Eigen::Vector2d v = chin_velocity + robot_to_world_vector(in.robot_pose, {outward_x, 0.0});
    release(out, Event::SlipTurn, with_z(v, 0.0), "slipped out on a fast grab turn");
    return;
  }
  if (in.pushed && chance(kPushSlipProbabilityPerFrame)) {
    // Squeezed out forward or to a side: a direction in the front half, relative heading -90..90.
    const double d = league::deg_to_rad(uniform(-90.0, 90.0));
    const double speed = uniform(kPushSlipMinSpeedCmS, kPushSlipMaxSpeedCmS);
    const Eigen::Vector2d v =
        chin_velocity + robot_to_world_vector(in.robot_pose, {-speed * std::sin(d), speed * std::cos(d)});
    release(out, Event::SlipPush, with_z(v, 0.0), "pushed off the ball");
    return;
  }
  ++held_frames_;
  hold(in, out, Event::Holding, "held under the chin");
}

void BallHandler::try_grab(const BallHandlingInput& in, const Local& local, BallHandlingOutput& out) {
  const HeadJoints& head = in.head_actual;
  const bool closed = head.tilt_deg < kGrabClosedTiltDeg && head.crane_deg > kGrabClosedMinCraneDeg &&
                      std::abs(head.pan_deg) <= kGrabClosedMaxAbsPanDeg;
  if (!closed || !grab_armed_) return;
  grab_armed_ = false;
  ++grab_attempts_;

  if (in.ball_held_by_other) {
    out.event = Event::GrabFailed;
    out.reason = "grab failed: another robot holds the ball";
    return;
  }
  const bool low = local.ball_z_cm <= kGrabReachMaxHeightCm;
  const bool in_reach = low && std::abs(local.ball_x_cm) <= kGrabReachMaxSideCm &&
                        local.ball_y_cm >= kGrabReachMinForwardCm && local.ball_y_cm <= kGrabReachMaxForwardCm;
  double probability = 0;
  if (in_reach) {
    probability = grab_success_probability(local.relative_velocity_cm_s);
    if (chance(probability)) {
      held_frames_ = 0;
      holding_ = true;
      hold(in, out, Event::GrabSucceeded, "grabbed: the head closed over the ball in reach (Algorithm 3.2)");
      return;
    }
  }
  const bool under_head = low && std::abs(local.ball_x_cm) <= kHeadFootprintMaxSideCm &&
                          local.ball_y_cm >= kGrabReachMinForwardCm - kBallRadiusCm &&
                          local.ball_y_cm <= kHeadFootprintMaxForwardCm;
  out.event = Event::GrabFailed;
  out.reason = in_reach ? "grab failed: the ball moved too fast to trap (thesis 3.1.4)"
                        : "grab failed: the ball was out of reach";
  if (under_head && chance(kKnockProbability)) {
    // Knocked away from the grab origin, with some spread.
    const double away_deg = league::local_heading_deg({local.ball_x_cm, std::max(local.ball_y_cm, 0.1)}) +
                            uniform(-kKnockDirectionNoiseDeg, kKnockDirectionNoiseDeg);
    const double d = league::deg_to_rad(away_deg);
    const double speed = uniform(kKnockMinSpeedCmS, kKnockMaxSpeedCmS);
    const Eigen::Vector2d v =
        in.robot_velocity_cm_s + robot_to_world_vector(in.robot_pose, {-speed * std::sin(d), speed * std::cos(d)});
    out.action = Action::SetVelocity;
    out.event = Event::GrabKnocked;
    out.ball_velocity_cm_s = with_z(v, 0.0);
    out.reason += "; the head knocked the ball away";
  }
}

void BallHandler::release(BallHandlingOutput& out, BallHandlingOutput::Event event, const Eigen::Vector3d& velocity,
                          std::string reason) {
  holding_ = false;
  held_frames_ = 0;
  out.action = Action::Release;
  out.event = event;
  out.ball_velocity_cm_s = velocity;
  out.reason = out.reason.empty() ? std::move(reason) : out.reason + "; " + reason;
}

void BallHandler::hold(const BallHandlingInput& in, BallHandlingOutput& out, BallHandlingOutput::Event event,
                       std::string reason) {
  out.action = Action::Hold;
  out.event = event;
  out.chin_offset_cm = {0.0, kHeldBallForwardCm, kBallRadiusCm};
  out.ball_velocity_cm_s = with_z(
      robot_point_velocity_cm_s(in.robot_pose, in.robot_velocity_cm_s, in.robot_turn_deg_s, {0.0, kHeldBallForwardCm}),
      0.0);
  out.reason = out.reason.empty() ? std::move(reason) : out.reason + "; " + reason;
}

}  // namespace fourlegs::world_sim
