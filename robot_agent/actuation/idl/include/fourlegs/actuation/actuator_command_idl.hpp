#pragma once
// ActuatorOutput -> the IDL ActuatorCommand (idl/actuator_command.idl). A separate library,
// fourlegs_actuation_idl, so fourlegs_actuation itself stays free of Fast DDS.

#include <fourlegs/idl/actuator_command.h>
#include <fourlegs/actuation/actuator.hpp>

namespace fourlegs::actuation {

// Fills walk, head (mouth included) and kick. The key (team, player), the header and
// answers_frame are the shell's: it knows who it is and which sensor frame it answers.
void fill_actuator_command(const ActuatorOutput& output, ::fourlegs::ActuatorCommand& command);

}  // namespace fourlegs::actuation
