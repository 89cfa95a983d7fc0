#pragma once
// The range of the time to reach ball a robot tells its team (thesis 7.4.1, reference-facts
// "Time to reach ball"): the sum of its terms, clipped to the team message's short. The
// bonuses make it negative for an attacker that holds the ball, never below the two together.

namespace fourlegs::league {

inline constexpr double kAttackerBonusMs = -800.0;
inline constexpr double kGrabbingBonusMs = -10000.0;
inline constexpr double kTimeToReachClipMs = 32767.0;  // the team message's short
// No sum of the terms is below this: every other term is at least 0.
inline constexpr double kTimeToReachBallMinMs = kAttackerBonusMs + kGrabbingBonusMs;

}  // namespace fourlegs::league
