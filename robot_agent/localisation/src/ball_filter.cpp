#include "fourlegs/localisation/ball_filter.hpp"

#include <fourlegs/league/angles.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "square.hpp"

namespace fourlegs::localisation {

using detail::sq;

namespace {

// Rolling on carpet: a constant deceleration plus drag proportional to speed (the carpet model
// world_sim measures: 40 cm/s^2 and 0.5 /s), so a kicked ball's predicted path stops where the
// real one does instead of rolling on for ever.
constexpr double kRollingDecelerationCmS2 = 40.0;
constexpr double kRollingDragPerS = 0.5;
// Unmodelled acceleration (robots brushing the ball, bounces): white noise on the velocity.
constexpr double kAccelerationSigmaCmS2 = 150.0;
// A visual ball's error: the distance a fixed fraction (radius and ground projection both scale
// with it) plus a floor, the bearing a few degrees.
constexpr double kBallDistanceSigmaFraction = 0.08;
constexpr double kBallDistanceSigmaFloorCm = 2.0;
constexpr double kBallBearingSigmaDeg = 3.0;
// Gate at chi-square 99.9 % for two degrees of freedom; after this many refused balls in a row
// the ball really is somewhere else (kicked, grabbed and carried, or the self estimate jumped)
// and the filter restarts there.
constexpr double kBallGate = 13.82;
constexpr int kResetAfterOutliers = 3;
// After a (re)start the velocity is unknown: any speed a kick gives the ball.
constexpr double kInitialVelocitySigmaCmS = 100.0;

}  // namespace

void BallFilter::reset_at(const league::Point& global) {
  state_ << global.x_cm, global.y_cm, 0.0, 0.0;
  covariance_ =
      Eigen::Vector4d(sq(10.0), sq(10.0), sq(kInitialVelocitySigmaCmS), sq(kInitialVelocitySigmaCmS)).asDiagonal();
  valid_ = true;
  outliers_in_a_row_ = 0;
}

void BallFilter::predict(int frames) {
  if (!valid_) return;
  const double dt = kFrameSeconds;
  const double q = sq(kAccelerationSigmaCmS2);
  for (int i = 0; i < frames; ++i) {
    const double speed = std::hypot(state_(2), state_(3));
    const double new_speed = std::max(0.0, speed - (kRollingDecelerationCmS2 + kRollingDragPerS * speed) * dt);
    const double slow_down = speed > 0.0 ? new_speed / speed : 0.0;
    state_(0) += state_(2) * dt;
    state_(1) += state_(3) * dt;
    state_(2) *= slow_down;
    state_(3) *= slow_down;
    // The covariance goes through the Jacobian of that step: the constant deceleration only
    // turns with the direction of motion, so only the drag shrinks the velocity's spread (and a
    // ball at rest keeps its velocity uncertainty, ready for the next kick).
    Eigen::Matrix4d transition = Eigen::Matrix4d::Identity();
    transition(0, 2) = dt;
    transition(1, 3) = dt;
    transition(2, 2) = 1.0 - kRollingDragPerS * dt;
    transition(3, 3) = 1.0 - kRollingDragPerS * dt;
    Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();
    for (int axis = 0; axis < 2; ++axis) {
      noise(axis, axis) = q * dt * dt * dt * dt / 4.0;
      noise(axis, axis + 2) = noise(axis + 2, axis) = q * dt * dt * dt / 2.0;
      noise(axis + 2, axis + 2) = q * dt * dt;
    }
    covariance_ = transition * covariance_ * transition.transpose() + noise;
  }
}

bool BallFilter::update(const league::Point& local, const league::Pose& self) {
  const league::Point global = league::local_to_global(self, local);
  if (!valid_) {
    reset_at(global);
    return true;
  }
  // The percept's error along and across the line of sight, turned into the team frame.
  const double distance_cm = std::hypot(local.x_cm, local.y_cm);
  const double ray_rad = league::deg_to_rad(self.heading_deg + league::local_heading_deg(local));
  const double along_sigma_cm = kBallDistanceSigmaFraction * distance_cm + kBallDistanceSigmaFloorCm;
  const double across_sigma_cm =
      std::max(distance_cm, kBallDistanceSigmaFloorCm) * league::deg_to_rad(kBallBearingSigmaDeg);
  const Eigen::Rotation2Dd ray(ray_rad);
  const Eigen::Matrix2d r = ray.toRotationMatrix() *
                            Eigen::Vector2d(sq(along_sigma_cm), sq(across_sigma_cm)).asDiagonal() *
                            ray.toRotationMatrix().transpose();
  const Eigen::Vector2d innovation(global.x_cm - state_(0), global.y_cm - state_(1));
  const Eigen::Matrix2d s = covariance_.topLeftCorner<2, 2>() + r;
  const Eigen::Matrix2d s_inverse = s.inverse();
  const double mahalanobis_sq = innovation.dot(s_inverse * innovation);
  if (!(mahalanobis_sq < kBallGate)) {
    if (++outliers_in_a_row_ >= kResetAfterOutliers) reset_at(global);
    return false;
  }
  outliers_in_a_row_ = 0;
  // H = [I 0], so the gain is the first two columns of the covariance through S^-1.
  const Eigen::Matrix<double, 4, 2> gain = covariance_.leftCols<2>() * s_inverse;
  state_ += gain * innovation;
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, 0) = 1.0;
  h(1, 1) = 1.0;
  const Eigen::Matrix4d i_kh = Eigen::Matrix4d::Identity() - gain * h;
  covariance_ = i_kh * covariance_ * i_kh.transpose() + gain * r * gain.transpose();
  return true;
}

}  // namespace fourlegs::localisation
