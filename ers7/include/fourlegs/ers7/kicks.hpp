#pragma once
// The ERS-7's kick catalogue (thesis 5.2.1 action types; Algorithms 4.8 and 4.9 choose the kicks
// from a grab): each kick's code, name, length, the motion frame in which it strikes the ball and
// the direction it sends the ball. The robot's kick executor is busy for the length and its
// behaviour expects the ball free at the strike frame; the simulator's ball handling strikes the
// ball then, in that direction.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace fourlegs::ers7 {

// Codes are the IDL's ActuatorCommand.kick.
enum class Kick : std::uint8_t {
  None = 0,
  PawKick = 1,       // thesis 5.2.1: with the paw while walking
  UpennLeft = 2,     // UPenn side swipe with the left leg: the ball goes to the robot's right
  UpennRight = 3,    // ... with the right leg: the ball goes left (Algorithms 4.8, 5.2)
  HeadTap = 4,       // Algorithm 4.8: the shot when lined up with the best gap
  NubotForward = 5,  // Algorithm 4.9: the clearing kick of the defensive third
  SoftTap = 6,
  GapKick = 7,  // Algorithm 4.9: through the gap between obstacles
  Release = 8,  // thesis 4.2.7: let the ball roll ahead and walk on after it
};
inline constexpr std::uint8_t kLastKickCode = static_cast<std::uint8_t>(Kick::Release);

// nullopt for a code that names no kick.
constexpr std::optional<Kick> kick_from_code(int code) {
  if (code < 0 || code > kLastKickCode) return std::nullopt;
  return static_cast<Kick>(code);
}

// A kick is a motion of length_frames vision frames, the first the one that sends it; on its
// strike_frame-th frame (1-based) it strikes the ball, which leaves in direction_deg relative to
// the robot's heading (0 ahead, +90 left).
struct KickMotion {
  Kick kick = Kick::None;
  const char* name = "";
  int length_frames = 0;
  int strike_frame = 0;
  double direction_deg = 0;
};

// Lengths: reference-facts, "Grab, approach and dribble constants" (head tap 28, NUBot forward
// kick 24, soft tap 22, UPenn side swipe 15, release 90). Reference-facts gives none for the paw
// kick and the gap kick: the paw kick is one full step of the default walk (2 x 22 joint frames x
// 8 ms = 352 ms, 11 frames), the paw driving forward in the second half step (frame 6); the gap
// kick resembles the NUBot kick, between it and the soft tap in length (20 frames).
// Strike frames, which reference-facts leaves out too: the head tap's head swings onto the ball
// mid-motion (12 of 28), the NUBot kick's front legs drive it at 14 of 24, the soft tap pushes at
// 10 of 22, the gap kick at 10 of 20, a side swipe at 8 of 15; the release opens the mouth and
// lifts the head off the ball at frame 3 of 90.
// Directions: UPENN_LEFT sends the ball to the robot's right, UPENN_RIGHT to its left, by the
// original code's UPENN_OFFSET_ANGLE 50 (the thesis picks UPENN_RIGHT for a target on the left
// at 45 <= |selfH2dad| < 60, Algorithms 4.8, 5.2/5.3); every other kick sends it straight ahead.
inline constexpr double UPENN_OFFSET_ANGLE = 50.0;
inline constexpr std::array<KickMotion, 9> kKickMotions{{
    {Kick::None, "none", 0, 0, 0.0},
    {Kick::PawKick, "paw kick", 11, 6, 0.0},
    {Kick::UpennLeft, "UPenn left side swipe", 15, 8, -UPENN_OFFSET_ANGLE},
    {Kick::UpennRight, "UPenn right side swipe", 15, 8, UPENN_OFFSET_ANGLE},
    {Kick::HeadTap, "head tap", 28, 12, 0.0},
    {Kick::NubotForward, "NUBot forward kick", 24, 14, 0.0},
    {Kick::SoftTap, "soft tap", 22, 10, 0.0},
    {Kick::GapKick, "gap kick", 20, 10, 0.0},
    {Kick::Release, "release", 90, 3, 0.0},
}};

// The motion of a kick; an unknown code is Kick::None's (length 0).
constexpr const KickMotion& kick_motion(Kick kick) {
  const auto index = static_cast<std::size_t>(kick);
  return index < kKickMotions.size() ? kKickMotions[index] : kKickMotions[0];
}

}  // namespace fourlegs::ers7
