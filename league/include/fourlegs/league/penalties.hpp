#pragma once

#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

// Penalties and the game's timing as the 2005 game-controller header and the thesis give them
// (reference-facts, "Game controller"; thesis 4.1: holding the ball over 3 s costs half a
// minute off the field).

namespace fourlegs::league {

// Values are the 2005 header's penalty codes; the IDL carries them as unsigned short.
enum class Penalty : std::uint16_t {
  None = 0,
  BallHolding = 1,
  GoaliePushing = 2,
  PlayerPushing = 3,
  IllegalDefender = 4,
  IllegalDefense = 5,
  Obstruction = 6,
  ReqForPickup = 7,
  Leaving = 8,
  Damage = 9,
};

inline constexpr std::array<Penalty, 10> kAllPenalties{
    Penalty::None,          Penalty::BallHolding,     Penalty::GoaliePushing,
    Penalty::PlayerPushing, Penalty::IllegalDefender, Penalty::IllegalDefense,
    Penalty::Obstruction,   Penalty::ReqForPickup,    Penalty::Leaving,
    Penalty::Damage,
};

// The header's name in lower case: "none", "ball_holding", ..., "req_for_pickup", "damage".
std::string_view penalty_name(Penalty penalty);
// Accepts the header's names in any letter case ("ball_holding", "BALL_HOLDING").
std::optional<Penalty> parse_penalty(std::string_view name);
// Decodes a code read off the network; unknown codes are rejected, not cast.
std::optional<Penalty> penalty_from_code(std::uint16_t code);

inline constexpr int kPenaltyDurationS = 30;      // default removal from the field
inline constexpr int kBallHoldingLimitMs = 3000;  // holding longer is BALL_HOLDING
inline constexpr int kHalfDurationS = 600;
inline constexpr int kPlayersPerTeam = 4;
inline constexpr int kGoaliePlayer = 1;  // player numbers run 1..kPlayersPerTeam

// Leaving the field (LEAVING): the body centre beyond a field line by more than about a
// robot's half length. The referee judges it; tests and the robots' field guard read it here.
inline constexpr double kLeavingMarginCm = 15.0;
inline constexpr bool is_leaving_field(Point centre) {
  return centre.x_cm < -kLeavingMarginCm || centre.x_cm > kFieldWidthCm + kLeavingMarginCm ||
         centre.y_cm < -kLeavingMarginCm || centre.y_cm > kFieldLengthCm + kLeavingMarginCm;
}

// Where the referee puts a penalised robot back, in its team frame: own half, beside the
// halfway line, facing the target goal. The controller places it there; the robot's
// localisation re-seeds there when its penalty ends.
inline constexpr Pose kPenaltyReturnPoseTeamFrame{kFieldWidthCm / 2.0 + 60.0, kFieldLengthCm / 2.0 - 30.0, 90.0};

}  // namespace fourlegs::league
