// The ball (thesis 2.1, 2.2.1, 3.2.5): the orange blob, its edge points, a least-squares
// circle, and the distance both from the circle's radius and from the ground projection of its
// centre.

#include "detectors.hpp"

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace fourlegs::perception {
namespace {

// Fewer orange pixels are noise: a ball 6 m away still covers about 8.
constexpr int kMinBallPixels = 5;
// Blobs tried, largest first, before giving up on a frame.
constexpr int kMaxBallCandidates = 3;
// Thesis 3.2.5: the verification checks are switched off for a ball this close (the
// ApproachBall CLOSE_DISTANCE of reference-facts), where the robot looks down at the ball and
// seldom sees orange noise in the green.
constexpr double kCloseBallDistanceCm = 40.0;
// The verification checks of a far ball (3.2.5: "no false ball edge is detected").
constexpr int kMinVerifiedEdgePoints = 8;
constexpr double kMinInlierFraction = 0.6;  // of the edge points the fit could use
constexpr double kMinFillFraction = 0.6;    // orange pixels / the disc's pixels in the image not hidden by a robot
constexpr double kMaxDistanceDisagreement = 0.5;  // |radius - ground| / ground distance
// Without the checks (close ball) a circle needs only this many points.
constexpr int kMinCloseEdgePoints = 4;
// A close ball's radius may put it this many times kCloseBallDistanceCm away at most: up close
// the radius of a ball cut by the image border is poor (56 % mean error at 20 cm), but not 2x.
constexpr double kCloseBallRadiusDistanceLimit = 2.0;
// An edge point is on the circle when it lies this near to it (pixel edges are 0.5 px from
// the pixel centres, and YUYV shares chroma between pixel pairs).
constexpr double kEdgeInlierTolerancePx = 1.5;
constexpr double kEdgeInlierToleranceFraction = 0.04;  // of the radius, for big balls
constexpr int kRansacIterations = 48;
// An edge point is the occluder's, not the ball's, when a robot colour lies this near beyond it.
constexpr int kOccluderLookPx = 3;
constexpr std::size_t kMaxFitPoints = 160;
constexpr double kMaxBallRadiusPx = 600.0;
// A ball under the chin fills the image and has no edge at all (3.2.5).
constexpr double kBallFillsImageFraction = 0.6;

// std::hypot guards against overflow that pixel coordinates never reach, at several times the
// cost; the RANSAC loop calls this thousands of times a frame.
double length(double dx, double dy) { return std::sqrt(dx * dx + dy * dy); }

struct EdgePoint {
  double x = 0.0;
  double y = 0.0;
  bool trusted = false;  // the pixel beyond is field or background, not an occluding robot
};

struct Circle {
  double cx = 0.0;
  double cy = 0.0;
  double r = 0.0;
};

std::optional<Circle> circle_through(const EdgePoint& a, const EdgePoint& b, const EdgePoint& c) {
  const double bx = b.x - a.x;
  const double by = b.y - a.y;
  const double cx = c.x - a.x;
  const double cy = c.y - a.y;
  const double d = 2.0 * (bx * cy - by * cx);
  if (std::abs(d) < 1e-6) return std::nullopt;
  const double b2 = bx * bx + by * by;
  const double c2 = cx * cx + cy * cy;
  const double ux = (cy * b2 - by * c2) / d;
  const double uy = (bx * c2 - cx * b2) / d;
  return Circle{a.x + ux, a.y + uy, length(ux, uy)};
}

double tolerance_px(const Circle& c) { return std::max(kEdgeInlierTolerancePx, kEdgeInlierToleranceFraction * c.r); }

// Geometric least squares (Gauss-Newton on the distances to the circle), started from a
// circle that is already close.
Circle refine(Circle circle, const std::vector<EdgePoint>& points) {
  for (int iteration = 0; iteration < 6; ++iteration) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const EdgePoint& p : points) {
      const double dx = p.x - circle.cx;
      const double dy = p.y - circle.cy;
      const double distance = length(dx, dy);
      if (distance < 1e-9) continue;
      const Eigen::Vector3d j(-dx / distance, -dy / distance, -1.0);
      const double residual = distance - circle.r;
      jtj += j * j.transpose();
      jtr += j * residual;
    }
    const Eigen::Vector3d step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite()) break;
    circle.cx += step(0);
    circle.cy += step(1);
    circle.r += step(2);
    if (step.norm() < 1e-3) break;
  }
  return circle;
}

std::vector<EdgePoint> inliers_of(const Circle& circle, const std::vector<EdgePoint>& points) {
  std::vector<EdgePoint> inliers;
  const double tolerance = tolerance_px(circle);
  for (const EdgePoint& p : points) {
    if (std::abs(length(p.x - circle.cx, p.y - circle.cy) - circle.r) <= tolerance) inliers.push_back(p);
  }
  return inliers;
}

// RANSAC over circles through three edge points, then least squares on the inliers: the
// straight edge of an occluder and stray points do not pull the circle.
std::optional<Circle> fit_circle(const std::vector<EdgePoint>& points, double centroid_x, double centroid_y,
                                 std::vector<EdgePoint>& inliers) {
  const std::size_t n = points.size();
  if (n < 3) return std::nullopt;
  std::optional<Circle> best;
  std::size_t best_count = 0;
  std::uint32_t state = 0x9E3779B9u;  // fixed seed: the same image gives the same fit
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<std::size_t>(state >> 8) % n;
  };
  const int iterations = n == 3 ? 1 : kRansacIterations;
  for (int i = 0; i < iterations; ++i) {
    std::size_t a = 0;
    std::size_t b = n / 3;
    std::size_t c = 2 * n / 3;
    if (i > 0) {
      a = next();
      b = next();
      c = next();
      if (a == b || b == c || a == c) continue;
    }
    const auto candidate = circle_through(points[a], points[b], points[c]);
    if (!candidate || candidate->r > kMaxBallRadiusPx) continue;
    // The orange blob lies inside its ball.
    if (length(centroid_x - candidate->cx, centroid_y - candidate->cy) > candidate->r) continue;
    const double tolerance = tolerance_px(*candidate);
    std::size_t count = 0;
    for (const EdgePoint& p : points) {
      if (std::abs(length(p.x - candidate->cx, p.y - candidate->cy) - candidate->r) <= tolerance) ++count;
    }
    if (count > best_count) {
      best_count = count;
      best = candidate;
    }
  }
  if (!best || best_count < 3) return std::nullopt;
  Circle circle = refine(*best, inliers_of(*best, points));
  inliers = inliers_of(circle, points);
  if (inliers.size() < 3) return std::nullopt;
  circle = refine(circle, inliers);
  inliers = inliers_of(circle, points);
  // The least-squares refinement of nearly collinear points (a ball's straight cut by a robot)
  // can run off to a huge circle the hypotheses were kept from.
  if (!(circle.r > 0.0 && circle.r <= kMaxBallRadiusPx) || !std::isfinite(circle.cx) || !std::isfinite(circle.cy)) {
    return std::nullopt;
  }
  return circle;
}

// The edge points of a blob: both ends of each of its runs and the top and bottom of each of
// its columns, at the pixel edge. Points on the image border are not edges of the ball.
void collect_edge_points(const cv::Mat& classes, Segmentation& segmentation, int blob_index, const Blob& blob,
                         std::vector<EdgePoint>& points) {
  const int width = classes.cols;
  const int height = classes.rows;
  // The pixel beyond an edge point and the one beyond it: YUYV pairs share their chroma, so
  // the pixel next to an occluder's edge is often Unknown rather than the occluder's colour.
  const auto outside_trusted = [&](int x, int y, int dx, int dy) {
    for (int step = 0; step < kOccluderLookPx; ++step) {
      const int ox = x + step * dx;
      const int oy = y + step * dy;
      if (ox < 0 || oy < 0 || ox >= width || oy >= height) break;
      if (is_robot_colour(static_cast<ColourClass>(classes.at<std::uint8_t>(oy, ox)))) return false;
    }
    return true;
  };
  std::vector<int> top(static_cast<std::size_t>(blob.width_px()), height);
  std::vector<int> bottom(static_cast<std::size_t>(blob.width_px()), -1);
  for (int i = 0; i < static_cast<int>(segmentation.runs.size()); ++i) {
    const Run& run = segmentation.runs[static_cast<std::size_t>(i)];
    if (run.y < blob.y_min || run.y > blob.y_max || run.colour != ColourClass::Orange) continue;
    if (segmentation.blob_of_run(i) != blob_index) continue;
    if (run.x0 > 0)
      points.push_back({run.x0 - 0.5, static_cast<double>(run.y), outside_trusted(run.x0 - 1, run.y, -1, 0)});
    if (run.x1 < width - 1) {
      points.push_back({run.x1 + 0.5, static_cast<double>(run.y), outside_trusted(run.x1 + 1, run.y, 1, 0)});
    }
    for (int x = run.x0; x <= run.x1; ++x) {
      const auto column = static_cast<std::size_t>(x - blob.x_min);
      top[column] = std::min(top[column], run.y);
      bottom[column] = std::max(bottom[column], run.y);
    }
  }
  for (int x = blob.x_min; x <= blob.x_max; ++x) {
    const auto column = static_cast<std::size_t>(x - blob.x_min);
    if (bottom[column] < 0) continue;
    if (top[column] > 0)
      points.push_back({static_cast<double>(x), top[column] - 0.5, outside_trusted(x, top[column] - 1, 0, -1)});
    if (bottom[column] < height - 1) {
      points.push_back({static_cast<double>(x), bottom[column] + 0.5, outside_trusted(x, bottom[column] + 1, 0, 1)});
    }
  }
}

// The pixels of the fitted disc that could show the ball: inside the image and not covered by
// a robot in front of it.
int unoccluded_disc_area_px(const cv::Mat& classes, const Circle& c) {
  const int x0 = std::max(0, static_cast<int>(std::floor(c.cx - c.r)));
  const int x1 = std::min(classes.cols - 1, static_cast<int>(std::ceil(c.cx + c.r)));
  const int y0 = std::max(0, static_cast<int>(std::floor(c.cy - c.r)));
  const int y1 = std::min(classes.rows - 1, static_cast<int>(std::ceil(c.cy + c.r)));
  const double r2 = c.r * c.r;
  int count = 0;
  for (int y = y0; y <= y1; ++y) {
    const std::uint8_t* row = classes.ptr<std::uint8_t>(y);
    for (int x = x0; x <= x1; ++x) {
      if ((x - c.cx) * (x - c.cx) + (y - c.cy) * (y - c.cy) <= r2 &&
          !is_robot_colour(static_cast<ColourClass>(row[x]))) {
        ++count;
      }
    }
  }
  return count;
}

// Distance from the fitted radius: the ball's angular radius is asin(R / d). Off the optical
// axis a sphere images as an ellipse, its minor axis stretched by 1 / cos(theta) and its major
// by 1 / cos^2(theta); the fitted circle lies between, hence cos^1.5.
std::optional<Eigen::Vector3d> ball_from_radius(const FrameGeometry& geometry, const Circle& circle) {
  const double focal_px = (geometry.intrinsics.fx_px + geometry.intrinsics.fy_px) / 2.0;
  const double ux = (circle.cx - geometry.intrinsics.cx_px) / geometry.intrinsics.fx_px;
  const double uy = (circle.cy - geometry.intrinsics.cy_px) / geometry.intrinsics.fy_px;
  const double cos_off_axis = 1.0 / std::sqrt(1.0 + ux * ux + uy * uy);
  const double tan_angular_radius = circle.r * std::pow(cos_off_axis, 1.5) / focal_px;
  const double sin_angular_radius = tan_angular_radius / std::sqrt(1.0 + tan_angular_radius * tan_angular_radius);
  if (!(sin_angular_radius > 0.0)) return std::nullopt;
  const double distance_cm = league::kBallRadiusCm / sin_angular_radius;
  return geometry.camera.position_cm + distance_cm * geometry.ray(circle.cx, circle.cy);
}

}  // namespace

BallPercept detect_ball(const cv::Mat& classes, Segmentation& segmentation, const FrameGeometry& geometry) {
  const int width = classes.cols;
  const int height = classes.rows;
  std::array<int, kMaxBallCandidates> candidates{};
  int candidate_count = 0;
  {
    std::vector<int> order;
    for (int i = 0; i < static_cast<int>(segmentation.blobs.size()); ++i) {
      const Blob& blob = segmentation.blobs[static_cast<std::size_t>(i)];
      if (blob.colour == ColourClass::Orange && blob.area_px >= kMinBallPixels) order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return segmentation.blobs[static_cast<std::size_t>(a)].area_px >
             segmentation.blobs[static_cast<std::size_t>(b)].area_px;
    });
    for (int i : order) {
      if (candidate_count == kMaxBallCandidates) break;
      candidates[static_cast<std::size_t>(candidate_count++)] = i;
    }
  }

  std::vector<EdgePoint> edge;
  std::vector<EdgePoint> usable;
  std::vector<EdgePoint> inliers;
  for (int c = 0; c < candidate_count; ++c) {
    const int blob_index = candidates[static_cast<std::size_t>(c)];
    const Blob blob = segmentation.blobs[static_cast<std::size_t>(blob_index)];
    BallPercept ball;
    ball.touches_image_edge = blob.touches_border(width, height);

    if (blob.area_px >= kBallFillsImageFraction * width * height) {
      // No edge to fit: the ball is under the chin; its centre is the blob's (3.2.5).
      ball.centre = {blob.centroid_x(), blob.centroid_y()};
      ball.radius_px = std::sqrt(blob.area_px / league::kPi);
      const auto ground = geometry.on_plane(ball.centre.x_px, ball.centre.y_px, league::kBallRadiusCm);
      if (!ground) continue;
      ball.seen = true;
      ball.close_ball = true;
      ball.local = *ground;
      ball.distance_from_ground_cm = std::hypot(ground->x_cm, ground->y_cm);
      ball.distance_cm = ball.distance_from_ground_cm;
      ball.heading_deg = league::local_heading_deg(ball.local);
      return ball;
    }

    edge.clear();
    collect_edge_points(classes, segmentation, blob_index, blob, edge);
    usable.clear();
    for (const EdgePoint& p : edge) {
      if (p.trusted) usable.push_back(p);
    }
    if (usable.size() < 3) usable = edge;  // no point is trustworthy: try all
    if (usable.size() > kMaxFitPoints) {
      const std::size_t stride = (usable.size() + kMaxFitPoints - 1) / kMaxFitPoints;
      std::size_t kept = 0;
      for (std::size_t i = 0; i < usable.size(); i += stride) usable[kept++] = usable[i];
      usable.resize(kept);
    }
    inliers.clear();
    const auto circle = fit_circle(usable, blob.centroid_x(), blob.centroid_y(), inliers);
    if (!circle) continue;

    ball.centre = {circle->cx, circle->cy};
    ball.radius_px = circle->r;
    ball.edge_points = static_cast<int>(inliers.size());
    const auto from_radius = ball_from_radius(geometry, *circle);
    const auto from_ground = geometry.on_plane(circle->cx, circle->cy, league::kBallRadiusCm);
    if (from_radius) ball.distance_from_radius_cm = std::hypot(from_radius->x(), from_radius->y());
    if (from_ground) ball.distance_from_ground_cm = std::hypot(from_ground->x_cm, from_ground->y_cm);
    // Thesis 2.2.1: the ground projection of the ball is the reliable one, up close too,
    // where a ball cut by the image border fits a poor radius; the radius is the fallback when
    // the centre's ray does not meet the plane.
    if (from_ground) {
      ball.local = *from_ground;
      ball.distance_cm = ball.distance_from_ground_cm;
    } else if (from_radius) {
      ball.local = {from_radius->x(), from_radius->y()};
      ball.distance_cm = ball.distance_from_radius_cm;
    } else {
      continue;
    }
    ball.heading_deg = league::local_heading_deg(ball.local);

    // Thesis 3.2.5: the verification switch, by the ball's distance. The radius must not say
    // the ball is far: a circle fitted to a few pixels of a far ball, its centre well below
    // them, projects onto the ground at the robot's feet (in simulated play every false ball
    // was such a "close" ball, 100-250 cm away, fitted 2-5 times too small for a close one).
    ball.close_ball =
        ball.distance_cm < kCloseBallDistanceCm &&
        !(from_radius && ball.distance_from_radius_cm > kCloseBallRadiusDistanceLimit * kCloseBallDistanceCm);
    if (ball.close_ball) {
      if (ball.edge_points < kMinCloseEdgePoints) continue;
      ball.seen = true;
      return ball;
    }
    const bool enough_edge = ball.edge_points >= kMinVerifiedEdgePoints &&
                             ball.edge_points >= kMinInlierFraction * static_cast<double>(usable.size());
    const bool filled = blob.area_px >= kMinFillFraction * unoccluded_disc_area_px(classes, *circle);
    const bool consistent = from_ground && from_radius &&
                            std::abs(ball.distance_from_radius_cm - ball.distance_from_ground_cm) <=
                                kMaxDistanceDisagreement * ball.distance_from_ground_cm;
    if (enough_edge && filled && consistent) {
      ball.edge_verified = true;
      ball.seen = true;
      return ball;
    }
  }
  return BallPercept{};
}

}  // namespace fourlegs::perception
