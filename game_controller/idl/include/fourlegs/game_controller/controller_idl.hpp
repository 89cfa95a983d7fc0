#pragma once
// The game controller's conversions between the IDL messages (idl/*.idl) and its own types
// (controller.hpp, rules.hpp): what the shell hears goes in through these, what the Controller
// decides goes out through them. The launcher reads gc/event's process requests with
// process_request_of.

#include <fourlegs/idl/game_event.h>
#include <fourlegs/idl/game_state.h>
#include <fourlegs/idl/sim_control.h>
#include <fourlegs/idl/team_message.h>
#include <fourlegs/idl/world_state.h>
#include <fourlegs/game_controller/controller.hpp>

#include <cstdint>
#include <optional>

namespace fourlegs::game_controller {

// sim/world: the referee's view of the ground truth. A last touch or holder that names no robot
// (team 255 or an out-of-range player) is none.
WorldView to_world_view(const WorldState& world);

// team/message: nothing when the message names no robot slot. A role octet that is no role code,
// or a game state that is no phase (255: not heard yet), is none.
std::optional<HeardTeamMessage> to_heard_message(const TeamMessage& message);

// gc/event. `header` carries the frame and the sender.
GameEvent to_game_event(const ControllerEvent& event, const Header& header);

// gc/state: the 2005 game state with the formation signal (thesis 7.1).
// `frame_answer`: sent in lock-step while judging world frame header.frame.
GameState to_game_state(const GameStatus& status, const Header& header, bool frame_answer = false);

// Lock-step: the controller's answer to world frame header.frame, after its requests.
SimControl frame_done(std::uint32_t revision, const Header& header, std::uint32_t state_frame,
                      std::uint32_t net_revision);

// sim/control: one of the referee's hands; `revision` counts the controller's requests.
SimControl to_sim_control(const SimRequest& request, std::uint32_t revision, const Header& header);

// What a gc/event asks of the launcher; nothing on every other event, or when the request names
// no process (a robot target with a bad team or player).
std::optional<ProcessRequest> process_request_of(const GameEvent& event);

}  // namespace fourlegs::game_controller
