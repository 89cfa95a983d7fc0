#include <fourlegs/league/angles.hpp>
#include <fourlegs/world_sim/camera.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace fourlegs::world_sim {

CameraPose camera_pose_from(const league::Pose& body_world, double camera_height_cm, double pan_deg, double tilt_deg) {
  const double heading_rad = league::deg_to_rad(body_world.heading_deg + pan_deg);
  const double tilt_rad = league::deg_to_rad(tilt_deg);
  // Camera axes (types.hpp): z along the line of sight, x to the right of it in the ground
  // plane (no roll), y = z cross x, which points down in the image.
  const Eigen::Vector3d forward(std::cos(tilt_rad) * std::cos(heading_rad), std::cos(tilt_rad) * std::sin(heading_rad),
                                std::sin(tilt_rad));
  const Eigen::Vector3d right(std::sin(heading_rad), -std::cos(heading_rad), 0.0);
  CameraPose pose;
  pose.position_cm = Eigen::Vector3d(body_world.x_cm, body_world.y_cm, camera_height_cm);
  pose.world_from_camera.col(0) = right;
  pose.world_from_camera.col(1) = forward.cross(right);
  pose.world_from_camera.col(2) = forward;
  return pose;
}

cv::Mat yuyv_to_bgr(const std::vector<std::uint8_t>& yuyv) {
  if (yuyv.size() != kYuyvImageBytes) {
    throw std::invalid_argument("yuyv_to_bgr: expected " + std::to_string(kYuyvImageBytes) +
                                " bytes (208 x 160 YUYV), got " + std::to_string(yuyv.size()));
  }
  // cvtColor only reads the source, so the const_cast never writes through.
  const cv::Mat packed(kImageHeight, kImageWidth, CV_8UC2, const_cast<std::uint8_t*>(yuyv.data()));
  cv::Mat bgr;
  cv::cvtColor(packed, bgr, cv::COLOR_YUV2BGR_YUYV);
  return bgr;
}

YuvColour yuyv_pixel(const std::vector<std::uint8_t>& yuyv, int x_px, int y_px) {
  if (yuyv.size() != kYuyvImageBytes || x_px < 0 || x_px >= kImageWidth || y_px < 0 || y_px >= kImageHeight) {
    throw std::invalid_argument("yuyv_pixel: pixel (" + std::to_string(x_px) + ", " + std::to_string(y_px) +
                                ") outside a 208 x 160 YUYV image of " + std::to_string(yuyv.size()) + " bytes");
  }
  const std::size_t pair = (static_cast<std::size_t>(y_px) * kImageWidth + static_cast<std::size_t>(x_px & ~1)) * 2;
  return YuvColour{yuyv[pair + ((x_px & 1) != 0 ? 2 : 0)], yuyv[pair + 1], yuyv[pair + 3]};
}

}  // namespace fourlegs::world_sim
