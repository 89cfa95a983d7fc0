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

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fourlegs::actuation {

// Codes are the IDL's WalkCommand.walk_type, shared with the simulator's walk model.
enum class WalkType : std::uint8_t {
  SkellipticalFast = 0,  // the thesis's SkellipticalWalkWT, the 2005 default (3.2.1), period 22
  GrabDribble = 1,       // thesis 4.2.1: front feet forward to keep the ball under the chin, period 18
  ShortStep = 2,         // thesis 3.2.1: the default walk in half steps of half its period (11)
};
std::optional<WalkType> walk_type_from_code(std::uint8_t code);
std::string_view walk_type_name(WalkType walk_type);

// The thesis's DefaultMWT; no other minor walk type is specified, so others are rejected.
inline constexpr std::uint8_t kDefaultMinorWalkType = 0;

// One locus point of the walk takes a joint frame of 8 ms (thesis 3.2.1); a walk's period counts
// the locus points of one half step, so a full step lasts period x 16 ms (reference-facts).
inline constexpr double kJointFrameMs = 8.0;

struct WalkSpeedLimits {
  double forward_cm_s = 0;
  double back_cm_s = 0;
  double left_cm_s = 0;
  double right_cm_s = 0;
  double turn_ccw_deg_s = 0;
  double turn_cw_deg_s = 0;
};

// Reference-facts, "Walk types". Turning while walking fast is limited to about 85 deg/s: the
// turn limit falls linearly from the walk's full turn speed when not moving forward to this at
// the walk's maximum forward (or backward) speed, as the simulator's walk model does.
inline constexpr WalkSpeedLimits kSkellipticalFastLimits{40.6, 29.0, 19.9, 19.5, 212.0, 221.0};
inline constexpr WalkSpeedLimits kGrabDribbleLimits{33.2, 0.0, 21.2, 22.3, 209.0, 222.0};
inline constexpr double kTurnWhileWalkingFastDegS = 85.0;

int half_step_period_joint_frames(WalkType walk_type);  // 22, 18, 11
double full_step_ms(WalkType walk_type);                // period x 16 ms
// The short step walk moves at the default walk's speeds, in smaller steps (thesis 3.2.1).
const WalkSpeedLimits& walk_speed_limits(WalkType walk_type);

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

// The command limited to its walk type's speeds (reference-facts, "Walk types"). Each
// component keeps its cmdType letter: a step size is limited to the step the speed limit allows
// in one full step.
LimitedWalk limit_walk(const WalkCommand& command);

}  // namespace fourlegs::actuation
