#pragma once

#include <optional>
#include <span>
#include <vector>

#include "fourlegs/formation/team_report.hpp"
#include "fourlegs/league/field.hpp"
#include "fourlegs/league/frames.hpp"

// Distributed ball finding strategy, thesis 7.6 (Figure 7.5), with the positions of
// reference-facts ("Positioning as the original code computed it"). Team frame, cm.

namespace fourlegs::formation {

// "A player will send true if it has lost the ball for more than 66 vision frames"
// (LOST_BALL_SCAN of reference-facts).
inline constexpr int kLostBallFrames = 66;

bool has_lost_ball(int lost_ball_frames);

// "Once a player receives that all the teammates have lost the ball": this robot has lost it
// and so has every valid, unpenalised teammate (the goalie included: it is a player too). With
// no valid teammate there is nobody to distribute, so it does not fire.
bool should_start_distributed_ball_finding(bool self_has_lost_ball, std::span<const TeammateReport> teammates);

inline constexpr league::Point kBallFindingPosition1{league::FIELD_WIDTH / 2, 0.3 * league::FIELD_LENGTH};
inline constexpr league::Point kBallFindingPosition2{80.0, 0.7 * league::FIELD_LENGTH};
inline constexpr league::Point kBallFindingPosition3{league::FIELD_WIDTH - 80.0, 0.7 * league::FIELD_LENGTH};

struct BallFindingPlayer {
  int player = 0;
  league::Point position;  // global
};

struct BallFindingAssignment {
  int player = 0;
  int position_number = 0;  // 1, 2 or 3 of Figure 7.5
  league::Point target;
  friend bool operator==(const BallFindingAssignment&, const BallFindingAssignment&) = default;
};

// Figure 7.5: the furthest player back -> position 1; of the others the one on the left
// (smallest x) -> position 2; the remaining one -> position 3. Ties go to the smaller player
// number. Field players only (the goalie stays in its box); a fourth gets nothing.
std::vector<BallFindingAssignment> assign_ball_finding_positions(std::span<const BallFindingPlayer> field_players);

// This robot's target among its valid, unpenalised field teammates; none for the goalie.
// Fewer than three field players leave a position of Figure 7.5 empty; `rotation` (how many
// times this robot has looked around at its position in vain, ball_finding_rotation) moves it
// on through the three positions in turn, so one or two finders cover all of them (a
// lone finder spun at position 1 for 30 s while the ball lay in view of position 3).
std::optional<league::Point> ball_finding_position(int self_player, league::Point self_position,
                                                   std::span<const TeammateReport> teammates, int rotation = 0);
// The field players among whom the positions are shared: this robot and its valid, unpenalised
// field teammates.
int ball_finders(int self_player, std::span<const TeammateReport> teammates);
// A finder looks around this long at its position before it moves on (fewer than three finders):
// one and a half turns of the 2.2.4 spin.
inline constexpr int kLookAroundFrames = 90;

}  // namespace fourlegs::formation
