#include <fourlegs/comms/validation.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/formations.hpp>
#include <fourlegs/league/robot_id.hpp>
#include <fourlegs/league/roles.hpp>
#include <fourlegs/league/time_to_reach_ball.hpp>

#include <cmath>
#include <initializer_list>
#include <string_view>

namespace fourlegs::comms {

namespace {

constexpr unsigned kMaxPenaltyCode = 9;        // DAMAGE, reference-facts
constexpr unsigned kNobody = 255;              // "no robot" in world-state fields
constexpr float kMaxFieldCoordinateCm = 2000;  // far beyond the carpet: a broken pose (a removed robot is parked there)
constexpr unsigned kLastRole = static_cast<unsigned>(league::Role::Goalie);
constexpr unsigned kLastFormation = league::kFormationNames.size() - 1;
constexpr unsigned kAllPlayersMask = (1u << league::kPlayersPerTeam) - 1;

// Collects the first reason a message is invalid; later checks are skipped.
class Checker {
 public:
  Checker& finite(std::string_view field, float value) {
    if (!reason_ && !std::isfinite(value)) fail(field, "is not a finite number");
    return *this;
  }
  Checker& coordinate(std::string_view field, float value_cm) {
    finite(field, value_cm);
    if (!reason_ && std::fabs(value_cm) > kMaxFieldCoordinateCm) fail(field, "is off the field");
    return *this;
  }
  Checker& pose(std::string_view field, const Pose2D& pose) {
    return coordinate(field, pose.x_cm()).coordinate(field, pose.y_cm()).finite(field, pose.heading_deg());
  }
  // A position a robot or the simulator states: within league::kStatedArea.
  Checker& stated(std::string_view field, float x_cm, float y_cm) {
    finite(field, x_cm).finite(field, y_cm);
    if (!reason_ && !league::kStatedArea.contains({x_cm, y_cm})) {
      fail(field, "is (" + std::to_string(x_cm) + ", " + std::to_string(y_cm) + ") cm, more than " +
                      std::to_string(static_cast<int>(league::kStatedAreaMarginCm)) + " cm beyond the carpet");
    }
    return *this;
  }
  Checker& stated_pose(std::string_view field, const Pose2D& pose) {
    return stated(field, pose.x_cm(), pose.y_cm()).finite(field, pose.heading_deg());
  }
  // A variance: finite and at least 0.
  Checker& variance(std::string_view field, float value) {
    finite(field, value);
    if (!reason_ && value < 0) fail(field, "is " + std::to_string(value) + ", a variance below 0");
    return *this;
  }
  Checker& in_range(std::string_view field, double value, double low, double high) {
    if (!reason_ && !(value >= low && value <= high)) {
      fail(field,
           "is " + std::to_string(value) + ", outside [" + std::to_string(low) + ", " + std::to_string(high) + "]");
    }
    return *this;
  }
  Checker& team(std::string_view field, unsigned team) { return in_range(field, team, 0, 1); }
  Checker& player(std::string_view field, unsigned player) {
    return in_range(field, player, 1, league::kPlayersPerTeam);
  }
  Checker& robot(unsigned team_value, unsigned player_value) {
    return team("team", team_value).player("player", player_value);
  }
  Checker& robot_or_nobody(std::string_view field, unsigned team_value, unsigned player_value) {
    if (team_value == kNobody) return *this;
    return team(field, team_value).player(field, player_value);
  }
  Checker& header(const Header& h) {
    return in_range("header.sender.kind", static_cast<unsigned>(h.sender().kind()), 0,
                    static_cast<unsigned>(PROCESS_TOOL));
  }
  Checker& that(bool condition, std::string_view what) {
    if (!reason_ && !condition) reason_ = std::string(what);
    return *this;
  }
  Invalid result() const { return reason_; }

 private:
  void fail(std::string_view field, const std::string& what) { reason_ = std::string(field) + " " + what; }
  Invalid reason_;
};

}  // namespace

Invalid validate(const GameState& msg) {
  Checker check;
  check.header(msg.header())
      .in_range("state", static_cast<unsigned>(msg.state()), 0, static_cast<unsigned>(STATE_FINISHED))
      .team("kick_off_team", msg.kick_off_team())
      .in_range("secs_remaining", msg.secs_remaining(), 0, 24 * 3600);
  if (msg.drop_in_team() != kNobody) check.team("drop_in_team", msg.drop_in_team());
  for (unsigned t = 0; t < 2; ++t) {
    const auto& team = msg.teams()[t];
    check.that(team.team_colour() == t, "teams[i].team_colour must equal i (0 blue, 1 red)");
    check.in_range("teams[].formation", team.formation(), 0, kLastFormation);
    for (const auto& player : team.players()) {
      check.in_range("teams[].players[].penalty", player.penalty(), 0, kMaxPenaltyCode);
    }
  }
  return check.result();
}

Invalid validate(const GameEvent& msg) {
  Checker check;
  check.header(msg.header())
      .in_range("kind", static_cast<unsigned>(msg.kind()), 0, static_cast<unsigned>(EVENT_ROBOT_PLACED))
      .in_range("penalty", msg.penalty(), 0, kMaxPenaltyCode)
      .in_range("verdict", static_cast<unsigned>(msg.verdict()), 0, static_cast<unsigned>(VERDICT_MEASURE))
      .in_range("process.kind", static_cast<unsigned>(msg.process().kind()), 0,
                static_cast<unsigned>(PROCESS_KILL_AND_RESTART))
      .in_range("process.target", static_cast<unsigned>(msg.process().target()), 0,
                static_cast<unsigned>(TARGET_SIMULATOR))
      .pose("place", msg.place());
  if (msg.team() != kNobody) check.team("team", msg.team());
  if (msg.player() != 0) check.player("player", msg.player());
  if (msg.process().kind() != PROCESS_NONE && msg.process().target() == TARGET_ROBOT) {
    check.robot(msg.process().team(), msg.process().player());
  }
  return check.result();
}

Invalid validate(const TeamMessage& msg) {
  Checker check;
  check.header(msg.header())
      .robot(msg.team(), msg.player())
      .stated_pose("self.pose", msg.self().pose())
      .variance("self.position_variance", msg.self().position_variance())
      .variance("self.heading_variance", msg.self().heading_variance())
      .in_range("time_to_reach_ball_ms", msg.time_to_reach_ball_ms(), league::kTimeToReachBallMinMs,
                league::kTimeToReachClipMs)
      .in_range("role", msg.role(), 0, kLastRole)
      .in_range("formation", msg.formation(), 0, kLastFormation)
      .in_range("missing_players", msg.missing_players(), 0, kAllPlayersMask)
      .stated("ball", msg.ball().x_cm(), msg.ball().y_cm())
      .variance("ball.variance", msg.ball().variance());
  if (msg.game_state() != GAME_STATE_NOT_HEARD) {
    check.in_range("game_state", msg.game_state(), 0, static_cast<unsigned>(STATE_FINISHED));
  }
  return check.result();
}

Invalid validate(const SensorFrame& msg) {
  Checker check;
  check.header(msg.header())
      .robot(msg.team(), msg.player())
      .that(msg.image_width() == CAMERA_WIDTH && msg.image_height() == CAMERA_HEIGHT, "image must be 208x160")
      .that(msg.image_yuv422().size() == CAMERA_IMAGE_BYTES, "image_yuv422 must hold 208*160*2 = 66560 bytes")
      .finite("head.tilt_deg", msg.head().tilt_deg())
      .finite("head.pan_deg", msg.head().pan_deg())
      .finite("head.crane_deg", msg.head().crane_deg())
      .finite("head.mouth_deg", msg.head().mouth_deg())
      .finite("chest_ir_cm", msg.chest_ir_cm())
      .finite("rear_leg_effort", msg.rear_leg_effort())
      .finite("turn_effort", msg.turn_effort())
      .finite("odometry.forward_cm", msg.odometry().forward_cm())
      .finite("odometry.left_cm", msg.odometry().left_cm())
      .finite("odometry.turn_ccw_deg", msg.odometry().turn_ccw_deg());
  return check.result();
}

Invalid validate(const ActuatorCommand& msg) {
  Checker check;
  const auto& walk = msg.walk();
  check.header(msg.header())
      .robot(msg.team(), msg.player())
      .finite("walk.forward", walk.forward())
      .finite("walk.left", walk.left())
      .finite("walk.turn_ccw", walk.turn_ccw())
      .finite("head.tilt_deg", msg.head().tilt_deg())
      .finite("head.pan_deg", msg.head().pan_deg())
      .finite("head.crane_deg", msg.head().crane_deg())
      .finite("head.mouth_deg", msg.head().mouth_deg());
  // Thesis 3.2.3: one letter per walk component, 's' speed or 'd' step size.
  const std::string cmd_type = walk.cmd_type().to_string();
  bool letters_ok = cmd_type.size() == 3;
  for (char letter : cmd_type) letters_ok = letters_ok && (letter == 's' || letter == 'd');
  check.that(letters_ok, "walk.cmd_type must be three letters of 's' or 'd', e.g. \"ssd\"");
  return check.result();
}

Invalid validate(const WorldState& msg) {
  Checker check;
  const auto& ball = msg.ball();
  check.header(msg.header())
      .coordinate("ball.x_cm", ball.x_cm())
      .coordinate("ball.y_cm", ball.y_cm())
      .coordinate("ball.z_cm", ball.z_cm())
      .finite("ball.vx_cm_s", ball.vx_cm_s())
      .finite("ball.vy_cm_s", ball.vy_cm_s())
      .finite("ball.vz_cm_s", ball.vz_cm_s())
      .robot_or_nobody("last_touch", msg.last_touch_team(), msg.last_touch_player())
      .robot_or_nobody("holder", msg.holder_team(), msg.holder_player())
      .stated("ball", ball.x_cm(), ball.y_cm());
  for (const auto& robot : msg.robots()) {
    check.robot(robot.team(), robot.player());
    // A removed robot is parked off the carpet, out of everyone's way.
    if (robot.active()) {
      check.stated_pose("robots[].pose", robot.pose());
    } else {
      check.pose("robots[].pose", robot.pose());
    }
  }
  for (const auto& contact : msg.contacts()) {
    check.team("contacts[].team_a", contact.team_a()).player("contacts[].player_a", contact.player_a());
    check.team("contacts[].team_b", contact.team_b()).player("contacts[].player_b", contact.player_b());
  }
  return check.result();
}

Invalid validate(const SimControl& msg) {
  Checker check;
  check.header(msg.header())
      .in_range("command", static_cast<unsigned>(msg.command()), 0, static_cast<unsigned>(SIM_FRAME_DONE))
      .pose("place", msg.place());
  const bool concerns_robot = msg.command() == SIM_PLACE_ROBOT || msg.command() == SIM_REMOVE_ROBOT ||
                              msg.command() == SIM_RETURN_ROBOT || msg.command() == SIM_ROBOT_LEAVES ||
                              msg.command() == SIM_ROBOT_JOINS;
  if (concerns_robot) check.robot(msg.team(), msg.player());
  if (msg.command() == SIM_RESET_KICKOFF) check.team("team (the team kicking off)", msg.team());
  return check.result();
}

Invalid validate(const NetFaults& msg) {
  Checker check;
  check.header(msg.header());
  for (const auto& link : msg.links()) {
    check.in_range("links[].loss", link.loss(), 0.0, 1.0)
        .in_range("links[].duplicate", link.duplicate(), 0.0, 1.0)
        .in_range("links[].delay_ms", link.delay_ms(), 0, 60000)
        .in_range("links[].jitter_ms", link.jitter_ms(), 0, 60000);
    const std::pair<unsigned, unsigned> sides[] = {{link.from_team(), link.from_player()},
                                                   {link.to_team(), link.to_player()}};
    for (const auto& [team, player] : sides) {
      if (team == CONTROLLER_TEAM) {
        // The controller is one endpoint: it has no players.
        if (player != ANY_PLAYER) check.in_range("links[].player of the controller", player, ANY_PLAYER, ANY_PLAYER);
        continue;
      }
      if (team != ANY_TEAM) check.team("links[].team", team);
      if (player != ANY_PLAYER) check.player("links[].player", player);
    }
  }
  return check.result();
}

}  // namespace fourlegs::comms
