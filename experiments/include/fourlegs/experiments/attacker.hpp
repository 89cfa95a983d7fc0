#pragma once
// Thesis 6.6.1 and 3.4.1, Tables 6.1, 6.2 and 3.1: one attacker plays for 3 minutes on a
// smaller field and scores as many goals as it can into the target goal, with a goalie in front
// of it (Table 6.1) or without (Table 6.2); its grabs are counted as they succeed, fail or
// hesitate (Table 3.1).
//
// The setup's readings (docs/experiments.md; Figure 6.9 is not in the text we have):
// - "a smaller scale": the attacker's half of the field, from the halfway line to the target
//   goal, the full width; the ball is out once it is wholly over a touch line, over the target
//   goal line outside the goal, or back over the halfway line;
// - a ball out is placed at the closer of the four throw-in points of that half (reference-facts:
//   x = 40 or 323, y = L/2 or L - 100): "we chose the closer throw-in point whenever the ball went
//   out"; a goal puts the ball at the start point, kStartPointAheadCm up the field from the
//   centre spot ("near the centre of the field, but a little closer to the target goal"). No
//   game controller signals the ball out: the people of the lab put the ball back by hand;
// - the attacker (blue 2) starts on the halfway line behind the start point; the goalie (red 1,
//   the thesis's own goalie behaviour, chapter 6) starts in its goal box;
// - a grab succeeds (the grab motion traps the ball under the chin) or fails (it closes on
//   nothing); it hesitates when the attacker, going for a grab, has the ball within GRAB_DIST in
//   front of its grab origin for kHesitationFrames or more and lets it go out of reach again
//   without starting the grab motion (3.5.1: "hesitated and did not grab the ball").

#include <fourlegs/experiments/experiment.hpp>
#include <fourlegs/world_sim/reality_gap.hpp>

#include <cstdint>

namespace fourlegs::experiments {

inline constexpr int kAttackerRunFrames = 30 * 180;
inline constexpr double kStartPointAheadCm = 50.0;
inline constexpr int kHesitationFrames = 10;

struct AttackerRunCounts {
  int goals = 0;
  int grab_success = 0;
  int grab_failed = 0;
  int grab_hesitated = 0;
  int balls_out = 0;
};

AttackerRunCounts attacker_run(std::uint32_t seed, bool with_goalie, const world_sim::RealityGap& gap);

// Both experiments of 6.6.1.
ExperimentResult run_attacker(const ExperimentOptions& options);

}  // namespace fourlegs::experiments
