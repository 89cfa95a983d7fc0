#pragma once
// The simulated world of one match, without DDS: ODE physics, each robot's ball handling
// (grab and kicks) and camera. The world_sim process feeds it commands and referee requests
// and publishes what it returns; tests drive it directly.

#include <fourlegs/fingerprint/fingerprint.hpp>
#include <fourlegs/world_sim/ball_handling.hpp>
#include <fourlegs/world_sim/camera.hpp>
#include <fourlegs/world_sim/physics.hpp>
#include <fourlegs/world_sim/reality_gap.hpp>
#include <fourlegs/world_sim/types.hpp>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::world_sim {

// What one robot asks of its body for the next frame.
struct RobotCommand {
  WalkRequest walk;
  HeadJoints head;
  Kick kick = Kick::None;
};

// The referee's hands (sim/control), in the world frame.
struct ControlRequest {
  enum class Kind { PlaceBall, PlaceRobot, RemoveRobot, ReturnRobot, Pause, Resume, ResetKickoff };
  Kind kind = Kind::PlaceBall;
  int slot = -1;       // robot requests
  league::Pose place;  // PlaceBall uses x, y; PlaceRobot the whole pose
  league::Team kicking_off = league::Team::Blue;
};

class Simulation {
 public:
  // `slots`: the robots that take part in the match; the others stay off the field. `gap`: the
  // reality gap's models (reality_gap.hpp; ideal_world() turns them off).
  Simulation(uint32_t seed, std::vector<int> slots, const RealityGap& gap = {});

  bool takes_part(int slot) const;
  const std::vector<int>& slots() const { return slots_; }

  // Kept until the next step; a robot that sends nothing keeps its last command.
  void command(int slot, const RobotCommand& command);
  // Carries out a referee request; returns why it was refused (unknown robot, bad place).
  std::optional<std::string> control(const ControlRequest& request);
  bool paused() const { return paused_; }
  // Sets the ball rolling (cm/s, world frame), as a pass from off the scene would: for the
  // skill scenarios (a slowly rolling ball to grab). Throws std::invalid_argument unless finite.
  void roll_ball(league::Point velocity_cm_s);

  // One vision frame: ball handling for every robot in slot order, then physics.
  void step();
  void render_camera(int slot, std::vector<uint8_t>& yuyv_out);
  // The colour class of every pixel of the slot's last rendered image (CameraRenderer::
  // last_classes): ground truth for evaluating the robot's vision, never sent to a robot.
  const cv::Mat& camera_classes(int slot) const;

  RobotState robot(int slot) const { return physics_.robot(slot); }
  const Physics& physics() const { return physics_; }
  uint64_t kicks_rejected() const;

  // The world's state after the last step, hashed part by part (fingerprint.hpp): the ball,
  // who holds it, the referee's requests so far and each robot's body and head. `frame` is
  // the frame number world_sim gives the state.
  fingerprint::FrameDigest digest(uint32_t frame) const;

 private:
  std::optional<std::string> apply_control(const ControlRequest& request);
  void handle_ball();

  Physics physics_;
  std::vector<int> slots_;
  std::array<bool, kRobotSlots> takes_part_{};
  std::array<RobotCommand, kRobotSlots> commands_{};
  std::array<std::unique_ptr<BallHandler>, kRobotSlots> ball_handlers_;
  std::array<std::unique_ptr<CameraRenderer>, kRobotSlots> cameras_;
  std::vector<RobotContact> last_contacts_;
  bool paused_ = false;
  fingerprint::Hasher referee_;  // every control request, carried out or refused, in order
};

}  // namespace fourlegs::world_sim
