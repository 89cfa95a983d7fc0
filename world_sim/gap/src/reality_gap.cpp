#include <fourlegs/world_sim/reality_gap.hpp>

#include <cmath>
#include <sstream>

namespace fourlegs::world_sim {

RealityGap ideal_world() {
  RealityGap gap;
  gap.camera.exposure_ms = 0.0;
  gap.head.command_latency_ms = 0.0;
  gap.head.max_accel_deg_s2 = 0.0;
  gap.head.position_gain_per_s = 0.0;
  gap.kick.direction_sd_deg = 0.0;
  gap.kick.speed_sd_fraction = 0.0;
  return gap;
}

RealityGap calibrated_gap() {
  RealityGap gap;
  gap.camera.exposure_ms = 7.0;
  gap.head.command_latency_ms = 32.0;
  gap.head.max_accel_deg_s2 = 4000.0;
  gap.head.position_gain_per_s = 25.0;
  gap.kick.direction_sd_deg = 8.0;
  gap.kick.speed_sd_fraction = 0.15;
  return gap;
}

namespace {

std::optional<std::string> check_range(double value, double high, const char* key, const char* unit) {
  if (std::isfinite(value) && value >= 0.0 && value <= high) return std::nullopt;
  std::ostringstream why;
  why << "reality_gap." << key << " must be between 0 and " << high << (*unit != 0 ? " " : "") << unit
      << " (0 turns the model off)";
  return why.str();
}

}  // namespace

std::optional<std::string> check_reality_gap(const RealityGap& gap) {
  if (auto why = check_range(gap.camera.exposure_ms, 33.0, "camera_exposure_ms", "ms")) return why;
  if (auto why = check_range(gap.head.command_latency_ms, 1000.0, "head_latency_ms", "ms")) return why;
  if (auto why = check_range(gap.head.max_accel_deg_s2, 1.0e6, "head_accel_deg_s2", "deg/s^2")) return why;
  if (auto why = check_range(gap.head.position_gain_per_s, 1000.0, "head_gain_per_s", "per second")) return why;
  if (auto why = check_range(gap.kick.direction_sd_deg, 45.0, "kick_direction_sd_deg", "deg")) return why;
  if (auto why = check_range(gap.kick.speed_sd_fraction, 0.5, "kick_speed_sd_fraction", "")) return why;
  return std::nullopt;
}

}  // namespace fourlegs::world_sim
