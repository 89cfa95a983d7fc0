#pragma once
// The ERS-7 walk engine as robot and simulator both know it (reference-facts, "Walk types";
// thesis 3.2.1): the walk types with their codes, half-step periods and maximum speeds, and the
// turn limit while walking fast. The robot limits its commands to them (actuation's
// limit_walk), the simulator's walk model moves the body at them (world_sim's walk_model).

#include <cstdint>
#include <optional>

namespace fourlegs::ers7 {

// Codes are the IDL's WalkCommand.walk_type.
enum class WalkType : std::uint8_t {
  SkellipticalFast = 0,  // the thesis's SkellipticalWalkWT, the 2005 default (3.2.1), period 22
  GrabDribble = 1,       // thesis 4.2.1: front feet forward to keep the ball under the chin, period 18
  ShortStep = 2,         // thesis 3.2.1: the default walk in half steps of half its period (11)
};
// nullopt for a code that names no walk.
constexpr std::optional<WalkType> walk_type_from_code(int code) {
  switch (code) {
    case static_cast<int>(WalkType::SkellipticalFast): return WalkType::SkellipticalFast;
    case static_cast<int>(WalkType::GrabDribble): return WalkType::GrabDribble;
    case static_cast<int>(WalkType::ShortStep): return WalkType::ShortStep;
    default: return std::nullopt;
  }
}

// One locus point of the walk takes a joint frame of 8 ms (thesis 3.2.1); a walk's period counts
// the locus points of one half step, so a full step lasts period x 16 ms (reference-facts).
inline constexpr double kJointFrameMs = 8.0;

// Reference-facts, "Walk types": the period of the skelliptical fast forward walk is 22, of the
// grab dribble 18; the short step walk is the default walk with half steps of half its period.
constexpr int half_step_period_joint_frames(WalkType walk_type) {
  switch (walk_type) {
    case WalkType::SkellipticalFast: return 22;
    case WalkType::GrabDribble: return 18;
    case WalkType::ShortStep: return 11;
  }
  return 22;
}
constexpr double full_step_ms(WalkType walk_type) {
  return 2.0 * half_step_period_joint_frames(walk_type) * kJointFrameMs;
}

struct WalkSpeedLimits {
  double forward_cm_s = 0;
  double back_cm_s = 0;
  double left_cm_s = 0;
  double right_cm_s = 0;
  double turn_ccw_deg_s = 0;
  double turn_cw_deg_s = 0;
};

// Reference-facts, "Walk types" (fwd, back, left, right cm/s; turn ccw / cw deg/s).
inline constexpr WalkSpeedLimits kSkellipticalFastLimits{40.6, 29.0, 19.9, 19.5, 212.0, 221.0};
inline constexpr WalkSpeedLimits kGrabDribbleLimits{33.2, 0.0, 21.2, 22.3, 209.0, 222.0};
// The short step walk moves at the default walk's speeds, in smaller steps (thesis 3.2.1).
constexpr const WalkSpeedLimits& walk_speed_limits(WalkType walk_type) {
  return walk_type == WalkType::GrabDribble ? kGrabDribbleLimits : kSkellipticalFastLimits;
}

// Reference-facts, "Walk types": "Turning while walking fast is limited to about 85 deg/s."
inline constexpr double kTurnWhileWalkingFastDegS = 85.0;

struct TurnLimits {
  double ccw_deg_s = 0;
  double cw_deg_s = 0;
};
// The turn blend: each turn limit falls linearly from the walk's full turn speed when not moving
// forward to kTurnWhileWalkingFastDegS at the walk's maximum forward (or backward) speed, never
// rising above the full turn speed. forward_cm_s is already within the walk's limits.
TurnLimits turn_limits_while_walking(const WalkSpeedLimits& limits, double forward_cm_s);

}  // namespace fourlegs::ers7
