#include "fourlegs/localisation/gps_obstacles.hpp"

#include <fourlegs/league/field.hpp>

#include <algorithm>
#include <cmath>

namespace fourlegs::localisation {

void GpsObstacleMap::decay(int frames) {
  const double factor = std::pow(kDecayPerFrame, std::max(frames, 0));
  for (GpsObstacle& obstacle : obstacles_) obstacle.confidence *= factor;
  std::erase_if(obstacles_, [](const GpsObstacle& o) { return o.confidence < kDropConfidence; });
}

void GpsObstacleMap::add(const std::vector<perception::ObstaclePoint>& visual, const league::Pose& self) {
  for (const perception::ObstaclePoint& point : visual) {
    const league::Point global = league::local_to_global(self, point.local);
    // Robots stand on the carpet: a point beyond it is a misprojection (a feature near the
    // horizon) or something past the field's edge, and caching it would only mislead (and
    // once made team messages too far off the field to send).
    if (!league::kCarpetRect.contains(global)) continue;
    GpsObstacle* nearest = nullptr;
    double nearest_cm = kMergeDistanceCm;
    for (GpsObstacle& obstacle : obstacles_) {
      const double d = league::distance_cm(obstacle.global, global);
      if (d <= nearest_cm) {
        nearest_cm = d;
        nearest = &obstacle;
      }
    }
    if (nearest != nullptr) {
      // Refresh: move toward the new sighting in proportion to how stale the cached one is.
      const double keep = nearest->confidence / (nearest->confidence + 1.0);
      nearest->global = {keep * nearest->global.x_cm + (1.0 - keep) * global.x_cm,
                         keep * nearest->global.y_cm + (1.0 - keep) * global.y_cm};
      nearest->confidence = 1.0;
      continue;
    }
    if (obstacles_.size() >= kMaxObstacles) {
      // Full: the faintest feature makes room for the one just seen.
      auto faintest =
          std::min_element(obstacles_.begin(), obstacles_.end(),
                           [](const GpsObstacle& a, const GpsObstacle& b) { return a.confidence < b.confidence; });
      *faintest = GpsObstacle{global, 1.0};
      continue;
    }
    obstacles_.push_back(GpsObstacle{global, 1.0});
  }
}

}  // namespace fourlegs::localisation
