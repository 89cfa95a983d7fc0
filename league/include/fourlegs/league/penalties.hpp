#pragma once

#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/robot_id.hpp>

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

// Leaving the field (LEAVING): the body centre beyond a field line by more than about a
// robot's half length. The referee judges it; tests and the robots' field guard read it here.
inline constexpr double kLeavingMarginCm = 15.0;
inline constexpr bool is_leaving_field(Point centre) {
  return centre.x_cm < -kLeavingMarginCm || centre.x_cm > kFieldWidthCm + kLeavingMarginCm ||
         centre.y_cm < -kLeavingMarginCm || centre.y_cm > kFieldLengthCm + kLeavingMarginCm;
}

// Ball holding as the referee sees it (reference-facts, "Game controller"): the ball kept under the chin, trapped
// against the chest between the front legs: its centre ahead of the body centre by
// kChinZoneMinAheadCm..kChinZoneMaxAheadCm (the chest front is 15 cm ahead; a ball touching it
// is at 19.2 cm, as a grabbed ball is) and within kChinZoneHalfWidthCm of the centre line (the
// paws are about 7 cm out), on the ground. Kept there without a break longer than
// kBallHoldingLimitMs is BALL_HOLDING, whether the robot grabbed it or stands over it: the
// referee sees the robot and the ball, not the grab. A ball pushed along bounces off the chest
// out of the zone and starts the count again; a wider zone (26 cm ahead, 9 cm to the side)
// called every pushing chase in full matches.
inline constexpr double kChinZoneMinAheadCm = 10.0;
inline constexpr double kChinZoneMaxAheadCm = 22.0;
inline constexpr double kChinZoneHalfWidthCm = 6.0;
inline constexpr double kChinZoneMaxBallHeightCm = 10.0;  // ball centre; a ball in the air is not kept
// `robot` and `ball` in one frame (world or team), the ball's centre height `ball_z_cm`.
bool is_ball_at_chin(const Pose& robot, Point ball, double ball_z_cm);

// A robot's footprint as the referee sees it: the ERS-7 body, 30 x 18 cm, centred on its pose
// (the simulator's robot box). Two robots touch when their footprints come within
// kRobotContactGapCm of each other (legs and head stick out of the box).
inline constexpr double kRobotFootprintLengthCm = 30.0;
inline constexpr double kRobotFootprintWidthCm = 18.0;
inline constexpr double kRobotContactGapCm = 3.0;
bool robots_touch(const Pose& a, const Pose& b);

// Goalie pushing (2005 penalty 2): a field player of the attacking team touching the goalie
// while the goalie's centre is in its own goal box, without a break for longer than this (the
// 3 s of the other rules). Two robots locked together by the goal froze a game for 20 s.
inline constexpr std::uint32_t kGoaliePushingLimitMs = 3000;

// Where the referee puts a penalised robot back, in its team frame: own half, beside the
// halfway line, facing the target goal. The controller places it there; the robot's
// localisation re-seeds there when its penalty ends.
inline constexpr Pose kPenaltyReturnPoseTeamFrame{kFieldWidthCm / 2.0 + 60.0, kFieldLengthCm / 2.0 - 30.0, 90.0};

}  // namespace fourlegs::league
