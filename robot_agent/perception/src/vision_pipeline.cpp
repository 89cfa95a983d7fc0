#include <fourlegs/perception/vision_pipeline.hpp>

#include "detectors.hpp"
#include "segmentation.hpp"

#include <cmath>
#include <utility>

namespace fourlegs::perception {

VisionPipeline::VisionPipeline(ColourTable table, league::Team own_team)
    : table_(std::move(table)),
      own_team_(own_team),
      intrinsics_(ers7::ers7_intrinsics()),
      classes_(ers7::kImageHeight, ers7::kImageWidth, CV_8UC1,
               cv::Scalar(static_cast<std::uint8_t>(ColourClass::Unknown))),
      segmentation_(std::make_unique<Segmentation>()) {}

VisionPipeline::~VisionPipeline() = default;
VisionPipeline::VisionPipeline(VisionPipeline&&) noexcept = default;
VisionPipeline& VisionPipeline::operator=(VisionPipeline&&) noexcept = default;

Percepts VisionPipeline::process(std::span<const std::uint8_t> yuyv, int width, int height,
                                 const ers7::HeadJoints& head, std::uint64_t frame) {
  Percepts percepts;
  percepts.frame = frame;
  const bool right_size = width == ers7::kImageWidth && height == ers7::kImageHeight &&
                          yuyv.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 2;
  const bool finite_head = std::isfinite(head.tilt_deg) && std::isfinite(head.pan_deg) && std::isfinite(head.crane_deg);
  if (!right_size || !finite_head) {
    ++dropped_images_;
    return percepts;
  }
  percepts.image_valid = true;

  // The camera in the robot-local frame: the body at the origin facing +y (heading 90).
  const FrameGeometry geometry{intrinsics_, ers7::camera_pose_from_head(league::Pose{0.0, 0.0, 90.0}, head), width,
                               height};
  classify_and_segment(yuyv, width, height, table_, classes_, *segmentation_);
  percepts.horizon = compute_horizon(geometry);
  percepts.ball = detect_ball(classes_, *segmentation_, geometry);
  detect_landmarks(classes_, *segmentation_, geometry, percepts);
  percepts.green_feature_count = count_green_features(classes_, geometry);
  find_obstacles(classes_, geometry, own_team_, percepts.obstacles);
  find_field_line_points(classes_, geometry, percepts.field_line_points);
  return percepts;
}

}  // namespace fourlegs::perception
