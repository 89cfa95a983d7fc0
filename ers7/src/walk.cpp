#include <fourlegs/ers7/walk.hpp>

#include <algorithm>
#include <cmath>

namespace fourlegs::ers7 {

TurnLimits turn_limits_while_walking(const WalkSpeedLimits& limits, double forward_cm_s) {
  const double forward_limit_cm_s = forward_cm_s >= 0 ? limits.forward_cm_s : limits.back_cm_s;
  const double fast_fraction = forward_limit_cm_s > 0 ? std::abs(forward_cm_s) / forward_limit_cm_s : 0.0;
  const auto blend = [fast_fraction](double standing_limit_deg_s) {
    return std::min(standing_limit_deg_s,
                    standing_limit_deg_s + (kTurnWhileWalkingFastDegS - standing_limit_deg_s) * fast_fraction);
  };
  return {blend(limits.turn_ccw_deg_s), blend(limits.turn_cw_deg_s)};
}

}  // namespace fourlegs::ers7
