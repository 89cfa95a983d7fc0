#include "fourlegs/league/angles.hpp"

#include <cmath>

namespace fourlegs::league {

double normaliseAngle_180(double angle_deg) {
  double wrapped_deg = std::fmod(angle_deg, 360.0);  // (-360, 360), sign of the input
  if (wrapped_deg > 180.0) {
    wrapped_deg -= 360.0;
  } else if (wrapped_deg <= -180.0) {
    wrapped_deg += 360.0;
  }
  return wrapped_deg;
}

double normaliseAngle_0_360(double angle_deg) {
  double wrapped_deg = std::fmod(angle_deg, 360.0);
  if (wrapped_deg < 0.0) {
    wrapped_deg += 360.0;
  }
  // A tiny negative input rounds to exactly 360 after the addition; keep the range half-open.
  if (wrapped_deg >= 360.0) {
    wrapped_deg = 0.0;
  }
  return wrapped_deg;
}

double getHeadingBetween(double fromX, double fromY, double toX, double toY) {
  return normaliseAngle_0_360(rad_to_deg(std::atan2(toY - fromY, toX - fromX)));
}

}  // namespace fourlegs::league
