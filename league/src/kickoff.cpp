#include <fourlegs/league/kickoff.hpp>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fourlegs::league {

Pose kickoff_position(int player, bool kicking_off) {
  if (player < 1 || player > 4) throw std::out_of_range("player " + std::to_string(player) + " is not 1..4");
  static constexpr std::array<Point, 4> kKickingOff{{{181.5, 25}, {181.5, 236}, {100, 200}, {263, 150}}};
  static constexpr std::array<Point, 4> kDefending{{{181.5, 25}, {181.5, 200}, {90, 180}, {273, 180}}};
  const Point p = (kicking_off ? kKickingOff : kDefending)[static_cast<std::size_t>(player - 1)];
  return Pose{p.x_cm, p.y_cm, 90.0};
}

bool in_kick_off_position(const Pose& pose, int player, bool kicking_off) {
  if (player < 1 || player > 4 || !is_finite(pose)) return false;
  const Pose position = kickoff_position(player, kicking_off);
  const double off_cm = std::hypot(pose.x_cm - position.x_cm, pose.y_cm - position.y_cm);
  return off_cm <= kKickOffPositionToleranceCm;
}

}  // namespace fourlegs::league
