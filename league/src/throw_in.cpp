#include "fourlegs/league/throw_in.hpp"

namespace fourlegs::league {

Point throw_in_point_in_kicker_frame(Point ball_exit_in_kicker_frame) {
  const bool left_side = ball_exit_in_kicker_frame.x_cm < kFieldCentre.x_cm;
  const bool defending_half = ball_exit_in_kicker_frame.y_cm < kFieldCentre.y_cm;
  return Point{left_side ? kThrowInLeftXCm : kThrowInRightXCm,
               defending_half ? kThrowInFromGoalLineCm : kFieldCentre.y_cm};
}

// Red's half and side must be judged in red's frame, the world's half turn.
Point throw_in_point(Point ball_exit_world, Team kicked_out_by) {
  const Point exit_in_kicker_frame = world_to_team(ball_exit_world, kicked_out_by);
  return team_to_world(throw_in_point_in_kicker_frame(exit_in_kicker_frame), kicked_out_by);
}

}  // namespace fourlegs::league
