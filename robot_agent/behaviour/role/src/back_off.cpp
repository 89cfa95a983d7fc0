#include "fourlegs/role/back_off.hpp"

#include <cmath>

namespace fourlegs::role {

PawBackOff update_paw_back_off(const PawBackOff& previous, bool left_paw, bool right_paw) {
  if (left_paw && right_paw) return {BackOffMove::StepBack, kPawBackOffFrames - 1};
  if (left_paw) return {BackOffMove::StepBackRight, kPawBackOffFrames - 1};
  if (right_paw) return {BackOffMove::StepBackLeft, kPawBackOffFrames - 1};
  if (previous.move != BackOffMove::None && previous.frames_left > 0) {
    return {previous.move, previous.frames_left - 1};
  }
  return {};
}

BackOffMove world_model_teammate_back_off(const TeammateBackOffInput& input) {
  const league::Point self{input.self.x_cm, input.self.y_cm};
  const double my_ball_distance_cm = league::distance_cm(self, input.ball);
  if (!(my_ball_distance_cm <= kTeammateBackOffBallDistanceCm)) return BackOffMove::None;
  for (const league::Point& mate : input.teammates) {
    if (league::distance_cm(self, mate) <= kTeammateBackOffDistanceCm &&
        league::distance_cm(mate, input.ball) < my_ball_distance_cm) {
      // Away from the teammate's side: a teammate on the right (local +x) -> step back left.
      return league::global_to_local(input.self, mate).x_cm > 0.0 ? BackOffMove::StepBackLeft
                                                                  : BackOffMove::StepBackRight;
    }
  }
  return BackOffMove::None;
}

NoGreenBackOff update_no_green_back_off(const NoGreenBackOff& previous, const NoGreenBackOffInput& input) {
  const bool looking_down = input.head_tilt_deg < kLookingDownTiltDeg;
  if (input.penalised || looking_down) return {};
  // Trigger below the threshold; keep going until the average is above it (the average's lag is
  // the hysteresis 6.3.2 wants).
  const bool keep_going = previous.active ? !(input.green_feature_average > kNoGreenAverageThreshold)
                                          : input.green_feature_average < kNoGreenAverageThreshold;
  if (!keep_going) return {};
  const int frames_active = previous.active ? previous.frames_active + 1 : 1;
  return {true, frames_active,
          frames_active <= kNoGreenStepBackFrames ? BackOffMove::StepBack : BackOffMove::TurnAround};
}

}  // namespace fourlegs::role
