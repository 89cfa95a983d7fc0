#include <fourlegs/world_sim/walk_model.hpp>

#include <algorithm>
#include <cmath>

namespace fourlegs::world_sim {

namespace {

// Limits value to [-below, above]; reports whether it had to.
double clamp_reporting(double value, double below, double above, bool& clamped) {
  const double limited = std::clamp(value, -below, above);
  if (limited != value) clamped = true;
  return limited;
}

}  // namespace

WalkTypeParameters walk_type_parameters(WalkType walk_type) {
  return {ers7::half_step_period_joint_frames(walk_type), ers7::walk_speed_limits(walk_type)};
}

ConvertedWalk convert_walk_request(const WalkRequest& request) {
  const ConvertedWalk rejected{{}, CommandVerdict::Rejected};
  const std::optional<WalkType> walk_type = walk_type_from_code(request.walk_type);
  if (!walk_type) return rejected;
  const std::string cmd_type = request.cmd_type.empty() ? std::string("ssd") : request.cmd_type;
  if (cmd_type.size() != 3) return rejected;
  for (const char letter : cmd_type) {
    if (letter != 's' && letter != 'd') return rejected;
  }
  if (!std::isfinite(request.forward) || !std::isfinite(request.left) || !std::isfinite(request.turn_ccw)) {
    return rejected;
  }

  const WalkTypeParameters parameters = walk_type_parameters(*walk_type);
  const double full_step_s = parameters.full_step_s();
  // 'd': a step size per full step; the walk then runs at the speed that step size gives.
  const auto speed_of = [full_step_s](char letter, double value) {
    return letter == 'd' ? value / full_step_s : value;
  };

  const WalkSpeedLimits& limits = parameters.limits;
  bool clamped = false;
  WalkVelocity velocity;
  velocity.forward_cm_s =
      clamp_reporting(speed_of(cmd_type[0], request.forward), limits.back_cm_s, limits.forward_cm_s, clamped);
  velocity.left_cm_s =
      clamp_reporting(speed_of(cmd_type[1], request.left), limits.right_cm_s, limits.left_cm_s, clamped);

  const ers7::TurnLimits turn_limits = ers7::turn_limits_while_walking(limits, velocity.forward_cm_s);
  velocity.turn_ccw_deg_s =
      clamp_reporting(speed_of(cmd_type[2], request.turn_ccw), turn_limits.cw_deg_s, turn_limits.ccw_deg_s, clamped);

  return {{velocity, *walk_type}, clamped ? CommandVerdict::Clamped : CommandVerdict::Accepted};
}

void WalkModel::command(const WalkRequest& request) {
  const ConvertedWalk converted = convert_walk_request(request);
  if (converted.verdict == CommandVerdict::Rejected) ++rejected_commands_;
  if (converted.verdict == CommandVerdict::Clamped) ++clamped_commands_;
  pending_ = converted.target;
}

void WalkModel::advance(double dt_s) {
  time_into_half_step_s_ += dt_s;
  // Thesis 3.2.1: walk parameters change only at half-step boundaries.
  while (time_into_half_step_s_ >= half_step_s()) {
    time_into_half_step_s_ -= half_step_s();
    ++half_steps_completed_;
    if (pending_) {
      active_ = *pending_;
      pending_.reset();
    }
  }
}

void WalkModel::reset() {
  active_ = WalkTarget{};
  pending_.reset();
  time_into_half_step_s_ = 0;
}

}  // namespace fourlegs::world_sim
