#include "fourlegs/probe/probe.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <string>

#include "fourlegs/ers7/head_kinematics.hpp"
#include "fourlegs/formation/ball_finding.hpp"
#include "fourlegs/formation/positions.hpp"
#include "fourlegs/formation/role_decision.hpp"
#include "fourlegs/formation/team_report.hpp"
#include "fourlegs/formation/time_to_reach.hpp"
#include "fourlegs/formation/wireless_down.hpp"
#include "fourlegs/player/behaviour_inputs.hpp"
#include "fourlegs/role/bird_of_prey.hpp"
#include "fourlegs/role/defender.hpp"
#include "fourlegs/role/goalie.hpp"
#include "fourlegs/role/striker.hpp"
#include "fourlegs/role/supporter.hpp"
#include "probe_world.hpp"

namespace fourlegs::probe {

using nlohmann::json;

namespace {

// Answers carry 6 decimals: enough for a micrometre or a microdegree, and readable.
inline constexpr double kAnswerResolution = 1e6;
// An "expect" number matches the answer within this, unless the request gives "tolerance".
inline constexpr double kDefaultExpectToleranceAbs = 1e-3;

// + 0.0 turns a rounded -0 into 0.
double rounded(double value) { return std::round(value * kAnswerResolution) / kAnswerResolution + 0.0; }

json point_json(league::Point point) { return {{"x_cm", rounded(point.x_cm)}, {"y_cm", rounded(point.y_cm)}}; }

json pose_json(const league::Pose& pose) {
  return {{"x_cm", rounded(pose.x_cm)}, {"y_cm", rounded(pose.y_cm)}, {"heading_deg", rounded(pose.heading_deg)}};
}

std::string role_string(role::Role role) { return std::string(role::role_name(role)); }

// The teammate reports as the formation layer reads them.
std::vector<formation::TeammateReport> teammate_reports(const ProbeWorld& world) {
  std::vector<formation::TeammateReport> reports;
  for (const ProbeTeammate& mate : world.teammates) {
    formation::TeammateReport report;
    report.player = mate.player;
    report.pose = mate.pose;
    report.time_to_reach_ball_ms = mate.time_to_reach_ball_ms;
    report.has_grabbed_ball = mate.grabbed;
    report.has_lost_ball = mate.lost_ball;
    report.role = mate.role;
    report.penalised = mate.penalised;
    report.valid = mate.valid;
    reports.push_back(report);
  }
  return reports;
}

json bird_of_prey_json(const ProbeWorld& world, league::Point destination) {
  const role::BirdOfPreyTarget target =
      role::bird_of_prey_target({world.self.x_cm, world.self.y_cm}, destination, world.ball);
  return {{"target", point_json(target.target)}, {"swooping", target.swooping}};
}

json supporter_position(const ProbeWorld& world, const localisation::WorldModel& model) {
  const std::vector<formation::TeammateReport> reports = teammate_reports(world);
  const role::SupporterPositionInput input = player::supporter_position_input(model, reports);
  json attacker = nullptr;
  if (const formation::TeammateReport* mate = player::attacker_mate(reports)) {
    attacker = {{"player", mate->player},
                {"position", point_json(input.attacker_mate->position)},
                {"grabbed", mate->has_grabbed_ball}};
  }
  const role::SupporterBasePosition base = role::get_supporter_pos(world.ball);
  const league::Point adjusted = role::adjusted_supporter_position(input);
  const league::Point position = formation::apply_minimum_supporter_back_line(world.ball, adjusted);
  return {{"zone", static_cast<int>(base.zone)},
          {"base",
           {{"sup_x_cm", rounded(base.sup_x_cm)},
            {"sup_y_cm", rounded(base.sup_y_cm)},
            {"offset_x_cm", rounded(base.offset_x_cm)}}},
          {"adjusted", point_json(adjusted)},
          {"position", point_json(position)},
          {"minimum_back_line_applied", position.y_cm != adjusted.y_cm},
          {"ball_seen", world.ball_seen},
          {"attacker_mate", attacker},
          {"bird_of_prey", bird_of_prey_json(world, position)}};
}

json striker_position(const ProbeWorld& world, const localisation::WorldModel&) {
  const league::Point position = role::striker_position(world.ball);
  return {{"zone", static_cast<int>(role::striker_zone(world.ball.y_cm))},
          {"position", point_json(position)},
          {"bird_of_prey", bird_of_prey_json(world, position)}};
}

json defender_position(const ProbeWorld& world, const localisation::WorldModel& model) {
  const league::Point position = role::defender_position(player::best_ball(model));
  const role::BallBlockInput block = player::defender_block_input(model, position);
  return {{"zone", static_cast<int>(role::defender_zone(world.ball.y_cm))},
          {"position", point_json(position)},
          {"in_position_cm", rounded(league::distance_cm({world.self.x_cm, world.self.y_cm}, position))},
          {"block", role::should_defender_block(block)},
          {"block_reachable_in_time",
           role::block_reachable_in_time(block.ball_local, block.ball_velocity_local_cm_per_frame)},
          {"facing_down_the_field", role::facing_down_the_field(world.self.heading_deg)},
          {"bird_of_prey", bird_of_prey_json(world, position)}};
}

std::string goalie_action_name(role::GoalieAction action) {
  switch (action) {
    case role::GoalieAction::Block: return "block";
    case role::GoalieAction::Clear: return "clear";
    case role::GoalieAction::Position: break;
  }
  return "position";
}

std::string goalie_clear_kick_name(role::GoalieClearKick kick);

json clear_plan_json(const role::GoalieClear& clear) {
  return {{"kick", goalie_clear_kick_name(clear.kick)},
          {"clear_heading_deg", clear.clear_heading_deg},
          {"stand", pose_json(clear.stand)}};
}

std::string goalie_clear_kick_name(role::GoalieClearKick kick) {
  switch (kick) {
    case role::GoalieClearKick::SwipeToTheRight: return "swipe_to_the_right";
    case role::GoalieClearKick::SwipeToTheLeft: return "swipe_to_the_left";
    case role::GoalieClearKick::PawKick: break;
  }
  return "paw_kick";
}

json goalie_position(const ProbeWorld&, const localisation::WorldModel& model) {
  const role::GoalieInput input = player::goalie_input(model);
  return {{"position", pose_json(role::goalie_position(input.ball_global))},
          {"action", goalie_action_name(role::decide_goalie_action(input))},
          {"block", role::should_goalie_block(input)},
          {"clear", role::should_goalie_clear(input)},
          {"clear_plan", clear_plan_json(role::goalie_clear(input.ball_global))}};
}

std::string field_third_name(skill::FieldThird third) {
  switch (third) {
    case skill::FieldThird::Defensive: return "defensive";
    case skill::FieldThird::Middle: return "middle";
    case skill::FieldThird::Offensive: break;
  }
  return "offensive";
}

json contested_json(const ProbeWorld& world, const localisation::WorldModel& model) {
  const skill::ContestedBallInputs inputs = contested_inputs(world, model);
  const skill::ContestedBall criteria = skill::is_ball_contested(inputs);
  return {{"contested", world.contested.contested.value_or(criteria.contested)},
          {"source", world.contested.contested ? "given" : "criteria"},
          {"by_gps_obstacles", criteria.by_gps_obstacles},
          {"by_rear_leg_effort", criteria.by_rear_leg_effort},
          {"by_front_paws", criteria.by_front_paws},
          {"gps_obstacles_between", inputs.gps_obstacles_between_robot_and_ball},
          {"gps_obstacles_behind", inputs.gps_obstacles_behind_robot}};
}

// Algorithm 5.1 through the selector, which refuses what validate() refuses.
skill::AttackerAction select_attacker_action(const ProbeWorld& world, const localisation::WorldModel& model) {
  skill::AttackerActionSelector selector;
  const auto action = selector.select(attacker_situation(world, model));
  if (!action) throw ProbeError("attacker action: " + selector.last_error());
  return *action;
}

json attacker_action(const ProbeWorld& world, const localisation::WorldModel& model) {
  const skill::AttackerAction action = select_attacker_action(world, model);
  return {{"action", std::string(skill::attacker_action_name(action.type))},
          {"dad_deg", rounded(action.dad_deg)},
          {"activate_distance_cm", rounded(action.activate_distance_cm)},
          {"activate_distance_auto", action.activate_distance_auto},
          {"requires_grab", skill::requires_grab(action.type)},
          {"selected_by", std::string(action.selected_by)},
          {"field_third", field_third_name(skill::field_third(world.ball.y_cm))},
          {"ball_near_edge", skill::ball_near_edge(world.ball)},
          {"ball_in_top_corner", skill::ball_in_top_corner(world.ball)},
          {"region_dad_deg", rounded(skill::desired_attack_direction_deg(world.ball))},
          {"ball_heading_deg", rounded(world.ball_heading_deg)},
          {"contested", contested_json(world, model)}};
}

struct TimeToReach {
  formation::TimeToReachBall terms;
  formation::TimeToReachBallInput input;
  std::string dad_source;
};

// 7.4.1 with the Player's inputs (the DAD of the ball's region, the obstacle points in dodgy
// dog's corridor), unless the request gives the DAD or the obstacle points.
TimeToReach compute_time_to_reach_ball(const ProbeWorld& world, const localisation::WorldModel& model) {
  TimeToReach result;
  result.input = player::time_to_reach_ball_input(model, world.attacker_last_frame, world.grabbed);
  result.dad_source = "ball_region";
  if (world.dad_deg) {
    result.input.dad_deg = *world.dad_deg;
    result.dad_source = "world";
  }
  if (world.obstacle_points_to_ball) result.input.obstacle_points_to_ball = *world.obstacle_points_to_ball;
  result.terms = formation::time_to_reach_ball(result.input);
  if (!result.terms.valid) throw ProbeError(result.terms.error);
  return result;
}

json time_to_reach_ball(const ProbeWorld& world, const localisation::WorldModel& model) {
  const TimeToReach t = compute_time_to_reach_ball(world, model);
  // The action the attacker would select here has a DAD of its own (chapter 5), which 7.4.1 does
  // not read: shown beside the DAD used.
  const skill::AttackerAction action = select_attacker_action(world, model);
  return {{"time_to_walk_to_ball_ms", rounded(t.terms.time_to_walk_to_ball_ms)},
          {"time_to_turn_towards_ball_ms", rounded(t.terms.time_to_turn_towards_ball_ms)},
          {"time_to_turn_to_dad_ms", rounded(t.terms.time_to_turn_to_dad_ms)},
          {"obstacle_delay_ms", rounded(t.terms.obstacle_delay_ms)},
          {"attacker_bonus_ms", rounded(t.terms.attacker_bonus_ms)},
          {"grabbing_bonus_ms", rounded(t.terms.grabbing_bonus_ms)},
          {"lost_ball_delay_ms", rounded(t.terms.lost_ball_delay_ms)},
          {"total_ms", rounded(t.terms.total_ms)},
          {"dad_deg", rounded(t.input.dad_deg)},
          {"dad_source", t.dad_source},
          {"selected_action", std::string(skill::attacker_action_name(action.type))},
          {"selected_action_dad_deg", rounded(action.dad_deg)},
          {"obstacle_points_to_ball", t.input.obstacle_points_to_ball}};
}

formation::WirelessDownInput wireless_input(const ProbeWorld& world) {
  return {world.frames_since_teammate_message, world.ms_since_game_controller};
}

json role_decision(const ProbeWorld& world, const localisation::WorldModel& model) {
  player::RoleDecisionSelf self;
  self.player = world.player;
  self.has_grabbed_ball = world.grabbed;
  self.wireless_down = formation::is_wireless_down(wireless_input(world));
  std::string time_source = "world";
  if (world.time_to_reach_ball_ms) {
    self.time_to_reach_ball_ms = *world.time_to_reach_ball_ms;
  } else if (world.player != role::kGoaliePlayer) {
    self.time_to_reach_ball_ms = compute_time_to_reach_ball(world, model).terms.total_ms;
    time_source = "time_to_reach_ball";
  }
  formation::RoleDecisionInput input;
  player::fill_role_decision_input(model, self, input);
  input.teammates = teammate_reports(world);
  const formation::RoleDecision decision = formation::decide_role(input);
  json team = json::array();
  for (const formation::PlayerRole& entry : decision.team) {
    team.push_back({{"player", entry.player}, {"role", role_string(entry.role)}});
  }
  json candidates = json::array();
  for (const formation::RoleCandidate& candidate : decision.candidates) {
    candidates.push_back(
        {{"player", candidate.player},
         {"pose", pose_json(candidate.pose)},
         {"time_to_reach_ball_ms", rounded(candidate.time_to_reach_ball_ms)},
         {"has_grabbed_ball", candidate.has_grabbed_ball},
         {"time_to_reach_second_position_ms", rounded(candidate.time_to_reach_second_position_ms)},
         {"time_to_reach_defender_position_ms", rounded(candidate.time_to_reach_defender_position_ms)}});
  }
  return {{"role", role_string(decision.role)},
          {"player", world.player},
          {"formation", std::string(formation::formation_name(world.formation))},
          {"wireless_down", decision.wireless_down},
          {"self_time_to_reach_ball_ms", rounded(input.self_time_to_reach_ball_ms)},
          {"self_time_to_reach_ball_source", world.player == role::kGoaliePlayer ? "goalie" : time_source},
          {"team", team},
          {"candidates", candidates},
          {"rejected_reports", decision.rejected_reports},
          {"last_rejected_report", decision.last_rejected_report}};
}

json head_joints_json(const ers7::HeadJoints& joints) {
  return {{"tilt_deg", rounded(joints.tilt_deg)},
          {"pan_deg", rounded(joints.pan_deg)},
          {"crane_deg", rounded(joints.crane_deg)}};
}

json head_angles(const ProbeWorld& world, const localisation::WorldModel&) {
  // Without a look-at point the head looks at the ball's centre, as ball tracking does (2.2.6).
  LookAtPoint point;
  std::string source = "world";
  if (world.look_at) {
    point = *world.look_at;
  } else {
    const league::Point ball = ball_local(world);
    point = {ball.x_cm, ball.y_cm, league::kBallRadiusCm};
    source = "ball";
  }
  const Eigen::Vector3d frame_point = ers7::look_at_point_from_robot_local({point.x_cm, point.y_cm}, point.z_cm);
  const ers7::LookAtSolution solution = ers7::solve_look_at(frame_point);
  if (solution.rejected) throw ProbeError("head angles: the look-at point is not finite");
  return {{"look_at",
           {{"x_cm", rounded(point.x_cm)},
            {"y_cm", rounded(point.y_cm)},
            {"z_cm", rounded(point.z_cm)},
            {"source", source}}},
          {"look_at_frame_cm", {rounded(frame_point.x()), rounded(frame_point.y()), rounded(frame_point.z())}},
          {"joints", head_joints_json(solution.joints)},
          {"unlimited", head_joints_json(solution.unlimited)},
          {"limited", solution.limited}};
}

json wireless_down(const ProbeWorld& world, const localisation::WorldModel&) {
  const bool down = formation::is_wireless_down(wireless_input(world));
  const auto fixed = formation::wireless_down_role(world.player);
  json frames = world.frames_since_teammate_message ? json(*world.frames_since_teammate_message) : json(nullptr);
  json ms = world.ms_since_game_controller ? json(rounded(*world.ms_since_game_controller)) : json(nullptr);
  return {{"wireless_down", down},
          {"frames_since_teammate_message", frames},
          {"ms_since_game_controller", ms},
          {"fixed_role", fixed ? json(role_string(*fixed)) : json(nullptr)}};
}

json ball_finding(const ProbeWorld& world, const localisation::WorldModel&) {
  const std::vector<formation::TeammateReport> reports = teammate_reports(world);
  const bool self_lost = formation::has_lost_ball(world.lost_ball_frames);
  const bool trigger = formation::should_start_distributed_ball_finding(self_lost, reports);
  const league::Point self{world.self.x_cm, world.self.y_cm};
  const auto position = formation::ball_finding_position(world.player, self, reports);
  // The whole assignment, as every robot computes it (Figure 7.5): this robot and its valid,
  // unpenalised field teammates.
  std::vector<formation::BallFindingPlayer> field_players;
  if (world.player != role::kGoaliePlayer) field_players.push_back({world.player, self});
  for (const formation::TeammateReport& report : reports) {
    if (!report.valid || report.penalised || report.player == role::kGoaliePlayer || report.player == world.player)
      continue;
    field_players.push_back({report.player, {report.pose.x_cm, report.pose.y_cm}});
  }
  json assignment = json::array();
  json position_number = nullptr;
  for (const formation::BallFindingAssignment& entry : formation::assign_ball_finding_positions(field_players)) {
    assignment.push_back(
        {{"player", entry.player}, {"position_number", entry.position_number}, {"target", point_json(entry.target)}});
    if (entry.player == world.player) position_number = entry.position_number;
  }
  return {{"self_has_lost_ball", self_lost},
          {"trigger", trigger},
          {"position", position ? point_json(*position) : json(nullptr)},
          {"position_number", position_number},
          {"assignment", assignment}};
}

// Every query reads the request's world and the world model the Player would read in it.
using QueryFunction = json (*)(const ProbeWorld&, const localisation::WorldModel&);

struct Query {
  std::string_view name;
  QueryFunction answer;
};

constexpr Query kQueries[] = {
    {"supporter_position", supporter_position},
    {"striker_position", striker_position},
    {"defender_position", defender_position},
    {"goalie_position", goalie_position},
    {"attacker_action", attacker_action},
    {"time_to_reach_ball", time_to_reach_ball},
    {"role", role_decision},
    {"head_angles", head_angles},
    {"wireless_down", wireless_down},
    {"ball_finding", ball_finding},
};
static_assert(std::size(kQueries) == std::size(kQueryNames));

std::string query_list() {
  std::string list;
  for (std::string_view name : kQueryNames) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

// Walks `expected` and compares each leaf with the same place in `actual`: numbers within the
// tolerance, everything else equal. An array in `expected` must match element by element.
void compare_expected(const json& expected, const json& actual, const std::string& path, double tolerance,
                      json& mismatches) {
  if (expected.is_object()) {
    if (!actual.is_object()) {
      mismatches.push_back({{"key", path}, {"expected", expected}, {"actual", actual}});
      return;
    }
    for (const auto& [key, value] : expected.items()) {
      const std::string child = path.empty() ? key : path + "." + key;
      if (!actual.contains(key)) {
        mismatches.push_back({{"key", child}, {"expected", value}, {"actual", "(missing)"}});
        continue;
      }
      compare_expected(value, actual[key], child, tolerance, mismatches);
    }
    return;
  }
  if (expected.is_array()) {
    if (!actual.is_array() || actual.size() != expected.size()) {
      mismatches.push_back({{"key", path}, {"expected", expected}, {"actual", actual}});
      return;
    }
    for (std::size_t i = 0; i < expected.size(); ++i) {
      compare_expected(expected[i], actual[i], path + "[" + std::to_string(i) + "]", tolerance, mismatches);
    }
    return;
  }
  const bool equal = expected.is_number() && actual.is_number()
                         ? std::abs(expected.get<double>() - actual.get<double>()) <= tolerance
                         : expected == actual;
  if (!equal) mismatches.push_back({{"key", path}, {"expected", expected}, {"actual", actual}});
}

}  // namespace

json ProbeSession::error_answer(const json& id, const json& query, const std::string& message) {
  json answer = {{"ok", false}, {"id", id}, {"error", message}, {"errors", ++errors_}};
  if (!query.is_null()) answer["query"] = query;
  return answer;
}

json ProbeSession::answer_checked(const json& request) {
  const json id = request.contains("id") ? request["id"] : json(nullptr);
  const json query = request.contains("query") ? request["query"] : json(nullptr);
  try {
    for (const auto& [key, value] : request.items()) {
      if (key != "query" && key != "world" && key != "id" && key != "expect" && key != "tolerance") {
        throw ProbeError("unknown key \"" + key +
                         "\" in the request; allowed keys: query, world, id, expect, tolerance");
      }
    }
    if (!query.is_string()) {
      throw ProbeError(query.is_null() ? "the request needs \"query\"; one of: " + query_list()
                                       : "\"query\" must be a string, one of: " + query_list());
    }
    const std::string name = query.get<std::string>();
    const auto found =
        std::find_if(std::begin(kQueries), std::end(kQueries), [&](const Query& q) { return q.name == name; });
    if (found == std::end(kQueries)) throw ProbeError("unknown query \"" + name + "\"; one of: " + query_list());
    double tolerance = kDefaultExpectToleranceAbs;
    if (request.contains("tolerance")) {
      const json& t = request["tolerance"];
      if (!t.is_number() || !std::isfinite(t.get<double>()) || t.get<double>() < 0.0) {
        throw ProbeError("\"tolerance\" must be a number >= 0 (cm, degrees or ms alike), got " + t.dump());
      }
      tolerance = t.get<double>();
    }
    if (request.contains("expect") && !request["expect"].is_object()) {
      throw ProbeError("\"expect\" must be an object of result keys, got " +
                       std::string(request["expect"].type_name()));
    }
    const ProbeWorld world = parse_world(request.contains("world") ? request["world"] : json(nullptr));
    json answer = {{"ok", true}, {"id", id}, {"query", name}, {"result", found->answer(world, world_model(world))}};
    if (request.contains("expect")) {
      json mismatches = json::array();
      compare_expected(request["expect"], answer["result"], "", tolerance, mismatches);
      const bool met = mismatches.empty();
      if (!met) ++expect_failures_;
      answer["expect"] = {{"met", met}, {"mismatches", mismatches}};
    }
    return answer;
  } catch (const ProbeError& error) {
    return error_answer(id, query, error.what());
  } catch (const std::exception& error) {
    return error_answer(id, query, std::string("internal error: ") + error.what());
  }
}

json ProbeSession::answer_request(const json& request) {
  if (!request.is_object()) {
    return error_answer(nullptr, nullptr,
                        "the request must be a JSON object {\"query\": ..., \"world\": {...}}, got " +
                            std::string(request.type_name()));
  }
  return answer_checked(request);
}

std::string ProbeSession::answer_line(std::string_view line) {
  json answer;
  try {
    answer = answer_request(json::parse(line));
  } catch (const json::exception& error) {
    // Syntax errors and numbers out of double's range (1e999) alike.
    answer = error_answer(nullptr, nullptr,
                          std::string("line is not JSON: ") + error.what() +
                              "; write one object a line, e.g. {\"query\": \"role\", \"world\": {}}");
  }
  // Strings of the input come back (id, unknown keys, the parser's "last read"): invalid UTF-8
  // in them is replaced rather than thrown on.
  return answer.dump(-1, ' ', false, json::error_handler_t::replace);
}

int run_probe(std::istream& in, std::ostream& out, std::ostream& err) {
  ProbeSession session;
  std::uint64_t lines = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (std::all_of(line.begin(), line.end(), [](unsigned char c) { return std::isspace(c); })) continue;
    ++lines;
    out << session.answer_line(line) << '\n' << std::flush;
  }
  err << "probe: " << lines << " requests, " << session.errors() << " errors, " << session.expect_failures()
      << " unmet expectations\n"
      << std::flush;
  return 0;
}

}  // namespace fourlegs::probe
