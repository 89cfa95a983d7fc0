#pragma once
// The world-model ("GPS") ball of thesis 1.4.2 ("the ball is tracked using a single Kalman
// Filter") with the velocity of 2.2.2: a linear Kalman filter over (x, y, vx, vy) in the robot's
// team frame. The prediction rolls the ball with the carpet's friction; a visual ball is a local
// point turned global through the self estimate, gated against the prediction, so one bad
// percept cannot throw the ball across the field while a really moved ball (kicked, or the
// robot re-localised) is taken after a few frames in a row.

#include <fourlegs/league/frame_clock.hpp>
#include <fourlegs/league/frames.hpp>

#include <Eigen/Core>

namespace fourlegs::localisation {

// One vision frame (thesis: 30 Hz).
inline constexpr double kFrameSeconds = league::kFrameSeconds;

class BallFilter {
 public:
  // Rolls the ball on by `frames` vision frames.
  void predict(int frames);
  // A visual ball at `local` (robot frame) seen from `self` (global). Returns false when the
  // gate refused it as an outlier.
  bool update(const league::Point& local, const league::Pose& self);
  void reset_at(const league::Point& global);

  bool valid() const { return valid_; }
  league::Point position() const { return {state_(0), state_(1)}; }
  league::Point velocity_cm_s() const { return {state_(2), state_(3)}; }
  double position_variance_cm2() const { return (covariance_(0, 0) + covariance_(1, 1)) / 2.0; }
  int outliers_in_a_row() const { return outliers_in_a_row_; }

 private:
  Eigen::Vector4d state_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d covariance_ = Eigen::Matrix4d::Identity();
  bool valid_ = false;
  int outliers_in_a_row_ = 0;
};

}  // namespace fourlegs::localisation
