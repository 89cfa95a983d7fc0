#pragma once
// One validation hook per message type. A reader drops and counts every sample for which
// the hook returns a reason, so no process ever acts on NaN, an unknown team or player, an
// out-of-range enum or a camera image of the wrong size.

#include <fourlegs/idl/actuator_command.h>
#include <fourlegs/idl/game_event.h>
#include <fourlegs/idl/game_state.h>
#include <fourlegs/idl/net_faults.h>
#include <fourlegs/idl/sensors.h>
#include <fourlegs/idl/sim_control.h>
#include <fourlegs/idl/team_message.h>
#include <fourlegs/idl/world_state.h>

#include <optional>
#include <string>

namespace fourlegs::comms {

using Invalid = std::optional<std::string>;  // nullopt = valid; otherwise why not

Invalid validate(const GameState& msg);
Invalid validate(const GameEvent& msg);
Invalid validate(const TeamMessage& msg);
Invalid validate(const SensorFrame& msg);
Invalid validate(const ActuatorCommand& msg);
Invalid validate(const WorldState& msg);
Invalid validate(const SimControl& msg);
Invalid validate(const NetFaults& msg);

}  // namespace fourlegs::comms
