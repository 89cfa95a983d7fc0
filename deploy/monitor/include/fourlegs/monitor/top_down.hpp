#pragma once
// The top-down picture of a match from ground truth (sim/world) and the referee's view
// (gc/state): carpet, field lines, goals, beacons, robots, ball, ball holder and an overlay
// with score, game state, half and time. Image up = world +y (the yellow goal), right = +x, so
// blue defends the bottom edge.

#include <fourlegs/idl/game_state.h>
#include <fourlegs/idl/world_state.h>
#include <fourlegs/league/penalties.hpp>

#include <opencv2/core.hpp>

namespace fourlegs::monitor {

// 1.1 px/cm puts the whole carpet (401 x 600 cm) and the overlay into 448 x 704 pixels, small
// enough to encode about a hundred video frames per wall second.
inline constexpr double kDefaultPixelsPerCm = 1.1;
// The overlay band above the carpet, in pixels at any scale.
inline constexpr int kOverlayHeightPx = 40;

// Drawing colours (BGR), so tests and tools can look for them.
inline const cv::Scalar kCarpetColour{40, 128, 40};
inline const cv::Scalar kLineColour{255, 255, 255};
inline const cv::Scalar kBlueTeamColour{200, 80, 0};
inline const cv::Scalar kRedTeamColour{0, 0, 210};
inline const cv::Scalar kBlueGoalColour{230, 120, 0};
inline const cv::Scalar kYellowGoalColour{0, 220, 240};
inline const cv::Scalar kPinkColour{180, 105, 255};
inline const cv::Scalar kBallColour{0, 140, 255};
inline const cv::Scalar kHeadingColour{255, 255, 255};
inline const cv::Scalar kHolderRingColour{0, 255, 255};
inline const cv::Scalar kOverlayColour{40, 40, 40};

// The AIBO ERS-7's footprint seen from above, drawn as a rotated rectangle about the pose.
inline constexpr double kRobotLengthCm = league::kRobotFootprintLengthCm;
inline constexpr double kRobotWidthCm = league::kRobotFootprintWidthCm;
// The heading marker runs from the pose this far forward, beyond the body's nose.
inline constexpr double kHeadingMarkerCm = 26.0;
inline constexpr double kHolderRingRadiusCm = 22.0;

// Holds the static field, drawn once; each frame copies it and draws the moving parts on the
// copy, so a frame costs a copy and a few shapes. Thread-safe for concurrent render() calls.
class TopDownRenderer {
 public:
  explicit TopDownRenderer(double pixels_per_cm = kDefaultPixelsPerCm);

  // The picture of one moment; `game` may be null (no game state heard yet): the overlay says so.
  cv::Mat render(const WorldState& world, const GameState* game) const;
  // The same into `out` (reallocated only when its size or type differs), for per-frame reuse.
  void render_into(const WorldState& world, const GameState* game, cv::Mat& out) const;

  // Pixel of a world point (cm), rounded to the nearest pixel.
  cv::Point to_pixel(double x_cm, double y_cm) const;
  cv::Size size() const { return field_.size(); }
  double pixels_per_cm() const { return pixels_per_cm_; }
  // The static field without robots, ball or overlay text.
  const cv::Mat& field() const { return field_; }

 private:
  cv::Point2d to_pixel_exact(double x_cm, double y_cm) const;
  void draw_field();
  void draw_robots(const WorldState& world, cv::Mat& image) const;
  void draw_ball(const WorldState& world, cv::Mat& image) const;
  void draw_overlay(const WorldState& world, const GameState* game, cv::Mat& image) const;

  double pixels_per_cm_;
  cv::Mat field_;
};

// One-off picture (draws the static field too; use TopDownRenderer for a stream of frames).
cv::Mat render_top_down(const WorldState& world, const GameState* game, double pixels_per_cm = kDefaultPixelsPerCm);

// "INITIAL", "READY", "SET", "PLAYING", "FINISHED", or "?" for a value off the network.
const char* game_phase_name(GamePhase phase);

}  // namespace fourlegs::monitor
