#include <fourlegs/actuation/actuator_command_idl.hpp>

namespace fourlegs::actuation {

void fill_actuator_command(const ActuatorOutput& output, ::fourlegs::ActuatorCommand& command) {
  ::fourlegs::WalkCommand& walk = command.walk();
  walk.forward(static_cast<float>(output.walk.forward));
  walk.left(static_cast<float>(output.walk.left));
  walk.turn_ccw(static_cast<float>(output.walk.turn_ccw));
  walk.cmd_type(output.walk.cmd_type.to_string());
  walk.walk_type(static_cast<uint8_t>(output.walk.walk_type));
  walk.minor_walk_type(output.walk.minor_walk_type);

  ::fourlegs::HeadCommand& head = command.head();
  head.tilt_deg(static_cast<float>(output.head.tilt_deg));
  head.pan_deg(static_cast<float>(output.head.pan_deg));
  head.crane_deg(static_cast<float>(output.head.crane_deg));
  head.mouth_deg(static_cast<float>(output.head.mouth_deg));

  command.kick(static_cast<uint8_t>(output.kick));
}

}  // namespace fourlegs::actuation
