#pragma once
// Thesis 2.4.1, Tables 2.2 and 2.3: a robot spins on the spot to find the ball and must track it
// once seen, turning to face it without losing it from its vision, with and without the heading
// clip of 2.2.6 (TrackOptions::heading_clip: the variant is the behaviour's option).
//
// The setup's readings (the thesis leaves them open; docs/experiments.md):
// - one robot at the centre circle facing a goal; the ball at rest at the given distance from
//   the body centre, on a bearing drawn per run from within 40 degrees of straight behind the
//   robot (so that it spins at least 140 degrees first, at full spin speed when it sees the ball,
//   and a ball at 250 cm still lies on the carpet);
// - the robot spins by the tracker's own spin action hint (2.2.8, findBySpin, looking ahead into
//   the turn) until it sees the ball; from then on the tracker tracks it (Algorithm 2.2, which
//   itself decides that the robot is spinning, 2.2.6) and the body turns on the spot toward the
//   ball's heading, with the walk's turn command (WalkCommand::turn) the behaviours use;
// - success, as the thesis counts it: the robot faces the ball (within kFacingDeg, by ground
//   truth) while it sees it, within kTrackFrames of the first sighting, and it never lost the
//   ball from its vision for more than LAST_VISUAL frames in a row meanwhile (past that the
//   tracker stops tracking and starts to search). The failures are told apart: lost (the ball
//   left the image for too long), slow (never faced within kTrackFrames) and unseen (the spin
//   never saw the ball within kSearchFrames).

#include <fourlegs/experiments/experiment.hpp>
#include <fourlegs/perception/colour_table.hpp>
#include <fourlegs/world_sim/reality_gap.hpp>

#include <cstdint>

namespace fourlegs::experiments {

inline constexpr double kFacingDeg = 10.0;
inline constexpr int kTrackFrames = 60;    // 2 s from the first sighting
inline constexpr int kSearchFrames = 180;  // 6 s of spinning: three full turns
inline constexpr double kBallBehindSpreadDeg = 40.0;

enum class SpinOutcome : std::uint8_t { Success, Lost, Slow, Unseen };

// One run of 2.4.1.
SpinOutcome spin_and_track(std::uint32_t seed, double ball_distance_cm, bool heading_clip,
                           const perception::ColourTable& colour_table, const world_sim::RealityGap& gap);

// Both variants at the six distances of Tables 2.2 and 2.3, and at the 280 cm limit.
ExperimentResult run_spin_tracking(const ExperimentOptions& options);

}  // namespace fourlegs::experiments
