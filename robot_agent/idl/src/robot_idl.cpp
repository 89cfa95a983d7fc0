#include <fourlegs/actuation/actuator_command_idl.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/stack/robot_idl.hpp>

#include <algorithm>

namespace fourlegs::stack {

::fourlegs::Header robot_header(league::Team team, int player, std::uint32_t frame) {
  ::fourlegs::Header header;
  header.frame(frame);
  header.sender().kind(PROCESS_ROBOT_AGENT);
  header.sender().team(static_cast<std::uint8_t>(team));
  header.sender().player(static_cast<std::uint8_t>(player));
  return header;
}

localisation::BodySensors body_sensors_from(const ::fourlegs::SensorFrame& frame) {
  localisation::BodySensors body;
  body.head.tilt_deg = frame.head().tilt_deg();
  body.head.pan_deg = frame.head().pan_deg();
  body.head.crane_deg = frame.head().crane_deg();
  body.head.mouth_deg = frame.head().mouth_deg();
  body.paw_left = frame.paw_left();
  body.paw_right = frame.paw_right();
  body.chest_ir_cm = frame.chest_ir_cm();
  body.rear_leg_effort = frame.rear_leg_effort();
  body.turn_effort = frame.turn_effort();
  body.odometry_forward_cm = frame.odometry().forward_cm();
  body.odometry_left_cm = frame.odometry().left_cm();
  body.odometry_turn_ccw_deg = frame.odometry().turn_ccw_deg();
  return body;
}

StackInput stack_input_from(const ::fourlegs::SensorFrame& frame) {
  StackInput input;
  input.frame = frame.header().frame();
  input.image_yuyv = std::span<const std::uint8_t>(frame.image_yuv422().data(), frame.image_yuv422().size());
  input.image_width = frame.image_width();
  input.image_height = frame.image_height();
  input.body = body_sensors_from(frame);
  return input;
}

localisation::GameInfo game_info_from(const ::fourlegs::GameState& state, league::Team team, int player,
                                      std::uint64_t frame) {
  const auto own = static_cast<std::size_t>(team);
  const auto other = static_cast<std::size_t>(league::opponent(team));
  const ::fourlegs::TeamInfo& own_team = state.teams()[own];
  const ::fourlegs::PlayerInfo& me = own_team.players()[static_cast<std::size_t>(player - 1)];
  localisation::GameInfo info;
  info.heard = true;
  info.last_heard_frame = frame;
  info.state = static_cast<int>(state.state());
  info.first_half = state.first_half();
  info.own_kick_off = state.kick_off_team() == static_cast<std::uint8_t>(team);
  info.secs_remaining = static_cast<int>(state.secs_remaining());
  info.penalised = me.penalty() != 0;
  info.secs_till_unpenalised = me.secs_till_unpenalised();
  for (std::size_t mate = 0; mate < info.player_penalised.size() && mate < own_team.players().size(); ++mate) {
    info.player_penalised[mate] = own_team.players()[mate].penalty() != 0;
  }
  info.formation = own_team.formation();
  if (state.drop_in_team() != kNoDropInTeam) info.drop_in_by_own_team = state.drop_in_team() == own;
  info.drop_in_time_s = static_cast<int>(state.drop_in_time());
  info.own_score = own_team.score();
  info.opponent_score = state.teams()[other].score();
  return info;
}

std::optional<localisation::TeammateReport> teammate_report_from(const ::fourlegs::TeamMessage& message,
                                                                 league::Team team, int player, std::uint64_t frame) {
  if (message.team() != static_cast<std::uint8_t>(team) || message.player() == player) return std::nullopt;
  localisation::TeammateReport report;
  report.player = message.player();
  report.received_frame = frame;
  report.pose = {message.self().pose().x_cm(), message.self().pose().y_cm(), message.self().pose().heading_deg()};
  report.position_variance_cm2 = message.self().position_variance();
  report.heading_variance_deg2 = message.self().heading_variance();
  report.time_to_reach_ball_ms = message.time_to_reach_ball_ms();
  report.has_grabbed_ball = message.has_grabbed_ball();
  report.has_seen_ball = message.has_seen_ball();
  report.has_lost_ball = message.has_lost_ball();
  report.role = message.role();
  report.role_counter = message.role_counter();
  report.penalised = message.penalised();
  report.ball_valid = message.ball().valid();
  report.ball = {message.ball().x_cm(), message.ball().y_cm()};
  report.ball_variance_cm2 = message.ball().variance();
  return report;
}

::fourlegs::TeamMessage team_message_from(const player::TeamShare& share, league::Team team, int player,
                                          std::uint32_t frame) {
  ::fourlegs::TeamMessage message;
  message.team(static_cast<std::uint8_t>(team));
  message.player(static_cast<std::uint8_t>(player));
  message.header(robot_header(team, player, frame));
  message.self().pose().x_cm(static_cast<float>(share.pose.x_cm));
  message.self().pose().y_cm(static_cast<float>(share.pose.y_cm));
  message.self().pose().heading_deg(static_cast<float>(share.pose.heading_deg));
  message.self().position_variance(static_cast<float>(share.position_variance_cm2));
  message.self().heading_variance(static_cast<float>(share.heading_variance_deg2));
  message.time_to_reach_ball_ms(static_cast<std::int16_t>(std::clamp(share.time_to_reach_ball_ms, -32767.0, 32767.0)));
  message.has_grabbed_ball(share.has_grabbed_ball);
  message.has_seen_ball(share.has_seen_ball);
  message.has_lost_ball(share.has_lost_ball);
  message.role(static_cast<std::uint8_t>(share.role));
  message.role_counter(static_cast<std::uint16_t>(std::clamp(share.role_counter, 0, 65535)));
  message.formation(static_cast<std::uint8_t>(share.formation));
  message.penalised(share.penalised);
  message.wireless_down(share.wireless_down);
  std::uint8_t missing = 0;
  for (std::size_t i = 0; i < share.missing_teammates.size(); ++i) {
    if (share.missing_teammates[i]) missing = static_cast<std::uint8_t>(missing | (1u << i));
  }
  message.missing_players(missing);
  message.game_state(share.game_state ? static_cast<std::uint8_t>(std::clamp(*share.game_state, 0, 254))
                                      : GAME_STATE_NOT_HEARD);
  // A ball believed beyond league::kStatedArea is a broken estimate: every reader would drop the
  // whole message for it, so it is said at the area's edge and not valid.
  const league::Rect& area = league::kStatedArea;
  const league::Point ball{std::clamp(share.ball.x_cm, area.min_x_cm, area.max_x_cm),
                           std::clamp(share.ball.y_cm, area.min_y_cm, area.max_y_cm)};
  message.ball().valid(share.ball_valid && ball.x_cm == share.ball.x_cm && ball.y_cm == share.ball.y_cm);
  message.ball().x_cm(static_cast<float>(ball.x_cm));
  message.ball().y_cm(static_cast<float>(ball.y_cm));
  message.ball().variance(static_cast<float>(share.ball_variance_cm2));
  message.activity(share.activity.substr(0, kActivityLimit));
  return message;
}

::fourlegs::ActuatorCommand actuator_command_from(const actuation::ActuatorOutput& output, league::Team team,
                                                  int player, std::uint32_t frame) {
  ::fourlegs::ActuatorCommand command;
  actuation::fill_actuator_command(output, command);
  command.team(static_cast<std::uint8_t>(team));
  command.player(static_cast<std::uint8_t>(player));
  command.header(robot_header(team, player, frame));
  command.answers_frame(frame);
  return command;
}

}  // namespace fourlegs::stack
