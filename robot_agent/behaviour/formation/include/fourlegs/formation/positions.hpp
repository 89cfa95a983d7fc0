#pragma once

#include "fourlegs/formation/formation.hpp"
#include "fourlegs/league/field.hpp"
#include "fourlegs/league/frames.hpp"
#include "fourlegs/role/supporter.hpp"

// Where the formation puts its non-attackers (chapter 6's positions, with 7.2.3's minimum
// supporter back line). Team frame, cm.

namespace fourlegs::formation {

// 7.2.3 Minimum Supporter Back Line: "the furthest back line a supporter can move back to when
// the ball is in the defensive third". Its y is Algorithm 6.1's Zone 4 supporter y (0.45 L),
// where Figure 7.3 draws it, just short of the halfway line.
inline constexpr double kMinimumSupporterBackLineYCm = league::FIELD_LENGTH * 0.45;
inline constexpr double kDefensiveThirdMaxBallYCm = league::FIELD_LENGTH / 3.0;

// 7.2.3: Algorithm 6.2's point, held on or in front of the back line while the ball is in the
// defensive third (this overrides 6.2's 20 cm drop for an unseen ball there).
league::Point apply_minimum_supporter_back_line(league::Point ball, league::Point supporter_position);

// The Supporter/Defender formation's supporter position: Algorithm 6.2 + 7.2.3.
league::Point formation_supporter_position(const role::SupporterPositionInput& input);

}  // namespace fourlegs::formation
