#include "fourlegs/localisation/world_model.hpp"

#include <algorithm>
#include <cmath>

namespace fourlegs::localisation {

int WorldModel::visual_obstacles_in_box(double min_x_cm, double max_x_cm, double min_y_cm, double max_y_cm) const {
  return static_cast<int>(std::count_if(visual_obstacles.begin(), visual_obstacles.end(), [&](const auto& point) {
    return point.local.x_cm >= min_x_cm && point.local.x_cm <= max_x_cm && point.local.y_cm >= min_y_cm &&
           point.local.y_cm <= max_y_cm;
  }));
}

int WorldModel::gps_obstacles_between(league::Point from, league::Point to, double corridor_width_cm,
                                      double min_confidence) const {
  const double dx = to.x_cm - from.x_cm;
  const double dy = to.y_cm - from.y_cm;
  const double length_sq = dx * dx + dy * dy;
  const double half_width_cm = corridor_width_cm / 2.0;
  int count = 0;
  for (const GpsObstacle& obstacle : gps_obstacles) {
    if (obstacle.confidence < min_confidence) continue;
    // Only beside the segment itself, not beyond its ends: "between" the robot and the ball.
    const double along =
        length_sq > 0.0
            ? ((obstacle.global.x_cm - from.x_cm) * dx + (obstacle.global.y_cm - from.y_cm) * dy) / length_sq
            : 0.0;
    if (along < 0.0 || along > 1.0) continue;
    const league::Point closest{from.x_cm + along * dx, from.y_cm + along * dy};
    if (league::distance_cm(closest, obstacle.global) <= half_width_cm) ++count;
  }
  return count;
}

int WorldModel::valid_teammate_count() const {
  int count = 0;
  for (const auto& teammate : teammates) {
    if (teammate && teammate->player != player && teammate->received_frame + kTeammateValidFrames >= frame) ++count;
  }
  return count;
}

}  // namespace fourlegs::localisation
