#pragma once
// The robot's vision (thesis 1.4.2, 2.1; DESIGN.md, "perception"): one YUYV camera frame and
// the head joints in, Percepts out. The stages, each in its own file under src/:
// colour classification and run-length blobs (segmentation.cpp), the ball (ball_detector.cpp),
// goals and beacons (landmark_detector.cpp), the horizon, green features and obstacles
// (field_features.cpp). Every geometric result is in the robot-local frame of percepts.hpp,
// through the camera pose ers7::camera_pose_from_head gives for the body at the origin.

#include <fourlegs/ers7/camera_model.hpp>
#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/perception/colour_table.hpp>
#include <fourlegs/perception/percepts.hpp>

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <span>

namespace fourlegs::perception {

struct Segmentation;  // src/segmentation.hpp

class VisionPipeline {
 public:
  // own_team tells teammates from opponents by the uniform colour (0 blue, 1 red).
  VisionPipeline(ColourTable table, league::Team own_team);
  ~VisionPipeline();
  VisionPipeline(VisionPipeline&&) noexcept;
  VisionPipeline& operator=(VisionPipeline&&) noexcept;

  // An image that is not width x height = 208 x 160 YUYV (66560 bytes), or head joints that
  // are not finite, is dropped: image_valid = false, counted, never processed.
  Percepts process(std::span<const std::uint8_t> yuyv, int width, int height, const ers7::HeadJoints& head,
                   std::uint64_t frame);

  std::uint64_t dropped_images() const { return dropped_images_; }
  // The colour classes of the last processed frame (CV_8UC1 of ColourClass), for tests and
  // debugging.
  const cv::Mat& classes() const { return classes_; }
  const ColourTable& colour_table() const { return table_; }

 private:
  ColourTable table_;
  league::Team own_team_;
  ers7::CameraIntrinsics intrinsics_;
  cv::Mat classes_;
  std::unique_ptr<Segmentation> segmentation_;
  std::uint64_t dropped_images_ = 0;
};

}  // namespace fourlegs::perception
