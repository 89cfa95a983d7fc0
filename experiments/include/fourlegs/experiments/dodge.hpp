#pragma once
// Thesis 4.4.2, Table 4.3: an attacker grabs the ball and grab dribbles straight at a stationary
// robot in a red uniform, the ball 40 or 50 cm from it; the dodge of 4.2.4 (Algorithm 4.5
// PerformDodge) should take it past.
//
// The setup's readings (docs/experiments.md):
// - the attacker (blue 2, the thesis's behaviour, the whole onboard stack) stands 25 cm behind
//   the ball facing red's goal, up to 10 cm to either side of the field's centre line; the ball
//   lies at rest 400 cm up the field (142 cm before red's goal line, where the attacker grabs
//   it and grab dribbles to the goal; at 350 cm it mostly chose a kick); the stationary robot (red 2, no stack: it
//   stands where it is put) faces the attacker on the centre line, its front (15 cm ahead of its centre) 40 or 50 cm
//   beyond the ball: "the ball was placed 40cm and 50cm away from the stationary robot";
// - a run lasts kDodgeRunFrames; the outcomes, as Table 4.3 counts them: success (a dodge
//   started and the ball got past the robot's centre with the ball grabbed on the way and the
//   robot not shoved more than kShovedCm), dodge failed (a dodge started, the ball never got
//   past: locked up with the robot), trigger failed (no dodge started and the ball never got
//   past). Ours adds two the thesis does not count: passed without a dodge, and no grab (the
//   attacker never had the ball under its chin).

#include <fourlegs/experiments/experiment.hpp>
#include <fourlegs/world_sim/reality_gap.hpp>

#include <cstdint>

namespace fourlegs::experiments {

inline constexpr int kDodgeRunFrames = 30 * 15;
inline constexpr double kShovedCm = 15.0;

enum class DodgeOutcome : std::uint8_t { Success, DodgeFailed, TriggerFailed, PassedWithoutDodge, NoGrab };

DodgeOutcome dodge_run(std::uint32_t seed, double ball_to_obstacle_cm, const world_sim::RealityGap& gap);

// Both distances of Table 4.3.
ExperimentResult run_dodge(const ExperimentOptions& options);

}  // namespace fourlegs::experiments
