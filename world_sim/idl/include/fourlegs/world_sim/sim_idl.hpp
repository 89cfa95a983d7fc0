#pragma once
// The simulator's DDS boundary (DESIGN.md, "House style": IDL conversions in a small tested
// adapter): robot/command and sim/control in, sim/sensors and sim/world out. A separate library,
// fourlegs_sim_idl, so the simulation itself stays free of generated types; only the world_sim
// shell and this adapter's tests include it.

#include <fourlegs/idl/actuator_command.h>
#include <fourlegs/idl/sensors.h>
#include <fourlegs/idl/sim_control.h>
#include <fourlegs/idl/world_state.h>
#include <fourlegs/world_sim/simulation.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::world_sim {

// sim/world's team value for "nobody" (last touch, holder).
inline constexpr std::uint8_t kNobodyTeam = 255;
// The bounds of WorldState's sequence<RobotContact, 28> and string<128> (world_state.idl).
inline constexpr std::size_t kMaxContacts = 28;
inline constexpr std::size_t kControlErrorLimit = 128;

// The slot of the robot a sample is keyed by (league::slot_of); nullopt unless the team is blue
// (0) or red (1) and the player a league player number.
std::optional<int> slot_of_robot(std::uint8_t team, std::uint8_t player);

// The header of every sample the simulator writes.
::fourlegs::Header sim_header(std::uint32_t frame);

// A robot's command as the simulation takes it. Values pass unchecked (the walk and head models
// reject or clamp them and count it); a kick code that names no kick is no kick.
RobotCommand robot_command_from(const ::fourlegs::ActuatorCommand& command);

// The referee's request; nullopt for an unknown command. A robot request for a team or player
// out of range gets slot -1, which Simulation::control refuses.
std::optional<ControlRequest> control_request_from(const ::fourlegs::SimControl& control);

// Fills `sensor` with the sensor frame of the robot in `slot` (state, camera image), so the
// shell can reuse one sample for every robot of a frame.
void fill_sensor_frame(const ::fourlegs::Header& header, std::uint64_t sim_time_ms, int slot, const RobotState& state,
                       const std::vector<std::uint8_t>& image_yuyv, ::fourlegs::SensorFrame& sensor);

// The ground truth of the simulation now, with the last sim/control request handled and why it
// was refused (empty when carried out; cut to kControlErrorLimit), at most kMaxContacts contacts.
::fourlegs::WorldState world_state_from(const Simulation& sim, const ::fourlegs::Header& header,
                                        std::uint32_t control_revision, const std::string& control_error);

}  // namespace fourlegs::world_sim
