#include "fourlegs/role/striker.hpp"

#include <algorithm>

namespace fourlegs::role {

using league::FIELD_LENGTH;
using league::FIELD_WIDTH;

StrikerZone striker_zone(double ball_y_cm) {
  if (ball_y_cm > kStrikerZone1MinBallYCm) return StrikerZone::Zone1;
  if (ball_y_cm >= kStrikerZone2MinBallYCm) return StrikerZone::Zone2;
  return StrikerZone::Zone3;
}

league::Point striker_position(league::Point ball) {
  const double offsetX = kStrikerOffsetXCm;
  const double offsetY = kStrikerOffsetYCm;
  const double ballX = ball.x_cm;
  const double ballY = ball.y_cm;
  // The opposite side of the ball (Zones 2 and 3).
  const double opposite_x_cm = ballX > FIELD_WIDTH / 2 ? offsetX : FIELD_WIDTH - offsetX;
  switch (striker_zone(ballY)) {
    case StrikerZone::Zone1: return {FIELD_WIDTH / 2, std::min(ballY - offsetY / 2, FIELD_LENGTH - offsetY)};
    case StrikerZone::Zone2: return {opposite_x_cm, std::max(ballY - offsetY / 2, FIELD_LENGTH / 2)};
    case StrikerZone::Zone3: break;
  }
  return {opposite_x_cm, FIELD_LENGTH / 2 + offsetY};
}

}  // namespace fourlegs::role
