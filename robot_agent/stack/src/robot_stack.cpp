#include <fourlegs/stack/robot_stack.hpp>

#include <utility>

namespace fourlegs::stack {

RobotStack::RobotStack(league::Team team, int player, player::BehaviourKind behaviour,
                       perception::ColourTable colour_table, const player::BehaviourOptions& options)
    : vision_(std::move(colour_table), team), world_model_(team, player), player_(team, player, behaviour, options) {}

bool sends_team_message(std::uint64_t frame, std::uint64_t frames_run, const player::TeamShare& share) {
  if (frame % kTeamMessageEveryFrames != 0 || share.penalised) return false;
  return share.game_state.has_value() || frames_run >= kStateWaitFrames;
}

StackOutput RobotStack::step(const StackInput& input) {
  for (int player : input.teammates_lost) world_model_.forget_teammate(player, input.frame);
  percepts_ = vision_.process(input.image_yuyv, input.image_width, input.image_height, input.body.head, input.frame);
  world_model_.set_ball_held(player_.holds_ball());
  const localisation::WorldModel& model = world_model_.update(percepts_, input.body, input.new_reports, input.game);
  player_.step(model, actuator_);
  StackOutput output;
  output.command = actuator_.end_frame();
  output.share = player_.share(model);
  return output;
}

}  // namespace fourlegs::stack
