#pragma once
// The robot's DDS boundary: IDL samples in, the stack's plain structs out, and back. Only
// the robot_agent shell includes this; the stack never sees a generated type.

#include <fourlegs/idl/game_state.h>
#include <fourlegs/idl/sensors.h>
#include <fourlegs/idl/team_message.h>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/localisation/world_model.hpp>
#include <fourlegs/player/player.hpp>

#include <cstdint>
#include <optional>

namespace fourlegs::agent {

// The drop-in team value of gc/state when no ball has gone out yet.
inline constexpr std::uint8_t kNoDropInTeam = 255;

localisation::BodySensors body_sensors_from(const SensorFrame& frame);

// What gc/state says to this robot (its team's score, penalty and formation signal).
localisation::GameInfo game_info_from(const GameState& state, league::Team team, int player, std::uint64_t frame);

// A teammate's message in this robot's terms; nullopt for a message of another team or of
// this robot itself (partitions keep other teams out, but a robot hears its own messages).
std::optional<localisation::TeammateReport> teammate_report_from(const TeamMessage& message, league::Team team,
                                                                 int player, std::uint64_t frame);

// The team message of a frame; the key (team, player) and the header are the shell's.
TeamMessage team_message_from(const player::TeamShare& share);

}  // namespace fourlegs::agent
