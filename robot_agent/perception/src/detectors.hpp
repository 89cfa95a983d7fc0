#pragma once
// The detectors of one frame and the camera geometry they share.

#include "segmentation.hpp"

#include <fourlegs/ers7/camera_model.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/perception/percepts.hpp>

#include <Eigen/Core>

#include <cmath>
#include <optional>

namespace fourlegs::perception {

// The camera of this frame in the robot-local frame (x right, y forward, z up, body centre on
// the ground at the origin).
struct FrameGeometry {
  const ers7::CameraIntrinsics& intrinsics;
  ers7::CameraPose camera;
  int width = 0;
  int height = 0;

  Eigen::Vector3d ray(double x_px, double y_px) const {
    return ers7::pixel_ray(intrinsics, camera, Eigen::Vector2d(x_px, y_px));
  }
  // Where the ray through an image point meets the plane z = plane_height_cm, robot-local.
  std::optional<league::Point> on_plane(double x_px, double y_px, double plane_height_cm) const {
    const auto p = ers7::intersect_plane(intrinsics, camera, Eigen::Vector2d(x_px, y_px), plane_height_cm);
    if (!p) return std::nullopt;
    return league::Point{p->x(), p->y()};
  }
  // Relative heading (positive left) of the vertical plane through the camera and the ray.
  double heading_deg(double x_px, double y_px) const {
    const Eigen::Vector3d r = ray(x_px, y_px);
    return league::local_heading_deg(league::Point{r.x(), r.y()});
  }
  // How the ray through an image point rises: the z component of R K^-1 (x, y, 1), not
  // normalised. Negative below the horizon; linear in x and y, so a scan can step it by
  // ray_rise_step per pixel.
  double ray_rise(double x_px, double y_px) const {
    const Eigen::Matrix3d& r = camera.world_from_camera;
    return r(2, 0) * (x_px - intrinsics.cx_px) / intrinsics.fx_px +
           r(2, 1) * (y_px - intrinsics.cy_px) / intrinsics.fy_px + r(2, 2);
  }
  double ray_rise_step(double dx_px, double dy_px) const {
    const Eigen::Matrix3d& r = camera.world_from_camera;
    return r(2, 0) * dx_px / intrinsics.fx_px + r(2, 1) * dy_px / intrinsics.fy_px;
  }
  // Whether the ray through an image point points below the horizon.
  bool below_horizon(double x_px, double y_px) const { return ray_rise(x_px, y_px) < 0.0; }
};

// Thesis 2.1, 2.2.1, 3.2.5 (ball_detector.cpp).
BallPercept detect_ball(const cv::Mat& classes, Segmentation& segmentation, const FrameGeometry& geometry);

// Thesis 4.2.3, 4.2.4, 4.3.5 and the beacons (landmark_detector.cpp). Beacon bands are found
// first, so that a band is never taken for a goal.
void detect_landmarks(const cv::Mat& classes, Segmentation& segmentation, const FrameGeometry& geometry,
                      Percepts& percepts);

// Algorithm 2.1's horizon points, the green feature count (6.3.2) and obstacle points (4.2.4)
// (field_features.cpp).
Horizon compute_horizon(const FrameGeometry& geometry);
int count_green_features(const cv::Mat& classes, const FrameGeometry& geometry);
void find_obstacles(const cv::Mat& classes, const FrameGeometry& geometry, league::Team own_team,
                    std::vector<ObstaclePoint>& obstacles);
// Points of the painted field lines (field_features.cpp).
void find_field_line_points(const cv::Mat& classes, const FrameGeometry& geometry, std::vector<FieldLinePoint>& points);

}  // namespace fourlegs::perception
