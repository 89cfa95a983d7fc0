#pragma once
// The robot's DDS boundary (DESIGN.md, "House style": IDL conversions in a small tested
// adapter): IDL samples in, the stack's plain structs out, and back. A separate library,
// fourlegs_robot_idl, so the stack itself never sees a generated type; only the robot_agent
// shell and this adapter's tests include it.

#include <fourlegs/idl/actuator_command.h>
#include <fourlegs/idl/game_state.h>
#include <fourlegs/idl/sensors.h>
#include <fourlegs/idl/team_message.h>
#include <fourlegs/actuation/actuator.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/localisation/world_model.hpp>
#include <fourlegs/player/player.hpp>
#include <fourlegs/stack/robot_stack.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>

namespace fourlegs::stack {

// The drop-in team value of gc/state when no ball has gone out yet.
inline constexpr std::uint8_t kNoDropInTeam = 255;
// TeamMessage.activity is a string<64> (team_message.idl).
inline constexpr std::size_t kActivityLimit = 64;

// The header of every sample this robot writes.
::fourlegs::Header robot_header(league::Team team, int player, std::uint32_t frame);

localisation::BodySensors body_sensors_from(const ::fourlegs::SensorFrame& frame);

// The sensor part of the stack's input: frame number, camera image and body sensors. The image
// is a view into `frame`, which must outlive the input. Team inbox, game state and lost
// teammates are the shell's to add.
StackInput stack_input_from(const ::fourlegs::SensorFrame& frame);

// What gc/state says to this robot (its team's score, penalty and formation signal). `player`
// is this robot's number, 1..4 (the shell's command line checks it).
localisation::GameInfo game_info_from(const ::fourlegs::GameState& state, league::Team team, int player,
                                      std::uint64_t frame);

// A teammate's message in this robot's terms; nullopt for a message of another team or of
// this robot itself (partitions keep other teams out, but a robot hears its own messages).
std::optional<localisation::TeammateReport> teammate_report_from(const ::fourlegs::TeamMessage& message,
                                                                 league::Team team, int player, std::uint64_t frame);

// The team message of a frame, keyed (team, player). Each value is clipped to its IDL field:
// time to reach ball to +-32767, role counter to 0..65535, game state to 0..254 (255 = not
// heard), the activity to kActivityLimit characters.
::fourlegs::TeamMessage team_message_from(const player::TeamShare& share, league::Team team, int player,
                                          std::uint32_t frame);

// The frame's command (actuation::fill_actuator_command), keyed (team, player), answering
// sensor frame `frame`.
::fourlegs::ActuatorCommand actuator_command_from(const actuation::ActuatorOutput& output, league::Team team,
                                                  int player, std::uint32_t frame);

}  // namespace fourlegs::stack
