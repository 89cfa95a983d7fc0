#include <fourlegs/league/angles.hpp>
#include <fourlegs/world_sim/head_model.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace fourlegs::world_sim {

namespace {

double clamp_reporting(double value, JointRange range, bool& clamped) {
  const double limited = std::clamp(value, range.min_deg, range.max_deg);
  if (limited != value) clamped = true;
  return limited;
}

double move_toward(double actual, double target, double max_step) {
  if (target > actual) return std::min(target, actual + max_step);
  return std::max(target, actual - max_step);
}

// Commands waiting out the servo's latency; at 30 commands a second a second's worth.
constexpr std::size_t kMaxPendingCommands = 30;

struct JointServo {
  double HeadJoints::*angle;
  double speed_deg_s;
  JointRange range;
};
constexpr std::array<JointServo, 4> kJoints{{{&HeadJoints::tilt_deg, kTiltSpeedDegS, kTiltRangeDeg},
                                             {&HeadJoints::pan_deg, kPanSpeedDegS, kPanRangeDeg},
                                             {&HeadJoints::crane_deg, kCraneSpeedDegS, kCraneRangeDeg},
                                             {&HeadJoints::mouth_deg, kMouthSpeedDegS, kMouthRangeDeg}}};

}  // namespace

CommandVerdict HeadModel::command(const HeadJoints& target) {
  if (!std::isfinite(target.tilt_deg) || !std::isfinite(target.pan_deg) || !std::isfinite(target.crane_deg) ||
      !std::isfinite(target.mouth_deg)) {
    ++rejected_commands_;
    return CommandVerdict::Rejected;
  }
  bool clamped = false;
  target_.tilt_deg = clamp_reporting(target.tilt_deg, kTiltRangeDeg, clamped);
  target_.pan_deg = clamp_reporting(target.pan_deg, kPanRangeDeg, clamped);
  target_.crane_deg = clamp_reporting(target.crane_deg, kCraneRangeDeg, clamped);
  target_.mouth_deg = clamp_reporting(target.mouth_deg, kMouthRangeDeg, clamped);
  if (clamped) ++clamped_commands_;
  if (servo_.command_latency_ms > 0.0) {
    // A head off the field is not advanced while commands still come: only the newest matter.
    if (pending_.size() >= kMaxPendingCommands) pending_.pop_front();
    pending_.push_back({clock_s_ + servo_.command_latency_ms / 1000.0, target_});
  } else {
    acting_ = target_;
  }
  return clamped ? CommandVerdict::Clamped : CommandVerdict::Accepted;
}

double HeadModel::step_joint(double actual, double target, double speed_limit_deg_s, double& velocity_deg_s,
                             double dt_s) const {
  if (servo_.position_gain_per_s <= 0.0 && servo_.max_accel_deg_s2 <= 0.0) {
    velocity_deg_s = 0.0;
    return move_toward(actual, target, speed_limit_deg_s * dt_s);
  }
  const double error = target - actual;
  double wanted =
      servo_.position_gain_per_s > 0.0 ? servo_.position_gain_per_s * error : std::copysign(speed_limit_deg_s, error);
  wanted = std::clamp(wanted, -speed_limit_deg_s, speed_limit_deg_s);
  if (servo_.max_accel_deg_s2 > 0.0) {
    const double max_change = servo_.max_accel_deg_s2 * dt_s;
    velocity_deg_s += std::clamp(wanted - velocity_deg_s, -max_change, max_change);
  } else {
    velocity_deg_s = wanted;
  }
  const double moved = actual + velocity_deg_s * dt_s;
  // Without a position loop the servo stops at the target rather than oscillating about it.
  if (servo_.position_gain_per_s <= 0.0 && (moved - target) * (actual - target) <= 0.0) {
    velocity_deg_s = 0.0;
    return target;
  }
  return moved;
}

void HeadModel::advance(double dt_s) {
  clock_s_ += dt_s;
  while (!pending_.empty() && pending_.front().due_s <= clock_s_ + 1e-9) {
    acting_ = pending_.front().target;
    pending_.pop_front();
  }
  for (std::size_t i = 0; i < kJoints.size(); ++i) {
    const JointServo& joint = kJoints[i];
    double& angle = actual_.*joint.angle;
    // A joint that overshoots into its mechanical stop stops there.
    bool at_stop = false;
    angle = clamp_reporting(step_joint(angle, acting_.*joint.angle, joint.speed_deg_s, velocity_deg_s_[i], dt_s),
                            joint.range, at_stop);
    if (at_stop) velocity_deg_s_[i] = 0.0;
  }
}

void HeadModel::reset(const HeadJoints& angles) {
  target_ = angles;
  acting_ = angles;
  actual_ = angles;
  velocity_deg_s_ = {};
  pending_.clear();
}

}  // namespace fourlegs::world_sim
