#pragma once
// The walk command interface of thesis 3.2.3, as a value:
//
//   def walk(fwd = 0, left = 0, turnCCW = 0, cmdType = "ssd", walkType = SkellipticalWalkWT,
//            minorWalkType = DefaultMWT)
//
// cmdType has one letter per component (forward, left, turn): 's' = the value is a speed
// (cm/s, deg/s) and the walk uses its maximum step size; 'd' = the value is a step size (cm or
// deg per full step) and the walk uses its maximum speed. The values carry no unit suffix
// because cmdType decides their unit, as in the thesis and the IDL's WalkCommand.

#include <fourlegs/ers7/walk.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fourlegs::actuation {

// The walk types, their periods and speed limits are the ERS-7's (ers7/walk.hpp), which the
// simulator's walk model reads too.
using ers7::full_step_ms;                   // period x 16 ms
using ers7::half_step_period_joint_frames;  // 22, 18, 11
using ers7::kGrabDribbleLimits;
using ers7::kJointFrameMs;
using ers7::kSkellipticalFastLimits;
using ers7::kTurnWhileWalkingFastDegS;
using ers7::walk_speed_limits;
using ers7::walk_type_from_code;
using ers7::WalkSpeedLimits;
using ers7::WalkType;
std::string_view walk_type_name(WalkType walk_type);

// The thesis's DefaultMWT; no other minor walk type is specified, so others are rejected.
inline constexpr std::uint8_t kDefaultMinorWalkType = 0;

enum class CmdLetter : char { Speed = 's', StepSize = 'd' };

// Thesis 3.2.3's cmdType: forward, left, turn.
struct CmdType {
  CmdLetter forward = CmdLetter::Speed;
  CmdLetter left = CmdLetter::Speed;
  CmdLetter turn = CmdLetter::StepSize;

  std::string to_string() const;  // e.g. "ssd"
  friend bool operator==(const CmdType&, const CmdType&) = default;
};
inline constexpr CmdType kDefaultCmdType{};  // "ssd"
// "ddd": maximum speed in variable step sizes, which the grab uses (thesis 3.2.3).
inline constexpr CmdType kAllStepSizes{CmdLetter::StepSize, CmdLetter::StepSize, CmdLetter::StepSize};
inline constexpr CmdType kAllSpeeds{CmdLetter::Speed, CmdLetter::Speed, CmdLetter::Speed};

struct CmdTypeParse {
  std::optional<CmdType> cmd_type;
  std::string error;  // empty when cmd_type is set
};
// Exactly three letters, each 's' or 'd' (lower case, as the thesis writes them). Anything else
// is an error that names the text and the fix.
CmdTypeParse parse_cmd_type(std::string_view text);

struct WalkCommand {
  double forward = 0;   // cm/s ('s') or cm per full step ('d'); negative = backwards
  double left = 0;      // likewise; negative = to the right
  double turn_ccw = 0;  // deg/s ('s') or deg per full step ('d'); negative = clockwise
  CmdType cmd_type = kDefaultCmdType;
  WalkType walk_type = WalkType::SkellipticalFast;
  std::uint8_t minor_walk_type = kDefaultMinorWalkType;

  // Named after the calls the thesis's behaviours make.
  static WalkCommand stand();
  // walk(fwd, left, turnCCW, cmdType, walkType) of thesis 3.2.3 itself.
  static WalkCommand walk(double forward, double left, double turn_ccw, CmdType cmd_type = kDefaultCmdType,
                          WalkType walk_type = WalkType::SkellipticalFast);
  // Turning on the spot; with the default cmdType the turn is a step size (deg per full step).
  static WalkCommand turn(double turn_ccw, CmdType cmd_type = kDefaultCmdType);
  // The side step adjustment of thesis 3.2.2: sideways only, so the robot stays lined up.
  static WalkCommand side_step(double left, CmdType cmd_type = kDefaultCmdType);
  // Thesis 3.2.1: the default walk answering commands every half short step.
  static WalkCommand short_step(double forward, double left, double turn_ccw, CmdType cmd_type = kDefaultCmdType);
  // Thesis 4.2.1: the walk type for walking with the ball under the chin.
  static WalkCommand grab_dribble(double forward, double left, double turn_ccw, CmdType cmd_type = kDefaultCmdType);

  // The component as a speed (cm/s, deg/s), converting a step size with this walk's full step.
  double forward_cm_s() const;
  double left_cm_s() const;
  double turn_ccw_deg_s() const;

  friend bool operator==(const WalkCommand&, const WalkCommand&) = default;
};

enum class WalkVerdict : std::uint8_t {
  Accepted,  // within the walk type's limits
  Clamped,   // a component beyond its limit was limited to it
  Rejected,  // not finite, or an unknown minor walk type: replaced by stand()
};

struct LimitedWalk {
  WalkCommand command;
  WalkVerdict verdict = WalkVerdict::Accepted;
  std::string problem;  // what was clamped or rejected, for the log; empty when accepted
};

// The command limited to its walk type's speeds (reference-facts, "Walk types"), turning at most
// ers7::turn_limits_while_walking. Each component keeps its cmdType letter: a step size is limited to the step the
// speed limit allows in one full step.
LimitedWalk limit_walk(const WalkCommand& command);

}  // namespace fourlegs::actuation
