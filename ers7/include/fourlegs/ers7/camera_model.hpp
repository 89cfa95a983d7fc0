#pragma once
// The ERS-7 camera as a pinhole (reference-facts: 208 x 160 pixels, 56.9 x 45.2 degrees, 30 Hz).
// Image coordinates follow OpenCV: pixel (i, j) has its centre at (i, j), so the image spans
// [-0.5, 207.5] x [-0.5, 159.5] and the optical axis meets it at (103.5, 79.5).
// Camera axes: x right, y down, z forward (optical axis).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <optional>

namespace fourlegs::ers7 {

inline constexpr int kImageWidth = 208;
inline constexpr int kImageHeight = 160;
inline constexpr double kHorizontalFovDeg = 56.9;
inline constexpr double kVerticalFovDeg = 45.2;
inline constexpr std::size_t kYuyvImageBytes = static_cast<std::size_t>(kImageWidth) * kImageHeight * 2;

// Points nearer than this in front of the camera are clipped away; project() rejects them.
inline constexpr double kCameraNearPlaneCm = 1.0;

struct CameraIntrinsics {
  double fx_px = 0.0;  // focal length in pixels, horizontal
  double fy_px = 0.0;
  double cx_px = 0.0;  // principal point, OpenCV convention (pixel centres at integers)
  double cy_px = 0.0;
};

struct CameraPose {
  Eigen::Vector3d position_cm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d world_from_camera = Eigen::Matrix3d::Identity();
};

// From the fields of view: fx = (width / 2) / tan(hfov / 2), likewise fy; principal point at
// the image centre.
CameraIntrinsics ers7_intrinsics();

// The image point of a world point, or nullopt when it lies behind the camera (camera depth
// at or below kCameraNearPlaneCm). The result may lie outside the image.
std::optional<Eigen::Vector2d> project(const CameraIntrinsics& intrinsics, const CameraPose& camera,
                                       const Eigen::Vector3d& world_point_cm);

// The unit direction, in the frame world_from_camera maps to, of the ray through an image point.
Eigen::Vector3d pixel_ray(const CameraIntrinsics& intrinsics, const CameraPose& camera, const Eigen::Vector2d& pixel);

// Where the ray through an image point meets the horizontal plane z = plane_height_cm, or
// nullopt when the ray runs parallel to it or away from it (at or above the horizon for the
// ground).
std::optional<Eigen::Vector3d> intersect_plane(const CameraIntrinsics& intrinsics, const CameraPose& camera,
                                               const Eigen::Vector2d& pixel, double plane_height_cm);

}  // namespace fourlegs::ers7
