// What the image says about the field itself: the horizon (Algorithm 2.1
// CalculateReacquiringDirection needs its two image points), the green feature count (the
// "no green" back off of 6.3.2) and the obstacle points where robots stand on the field
// (the dodge box of 4.2.4, the dodgy dog of 6.2.5), and the points of the painted field lines
// that localisation matches to the field's lines.

#include "detectors.hpp"

#include <algorithm>
#include <cmath>

namespace fourlegs::perception {
namespace {

// The green features are the pixels of a grid with this spacing (and half of it as the
// offset) that lie below the horizon and are field green: 52 x 40 = 2080 at most.
constexpr int kGreenGridStepPx = 4;
// The obstacle scan looks at every kObstacleColumnStepPx-th column from the bottom up.
constexpr int kObstacleColumnStepPx = 4;
// A robot starts where this many robot-coloured pixels follow the field (fewer are noise).
constexpr int kMinObstacleRunPx = 3;
// This many pixels of a landmark or ball colour end the scan of a column: what stands there
// hides the ground behind it.
constexpr int kMaxForeignRunPx = 3;
// A foot is only where the robot's lower edge runs across the column: with the pixels this far
// to either side, two rows lower, off the robot. At a robot's slanted side edge (vertical
// edges converge in a tilted camera) the column's lowest robot pixel is not on the ground.
constexpr int kFootCheckOffsetPx = 2;
// The uniform patch counts when at least this many of its pixels are in the column above the
// robot's foot.
constexpr int kMinUniformPx = 2;

bool is_field_colour(ColourClass c) { return c == ColourClass::FieldGreen || c == ColourClass::White; }

// Field lines are scanned along every kLineScanStepPx-th column (bottom up) and row (left to
// right). A line point is a run of white with field green on both sides, at most
// kMaxLineBorderPx unknown pixels away (YUYV shares chroma between pixel pairs, so the border
// pixels of a thin line are often mixed).
constexpr int kLineScanStepPx = 4;
constexpr int kMaxLineBorderPx = 2;
// A painted line is 2.5 cm wide: across a column or row its run covers at most this much ground
// (a line crossing the scan at 25 degrees; one more oblique is found by the other scan). Wider
// white is something else: the foot of a beacon's white base is 10 cm across.
constexpr double kMaxLineRunGroundCm = 6.0;
// Farther away one pixel covers more ground than a line is wide and the point's distance is
// poor (about d^2 / (h f): 12 cm per pixel at 250 cm).
constexpr double kMaxLinePointDistanceCm = 200.0;
constexpr std::size_t kMaxLinePoints = 96;

// Whether the white above an image point ends in field green (or at the horizon or the image's
// top): a line running away from the camera does, while the foot of a beacon's white base, whose
// narrowest chord a row scan can take for a line, ends in its lower band.
bool white_above_ends_on_field(const cv::Mat& classes, const FrameGeometry& geometry, int x, int y) {
  for (int up = y; up >= 0 && geometry.below_horizon(x, up); --up) {
    const auto c = static_cast<ColourClass>(classes.at<std::uint8_t>(up, x));
    if (c == ColourClass::White || c == ColourClass::Unknown) continue;
    return c == ColourClass::FieldGreen;
  }
  return true;
}

// Scans `length` pixels from `start` in steps of `step` (a column upward or a row rightward) for
// white runs between green. A row scan (`check_above`) also asks that the white above the run
// end on the field. The class image is read through its data pointer and the horizon test is
// kept as a running sum: a frame scans some 16000 pixels this way.
void scan_line_points(cv::Point start, cv::Point step, int length, bool check_above, const cv::Mat& classes,
                      const FrameGeometry& geometry, std::vector<FieldLinePoint>& points) {
  constexpr int kNone = -1000;
  int green_end = kNone;  // the last green pixel before the current white run
  int white_first = -1;
  int white_last = -1;
  const auto pixel_at = [&](int i) { return cv::Point2d(start.x + i * step.x, start.y + i * step.y); };
  const auto emit = [&](int first, int last) {
    const cv::Point2d half_step = 0.5 * cv::Point2d(step);
    const cv::Point2d a = pixel_at(first) - half_step;
    const cv::Point2d b = pixel_at(last) + half_step;
    const auto near_edge = geometry.on_plane(a.x, a.y, 0.0);
    const auto far_edge = geometry.on_plane(b.x, b.y, 0.0);
    if (!near_edge || !far_edge || league::distance_cm(*near_edge, *far_edge) > kMaxLineRunGroundCm) return;
    const cv::Point2d middle = 0.5 * (a + b);
    if (check_above && !white_above_ends_on_field(classes, geometry, static_cast<int>(std::lround(middle.x)),
                                                  static_cast<int>(std::lround(middle.y)))) {
      return;
    }
    const auto ground = geometry.on_plane(middle.x, middle.y, 0.0);
    if (!ground) return;
    const FieldLinePoint point{*ground};
    if (point.distance_cm() > kMaxLinePointDistanceCm || points.size() >= kMaxLinePoints) return;
    points.push_back(point);
  };
  // below_horizon along the scan, stepped: the ray's rise is linear in the pixel.
  double rise = geometry.ray_rise(start.x, start.y);
  const double rise_step = geometry.ray_rise_step(step.x, step.y);
  const std::uint8_t* pixel = classes.ptr<std::uint8_t>(start.y) + start.x;
  const std::ptrdiff_t stride =
      static_cast<std::ptrdiff_t>(step.y) * static_cast<std::ptrdiff_t>(classes.step[0]) + step.x;
  for (int i = 0; i < length; ++i, pixel += stride, rise += rise_step) {
    if (rise >= 0.0) {
      green_end = kNone;
      white_first = -1;
      continue;
    }
    const auto c = static_cast<ColourClass>(*pixel);
    if (c == ColourClass::White) {
      if (white_first < 0) white_first = i;
      white_last = i;
    } else if (c == ColourClass::FieldGreen) {
      if (white_first >= 0 && white_first - green_end - 1 <= kMaxLineBorderPx &&
          i - white_last - 1 <= kMaxLineBorderPx) {
        emit(white_first, white_last);
      }
      white_first = -1;
      green_end = i;
    } else if (c != ColourClass::Unknown) {
      green_end = kNone;
      white_first = -1;
    }
  }
}

}  // namespace

Horizon compute_horizon(const FrameGeometry& geometry) {
  // A pixel's ray rises by r20 (u - cx) / fx + r21 (v - cy) / fy + r22, with r2. the world_from_camera
  // row of z; the horizon is where that is zero.
  const Eigen::RowVector3d r = geometry.camera.world_from_camera.row(2);
  const ers7::CameraIntrinsics& k = geometry.intrinsics;
  Horizon horizon;
  if (std::abs(r(1)) < 1e-9) return horizon;  // the horizon runs vertically through the image
  const auto row_at = [&](double u_px) {
    return k.cy_px - k.fy_px * (r(2) + r(0) * (u_px - k.cx_px) / k.fx_px) / r(1);
  };
  const double left_x = -0.5;
  const double right_x = geometry.width - 0.5;
  horizon.left = {left_x, row_at(left_x)};
  horizon.right = {right_x, row_at(right_x)};
  horizon.valid = std::isfinite(horizon.left.y_px) && std::isfinite(horizon.right.y_px);
  return horizon;
}

int count_green_features(const cv::Mat& classes, const FrameGeometry& geometry) {
  const auto green = static_cast<std::uint8_t>(ColourClass::FieldGreen);
  const double rise_per_column = geometry.ray_rise_step(kGreenGridStepPx, 0.0);
  // The grid's first sample is half a step in from the image's corner.
  constexpr int first_px = kGreenGridStepPx / 2;
  int count = 0;
  for (int y = first_px; y < classes.rows; y += kGreenGridStepPx) {
    double rise = geometry.ray_rise(static_cast<double>(first_px), y);
    const std::uint8_t* row = classes.ptr<std::uint8_t>(y);
    for (int x = first_px; x < classes.cols; x += kGreenGridStepPx, rise += rise_per_column) {
      if (row[x] == green && rise < 0.0) ++count;
    }
  }
  return count;
}

void find_obstacles(const cv::Mat& classes, const FrameGeometry& geometry, league::Team own_team,
                    std::vector<ObstaclePoint>& obstacles) {
  const ColourClass own_uniform = own_team == league::Team::Blue ? ColourClass::RobotBlue : ColourClass::RobotRed;
  const ColourClass other_uniform = own_team == league::Team::Blue ? ColourClass::RobotRed : ColourClass::RobotBlue;
  for (int x = kObstacleColumnStepPx / 2; x < classes.cols; x += kObstacleColumnStepPx) {
    bool field_below = false;
    int robot_run = 0;
    int robot_start = -1;
    int foreign_run = 0;
    for (int y = classes.rows - 1; y >= 0; --y) {
      if (!geometry.below_horizon(x, y)) break;
      const auto c = static_cast<ColourClass>(classes.at<std::uint8_t>(y, x));
      if (is_field_colour(c)) {
        field_below = true;
        robot_run = 0;
        foreign_run = 0;
        continue;
      }
      if (c == ColourClass::Unknown) continue;
      if (!is_robot_colour(c)) {
        robot_run = 0;
        if (++foreign_run >= kMaxForeignRunPx) break;
        continue;
      }
      foreign_run = 0;
      if (robot_run++ == 0) robot_start = y;
      if (robot_run < kMinObstacleRunPx) continue;
      // A robot whose foot is under the image's bottom edge gives no ground point.
      if (!field_below) break;
      const int check_y = std::min(robot_start + kFootCheckOffsetPx, classes.rows - 1);
      const auto robot_at = [&](int cx) {
        return cx >= 0 && cx < classes.cols &&
               is_robot_colour(static_cast<ColourClass>(classes.at<std::uint8_t>(check_y, cx)));
      };
      if (robot_at(x - kFootCheckOffsetPx) || robot_at(x + kFootCheckOffsetPx)) break;
      const auto foot = geometry.on_plane(x, robot_start + 0.5, 0.0);
      if (!foot) break;
      ObstaclePoint point;
      point.local = *foot;
      // The uniform patch: up the column while it stays on the robot.
      int own = 0;
      int other = 0;
      int off_robot = 0;
      for (int up = robot_start; up >= 0 && off_robot < kMaxForeignRunPx; --up) {
        const auto above = static_cast<ColourClass>(classes.at<std::uint8_t>(up, x));
        if (above == own_uniform) ++own;
        if (above == other_uniform) ++other;
        off_robot = (is_robot_colour(above) || above == ColourClass::Unknown) ? 0 : off_robot + 1;
      }
      point.teammate_colour = own >= kMinUniformPx && own >= other;
      point.opponent_colour = other >= kMinUniformPx && other > own;
      obstacles.push_back(point);
      break;
    }
  }
}

void find_field_line_points(const cv::Mat& classes, const FrameGeometry& geometry,
                            std::vector<FieldLinePoint>& points) {
  // Columns from the bottom up find the lines that cross the view; rows the lines that run
  // away from the camera, which a column meets along their length.
  for (int x = kLineScanStepPx / 2; x < classes.cols; x += kLineScanStepPx) {
    scan_line_points({x, classes.rows - 1}, {0, -1}, classes.rows, false, classes, geometry, points);
  }
  for (int y = kLineScanStepPx / 2; y < classes.rows; y += kLineScanStepPx) {
    scan_line_points({0, y}, {1, 0}, classes.cols, true, classes, geometry, points);
  }
}

}  // namespace fourlegs::perception
