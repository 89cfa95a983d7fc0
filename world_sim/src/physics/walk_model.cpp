#include <fourlegs/world_sim/walk_model.hpp>

#include <algorithm>
#include <cmath>

namespace fourlegs::world_sim {

namespace {

constexpr WalkSpeedLimits kSkellipticalLimits{40.6, 29.0, 19.9, 19.5, 212.0, 221.0};
constexpr WalkSpeedLimits kGrabDribbleLimits{33.2, 0.0, 21.2, 22.3, 209.0, 222.0};

// Limits value to [-below, above]; reports whether it had to.
double clamp_reporting(double value, double below, double above, bool& clamped) {
  const double limited = std::clamp(value, -below, above);
  if (limited != value) clamped = true;
  return limited;
}

}  // namespace

WalkTypeParameters walk_type_parameters(WalkType walk_type) {
  switch (walk_type) {
    case WalkType::SkellipticalFast: return {22, kSkellipticalLimits};
    case WalkType::GrabDribble: return {18, kGrabDribbleLimits};
    case WalkType::ShortStep: return {11, kSkellipticalLimits};
  }
  return {22, kSkellipticalLimits};
}

std::optional<WalkType> walk_type_from_code(int walk_type_code) {
  switch (walk_type_code) {
    case static_cast<int>(WalkType::SkellipticalFast): return WalkType::SkellipticalFast;
    case static_cast<int>(WalkType::GrabDribble): return WalkType::GrabDribble;
    case static_cast<int>(WalkType::ShortStep): return WalkType::ShortStep;
    default: return std::nullopt;
  }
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

  const double forward_limit_cm_s = velocity.forward_cm_s >= 0 ? limits.forward_cm_s : limits.back_cm_s;
  const double fast_fraction = forward_limit_cm_s > 0 ? std::abs(velocity.forward_cm_s) / forward_limit_cm_s : 0.0;
  const auto turn_limit = [fast_fraction](double standing_limit_deg_s) {
    const double walking_limit =
        standing_limit_deg_s + (kTurnWhileWalkingFastDegS - standing_limit_deg_s) * fast_fraction;
    return std::min(standing_limit_deg_s, walking_limit);
  };
  velocity.turn_ccw_deg_s = clamp_reporting(speed_of(cmd_type[2], request.turn_ccw), turn_limit(limits.turn_cw_deg_s),
                                            turn_limit(limits.turn_ccw_deg_s), clamped);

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
