// Distributed ball finding (thesis 7.6): when every field player has lost the ball, each goes
// to its position of Figure 7.5 and looks around there.
#include <fourlegs/formation/ball_finding.hpp>
#include <fourlegs/player/behaviour_inputs.hpp>
#include <fourlegs/player/locomotion.hpp>
#include "player_state.hpp"

namespace fourlegs::player {

namespace {

using localisation::WorldModel;

}  // namespace

bool Player::State::distributed_ball_finding(const WorldModel& model, actuation::Actuator& actuator) {
  // 7.6 distributed ball finding: every valid teammate (and this robot) has lost the ball.
  const std::vector<formation::TeammateReport>& mates = role_input.teammates;
  const bool lost = formation::has_lost_ball(model.ball.lost_frames);
  if (!mates.empty() && formation::should_start_distributed_ball_finding(lost, mates)) {
    if (auto target = formation::ball_finding_position(player, self_point(model), mates, ball_finding_rotation)) {
      // At its position the robot looks for the ball (7.6: "to look for the ball quickly"):
      // the finding routine of chapter 2 with its spin, not only the head scan (a freeze guard: a
      // robot that stood at its position facing away from the ball froze a game).
      if (arrived(model.self.pose, {*target, std::nullopt})) {
        activity = "ball finding (7.6): look around";
        // Fewer than three finders: after looking around in vain, on to the next position.
        if (++looking_around_frames >= formation::kLookAroundFrames && formation::ball_finders(player, mates) < 3) {
          ++ball_finding_rotation;
          looking_around_frames = 0;
        }
        skill::TrackOptions options;
        options.attacker = true;
        const skill::TrackResult track = tracker.perform_track_and_find_ball(model, actuator, options);
        if (!track.body_controlled) actuator.walk(actuation::WalkCommand::stand());
        return true;
      }
      activity = "ball finding (7.6): go to position";
      looking_around_frames = 0;
      position_at(model, actuator, *target);
      return true;
    }
  }
  return false;
}

}  // namespace fourlegs::player
