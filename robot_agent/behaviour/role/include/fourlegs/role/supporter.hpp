#pragma once

#include <optional>

#include "fourlegs/league/field.hpp"
#include "fourlegs/league/frames.hpp"

// Supporter positioning, thesis 6.3.1 (Figure 6.4, Algorithms 6.1 and 6.2). Team frame, cm.

namespace fourlegs::role {

// 6.3.1's zones, chosen by the ball's y alone. A ball exactly on a boundary belongs to the
// zone further back (Zone 1 is "greater than", Zone 4 "less than"; the "between" zones take
// their upper boundary).
enum class SupporterZone { Zone1 = 1, Zone2 = 2, Zone3 = 3, Zone4 = 4 };

inline constexpr double kSupporterZone1MinBallYCm = league::FIELD_LENGTH * 0.75;
inline constexpr double kSupporterZone2MinBallYCm = league::FIELD_LENGTH * 0.5 + 15.0;
inline constexpr double kSupporterZone3MinBallYCm = league::FIELD_LENGTH * 0.22 + 80.0;

SupporterZone supporter_zone(double ball_y_cm);

// Algorithm 6.1's constants.
inline constexpr double kSupporterOffsetXCm = 40.0;
inline constexpr double kSupporterOffsetYCm = 80.0;

// Algorithm 6.1's tuple: the base supporter position and the x offset to either side of it.
struct SupporterBasePosition {
  double sup_x_cm = 0.0;
  double sup_y_cm = 0.0;
  double offset_x_cm = 0.0;
  SupporterZone zone = SupporterZone::Zone4;
};

// Algorithm 6.1 Calculating Supporter Positioning (GetSupporterPos).
SupporterBasePosition get_supporter_pos(league::Point ball);

// Algorithm 6.2, "supX is near the field edge": within 60 cm of a touch line, the thesis's
// "near the field edge" of the edge skill (reference-facts, "Edge").
inline constexpr double kSupporterNearEdgeCm = 60.0;
// Algorithm 6.2 lines 2-4: a supporter that cannot see the ball drops 20 cm back and widens
// its offset by a fifth.
inline constexpr double kSupporterBallUnseenDropBackCm = 20.0;
inline constexpr double kSupporterBallUnseenOffsetFactor = 1.2;
// Not in the thesis: the adjusted position is kept this far inside the touch lines, since a
// base x of 61 cm minus 96 cm would send the supporter off the field (a leaving penalty).
inline constexpr double kSupporterFieldMarginCm = 15.0;

// The teammate playing attacker, as Algorithm 6.2 lines 18-24 read it.
struct AttackerMate {
  league::Point position;
  bool has_grabbed_ball = false;
};

struct SupporterPositionInput {
  league::Point ball;                         // global ball (world model)
  bool can_see_ball = true;                   // line 2
  std::optional<AttackerMate> attacker_mate;  // none: no valid teammate is the attacker
};

// Algorithm 6.2 Calculating Adjusted Supporter Positioning. "Towards the inside of the field"
// follows the text (a base x near the left edge supports on the right, +offset), where the
// pseudo-code's signs (supX < W/2 -> supX - offsetX) would push it out over the touch line;
// see docs/traceability_chapters6_7.md.
league::Point adjusted_supporter_position(const SupporterPositionInput& input);

}  // namespace fourlegs::role
