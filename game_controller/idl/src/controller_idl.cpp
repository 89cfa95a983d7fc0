#include <fourlegs/game_controller/controller_idl.hpp>
#include <fourlegs/league/roles.hpp>

#include <algorithm>
#include <string>

namespace fourlegs::game_controller {
namespace {

constexpr std::uint8_t kNobody = 255;      // the IDL's team octet of an event that concerns no team
constexpr std::size_t kReasonLimit = 256;  // string<256> in game_event.idl

std::optional<int> slot_of(std::uint8_t team, std::uint8_t player) {
  if (team > 1 || !league::is_player(player)) return std::nullopt;
  return league::slot_of(team, player);
}

std::optional<Phase> phase_of_code(std::uint8_t code) {
  if (code == GAME_STATE_NOT_HEARD) return std::nullopt;
  return league::game_phase_from_code(code);
}

GameEventKind idl_kind(EventKind kind) { return static_cast<GameEventKind>(kind); }
static_assert(static_cast<int>(EventKind::Console) == EVENT_CONSOLE, "EventKind follows the IDL's GameEventKind");
static_assert(static_cast<int>(EventKind::RobotPlaced) == EVENT_ROBOT_PLACED,
              "EventKind follows the IDL's GameEventKind");
static_assert(static_cast<int>(EventKind::Journal) == EVENT_JOURNAL, "EventKind follows the IDL's GameEventKind");
static_assert(static_cast<int>(EventKind::NetworkFault) == EVENT_NETWORK_FAULT,
              "EventKind follows the IDL's GameEventKind");

ScriptVerdict idl_verdict(const std::optional<ScriptResult>& result) {
  if (!result) return VERDICT_NONE;
  switch (result->verdict) {
    case Verdict::Pass: return VERDICT_PASS;
    case Verdict::Fail: return VERDICT_FAIL;
    case Verdict::Measure: return VERDICT_MEASURE;
  }
  return VERDICT_NONE;
}

fourlegs::ProcessRequest idl_process(const std::optional<ProcessRequest>& request) {
  fourlegs::ProcessRequest out;
  out.kind(PROCESS_NONE);
  if (!request) return out;
  switch (request->kind) {
    case ProcessRequest::Kind::Kill: out.kind(PROCESS_KILL); break;
    case ProcessRequest::Kind::Restart: out.kind(PROCESS_RESTART); break;
    case ProcessRequest::Kind::Stall: out.kind(PROCESS_STALL); break;
    case ProcessRequest::Kind::KillAndRestart: out.kind(PROCESS_KILL_AND_RESTART); break;
  }
  switch (request->target.kind) {
    case script::ProcessTarget::Kind::Robot:
      out.target(TARGET_ROBOT);
      out.team(static_cast<std::uint8_t>(request->target.robot.team));
      out.player(static_cast<std::uint8_t>(request->target.robot.player));
      break;
    case script::ProcessTarget::Kind::Controller: out.target(TARGET_CONTROLLER); break;
    case script::ProcessTarget::Kind::Simulator: out.target(TARGET_SIMULATOR); break;
  }
  out.delay_ms(static_cast<std::uint32_t>(std::min<std::uint64_t>(request->delay_ms, UINT32_MAX)));
  return out;
}

Pose2D idl_pose(const league::Pose& pose) {
  Pose2D out;
  out.x_cm(static_cast<float>(pose.x_cm));
  out.y_cm(static_cast<float>(pose.y_cm));
  out.heading_deg(static_cast<float>(pose.heading_deg));
  return out;
}

}  // namespace

WorldView to_world_view(const WorldState& world) {
  WorldView view;
  view.sim_time_ms = world.sim_time_ms();
  view.ball_cm = {world.ball().x_cm(), world.ball().y_cm()};
  view.ball_z_cm = world.ball().z_cm();
  for (std::size_t slot = 0; slot < view.robots.size(); ++slot) {
    const auto& truth = world.robots()[slot];
    view.robots[slot].active = truth.active();
    view.robots[slot].pose = {truth.pose().x_cm(), truth.pose().y_cm(), truth.pose().heading_deg()};
  }
  view.last_touch_slot = slot_of(world.last_touch_team(), world.last_touch_player());
  view.holder_slot = slot_of(world.holder_team(), world.holder_player());
  view.holding_ms = world.holding_ms();
  return view;
}

std::optional<HeardTeamMessage> to_heard_message(const TeamMessage& message) {
  const auto slot = slot_of(message.team(), message.player());
  if (!slot) return std::nullopt;
  HeardTeamMessage heard;
  heard.slot = *slot;
  heard.view.role = league::role_from_code(message.role());
  heard.view.has_lost_ball = message.has_lost_ball();
  heard.view.wireless_down = message.wireless_down();
  heard.view.missing_players = message.missing_players();
  heard.view.game_state = phase_of_code(message.game_state());
  const auto& shared = message.self().pose();
  heard.believed_world =
      league::team_to_world({shared.x_cm(), shared.y_cm(), shared.heading_deg()}, league::team_of_slot(*slot));
  heard.activity = message.activity().to_string();
  return heard;
}

GameEvent to_game_event(const ControllerEvent& event, const Header& header) {
  GameEvent out;
  out.header(header);
  out.revision(event.revision);
  out.game_time_ms(static_cast<std::uint32_t>(event.game_time_ms));
  out.kind(idl_kind(event.kind));
  out.team(event.team ? static_cast<std::uint8_t>(*event.team) : kNobody);
  out.player(static_cast<std::uint8_t>(std::clamp(event.player, 0, 255)));
  out.penalty(static_cast<std::uint16_t>(event.penalty));
  out.place(idl_pose(event.place));
  out.verdict(idl_verdict(event.result));
  out.line(static_cast<std::uint32_t>(std::max(event.line, 0)));
  out.process(idl_process(event.process));
  out.reason(event.reason.substr(0, kReasonLimit));
  return out;
}

SimControl frame_done(std::uint32_t revision, const Header& header, std::uint32_t state_frame,
                      std::uint32_t net_revision) {
  SimControl control;
  control.header(header);
  control.revision(revision);
  control.command(SIM_FRAME_DONE);
  control.state_frame(state_frame);
  control.net_revision(net_revision);
  return control;
}

GameState to_game_state(const GameStatus& status, const Header& header, bool frame_answer) {
  GameState state;
  state.header(header);
  state.frame_answer(frame_answer);
  state.revision(status.revision);
  state.state(static_cast<fourlegs::GamePhase>(status.phase));
  state.first_half(status.first_half);
  state.kick_off_team(status.kick_off_team);
  state.secs_remaining(status.secs_remaining);
  state.drop_in_team(status.drop_in_team);
  state.drop_in_time(status.drop_in_time);
  state.game_time_ms(static_cast<std::uint32_t>(status.game_time_ms));
  for (std::uint8_t colour = 0; colour < 2; ++colour) {
    auto& team = state.teams()[colour];
    team.team_colour(colour);
    team.team_number(colour + 1);
    team.score(status.score[colour]);
    team.formation(status.formation[colour]);
    for (std::size_t player = 0; player < league::kPlayersPerTeam; ++player) {
      team.players()[player].penalty(static_cast<std::uint16_t>(status.players[colour][player].penalty));
      team.players()[player].secs_till_unpenalised(status.players[colour][player].secs_till_unpenalised);
    }
  }
  return state;
}

SimControl to_sim_control(const SimRequest& request, std::uint32_t revision, const Header& header) {
  SimControl control;
  control.header(header);
  control.revision(revision);
  control.command(static_cast<SimCommandKind>(request.kind));
  control.team(static_cast<std::uint8_t>(std::max(request.team, 0)));
  control.player(static_cast<std::uint8_t>(request.player));
  control.place(idl_pose(request.place));
  return control;
}

std::optional<ProcessRequest> process_request_of(const GameEvent& event) {
  const auto& process = event.process();
  ProcessRequest request;
  switch (process.kind()) {
    case PROCESS_KILL: request.kind = ProcessRequest::Kind::Kill; break;
    case PROCESS_RESTART: request.kind = ProcessRequest::Kind::Restart; break;
    case PROCESS_STALL: request.kind = ProcessRequest::Kind::Stall; break;
    case PROCESS_KILL_AND_RESTART: request.kind = ProcessRequest::Kind::KillAndRestart; break;
    default: return std::nullopt;
  }
  switch (process.target()) {
    case TARGET_ROBOT:
      if (process.team() > 1 || !league::is_player(process.player())) return std::nullopt;
      request.target = {script::ProcessTarget::Kind::Robot,
                        {static_cast<league::Team>(process.team()), static_cast<int>(process.player())}};
      break;
    case TARGET_CONTROLLER: request.target.kind = script::ProcessTarget::Kind::Controller; break;
    case TARGET_SIMULATOR: request.target.kind = script::ProcessTarget::Kind::Simulator; break;
    default: return std::nullopt;
  }
  request.delay_ms = process.delay_ms();
  return request;
}

}  // namespace fourlegs::game_controller
