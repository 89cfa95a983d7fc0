#include <fourlegs/league/angles.hpp>
#include <fourlegs/world_sim/head_model.hpp>

#include <algorithm>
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
  return clamped ? CommandVerdict::Clamped : CommandVerdict::Accepted;
}

void HeadModel::advance(double dt_s) {
  actual_.tilt_deg = move_toward(actual_.tilt_deg, target_.tilt_deg, kTiltSpeedDegS * dt_s);
  actual_.pan_deg = move_toward(actual_.pan_deg, target_.pan_deg, kPanSpeedDegS * dt_s);
  actual_.crane_deg = move_toward(actual_.crane_deg, target_.crane_deg, kCraneSpeedDegS * dt_s);
  actual_.mouth_deg = move_toward(actual_.mouth_deg, target_.mouth_deg, kMouthSpeedDegS * dt_s);
}

void HeadModel::reset(const HeadJoints& angles) {
  target_ = angles;
  actual_ = angles;
}

}  // namespace fourlegs::world_sim
