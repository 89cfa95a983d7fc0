#include <fourlegs/world_sim/simulation.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace fourlegs::world_sim {

namespace {

// Separate, reproducible random streams for each robot's ball handling and camera noise.
uint32_t stream_seed(uint32_t seed, int slot, uint32_t stream) {
  return seed * 2654435761u + static_cast<uint32_t>(slot) * 97u + stream * 7919u;
}

bool in_contact(const std::vector<RobotContact>& contacts, int slot) {
  return std::any_of(contacts.begin(), contacts.end(),
                     [slot](const RobotContact& c) { return c.first_slot == slot || c.second_slot == slot; });
}

}  // namespace

Simulation::Simulation(uint32_t seed, std::vector<int> slots, const RealityGap& gap)
    : physics_(seed, gap.head), slots_(std::move(slots)) {
  for (int slot : slots_) {
    if (slot < 0 || slot >= kRobotSlots)
      throw std::invalid_argument("robot slot " + std::to_string(slot) + " does not exist");
    takes_part_[static_cast<size_t>(slot)] = true;
  }
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    if (!takes_part(slot)) {
      physics_.remove_robot(slot);
      continue;
    }
    ball_handlers_[static_cast<size_t>(slot)] = std::make_unique<BallHandler>(stream_seed(seed, slot, 1), gap.kick);
    cameras_[static_cast<size_t>(slot)] =
        std::make_unique<CameraRenderer>(stream_seed(seed, slot, 2), true, gap.camera);
  }
}

bool Simulation::takes_part(int slot) const {
  return slot >= 0 && slot < kRobotSlots && takes_part_[static_cast<size_t>(slot)];
}

void Simulation::command(int slot, const RobotCommand& command) {
  if (!takes_part(slot)) return;
  commands_[static_cast<size_t>(slot)] = command;
  physics_.set_walk(slot, command.walk);
  physics_.set_head(slot, command.head);
}

std::optional<std::string> Simulation::control(const ControlRequest& request) {
  std::optional<std::string> refused = apply_control(request);
  // A pause changes no state a robot sees (a paused world publishes no frame) and comes in wall
  // time (a simulator stall): it is left out, so a stalled run fingerprints as an unstalled one.
  if (request.kind == ControlRequest::Kind::Pause || request.kind == ControlRequest::Kind::Resume) return refused;
  referee_.add(static_cast<int>(request.kind)).add(request.slot).add(request.place.x_cm).add(request.place.y_cm);
  referee_.add(request.place.heading_deg).add(static_cast<int>(request.kicking_off)).add(refused.has_value());
  return refused;
}

std::optional<std::string> Simulation::apply_control(const ControlRequest& request) {
  using Kind = ControlRequest::Kind;
  const bool for_robot =
      request.kind == Kind::PlaceRobot || request.kind == Kind::RemoveRobot || request.kind == Kind::ReturnRobot;
  if (for_robot && !takes_part(request.slot)) {
    return "robot " +
           std::string(league::team_name(static_cast<league::Team>(team_of_slot(std::max(request.slot, 0))))) + " " +
           std::to_string(player_of_slot(std::max(request.slot, 0))) + " does not take part in this match";
  }
  try {
    switch (request.kind) {
      case Kind::PlaceBall:
        if (auto holder = physics_.ball_holder()) ball_handlers_[static_cast<size_t>(*holder)]->ball_taken_away();
        physics_.place_ball({request.place.x_cm, request.place.y_cm});
        break;
      case Kind::PlaceRobot:
        ball_handlers_[static_cast<size_t>(request.slot)]->reset();
        physics_.place_robot(request.slot, request.place);
        cameras_[static_cast<size_t>(request.slot)]->forget_motion();
        break;
      case Kind::RemoveRobot:
        ball_handlers_[static_cast<size_t>(request.slot)]->reset();
        physics_.remove_robot(request.slot);
        break;
      case Kind::ReturnRobot: physics_.return_robot(request.slot, request.place); break;
      case Kind::Pause: paused_ = true; break;
      case Kind::Resume: paused_ = false; break;
      case Kind::ResetKickoff:
        for (int slot : slots_) ball_handlers_[static_cast<size_t>(slot)]->reset();
        physics_.reset_kickoff(request.kicking_off);
        for (int slot = 0; slot < kRobotSlots; ++slot) {
          if (!takes_part(slot)) physics_.remove_robot(slot);
        }
        break;
    }
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

// Each robot's ball handling in slot order, so that at most one robot takes the ball per
// frame and the order never depends on timing (determinism).
void Simulation::handle_ball() {
  for (int slot : slots_) {
    const RobotState state = physics_.robot(slot);
    if (!state.on_field) continue;
    auto& handler = *ball_handlers_[static_cast<size_t>(slot)];
    const auto holder = physics_.ball_holder();
    BallHandlingInput input;
    input.robot_pose = state.pose;
    input.robot_velocity_cm_s = state.velocity_cm_s;
    input.robot_turn_deg_s = state.turn_deg_s;
    input.head_actual = state.head;
    input.ball_cm = physics_.ball_position_cm();
    input.ball_velocity_cm_s = physics_.ball_velocity_cm_s();
    input.kick_request = commands_[static_cast<size_t>(slot)].kick;
    input.pushed = in_contact(last_contacts_, slot);
    input.ball_held_by_other = holder && *holder != slot;
    const auto output = handler.update(input);
    commands_[static_cast<size_t>(slot)].kick = Kick::None;  // a kick request counts once
    switch (output.action) {
      case BallHandlingOutput::Action::Hold: physics_.hold_ball(slot, output.chin_offset_cm); break;
      case BallHandlingOutput::Action::Release:
      case BallHandlingOutput::Action::SetVelocity:
        physics_.set_ball_velocity(output.ball_velocity_cm_s);
        physics_.kicked_by(slot);
        break;
      case BallHandlingOutput::Action::None: break;
    }
  }
}

void Simulation::step() {
  if (paused_) return;
  handle_ball();
  physics_.step_frame();
  last_contacts_ = physics_.contacts();
}

void Simulation::render_camera(int slot, std::vector<uint8_t>& yuyv_out) {
  if (!takes_part(slot)) throw std::invalid_argument("robot slot " + std::to_string(slot) + " has no camera");
  cameras_[static_cast<size_t>(slot)]->render(physics_.camera_pose(slot), physics_.scene(), slot, yuyv_out);
}

void Simulation::roll_ball(league::Point velocity_cm_s) {
  if (!std::isfinite(velocity_cm_s.x_cm) || !std::isfinite(velocity_cm_s.y_cm)) {
    throw std::invalid_argument("roll_ball: the velocity must be finite");
  }
  physics_.set_ball_velocity(Eigen::Vector3d(velocity_cm_s.x_cm, velocity_cm_s.y_cm, 0.0));
}

const cv::Mat& Simulation::camera_classes(int slot) const {
  if (!takes_part(slot)) throw std::invalid_argument("robot slot " + std::to_string(slot) + " has no camera");
  return cameras_[static_cast<size_t>(slot)]->last_classes();
}

uint64_t Simulation::kicks_rejected() const {
  uint64_t total = 0;
  for (int slot : slots_) total += ball_handlers_[static_cast<size_t>(slot)]->kicks_rejected();
  return total;
}

fingerprint::FrameDigest Simulation::digest(uint32_t frame) const {
  fingerprint::FrameDigest digest;
  digest.frame = frame;
  const Eigen::Vector3d ball = physics_.ball_position_cm();
  const Eigen::Vector3d ball_velocity = physics_.ball_velocity_cm_s();
  fingerprint::Hasher hash_ball;
  for (int axis = 0; axis < 3; ++axis) hash_ball.add(ball[axis]).add(ball_velocity[axis]);
  digest.ball = hash_ball.value();
  fingerprint::Hasher holder;
  holder.add(physics_.ball_holder().value_or(-1)).add(static_cast<uint64_t>(physics_.holding_ms()));
  digest.holder = holder.add(physics_.last_touch().value_or(-1)).value();
  digest.referee = referee_.value();
  for (int slot : slots_) {
    const RobotState robot = physics_.robot(slot);
    fingerprint::Hasher body;
    body.add(robot.pose.x_cm).add(robot.pose.y_cm).add(robot.pose.heading_deg);
    body.add(robot.velocity_cm_s.x()).add(robot.velocity_cm_s.y()).add(robot.turn_deg_s).add(robot.on_field);
    body.add(robot.head.tilt_deg).add(robot.head.pan_deg).add(robot.head.crane_deg).add(robot.head.mouth_deg);
    digest.robots[static_cast<size_t>(slot)] = body.value();
  }
  return digest;
}

}  // namespace fourlegs::world_sim
