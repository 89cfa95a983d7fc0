#include <fourlegs/experiments/sim_team.hpp>

#include <fourlegs/perception/colour_table.hpp>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

namespace fourlegs::experiments {

namespace {

constexpr int kStatePlaying = 3;

localisation::TeammateReport report_of(const SimRobot& robot, std::uint64_t frame) {
  const player::TeamShare& share = robot.last_output.share;
  localisation::TeammateReport report;
  report.player = robot.player;
  report.received_frame = frame;
  report.pose = share.pose;
  report.position_variance_cm2 = share.position_variance_cm2;
  report.heading_variance_deg2 = share.heading_variance_deg2;
  report.time_to_reach_ball_ms = share.time_to_reach_ball_ms;
  report.has_grabbed_ball = share.has_grabbed_ball;
  report.has_seen_ball = share.has_seen_ball;
  report.has_lost_ball = share.has_lost_ball;
  report.role = static_cast<int>(share.role);
  report.role_counter = share.role_counter;
  report.penalised = share.penalised;
  report.ball_valid = share.ball_valid;
  report.ball = share.ball;
  report.ball_variance_cm2 = share.ball_variance_cm2;
  return report;
}

}  // namespace

localisation::BodySensors body_of(const world_sim::RobotState& state) {
  localisation::BodySensors body;
  body.head = state.head;
  body.paw_left = state.paw_left;
  body.paw_right = state.paw_right;
  body.chest_ir_cm = state.chest_ir_cm;
  body.rear_leg_effort = state.rear_leg_effort;
  body.turn_effort = state.turn_effort;
  body.odometry_forward_cm = state.odometry_since_last_frame.forward_cm;
  body.odometry_left_cm = state.odometry_since_last_frame.left_cm;
  body.odometry_turn_ccw_deg = state.odometry_since_last_frame.turn_ccw_deg;
  return body;
}

world_sim::RobotCommand to_sim(const actuation::ActuatorOutput& output) {
  world_sim::RobotCommand command;
  command.walk.forward = output.walk.forward;
  command.walk.left = output.walk.left;
  command.walk.turn_ccw = output.walk.turn_ccw;
  command.walk.cmd_type = output.walk.cmd_type.to_string();
  command.walk.walk_type = static_cast<int>(output.walk.walk_type);
  command.walk.minor_walk_type = output.walk.minor_walk_type;
  command.head = output.head;
  command.kick = static_cast<world_sim::Kick>(output.kick);
  return command;
}

namespace {
std::vector<int> all_slots(std::vector<int> slots, const std::vector<int>& stationary) {
  slots.insert(slots.end(), stationary.begin(), stationary.end());
  std::sort(slots.begin(), slots.end());
  return slots;
}
}  // namespace

SimTeam::SimTeam(std::uint32_t seed, const std::vector<int>& slots, player::BehaviourKind blue,
                 player::BehaviourKind red, const std::vector<int>& stationary, const world_sim::RealityGap& gap,
                 const player::BehaviourOptions& blue_options)
    : sim_(seed, all_slots(slots, stationary), gap) {
  const perception::ColourTable table = perception::ColourTable::load(perception::default_colour_table_path());
  for (int slot : slots) {
    SimRobot robot;
    robot.slot = slot;
    robot.team = world_sim::team_of_slot(slot) == 0 ? league::Team::Blue : league::Team::Red;
    robot.player = world_sim::player_of_slot(slot);
    const bool is_blue = robot.team == league::Team::Blue;
    robot.stack = std::make_unique<stack::RobotStack>(robot.team, robot.player, is_blue ? blue : red, table,
                                                      is_blue ? blue_options : player::BehaviourOptions{});
    robot.stack->reset_pose(league::world_to_team(sim_.robot(slot).pose, robot.team));
    robots_.push_back(std::move(robot));
  }
  game_.heard = true;
  game_.state = kStatePlaying;
}

bool SimTeam::has_stack(int slot) const {
  return std::any_of(robots_.begin(), robots_.end(), [slot](const SimRobot& robot) { return robot.slot == slot; });
}

SimRobot& SimTeam::robot(int slot) {
  for (auto& robot : robots_) {
    if (robot.slot == slot) return robot;
  }
  throw std::invalid_argument("robot slot " + std::to_string(slot) + " does not take part");
}

void SimTeam::step(const std::function<void(const SimRobot&)>& observe) {
  ++frame_;
  std::vector<localisation::TeammateReport> inbox[2];
  for (const auto& robot : robots_) {
    if (stack::sends_team_message(frame_, frame_, robot.last_output.share)) {
      inbox[static_cast<int>(robot.team)].push_back(report_of(robot, frame_));
    }
  }
  for (auto& robot : robots_) {
    sim_.render_camera(robot.slot, image_);
    stack::StackInput input;
    input.frame = frame_;
    input.image_yuyv = image_;
    input.image_width = ers7::kImageWidth;
    input.image_height = ers7::kImageHeight;
    input.body = body_of(sim_.robot(robot.slot));
    for (const auto& report : inbox[static_cast<int>(robot.team)]) {
      if (report.player != robot.player) input.new_reports.push_back(report);
    }
    input.game = game_source_ ? game_source_(robot.team, robot.player) : game_;
    input.game.last_heard_frame = frame_;
    const auto start = std::chrono::steady_clock::now();
    robot.last_output = robot.stack->step(input);
    robot.last_step_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    sim_.command(robot.slot, to_sim(robot.last_output.command));
    if (observe) observe(robot);
  }
  sim_.step();
}

void SimTeam::run(int frames) {
  for (int i = 0; i < frames; ++i) step();
}

league::Point SimTeam::ball_world() const {
  const Eigen::Vector3d ball = sim_.physics().ball_position_cm();
  return {ball.x(), ball.y()};
}

league::Pose SimTeam::pose_world(int slot) const { return sim_.robot(slot).pose; }

void SimTeam::place_robot(int slot, const league::Pose& world_pose) {
  world_sim::ControlRequest request;
  request.kind = world_sim::ControlRequest::Kind::PlaceRobot;
  request.slot = slot;
  request.place = world_pose;
  if (auto error = sim_.control(request)) throw std::invalid_argument(*error);
  if (!has_stack(slot)) return;
  SimRobot& placed = robot(slot);
  placed.stack->reset_pose(league::world_to_team(world_pose, placed.team));
}

void SimTeam::place_ball(league::Point world) {
  world_sim::ControlRequest request;
  request.kind = world_sim::ControlRequest::Kind::PlaceBall;
  request.place = {world.x_cm, world.y_cm, 0.0};
  if (auto error = sim_.control(request)) throw std::invalid_argument(*error);
}

}  // namespace fourlegs::experiments
