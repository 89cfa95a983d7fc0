#include "probe_world.hpp"

#include <cmath>
#include <initializer_list>
#include <string_view>

#include "fourlegs/league/angles.hpp"
#include "fourlegs/league/formations.hpp"
#include "fourlegs/league/frame_clock.hpp"
#include "fourlegs/league/roles.hpp"
#include "fourlegs/player/behaviour_inputs.hpp"

namespace fourlegs::probe {

using nlohmann::json;

namespace {

// What a value is, for messages: the JSON type and, for a string, the string itself (so
// "NaN" given as a string is named).
std::string describe(const json& value) {
  if (value.is_string()) return "string \"" + value.get<std::string>() + "\"";
  return std::string(value.type_name());
}

void check_keys(const json& object, const std::string& path, std::initializer_list<std::string_view> allowed) {
  if (!object.is_object()) throw ProbeError(path + " must be an object, got " + describe(object));
  for (const auto& [key, value] : object.items()) {
    bool known = false;
    for (std::string_view name : allowed) known = known || key == name;
    if (known) continue;
    std::string list;
    for (std::string_view name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
    throw ProbeError("unknown key \"" + key + "\" in " + path + "; allowed keys: " + list);
  }
}

double number(const json& value, const std::string& path) {
  if (!value.is_number()) {
    throw ProbeError(path + " must be a number, got " + describe(value) +
                     " (JSON has no NaN or infinity: give a finite number)");
  }
  const double result = value.get<double>();
  if (!std::isfinite(result)) throw ProbeError(path + " must be finite, got " + value.dump());
  return result;
}

double number_at_least(const json& value, const std::string& path, double min) {
  const double result = number(value, path);
  if (result < min) throw ProbeError(path + " must be >= " + json(min).dump() + ", got " + value.dump());
  return result;
}

int integer(const json& value, const std::string& path, int min, int max) {
  if (!value.is_number_integer()) throw ProbeError(path + " must be an integer, got " + describe(value));
  const auto result = value.get<std::int64_t>();
  if (result < min || result > max) {
    throw ProbeError(path + " must be in " + std::to_string(min) + ".." + std::to_string(max) + ", got " +
                     value.dump());
  }
  return static_cast<int>(result);
}

bool boolean(const json& value, const std::string& path) {
  if (!value.is_boolean()) throw ProbeError(path + " must be true or false, got " + describe(value));
  return value.get<bool>();
}

// Counts and frame numbers: no upper bound worth naming, but they must fit an int.
constexpr int kMaxCount = 1'000'000'000;

league::Point parse_point(const json& value, const std::string& path) {
  check_keys(value, path, {"x", "y"});
  if (!value.contains("x") || !value.contains("y")) throw ProbeError(path + " needs both \"x\" and \"y\" (cm)");
  return {number(value["x"], path + ".x"), number(value["y"], path + ".y")};
}

role::Role parse_role(const json& value, const std::string& path) {
  if (value.is_string()) {
    if (auto role = league::role_from_name(value.get<std::string>())) return *role;
  } else if (value.is_number_integer()) {
    const auto code = value.get<std::int64_t>();
    if (code >= 0 && code <= 255) {
      if (auto role = league::role_from_code(static_cast<std::uint8_t>(code))) return *role;
    }
  }
  std::string names;
  for (const auto& entry : league::kRoleNames) names += (names.empty() ? "" : ", ") + std::string(entry.name);
  throw ProbeError(path + " must be a role name (" + names + ") or its code 0..5, got " + value.dump());
}

formation::Formation parse_formation(const json& value, const std::string& path) {
  if (value.is_string()) {
    if (auto formation = league::formation_from_name(value.get<std::string>())) return *formation;
  } else if (value.is_number_integer()) {
    const auto signal = value.get<std::int64_t>();
    if (signal >= 0 && signal <= 255) {
      if (auto formation = league::formation_from_signal(static_cast<std::uint8_t>(signal))) return *formation;
    }
  }
  std::string names;
  for (const auto& entry : league::kFormationNames) {
    names += (names.empty() ? "" : ", ") + std::string(entry.name) + " (" +
             std::to_string(static_cast<int>(entry.formation)) + ")";
  }
  throw ProbeError(path + " must be a formation name or signal number: " + names + "; got " + value.dump());
}

void parse_self(const json& value, ProbeWorld& world) {
  const std::string path = "world.self";
  check_keys(value, path, {"x", "y", "heading", "position_variance", "heading_variance"});
  if (value.contains("x")) world.self.x_cm = number(value["x"], path + ".x");
  if (value.contains("y")) world.self.y_cm = number(value["y"], path + ".y");
  if (value.contains("heading")) world.self.heading_deg = number(value["heading"], path + ".heading");
  if (value.contains("position_variance"))
    world.position_variance_cm2 = number_at_least(value["position_variance"], path + ".position_variance", 0.0);
  if (value.contains("heading_variance"))
    world.heading_variance_deg2 = number_at_least(value["heading_variance"], path + ".heading_variance", 0.0);
}

void parse_ball(const json& value, ProbeWorld& world) {
  const std::string path = "world.ball";
  check_keys(value, path, {"x", "y", "seen", "distance", "heading", "vx", "vy"});
  if (value.contains("x")) world.ball.x_cm = number(value["x"], path + ".x");
  if (value.contains("y")) world.ball.y_cm = number(value["y"], path + ".y");
  if (value.contains("seen")) world.ball_seen = boolean(value["seen"], path + ".seen");
  if (value.contains("distance")) {
    world.ball_distance_cm = number_at_least(value["distance"], path + ".distance", 0.0);
    world.ball_distance_given = true;
  }
  if (value.contains("heading")) {
    world.ball_heading_deg = league::normaliseAngle_180(number(value["heading"], path + ".heading"));
    world.ball_heading_given = true;
  }
  if (value.contains("vx")) world.ball_velocity_cm_per_frame.x_cm = number(value["vx"], path + ".vx");
  if (value.contains("vy")) world.ball_velocity_cm_per_frame.y_cm = number(value["vy"], path + ".vy");
}

void parse_contested(const json& value, ProbeWorld& world) {
  const std::string path = "world.contested";
  if (value.is_boolean()) {
    world.contested.contested = value.get<bool>();
    return;
  }
  if (!value.is_object()) {
    throw ProbeError(path + " must be true/false or an object of the 5.2.5 inputs, got " + describe(value));
  }
  check_keys(value, path,
             {"gps_obstacles_between", "gps_obstacles_behind", "rear_leg_effort_left", "rear_leg_effort_right",
              "paw_left", "paw_right"});
  ProbeContested& c = world.contested;
  if (value.contains("gps_obstacles_between"))
    c.gps_obstacles_between = integer(value["gps_obstacles_between"], path + ".gps_obstacles_between", 0, kMaxCount);
  if (value.contains("gps_obstacles_behind"))
    c.gps_obstacles_behind = integer(value["gps_obstacles_behind"], path + ".gps_obstacles_behind", 0, kMaxCount);
  if (value.contains("rear_leg_effort_left"))
    c.rear_leg_effort_left = number_at_least(value["rear_leg_effort_left"], path + ".rear_leg_effort_left", 0.0);
  if (value.contains("rear_leg_effort_right"))
    c.rear_leg_effort_right = number_at_least(value["rear_leg_effort_right"], path + ".rear_leg_effort_right", 0.0);
  if (value.contains("paw_left")) c.paw_left = boolean(value["paw_left"], path + ".paw_left");
  if (value.contains("paw_right")) c.paw_right = boolean(value["paw_right"], path + ".paw_right");
}

ProbeTeammate parse_teammate(const json& value, const std::string& path) {
  check_keys(
      value, path,
      {"player", "x", "y", "heading", "time_to_reach_ball", "lost_ball", "grabbed", "role", "penalised", "valid"});
  if (!value.contains("player")) throw ProbeError(path + " needs \"player\" (1..4)");
  ProbeTeammate mate;
  mate.player = integer(value["player"], path + ".player", 1, 4);
  if (value.contains("x")) mate.pose.x_cm = number(value["x"], path + ".x");
  if (value.contains("y")) mate.pose.y_cm = number(value["y"], path + ".y");
  if (value.contains("heading")) mate.pose.heading_deg = number(value["heading"], path + ".heading");
  if (value.contains("time_to_reach_ball"))
    mate.time_to_reach_ball_ms = number(value["time_to_reach_ball"], path + ".time_to_reach_ball");
  if (value.contains("lost_ball")) mate.lost_ball = boolean(value["lost_ball"], path + ".lost_ball");
  if (value.contains("grabbed")) mate.grabbed = boolean(value["grabbed"], path + ".grabbed");
  if (value.contains("role")) mate.role = parse_role(value["role"], path + ".role");
  if (value.contains("penalised")) mate.penalised = boolean(value["penalised"], path + ".penalised");
  if (value.contains("valid")) mate.valid = boolean(value["valid"], path + ".valid");
  return mate;
}

void parse_look_at(const json& value, ProbeWorld& world) {
  const std::string path = "world.look_at";
  check_keys(value, path, {"x", "y", "z"});
  if (!value.contains("x") || !value.contains("y")) {
    throw ProbeError(path + " needs \"x\" (right) and \"y\" (forward), robot-local cm; \"z\" (up) defaults to 0");
  }
  LookAtPoint point;
  point.x_cm = number(value["x"], path + ".x");
  point.y_cm = number(value["y"], path + ".y");
  if (value.contains("z")) point.z_cm = number(value["z"], path + ".z");
  world.look_at = point;
}

league::Point self_point(const ProbeWorld& world) { return {world.self.x_cm, world.self.y_cm}; }

}  // namespace

ProbeWorld parse_world(const json& value) {
  ProbeWorld world;
  if (value.is_null()) return world;
  check_keys(
      value, "world",
      {"team", "player", "self", "ball", "grabbed", "contested", "own_goal_visible", "target_goal_visible", "obstacles",
       "obstacle_points_to_ball", "teammates", "lost_ball_frames", "formation", "attacker_last_frame", "dad",
       "time_to_reach_ball", "frames_since_teammate_message", "ms_since_game_controller", "look_at"});
  if (value.contains("team")) {
    const json& team = value["team"];
    const auto parsed = team.is_string() ? league::parse_team(team.get<std::string>()) : std::nullopt;
    if (!parsed) throw ProbeError("world.team must be \"blue\" or \"red\", got " + team.dump());
    world.team = *parsed;
  }
  if (value.contains("player")) world.player = integer(value["player"], "world.player", 1, 4);
  if (value.contains("self")) parse_self(value["self"], world);
  if (value.contains("ball")) parse_ball(value["ball"], world);
  if (value.contains("grabbed")) world.grabbed = boolean(value["grabbed"], "world.grabbed");
  if (value.contains("contested")) parse_contested(value["contested"], world);
  if (value.contains("own_goal_visible"))
    world.own_goal_visible = boolean(value["own_goal_visible"], "world.own_goal_visible");
  if (value.contains("target_goal_visible"))
    world.target_goal_visible = boolean(value["target_goal_visible"], "world.target_goal_visible");
  if (value.contains("obstacles")) {
    const json& list = value["obstacles"];
    if (!list.is_array()) throw ProbeError("world.obstacles must be an array of {x, y}, got " + describe(list));
    for (std::size_t i = 0; i < list.size(); ++i) {
      world.obstacles.push_back(parse_point(list[i], "world.obstacles[" + std::to_string(i) + "]"));
    }
  }
  if (value.contains("obstacle_points_to_ball")) {
    world.obstacle_points_to_ball =
        integer(value["obstacle_points_to_ball"], "world.obstacle_points_to_ball", 0, kMaxCount);
  }
  if (value.contains("teammates")) {
    const json& list = value["teammates"];
    if (!list.is_array()) throw ProbeError("world.teammates must be an array of objects, got " + describe(list));
    for (std::size_t i = 0; i < list.size(); ++i) {
      world.teammates.push_back(parse_teammate(list[i], "world.teammates[" + std::to_string(i) + "]"));
    }
  }
  if (value.contains("lost_ball_frames"))
    world.lost_ball_frames = integer(value["lost_ball_frames"], "world.lost_ball_frames", 0, kMaxCount);
  if (value.contains("formation")) world.formation = parse_formation(value["formation"], "world.formation");
  if (value.contains("attacker_last_frame"))
    world.attacker_last_frame = boolean(value["attacker_last_frame"], "world.attacker_last_frame");
  if (value.contains("dad")) world.dad_deg = league::normaliseAngle_0_360(number(value["dad"], "world.dad"));
  if (value.contains("time_to_reach_ball"))
    world.time_to_reach_ball_ms = number(value["time_to_reach_ball"], "world.time_to_reach_ball");
  if (value.contains("frames_since_teammate_message")) {
    const json& frames = value["frames_since_teammate_message"];
    world.frames_since_teammate_message =
        frames.is_null() ? std::nullopt
                         : std::optional<int>(integer(frames, "world.frames_since_teammate_message", 0, kMaxCount));
  }
  if (value.contains("ms_since_game_controller")) {
    const json& ms = value["ms_since_game_controller"];
    world.ms_since_game_controller =
        ms.is_null() ? std::nullopt : std::optional<double>(number_at_least(ms, "world.ms_since_game_controller", 0.0));
  }
  if (value.contains("look_at")) parse_look_at(value["look_at"], world);

  if (!world.ball_distance_given) world.ball_distance_cm = league::distance_cm(self_point(world), world.ball);
  if (!world.ball_heading_given) world.ball_heading_deg = league::relative_heading_deg(world.self, world.ball);
  return world;
}

league::Point ball_local(const ProbeWorld& world) {
  const double heading_rad = league::deg_to_rad(world.ball_heading_deg);
  return {-world.ball_distance_cm * std::sin(heading_rad), world.ball_distance_cm * std::cos(heading_rad)};
}

league::Point velocity_local(const ProbeWorld& world) {
  return league::global_to_local({0.0, 0.0, world.self.heading_deg}, world.ball_velocity_cm_per_frame);
}

localisation::WorldModel world_model(const ProbeWorld& world) {
  localisation::WorldModel model;
  model.team = static_cast<int>(world.team);
  model.player = world.player;
  model.self.pose = world.self;
  model.self.position_variance_cm2 = world.position_variance_cm2;
  model.self.heading_variance_deg2 = world.heading_variance_deg2;
  localisation::BallEstimate& ball = model.ball;
  ball.gps_valid = true;
  ball.visible = world.ball_seen;
  ball.lost_frames = world.lost_ball_frames;
  ball.global = world.ball;
  ball.local = ball_local(world);
  ball.distance_cm = world.ball_distance_cm;
  ball.heading_deg = world.ball_heading_deg;
  const league::Point velocity_local_cm_per_frame = velocity_local(world);
  ball.velocity_global_cm_s = {world.ball_velocity_cm_per_frame.x_cm * league::kFramesPerSecond,
                               world.ball_velocity_cm_per_frame.y_cm * league::kFramesPerSecond};
  ball.velocity_local_cm_s = {velocity_local_cm_per_frame.x_cm * league::kFramesPerSecond,
                              velocity_local_cm_per_frame.y_cm * league::kFramesPerSecond};
  model.own_goal.visible = world.own_goal_visible;
  model.target_goal.visible = world.target_goal_visible;
  for (const league::Point& obstacle : world.obstacles) model.gps_obstacles.push_back({obstacle, 1.0});
  model.body.paw_left = world.contested.paw_left;
  model.body.paw_right = world.contested.paw_right;
  model.game.formation = static_cast<int>(world.formation);
  return model;
}

skill::ContestedBallInputs contested_inputs(const ProbeWorld& world, const localisation::WorldModel& model) {
  skill::ContestedBallInputs inputs = player::contested_ball_inputs(model);
  const ProbeContested& given = world.contested;
  if (given.gps_obstacles_between) inputs.gps_obstacles_between_robot_and_ball = *given.gps_obstacles_between;
  if (given.gps_obstacles_behind) inputs.gps_obstacles_behind_robot = *given.gps_obstacles_behind;
  inputs.left_rear_rotator_max_step_pwm = given.rear_leg_effort_left;
  inputs.right_rear_rotator_max_step_pwm = given.rear_leg_effort_right;
  return inputs;
}

skill::AttackerSituation attacker_situation(const ProbeWorld& world, const localisation::WorldModel& model) {
  const bool contested =
      world.contested.contested.value_or(skill::is_ball_contested(contested_inputs(world, model)).contested);
  return player::attacker_situation(model, world.grabbed, contested);
}

}  // namespace fourlegs::probe
