#pragma once
// Thesis 4.4.1, Tables 4.1 and 4.2: an attacker grabs a ball lying just outside the goal box,
// lines up with the best gap beside a stationary robot in the goal mouth, and shoots, lining up
// by turning on the spot (Table 4.1, "grab turn kick with gap lock") or by dribbling towards the
// gap (Table 4.2, "grab dribble kick with gap lock"); the 3 s ball-holding rule cuts a line-up
// short. The variant is the grab dribbler's option (skill::LineUp), not a copy of it.
//
// The setup's readings (docs/experiments.md):
// - the stationary robot (red 1, no stack: it stands where it is put) stands in the middle of
//   the target goal's mouth, its centre kKeeperInFrontOfLineCm in front of the goal line,
//   facing the field; the ball lies at rest kBallOutsideBoxCm outside the goal box's front
//   edge, up to kBallSideSpreadCm either side of the field's centre line;
// - the attacker (blue 2, the thesis's behaviour, the whole onboard stack) starts
//   kAttackerFromBallCm from the ball, facing it, on a bearing up to kAttackerSpreadDeg either
//   side of straight behind it: it grabs the ball facing up to that far away from the goal and
//   has to line up;
// - a run ends kShotFollowFrames after the ball leaves the chin, or after kNoGrabFrames without
//   a grab. The outcomes, as Tables 4.1 and 4.2 count them: success (a shot that scores), missed
//   left, centre or right (a shot that does not: where the ball crossed the goal line or came to
//   rest, against the posts, as the attacker faces the goal), turned less or turned far (no shot:
//   the 3 s timer released the ball with the goal still on the side it had to turn to, or past
//   it). Ours adds two the thesis does not count: lost (the ball left the chin without a kick)
//   and no grab.

#include <fourlegs/experiments/experiment.hpp>
#include <fourlegs/skill/grab_dribble.hpp>
#include <fourlegs/world_sim/reality_gap.hpp>

#include <cstdint>

namespace fourlegs::experiments {

inline constexpr double kKeeperInFrontOfLineCm = 25.0;
inline constexpr double kBallOutsideBoxCm = 10.0;
inline constexpr double kBallSideSpreadCm = 40.0;
inline constexpr double kAttackerFromBallCm = 50.0;
inline constexpr double kAttackerSpreadDeg = 40.0;
inline constexpr int kNoGrabFrames = 30 * 10;
inline constexpr int kShotFollowFrames = 30 * 3;

enum class LineUpOutcome : std::uint8_t {
  Success,
  MissedLeft,
  MissedCentre,
  MissedRight,
  TurnedLess,
  TurnedFar,
  Lost,
  NoGrab,
};

LineUpOutcome line_up_run(std::uint32_t seed, skill::LineUp line_up, const world_sim::RealityGap& gap);

// Both variants of Tables 4.1 and 4.2.
ExperimentResult run_line_up(const ExperimentOptions& options);

}  // namespace fourlegs::experiments
