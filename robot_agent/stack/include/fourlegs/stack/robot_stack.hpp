#pragma once
// The onboard stack of one robot (DESIGN.md, "The onboard stack"), one call per vision frame:
//
//   sensors -> perception -> world model -> behaviour -> actuation -> command
//                team inbox, game state ----^             team share <-'
//
// No DDS here: the robot_agent shell converts samples to these structs and back, and tests
// and benchmarks drive the same stack with hand-made or simulated inputs.

#include <fourlegs/actuation/actuator.hpp>
#include <fourlegs/league/frame_clock.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/localisation/world_model.hpp>
#include <fourlegs/localisation/world_model_builder.hpp>
#include <fourlegs/perception/colour_table.hpp>
#include <fourlegs/perception/vision_pipeline.hpp>
#include <fourlegs/player/player.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace fourlegs::stack {

struct StackInput {
  std::uint64_t frame = 0;
  std::span<const std::uint8_t> image_yuyv;
  int image_width = 0;
  int image_height = 0;
  localisation::BodySensors body;
  std::vector<localisation::TeammateReport> new_reports;  // arrived since the last frame
  std::vector<int> teammates_lost;  // players DDS reported lost since the last frame (lease expired)
  localisation::GameInfo game;
};

struct StackOutput {
  actuation::ActuatorOutput command;
  player::TeamShare share;
};

// Team messages (DESIGN.md, team/message): a robot shares every kTeamMessageEveryFrames-th
// frame, and says nothing while it is penalised (off the field). A robot that has just started,
// or been restarted, also waits for the game state (gc/state is transient-local, so it comes
// with discovery) before its first message, for at most kStateWaitFrames of its own frames:
// until then its messages would tell its team it is in no phase at all, and without a
// controller it still speaks after the wait.
inline constexpr std::uint64_t kTeamMessageEveryFrames = 5;
inline constexpr std::uint64_t kStateWaitFrames = 2 * league::kFramesPerSecond;

// Whether the share of `frame` goes out; `frames_run` counts the frames this process has run.
bool sends_team_message(std::uint64_t frame, std::uint64_t frames_run, const player::TeamShare& share);

class RobotStack {
 public:
  RobotStack(league::Team team, int player, player::BehaviourKind behaviour, perception::ColourTable colour_table,
             const player::BehaviourOptions& options = {});

  StackOutput step(const StackInput& input);

  // Starts the self estimate from a known pose (a referee's placement, a test's start).
  void reset_pose(const league::Pose& pose) { world_model_.reset_pose(pose); }

  const localisation::WorldModel& world_model() const { return world_model_.model(); }
  const perception::Percepts& last_percepts() const { return percepts_; }
  const perception::VisionPipeline& vision() const { return vision_; }
  const actuation::Actuator& actuator() const { return actuator_; }
  const player::Player& player() const { return player_; }

 private:
  perception::VisionPipeline vision_;
  localisation::WorldModelBuilder world_model_;
  player::Player player_;
  actuation::Actuator actuator_;
  perception::Percepts percepts_;
};

}  // namespace fourlegs::stack
