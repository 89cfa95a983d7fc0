#pragma once
// The GPS obstacles of thesis 5.2.5: "tracked by caching obstacle features detected by the
// vision module and decaying them as time goes by". Each frame's visual obstacle points are
// turned global through the self estimate; a point near a cached one refreshes it, a new one
// is added; every frame the confidences decay and the faint ones are dropped.

#include <fourlegs/localisation/world_model.hpp>

#include <vector>

namespace fourlegs::localisation {

class GpsObstacleMap {
 public:
  // Confidence kept per frame: it halves in about 23 frames (0.8 s), about the time a robot
  // takes to walk past another, and falls below kDropConfidence after about 3 s.
  static constexpr double kDecayPerFrame = 0.97;
  static constexpr double kDropConfidence = 0.1;
  // Points closer than this are one obstacle feature (a robot is about 30 cm long).
  static constexpr double kMergeDistanceCm = 15.0;
  // Bounded: the 2005 message carried at most 24 obstacle cells; the cache holds a few robots'
  // worth of features.
  static constexpr std::size_t kMaxObstacles = 64;

  // One frame: decay by `frames` vision frames, then add the points of this frame.
  void decay(int frames);
  void add(const std::vector<perception::ObstaclePoint>& visual, const league::Pose& self);
  void clear() { obstacles_.clear(); }
  const std::vector<GpsObstacle>& obstacles() const { return obstacles_; }

 private:
  std::vector<GpsObstacle> obstacles_;
};

}  // namespace fourlegs::localisation
