#include <fourlegs/league/robot_id.hpp>
#include <fourlegs/world_sim/sim_idl.hpp>

namespace fourlegs::world_sim {

std::optional<int> slot_of_robot(std::uint8_t team, std::uint8_t player) {
  if (team > 1 || !league::is_player(player)) return std::nullopt;
  return slot_of(team, player);
}

::fourlegs::Header sim_header(std::uint32_t frame) {
  ::fourlegs::Header header;
  header.frame(frame);
  header.sender().kind(PROCESS_WORLD_SIM);
  return header;
}

RobotCommand robot_command_from(const ::fourlegs::ActuatorCommand& command) {
  RobotCommand out;
  const auto& walk = command.walk();
  out.walk = {walk.forward(),   walk.left(),           walk.turn_ccw(), walk.cmd_type().to_string(),
              walk.walk_type(), walk.minor_walk_type()};
  out.head = {command.head().tilt_deg(), command.head().pan_deg(), command.head().crane_deg(),
              command.head().mouth_deg()};
  out.kick = ers7::kick_from_code(command.kick()).value_or(Kick::None);
  return out;
}

std::optional<ControlRequest> control_request_from(const ::fourlegs::SimControl& control) {
  using Kind = ControlRequest::Kind;
  ControlRequest request;
  request.slot = slot_of_robot(control.team(), control.player()).value_or(-1);
  request.place = {control.place().x_cm(), control.place().y_cm(), control.place().heading_deg()};
  switch (control.command()) {
    case SIM_PLACE_BALL: request.kind = Kind::PlaceBall; break;
    case SIM_PLACE_ROBOT: request.kind = Kind::PlaceRobot; break;
    case SIM_REMOVE_ROBOT: request.kind = Kind::RemoveRobot; break;
    case SIM_RETURN_ROBOT: request.kind = Kind::ReturnRobot; break;
    case SIM_PAUSE: request.kind = Kind::Pause; break;
    case SIM_RESUME: request.kind = Kind::Resume; break;
    case SIM_RESET_KICKOFF:
      request.kind = Kind::ResetKickoff;
      request.kicking_off = static_cast<league::Team>(control.team());
      break;
    default: return std::nullopt;
  }
  return request;
}

void fill_sensor_frame(const ::fourlegs::Header& header, std::uint64_t sim_time_ms, int slot, const RobotState& state,
                       const std::vector<std::uint8_t>& image_yuyv, ::fourlegs::SensorFrame& sensor) {
  sensor.header(header);
  sensor.sim_time_ms(sim_time_ms);
  sensor.image_width(CAMERA_WIDTH);
  sensor.image_height(CAMERA_HEIGHT);
  sensor.team(static_cast<std::uint8_t>(team_of_slot(slot)));
  sensor.player(static_cast<std::uint8_t>(player_of_slot(slot)));
  sensor.active(state.on_field);
  sensor.image_yuv422(image_yuyv);
  sensor.head().tilt_deg(static_cast<float>(state.head.tilt_deg));
  sensor.head().pan_deg(static_cast<float>(state.head.pan_deg));
  sensor.head().crane_deg(static_cast<float>(state.head.crane_deg));
  sensor.head().mouth_deg(static_cast<float>(state.head.mouth_deg));
  sensor.paw_left(state.paw_left);
  sensor.paw_right(state.paw_right);
  sensor.chest_ir_cm(static_cast<float>(state.chest_ir_cm));
  sensor.rear_leg_effort(static_cast<float>(state.rear_leg_effort));
  sensor.turn_effort(static_cast<float>(state.turn_effort));
  sensor.odometry().forward_cm(static_cast<float>(state.odometry_since_last_frame.forward_cm));
  sensor.odometry().left_cm(static_cast<float>(state.odometry_since_last_frame.left_cm));
  sensor.odometry().turn_ccw_deg(static_cast<float>(state.odometry_since_last_frame.turn_ccw_deg));
}

::fourlegs::WorldState world_state_from(const Simulation& sim, const ::fourlegs::Header& header,
                                        std::uint32_t control_revision, const std::string& control_error) {
  const Physics& physics = sim.physics();
  ::fourlegs::WorldState world;
  world.header(header);
  world.sim_time_ms(physics.sim_time_ms());
  const auto ball = physics.ball_position_cm();
  const auto ball_velocity = physics.ball_velocity_cm_s();
  world.ball().x_cm(static_cast<float>(ball.x()));
  world.ball().y_cm(static_cast<float>(ball.y()));
  world.ball().z_cm(static_cast<float>(ball.z()));
  world.ball().vx_cm_s(static_cast<float>(ball_velocity.x()));
  world.ball().vy_cm_s(static_cast<float>(ball_velocity.y()));
  world.ball().vz_cm_s(static_cast<float>(ball_velocity.z()));
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    auto& truth = world.robots()[static_cast<std::size_t>(slot)];
    truth.team(static_cast<std::uint8_t>(team_of_slot(slot)));
    truth.player(static_cast<std::uint8_t>(player_of_slot(slot)));
    const auto state = physics.robot(slot);
    truth.active(sim.takes_part(slot) && state.on_field);
    truth.pose().x_cm(static_cast<float>(state.pose.x_cm));
    truth.pose().y_cm(static_cast<float>(state.pose.y_cm));
    truth.pose().heading_deg(static_cast<float>(state.pose.heading_deg));
  }
  const auto team_code = [](std::optional<int> slot) {
    return slot ? static_cast<std::uint8_t>(team_of_slot(*slot)) : kNobodyTeam;
  };
  const auto player_number = [](std::optional<int> slot) {
    return slot ? static_cast<std::uint8_t>(player_of_slot(*slot)) : std::uint8_t{0};
  };
  world.last_touch_team(team_code(physics.last_touch()));
  world.last_touch_player(player_number(physics.last_touch()));
  world.holder_team(team_code(physics.ball_holder()));
  world.holder_player(player_number(physics.ball_holder()));
  world.holding_ms(physics.holding_ms());
  for (const auto& contact : physics.contacts()) {
    if (world.contacts().size() >= kMaxContacts) break;
    ::fourlegs::RobotContact out;
    out.team_a(static_cast<std::uint8_t>(team_of_slot(contact.first_slot)));
    out.player_a(static_cast<std::uint8_t>(player_of_slot(contact.first_slot)));
    out.team_b(static_cast<std::uint8_t>(team_of_slot(contact.second_slot)));
    out.player_b(static_cast<std::uint8_t>(player_of_slot(contact.second_slot)));
    world.contacts().push_back(out);
  }
  world.control_revision(control_revision);
  world.control_error(control_error.substr(0, kControlErrorLimit));
  return world;
}

}  // namespace fourlegs::world_sim
