#pragma once

#include "fourlegs/league/field.hpp"
#include "fourlegs/league/frames.hpp"

// Striker positioning, thesis 6.4.1 (Figure 6.7, Algorithm 6.3). Team frame, cm.

namespace fourlegs::role {

// 6.4.1's zones by the ball's y; a ball on a boundary belongs to the zone further back.
enum class StrikerZone { Zone1 = 1, Zone2 = 2, Zone3 = 3 };

inline constexpr double kStrikerZone1MinBallYCm = league::FIELD_LENGTH * 0.6;
inline constexpr double kStrikerZone2MinBallYCm = league::FIELD_LENGTH / 2;

StrikerZone striker_zone(double ball_y_cm);

// Algorithm 6.3's constants.
inline constexpr double kStrikerOffsetXCm = 60.0;
inline constexpr double kStrikerOffsetYCm = 80.0;

// Algorithm 6.3 Calculating striker positioning. Zone 2 uses
// strY = max(ballY - offsetY / 2, FIELD_LENGTH / 2), not the pseudo-code's min, which would
// pull the striker into its own half against 6.4.1's text (reference-facts, "Where the
// thesis's pseudo-code contradicts its own text").
league::Point striker_position(league::Point ball);

}  // namespace fourlegs::role
