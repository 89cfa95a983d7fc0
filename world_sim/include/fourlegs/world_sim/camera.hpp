#pragma once
// The simulator's camera (DESIGN.md, "The simulator"): a pinhole model of the ERS-7 camera
// (reference-facts: 208 x 160 pixels, 56.9 x 45.2 degrees) and a renderer that paints each
// robot's image from its camera pose: the field through the ground homography, then ball,
// beacons, goals and robots far to near, then pixel noise. Output is YUV422 in YUYV byte
// order (Y0 U Y1 V per pixel pair), 208 * 160 * 2 bytes.
//
// With the reality gap's exposure (reality_gap.hpp) the image is blurred along the camera's
// motion since the last render, before the noise: the vision pipeline meets the smear.
//
// Image coordinates follow OpenCV: pixel (i, j) has its centre at (i, j), so the image spans
// [-0.5, 207.5] x [-0.5, 159.5] and the optical axis meets it at (103.5, 79.5).

#include <fourlegs/league/frames.hpp>
#include <fourlegs/world_sim/palette.hpp>
#include <fourlegs/world_sim/reality_gap.hpp>
#include <fourlegs/world_sim/types.hpp>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

namespace fourlegs::world_sim {

using ers7::CameraIntrinsics;
using ers7::ers7_intrinsics;
using ers7::kCameraNearPlaneCm;
using ers7::kYuyvImageBytes;
using ers7::project;

// The camera turns at most this much between two images of a moving robot; more is a placement.
inline constexpr double kMaxBlurTurnDeg = 45.0;

// ERS-7 body as the renderer draws other robots: a box on the ground about the pose.
inline constexpr double kRobotBodyLengthCm = 30.0;  // along the heading
inline constexpr double kRobotBodyWidthCm = 18.0;
inline constexpr double kRobotBodyHeightCm = 25.0;

// Beacons (reference-facts: radius 5, height 30, "two coloured bands on a white base"): the
// lower third is the white base, then the bottom band, then the top band, 10 cm each.
inline constexpr double kBeaconBandHeightCm = league::kBeaconHeightCm / 3.0;

// The simple camera pose of a robot: the camera over the body centre at camera_height_cm,
// looking along the body heading turned by pan_deg (positive left) and tilted by tilt_deg
// (0 horizontal, negative down), with no roll. The physics module replaces it with the pose
// from the head joints.
CameraPose camera_pose_from(const league::Pose& body_world, double camera_height_cm, double pan_deg, double tilt_deg);

// YUYV -> BGR for debugging and tests (cv::COLOR_YUV2BGR_YUYV). Throws std::invalid_argument
// unless the buffer holds exactly one image.
cv::Mat yuyv_to_bgr(const std::vector<std::uint8_t>& yuyv);

// The YUV of one pixel of a YUYV image: its own Y and the chroma of its pixel pair.
YuvColour yuyv_pixel(const std::vector<std::uint8_t>& yuyv, int x_px, int y_px);

class CameraRenderer {
 public:
  // Noise is on by default; everything the renderer draws follows from the seed and the
  // camera poses it is given, in order.
  explicit CameraRenderer(std::uint32_t seed, bool noise = true, CameraGap gap = {});

  // Renders the image of `camera` into yuyv_out (resized to kYuyvImageBytes). self_slot is the
  // robot whose camera it is, whose body is not drawn; -1 draws every robot on the field.
  void render(const CameraPose& camera, const Scene& scene, int self_slot, std::vector<std::uint8_t>& yuyv_out);

  // The colour classes of the last render, before packing and noise (CV_8UC1, values are
  // PaletteColour): the ground truth a vision test can compare its classification with.
  const cv::Mat& last_classes() const { return classes_; }
  // The motion blur of the last render, image pixels (horizontal, vertical); zero without it.
  Eigen::Vector2d last_blur_px() const { return last_blur_px_; }
  // Forgets the last camera pose: the next image has no motion blur (the robot was placed).
  void forget_motion() { previous_pose_.reset(); }

 private:
  void draw_objects(const CameraPose& camera, const Scene& scene, int self_slot);
  void pack_yuyv(std::vector<std::uint8_t>& yuyv_out) const;
  void add_noise(std::vector<std::uint8_t>& yuyv_out);
  // The image travel of the scene during the exposure, from the camera's turn since the last
  // render; zero for the first image and after a jump of more than kMaxBlurTurnDeg (a placement).
  Eigen::Vector2d blur_extent_px(const CameraPose& camera) const;
  void motion_blur(Eigen::Vector2d extent_px, std::vector<std::uint8_t>& yuyv);

  bool noise_;
  CameraGap gap_;
  std::optional<CameraPose> previous_pose_;
  Eigen::Vector2d last_blur_px_ = Eigen::Vector2d::Zero();
  cv::Mat yuv_;  // scratch: the image as one Y, U, V per pixel while it is blurred
  std::mt19937 rng_;
  CameraIntrinsics intrinsics_;
  cv::Mat classes_;                    // kImageHeight x kImageWidth, CV_8UC1
  std::vector<cv::Point> hull_input_;  // scratch for the beacons' silhouettes
  std::vector<cv::Point> hull_;
  // Noise of a few frames, split into its positive and negative parts so that two saturating
  // byte operations add it; each frame starts at a random offset into the table.
  std::vector<std::uint8_t> noise_up_;
  std::vector<std::uint8_t> noise_down_;
};

}  // namespace fourlegs::world_sim
