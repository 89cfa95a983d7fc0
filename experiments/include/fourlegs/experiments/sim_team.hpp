#pragma once
// Robots' full onboard stacks (stack::RobotStack) playing in one process on the simulator,
// in lockstep, without DDS: the skill scenarios and the thesis's experiments run on it. Each frame every robot gets its
// rendered image and sensors, its stack answers, and the answers drive the simulator; team messages go to teammates
// every 5 frames, as over the wireless. The game state is whatever the test sets (no referee here).

#include <fourlegs/localisation/world_model.hpp>
#include <fourlegs/player/player.hpp>
#include <fourlegs/stack/robot_stack.hpp>
#include <fourlegs/world_sim/simulation.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace fourlegs::experiments {

// The simulator's sensors of one robot as the stack reads them, and a frame's actuator output
// as the simulator takes it: the conversions robot_agent makes through DDS, without DDS.
localisation::BodySensors body_of(const world_sim::RobotState& state);
world_sim::RobotCommand to_sim(const actuation::ActuatorOutput& output);

struct SimRobot {
  int slot = 0;
  league::Team team = league::Team::Blue;
  int player = 1;
  std::unique_ptr<stack::RobotStack> stack;
  stack::StackOutput last_output;
  double last_step_us = 0.0;  // the stack's time for the last frame
};

class SimTeam {
 public:
  // `slots` take part; each runs the behaviour of its team. `stationary` robots are on the
  // field too, without a stack: they stand where they are put (the thesis's obstacles, 4.4.2).
  // `gap`: the simulator's reality gap (world_sim/reality_gap.hpp), the defaults of every match.
  // `blue_options`: the blue team's behaviour options (an experiment's variant).
  SimTeam(std::uint32_t seed, const std::vector<int>& slots, player::BehaviourKind blue = player::BehaviourKind::Thesis,
          player::BehaviourKind red = player::BehaviourKind::Baseline, const std::vector<int>& stationary = {},
          const world_sim::RealityGap& gap = {}, const player::BehaviourOptions& blue_options = {});

  // Every robot of both teams hears this game state (a PLAYING game by default) ...
  localisation::GameInfo& game() { return game_; }
  // ... unless a source gives each robot its own (a referee's: penalties and the ball-out
  // signal differ by team and player). The frame's last_heard_frame is set by step().
  using GameSource = std::function<localisation::GameInfo(league::Team team, int player)>;
  void set_game_source(GameSource source) { game_source_ = std::move(source); }
  // One frame. `observe` (if given) sees each robot right after its stack answered, before
  // the physics moves on: the image, the percepts and the truth are of the same instant.
  void step(const std::function<void(const SimRobot&)>& observe = {});
  void run(int frames);

  world_sim::Simulation& sim() { return sim_; }
  const world_sim::Simulation& sim() const { return sim_; }
  SimRobot& robot(int slot);
  bool has_stack(int slot) const;
  std::uint64_t frame() const { return frame_; }

  // Ground truth helpers (world frame).
  league::Point ball_world() const;
  league::Pose pose_world(int slot) const;
  // Places a robot and tells its localisation (if it has a stack), as a referee's placement.
  void place_robot(int slot, const league::Pose& world_pose);
  // Places the ball, at rest on the carpet (world frame).
  void place_ball(league::Point world);

 private:
  world_sim::Simulation sim_;
  std::vector<SimRobot> robots_;
  localisation::GameInfo game_;
  GameSource game_source_;
  std::uint64_t frame_ = 0;
  std::vector<std::uint8_t> image_;
};

}  // namespace fourlegs::experiments
