#include <fourlegs/ers7/camera_model.hpp>
#include <fourlegs/league/angles.hpp>

#include <cmath>

namespace fourlegs::ers7 {

namespace {
// Rays closer than this to parallel with a plane never meet it in front of the camera.
constexpr double kParallelEpsilon = 1e-9;
}  // namespace

CameraIntrinsics ers7_intrinsics() {
  CameraIntrinsics k;
  k.fx_px = (kImageWidth / 2.0) / std::tan(league::deg_to_rad(kHorizontalFovDeg) / 2.0);
  k.fy_px = (kImageHeight / 2.0) / std::tan(league::deg_to_rad(kVerticalFovDeg) / 2.0);
  k.cx_px = (kImageWidth - 1) / 2.0;
  k.cy_px = (kImageHeight - 1) / 2.0;
  return k;
}

std::optional<Eigen::Vector2d> project(const CameraIntrinsics& intrinsics, const CameraPose& camera,
                                       const Eigen::Vector3d& world_point_cm) {
  const Eigen::Vector3d p_cm = camera.world_from_camera.transpose() * (world_point_cm - camera.position_cm);
  if (p_cm.z() <= kCameraNearPlaneCm) return std::nullopt;
  return Eigen::Vector2d(intrinsics.fx_px * p_cm.x() / p_cm.z() + intrinsics.cx_px,
                         intrinsics.fy_px * p_cm.y() / p_cm.z() + intrinsics.cy_px);
}

Eigen::Vector3d pixel_ray(const CameraIntrinsics& intrinsics, const CameraPose& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d in_camera((pixel.x() - intrinsics.cx_px) / intrinsics.fx_px,
                                  (pixel.y() - intrinsics.cy_px) / intrinsics.fy_px, 1.0);
  return (camera.world_from_camera * in_camera).normalized();
}

std::optional<Eigen::Vector3d> intersect_plane(const CameraIntrinsics& intrinsics, const CameraPose& camera,
                                               const Eigen::Vector2d& pixel, double plane_height_cm) {
  const Eigen::Vector3d ray = pixel_ray(intrinsics, camera, pixel);
  const double rise_cm = plane_height_cm - camera.position_cm.z();
  if (std::abs(ray.z()) < kParallelEpsilon) return std::nullopt;
  const double along = rise_cm / ray.z();
  if (along <= 0.0) return std::nullopt;
  return camera.position_cm + along * ray;
}

}  // namespace fourlegs::ers7
