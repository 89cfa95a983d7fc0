#include <fourlegs/actuation/walk_command.hpp>

#include <algorithm>
#include <cmath>

namespace fourlegs::actuation {

namespace {

double to_speed(CmdLetter letter, double value, double full_step_s) {
  return letter == CmdLetter::StepSize ? value / full_step_s : value;
}

double from_speed(CmdLetter letter, double speed, double full_step_s) {
  return letter == CmdLetter::StepSize ? speed * full_step_s : speed;
}

// Limits a speed to [-below, above]; names the component in `problem` when it had to.
double clamp_speed(double speed, double below, double above, const char* component, std::string& problem) {
  const double limited = std::clamp(speed, -below, above);
  if (limited != speed) {
    if (!problem.empty()) problem += "; ";
    problem += std::string(component) + " " + std::to_string(speed) + " limited to " + std::to_string(limited);
  }
  return limited;
}

}  // namespace

std::string_view walk_type_name(WalkType walk_type) {
  switch (walk_type) {
    case WalkType::SkellipticalFast: return "skelliptical fast forward";
    case WalkType::GrabDribble: return "grab dribble";
    case WalkType::ShortStep: return "short step";
  }
  return "unknown";
}

std::string CmdType::to_string() const {
  return {static_cast<char>(forward), static_cast<char>(left), static_cast<char>(turn)};
}

CmdTypeParse parse_cmd_type(std::string_view text) {
  const auto fail = [text](const std::string& why) {
    return CmdTypeParse{std::nullopt, "cmd_type \"" + std::string(text) + "\" " + why +
                                          ": give three letters, forward/left/turn, each 's' (speed) or 'd' "
                                          "(step size), e.g. \"ssd\""};
  };
  if (text.size() != 3) return fail("has " + std::to_string(text.size()) + " letters, not 3");
  std::array<CmdLetter, 3> letters{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (text[i] == 's') {
      letters[i] = CmdLetter::Speed;
    } else if (text[i] == 'd') {
      letters[i] = CmdLetter::StepSize;
    } else {
      return fail("has '" + std::string(1, text[i]) + "' at position " + std::to_string(i + 1));
    }
  }
  return {CmdType{letters[0], letters[1], letters[2]}, {}};
}

WalkCommand WalkCommand::stand() { return {}; }

WalkCommand WalkCommand::walk(double forward, double left, double turn_ccw, CmdType cmd_type, WalkType walk_type) {
  return {forward, left, turn_ccw, cmd_type, walk_type, kDefaultMinorWalkType};
}

WalkCommand WalkCommand::turn(double turn_ccw, CmdType cmd_type) { return walk(0, 0, turn_ccw, cmd_type); }

WalkCommand WalkCommand::side_step(double left, CmdType cmd_type) { return walk(0, left, 0, cmd_type); }

WalkCommand WalkCommand::short_step(double forward, double left, double turn_ccw, CmdType cmd_type) {
  return walk(forward, left, turn_ccw, cmd_type, WalkType::ShortStep);
}

WalkCommand WalkCommand::grab_dribble(double forward, double left, double turn_ccw, CmdType cmd_type) {
  return walk(forward, left, turn_ccw, cmd_type, WalkType::GrabDribble);
}

double WalkCommand::forward_cm_s() const { return to_speed(cmd_type.forward, forward, full_step_ms(walk_type) / 1000); }
double WalkCommand::left_cm_s() const { return to_speed(cmd_type.left, left, full_step_ms(walk_type) / 1000); }
double WalkCommand::turn_ccw_deg_s() const { return to_speed(cmd_type.turn, turn_ccw, full_step_ms(walk_type) / 1000); }

LimitedWalk limit_walk(const WalkCommand& command) {
  LimitedWalk out;
  if (!walk_type_from_code(static_cast<std::uint8_t>(command.walk_type))) {
    out.command = WalkCommand::stand();
    out.verdict = WalkVerdict::Rejected;
    out.problem = "walk type " + std::to_string(static_cast<int>(command.walk_type)) +
                  " is unknown (0 skelliptical, 1 grab dribble, 2 short step): standing instead";
    return out;
  }
  if (!std::isfinite(command.forward) || !std::isfinite(command.left) || !std::isfinite(command.turn_ccw)) {
    out.command = WalkCommand::stand();
    out.verdict = WalkVerdict::Rejected;
    out.problem = "walk command not finite (forward " + std::to_string(command.forward) + ", left " +
                  std::to_string(command.left) + ", turn " + std::to_string(command.turn_ccw) + "): standing instead";
    return out;
  }
  if (command.minor_walk_type != kDefaultMinorWalkType) {
    out.command = WalkCommand::stand();
    out.verdict = WalkVerdict::Rejected;
    out.problem = "minor walk type " + std::to_string(command.minor_walk_type) +
                  " is unknown (only the default, 0): standing instead";
    return out;
  }

  const double full_step_s = full_step_ms(command.walk_type) / 1000;
  const WalkSpeedLimits& limits = walk_speed_limits(command.walk_type);
  out.command = command;
  const double forward_cm_s =
      clamp_speed(command.forward_cm_s(), limits.back_cm_s, limits.forward_cm_s, "forward", out.problem);
  const double left_cm_s = clamp_speed(command.left_cm_s(), limits.right_cm_s, limits.left_cm_s, "left", out.problem);

  const ers7::TurnLimits turn_limits = ers7::turn_limits_while_walking(limits, forward_cm_s);
  const double turn_deg_s =
      clamp_speed(command.turn_ccw_deg_s(), turn_limits.cw_deg_s, turn_limits.ccw_deg_s, "turn", out.problem);

  // Only a clamped component is rewritten, so an accepted value comes back bit for bit.
  if (forward_cm_s != command.forward_cm_s()) {
    out.command.forward = from_speed(command.cmd_type.forward, forward_cm_s, full_step_s);
  }
  if (left_cm_s != command.left_cm_s()) out.command.left = from_speed(command.cmd_type.left, left_cm_s, full_step_s);
  if (turn_deg_s != command.turn_ccw_deg_s()) {
    out.command.turn_ccw = from_speed(command.cmd_type.turn, turn_deg_s, full_step_s);
  }
  if (!out.problem.empty()) {
    out.verdict = WalkVerdict::Clamped;
    out.problem = std::string(walk_type_name(command.walk_type)) + " walk (speeds in cm/s, deg/s): " + out.problem;
  }
  return out;
}

}  // namespace fourlegs::actuation
