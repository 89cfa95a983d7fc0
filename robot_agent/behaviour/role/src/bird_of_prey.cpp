#include "fourlegs/role/bird_of_prey.hpp"

#include <cmath>

#include "fourlegs/league/field.hpp"

namespace fourlegs::role {

BirdOfPreyTarget bird_of_prey_target(league::Point self, league::Point destination, league::Point ball) {
  const double dx = destination.x_cm - self.x_cm;
  const double dy = destination.y_cm - self.y_cm;
  const double length_sq = dx * dx + dy * dy;
  if (!(length_sq > 1e-9)) return {destination, false};
  // Where along the path the ball is nearest; a ball behind the robot or beyond the
  // destination is not in the way.
  const double along = ((ball.x_cm - self.x_cm) * dx + (ball.y_cm - self.y_cm) * dy) / length_sq;
  if (!(along > 0.0 && along < 1.0)) return {destination, false};
  const league::Point nearest{self.x_cm + along * dx, self.y_cm + along * dy};
  if (!(league::distance_cm(nearest, ball) < kBirdOfPreyClearanceCm)) return {destination, false};
  // Beside the ball on the robot's side of it; with the robot level with the ball, on the side
  // towards the field centre, where there is room.
  double side = self.x_cm - ball.x_cm;
  if (std::abs(side) < 1e-6) side = league::kFieldWidthCm / 2 - ball.x_cm;
  double waypoint_x_cm = ball.x_cm + (side < 0.0 ? -kBirdOfPreyClearanceCm : kBirdOfPreyClearanceCm);
  // A ball near a touch line is passed on its inner side rather than off the field.
  if (waypoint_x_cm < 0.0 || waypoint_x_cm > league::kFieldWidthCm) {
    waypoint_x_cm = ball.x_cm + (side < 0.0 ? kBirdOfPreyClearanceCm : -kBirdOfPreyClearanceCm);
  }
  return {{waypoint_x_cm, ball.y_cm}, true};
}

}  // namespace fourlegs::role
