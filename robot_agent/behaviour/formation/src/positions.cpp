#include "fourlegs/formation/positions.hpp"

#include <algorithm>

namespace fourlegs::formation {

league::Point apply_minimum_supporter_back_line(league::Point ball, league::Point supporter_position) {
  if (ball.y_cm < kDefensiveThirdMaxBallYCm) {
    supporter_position.y_cm = std::max(supporter_position.y_cm, kMinimumSupporterBackLineYCm);
  }
  return supporter_position;
}

league::Point formation_supporter_position(const role::SupporterPositionInput& input) {
  return apply_minimum_supporter_back_line(input.ball, role::adjusted_supporter_position(input));
}

}  // namespace fourlegs::formation
