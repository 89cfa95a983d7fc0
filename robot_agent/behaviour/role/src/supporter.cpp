#include "fourlegs/role/supporter.hpp"

#include <algorithm>

namespace fourlegs::role {

using league::FIELD_LENGTH;
using league::FIELD_WIDTH;

SupporterZone supporter_zone(double ball_y_cm) {
  if (ball_y_cm > kSupporterZone1MinBallYCm) return SupporterZone::Zone1;
  if (ball_y_cm > kSupporterZone2MinBallYCm) return SupporterZone::Zone2;
  if (ball_y_cm >= kSupporterZone3MinBallYCm) return SupporterZone::Zone3;
  return SupporterZone::Zone4;
}

SupporterBasePosition get_supporter_pos(league::Point ball) {
  const double offsetY = kSupporterOffsetYCm;
  const double offsetX = kSupporterOffsetXCm;
  const double ballX = ball.x_cm;
  const double ballY = ball.y_cm;
  const SupporterZone zone = supporter_zone(ballY);
  switch (zone) {
    case SupporterZone::Zone1:
      return {std::min(std::max(ballX, offsetX * 1.5), FIELD_WIDTH - offsetX * 1.5), ballY - (offsetY * 0.8),
              offsetX * 1.5, zone};
    case SupporterZone::Zone2:
      return {std::min(std::max(ballX, offsetX), FIELD_WIDTH - offsetX), ballY - offsetY, offsetX, zone};
    case SupporterZone::Zone3:
      return {std::min(std::max(ballX, offsetX), FIELD_WIDTH - offsetX), std::max(ballY - offsetY * 0.5, 100.0),
              2 * offsetX, zone};
    case SupporterZone::Zone4: break;
  }
  return {FIELD_WIDTH * 0.5, FIELD_LENGTH * 0.45, 0.0, SupporterZone::Zone4};
}

namespace {

bool near_touch_line(double x_cm) { return x_cm < kSupporterNearEdgeCm || x_cm > FIELD_WIDTH - kSupporterNearEdgeCm; }

// The side of the ball towards the inside of the field.
double towards_inside(double sup_x_cm, double offset_x_cm) {
  return sup_x_cm < FIELD_WIDTH * 0.5 ? sup_x_cm + offset_x_cm : sup_x_cm - offset_x_cm;
}

}  // namespace

league::Point adjusted_supporter_position(const SupporterPositionInput& input) {
  const SupporterBasePosition base = get_supporter_pos(input.ball);
  double supX = base.sup_x_cm;
  double supY = base.sup_y_cm;
  double offsetX = base.offset_x_cm;
  if (!input.can_see_ball) {
    supY = supY - kSupporterBallUnseenDropBackCm;
    offsetX = offsetX * kSupporterBallUnseenOffsetFactor;
  }
  const bool attacker_has_ball = input.attacker_mate && input.attacker_mate->has_grabbed_ball;
  if (near_touch_line(supX) || base.zone == SupporterZone::Zone1 || attacker_has_ball) {
    supX = towards_inside(supX, offsetX);
  } else if (input.attacker_mate && input.attacker_mate->position.x_cm < input.ball.x_cm) {
    supX = supX + offsetX;  // the attacker is left of the ball: back up on its right
  } else {
    supX = supX - offsetX;
  }
  supX = std::clamp(supX, kSupporterFieldMarginCm, FIELD_WIDTH - kSupporterFieldMarginCm);
  supY = std::clamp(supY, kSupporterFieldMarginCm, FIELD_LENGTH - kSupporterFieldMarginCm);
  return {supX, supY};
}

}  // namespace fourlegs::role
