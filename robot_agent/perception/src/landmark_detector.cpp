// Goals and beacons. A beacon is a pink band directly above or below a sky-blue or yellow band
// of about its size (reference-facts: two 10 cm bands on a white base); every other sky-blue
// or yellow blob belongs to a goal. The goal's mouth is scanned column by column for robots in
// front of it, giving the best gap to shoot at (thesis 4.2.3 Lining Up To Best Gap, 4.2.4,
// 4.3.5).

#include "detectors.hpp"

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace fourlegs::perception {
namespace {

// Smaller blobs of a band colour are noise.
constexpr int kMinBandPixels = 4;
// Two bands are one beacon when their columns overlap by this fraction of the narrower band,
// their widths differ by at most this factor, and the gap between them is at most this many
// pixels or this fraction of the taller band (noise eats the rows where they meet, and their
// boundary is curved).
constexpr double kMinBandOverlapFraction = 0.5;
constexpr double kMaxBandWidthRatio = 2.0;
constexpr int kMaxBandGapPx = 2;
constexpr double kMaxBandGapFraction = 0.3;
// A band on a white base: white within this many rows under most of its columns.
constexpr int kBaseLookPx = 2;
constexpr double kMinBaseFraction = 0.5;
// A beacon's white base is as tall as one of its bands (10 cm); the white goal line a goal
// stands on up close is 2.5 cm wide against the goal's 30 cm. White under a band counts as a
// base only when it runs down for this share of the band's height (or out of the image).
constexpr double kMinBaseHeightFraction = 0.3;
// Goal blobs smaller than this are noise or a sliver at the image border.
constexpr int kMinGoalPixels = 20;
// Columns scanned at the goal's sides for the feet of its posts.
constexpr int kPostFootColumns = 3;

// The heights (cm) of the beacon's band edges: base top, band boundary, beacon top.
constexpr double kLowerBandBottomCm = league::kBeaconHeightCm / 3.0;
constexpr double kBandBoundaryCm = 2.0 * league::kBeaconHeightCm / 3.0;
constexpr double kUpperBandTopCm = league::kBeaconHeightCm;

std::optional<league::Colour> league_colour_of(ColourClass c) {
  switch (c) {
    case ColourClass::Pink: return league::Colour::Pink;
    case ColourClass::SkyBlue: return league::Colour::Blue;
    case ColourClass::Yellow: return league::Colour::Yellow;
    default: return std::nullopt;
  }
}

// The image's own up and right (Algorithm 2.1's horizon): with the neck tilted down and the
// head panned the image is rolled, and a beacon's bands stack along the direction in which the
// rays rise, not along the image's columns. `v` grows upwards, `u` to the right; both are in
// pixels (the ERS-7's pixels are square), and an upright camera has v = -y and u = x.
struct UprightFrame {
  Eigen::Vector2d up{0.0, -1.0};
  Eigen::Vector2d right{1.0, 0.0};

  explicit UprightFrame(const FrameGeometry& geometry) {
    const Eigen::Vector2d rise(geometry.ray_rise_step(1.0, 0.0), geometry.ray_rise_step(0.0, 1.0));
    if (rise.norm() > 1e-9) up = rise.normalized();
    right = {-up.y(), up.x()};
  }
  double u(double x_px, double y_px) const { return right.x() * x_px + right.y() * y_px; }
  double v(double x_px, double y_px) const { return up.x() * x_px + up.y() * y_px; }
  Eigen::Vector2d pixel(double u_px, double v_px) const { return u_px * right + v_px * up; }
};

// A band blob measured in the upright frame: its extent between pixel corners, its centroid,
// and whether its top and bottom are its own or the image border's.
struct UprightBlob {
  double u_min = 0.0;
  double u_max = 0.0;
  double v_min = 0.0;
  double v_max = 0.0;
  double v_max_inside = -1e9;  // the highest corner not on the image border
  double v_min_inside = 1e9;
  double u_min_inside = 1e9;
  double u_max_inside = -1e9;
  double u_centroid = 0.0;
  double v_centroid = 0.0;
  bool seen = false;
  double width_px() const { return u_max - u_min; }
  double height_px() const { return v_max - v_min; }
  // A half-pixel step is the corner next to the extreme one: the edge is the band's own.
  bool top_is_own() const { return v_max_inside >= v_max - 0.5; }
  bool bottom_is_own() const { return v_min_inside <= v_min + 0.5; }
  bool left_is_own() const { return u_min_inside <= u_min + 0.5; }
  bool right_is_own() const { return u_max_inside >= u_max - 0.5; }
  void add(const UprightBlob& other) {
    if (!other.seen) return;
    if (!seen) {
      *this = other;
      return;
    }
    u_min = std::min(u_min, other.u_min);
    u_max = std::max(u_max, other.u_max);
    v_min = std::min(v_min, other.v_min);
    v_max = std::max(v_max, other.v_max);
    v_max_inside = std::max(v_max_inside, other.v_max_inside);
    v_min_inside = std::min(v_min_inside, other.v_min_inside);
    u_min_inside = std::min(u_min_inside, other.u_min_inside);
    u_max_inside = std::max(u_max_inside, other.u_max_inside);
  }
};

// The upright extents of every band-coloured blob, from the corners of its runs (a linear
// coordinate is extreme at a run's end).
std::vector<UprightBlob> upright_blobs(Segmentation& segmentation, const UprightFrame& frame, int width, int height) {
  std::vector<UprightBlob> bands(segmentation.blobs.size());
  for (std::size_t i = 0; i < segmentation.runs.size(); ++i) {
    const Run& run = segmentation.runs[i];
    if (run.colour != ColourClass::Pink && run.colour != ColourClass::SkyBlue && run.colour != ColourClass::Yellow) {
      continue;
    }
    UprightBlob& band = bands[static_cast<std::size_t>(segmentation.blob_of_run(static_cast<int>(i)))];
    for (const int side : {0, 1}) {
      const double x = side == 0 ? run.x0 - 0.5 : run.x1 + 0.5;
      const bool side_on_border = side == 0 ? run.x0 == 0 : run.x1 == width - 1;
      for (const int edge : {0, 1}) {
        const double y = edge == 0 ? run.y - 0.5 : run.y + 0.5;
        const bool on_border = side_on_border || (edge == 0 ? run.y == 0 : run.y == height - 1);
        const double u = frame.u(x, y);
        const double v = frame.v(x, y);
        if (!band.seen) {
          band.u_min = band.u_max = u;
          band.v_min = band.v_max = v;
          band.seen = true;
        }
        band.u_min = std::min(band.u_min, u);
        band.u_max = std::max(band.u_max, u);
        band.v_min = std::min(band.v_min, v);
        band.v_max = std::max(band.v_max, v);
        if (!on_border) {
          band.v_max_inside = std::max(band.v_max_inside, v);
          band.v_min_inside = std::min(band.v_min_inside, v);
          band.u_min_inside = std::min(band.u_min_inside, u);
          band.u_max_inside = std::max(band.u_max_inside, u);
        }
      }
    }
  }
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const Blob& blob = segmentation.blobs[b];
    bands[b].u_centroid = frame.u(blob.centroid_x(), blob.centroid_y());
    bands[b].v_centroid = frame.v(blob.centroid_x(), blob.centroid_y());
  }
  return bands;
}

bool bands_stack(const UprightBlob& upper, const UprightBlob& lower) {
  const double overlap = std::min(upper.u_max, lower.u_max) - std::max(upper.u_min, lower.u_min);
  const double narrower = std::min(upper.width_px(), lower.width_px());
  if (overlap < kMinBandOverlapFraction * narrower) return false;
  const double ratio = std::max(upper.width_px(), lower.width_px()) / narrower;
  if (ratio > kMaxBandWidthRatio) return false;
  const double gap = upper.v_min - lower.v_max;
  const double allowed =
      std::max<double>(kMaxBandGapPx, kMaxBandGapFraction * std::max(upper.height_px(), lower.height_px()));
  // The boundary between the bands is an arc in the image (the rim of a cylinder seen from
  // off its height), so the bands' boxes may overlap by as much as they may be apart.
  return upper.v_centroid > lower.v_centroid && gap >= -allowed && gap <= allowed;
}

// The elevation (tangent of the angle above the camera's horizontal plane) of a ray.
double elevation_tan(const Eigen::Vector3d& ray) { return ray.z() / std::hypot(ray.x(), ray.y()); }

// Beacon distance from the elevations of two band edges of known height: (h2 - h1) / D =
// tan(e2) - tan(e1) for the horizontal distance D from the camera to the near side of the
// beacon, whatever the camera's height, tilt and roll. The edges are taken on the beacon's
// axis in the image: through the bands' centroid along the image's up.
std::optional<BeaconPercept> measure_beacon(const Blob& upper_blob, const Blob& lower_blob, const UprightBlob& upper,
                                            const UprightBlob& lower, int beacon_index, const FrameGeometry& geometry,
                                            const UprightFrame& frame) {
  const int width = geometry.width;
  const int height = geometry.height;
  const double u_axis = (upper.u_centroid * upper_blob.area_px + lower.u_centroid * lower_blob.area_px) /
                        (upper_blob.area_px + lower_blob.area_px);
  struct Edge {
    double v_px;
    double height_cm;
  };
  std::vector<Edge> edges;
  if (upper.top_is_own()) edges.push_back({upper.v_max, kUpperBandTopCm});
  const double boundary_v = (upper.v_min + lower.v_max) / 2.0;
  edges.push_back({boundary_v, kBandBoundaryCm});
  if (lower.bottom_is_own()) edges.push_back({lower.v_min, kLowerBandBottomCm});
  if (edges.size() < 2) return std::nullopt;
  const auto ray_at = [&](double v_px) {
    const Eigen::Vector2d p = frame.pixel(u_axis, v_px);
    return geometry.ray(p.x(), p.y());
  };
  const Edge& high = edges.front();
  const Edge& low = edges.back();
  const double spread = elevation_tan(ray_at(high.v_px)) - elevation_tan(ray_at(low.v_px));
  if (!(spread > 0.0)) return std::nullopt;
  const double near_side_cm = (high.height_cm - low.height_cm) / spread;
  const Eigen::Vector3d centre_ray = ray_at(boundary_v);
  const double horizontal = std::hypot(centre_ray.x(), centre_ray.y());
  const double axis_cm = near_side_cm + league::kBeaconRadiusCm;
  BeaconPercept beacon;
  beacon.beacon_index = beacon_index;
  beacon.local = {geometry.camera.position_cm.x() + axis_cm * centre_ray.x() / horizontal,
                  geometry.camera.position_cm.y() + axis_cm * centre_ray.y() / horizontal};
  beacon.distance_cm = std::hypot(beacon.local.x_cm, beacon.local.y_cm);
  beacon.heading_deg = league::local_heading_deg(beacon.local);
  const Eigen::Vector2d centre = frame.pixel(u_axis, (upper.v_max + lower.v_min) / 2.0);
  beacon.image_centre = {centre.x(), centre.y()};
  beacon.height_px = upper.v_max - lower.v_min;
  beacon.touches_image_edge = upper_blob.touches_border(width, height) || lower_blob.touches_border(width, height);
  return beacon;
}

// A lone band whose partner is outside the image still stands on the beacon's white base,
// where a goal stands on green, or up close on its white goal line: most of the columns under
// its bottom (along the image's up) are white, and the white runs down as a base does, not as a
// line. A band with nothing of the image under it cannot tell.
bool on_white_base(const cv::Mat& classes, const UprightBlob& band, const UprightFrame& frame) {
  const auto white = static_cast<std::uint8_t>(ColourClass::White);
  const int columns = std::max(1, static_cast<int>(std::lround(band.width_px())));
  const int base_px = std::max(kBaseLookPx, static_cast<int>(std::lround(kMinBaseHeightFraction * band.height_px())));
  const auto class_at = [&](double u, double v) -> std::optional<std::uint8_t> {
    const Eigen::Vector2d p = frame.pixel(u, v);
    const int x = static_cast<int>(std::lround(p.x()));
    const int y = static_cast<int>(std::lround(p.y()));
    if (x < 0 || y < 0 || x >= classes.cols || y >= classes.rows) return std::nullopt;
    return classes.at<std::uint8_t>(y, x);
  };
  int white_columns = 0;
  for (int c = 0; c < columns; ++c) {
    const double u = band.u_min + 0.5 + c * band.width_px() / columns;
    for (int dv = 1; dv <= kBaseLookPx; ++dv) {
      const auto seen = class_at(u, band.v_min + 0.5 - dv);
      if (!seen) return false;
      if (*seen != white) continue;
      int run = 1;
      while (run < base_px) {
        const auto below = class_at(u, band.v_min + 0.5 - dv - run);
        if (below && *below != white) break;
        ++run;
        if (!below) run = base_px;  // the image ends on white: a base as far as it can tell
      }
      if (run >= base_px) ++white_columns;
      break;
    }
  }
  return white_columns >= kMinBaseFraction * band.width_px();
}

// A goal's left and right edges and the feet of its posts. Every vertical plane through the
// camera images as a line through the vertical's vanishing point, and the heading names that
// line: so the goal's edges are the largest and smallest headings of its pixels (taken at
// the ends of its runs), whatever the image's roll and perspective, and a post's foot is the
// lowest of its pixels within a few pixels' heading of its edge. An edge whose extreme lies
// on the image border is the border's, not a post.
struct GoalEdges {
  double left_deg = -1e9;
  double right_deg = 1e9;
  bool left_is_post = false;
  bool right_is_post = false;
  std::optional<Eigen::Vector2d> left_foot_px;
  std::optional<Eigen::Vector2d> right_foot_px;
  bool reaches_below_horizon = false;  // a goal stands on the carpet; a band above a robot does not
};

GoalEdges goal_edges(Segmentation& segmentation, const std::vector<char>& in_goal, const FrameGeometry& geometry) {
  GoalEdges edges;
  const int width = geometry.width;
  const int height = geometry.height;
  double left_inside = -1e9;
  double right_inside = 1e9;
  std::vector<int> goal_runs;
  for (std::size_t i = 0; i < segmentation.runs.size(); ++i) {
    const Run& run = segmentation.runs[i];
    if (!is_blob_colour(run.colour) ||
        !in_goal[static_cast<std::size_t>(segmentation.blob_of_run(static_cast<int>(i)))]) {
      continue;
    }
    goal_runs.push_back(static_cast<int>(i));
    if (geometry.below_horizon(run.x0, run.y + 0.5) || geometry.below_horizon(run.x1, run.y + 0.5)) {
      edges.reaches_below_horizon = true;
    }
    const bool row_on_border = run.y == 0 || run.y == height - 1;
    for (const int side : {0, 1}) {
      const double x = side == 0 ? run.x0 - 0.5 : run.x1 + 0.5;
      const bool on_border = row_on_border || (side == 0 ? run.x0 == 0 : run.x1 == width - 1);
      const double heading = geometry.heading_deg(x, run.y);
      edges.left_deg = std::max(edges.left_deg, heading);
      edges.right_deg = std::min(edges.right_deg, heading);
      if (!on_border) {
        left_inside = std::max(left_inside, heading);
        right_inside = std::min(right_inside, heading);
      }
    }
  }
  const double pixel_deg = league::rad_to_deg(1.0 / geometry.intrinsics.fx_px);
  edges.left_is_post = left_inside >= edges.left_deg - 0.5 * pixel_deg;
  edges.right_is_post = right_inside <= edges.right_deg + 0.5 * pixel_deg;
  const double foot_band_deg = kPostFootColumns * pixel_deg;
  double left_rise = 1e9;
  double right_rise = 1e9;
  for (const int i : goal_runs) {
    const Run& run = segmentation.runs[static_cast<std::size_t>(i)];
    const double h0 = geometry.heading_deg(run.x0, run.y);
    const double h1 = geometry.heading_deg(run.x1, run.y);
    const bool near_left = std::max(h0, h1) >= edges.left_deg - foot_band_deg;
    const bool near_right = std::min(h0, h1) <= edges.right_deg + foot_band_deg;
    if (!near_left && !near_right) continue;
    for (int x = run.x0; x <= run.x1; ++x) {
      const double heading = geometry.heading_deg(x, run.y);
      const double rise = geometry.ray_rise(x, run.y + 0.5);
      if (heading >= edges.left_deg - foot_band_deg && rise < left_rise) {
        left_rise = rise;
        edges.left_foot_px = Eigen::Vector2d(x, run.y + 0.5);
      }
      if (heading <= edges.right_deg + foot_band_deg && rise < right_rise) {
        right_rise = rise;
        edges.right_foot_px = Eigen::Vector2d(x, run.y + 0.5);
      }
    }
  }
  return edges;
}

// A goal is measured in the upright frame too: its "columns" run along the image's up, so its
// posts are its outermost columns and their feet its lowest pixels however the image is rolled.
GoalPercept measure_goal(const cv::Mat& classes, ColourClass colour, const std::vector<std::size_t>& parts,
                         Segmentation& segmentation, const std::vector<UprightBlob>& upright,
                         const FrameGeometry& geometry, const UprightFrame& frame) {
  const std::vector<Blob>& blobs = segmentation.blobs;
  GoalPercept goal;
  goal.colour = colour == ColourClass::SkyBlue ? GoalColour::Blue : GoalColour::Yellow;
  int area = 0;
  UprightBlob extent;
  for (const std::size_t part : parts) {
    area += blobs[part].area_px;
    extent.add(upright[part]);
  }
  if (area < kMinGoalPixels || !extent.seen) return goal;
  goal.seen = true;
  goal.pixel_count = area;
  const auto code = static_cast<std::uint8_t>(colour);
  const auto class_at = [&](double u, double v) -> std::optional<ColourClass> {
    const Eigen::Vector2d p = frame.pixel(u, v);
    const int x = static_cast<int>(std::lround(p.x()));
    const int y = static_cast<int>(std::lround(p.y()));
    if (x < 0 || y < 0 || x >= classes.cols || y >= classes.rows) return std::nullopt;
    return static_cast<ColourClass>(classes.at<std::uint8_t>(y, x));
  };

  // Per column of the goal (one pixel wide, from its left): the v of its lowest goal pixel's
  // centre, and whether a robot stands in front of it (robot colours between the goal's top and
  // its bottom).
  const int columns = std::max(1, static_cast<int>(std::lround(extent.width_px())));
  const int rows = std::max(1, static_cast<int>(std::lround(extent.height_px())));
  const auto column_u = [&](int c) { return extent.u_min + 0.5 + c; };
  std::vector<std::optional<double>> bottom(static_cast<std::size_t>(columns));
  std::vector<char> free(bottom.size(), 0);
  for (int c = 0; c < columns; ++c) {
    bool goal_pixel = false;
    bool robot_pixel = false;
    for (int r = 0; r < rows; ++r) {
      const double v = extent.v_max - 0.5 - r;  // top to bottom
      const std::optional<ColourClass> seen = class_at(column_u(c), v);
      if (!seen) continue;
      if (static_cast<std::uint8_t>(*seen) == code) {
        goal_pixel = true;
        bottom[static_cast<std::size_t>(c)] = v;
      } else if (is_robot_colour(*seen)) {
        robot_pixel = true;
      }
    }
    free[static_cast<std::size_t>(c)] = goal_pixel && !robot_pixel;
  }

  // The gap's headings are taken at the goal's bottom.
  const auto heading_at_u = [&](double u) {
    const Eigen::Vector2d p = frame.pixel(u, extent.v_min);
    return geometry.heading_deg(p.x(), p.y());
  };
  std::vector<char> in_goal(blobs.size(), 0);
  for (const std::size_t part : parts) in_goal[part] = 1;
  const GoalEdges edges = goal_edges(segmentation, in_goal, geometry);
  // Every goal's feet are on the carpet, below the horizon. Sky blue or yellow wholly above it
  // is a beacon's band over a robot that hides the rest (or nothing a goal could be).
  if (!edges.reaches_below_horizon) {
    goal = GoalPercept{};
    goal.colour = colour == ColourClass::SkyBlue ? GoalColour::Blue : GoalColour::Yellow;
    return goal;
  }
  goal.left_edge_heading_deg = edges.left_deg;
  goal.right_edge_heading_deg = edges.right_deg;
  goal.left_post_visible = edges.left_is_post;
  goal.right_post_visible = edges.right_is_post;

  // Distance from the bottom edge: the feet of the posts on the ground; the mouth's middle
  // lies between them.
  const auto on_ground = [&](const std::optional<Eigen::Vector2d>& px) -> std::optional<league::Point> {
    if (!px) return std::nullopt;
    return geometry.on_plane(px->x(), px->y(), 0.0);
  };
  const auto left_foot = goal.left_post_visible ? on_ground(edges.left_foot_px) : std::nullopt;
  const auto right_foot = goal.right_post_visible ? on_ground(edges.right_foot_px) : std::nullopt;
  const auto middle_bottom = [&]() -> std::optional<league::Point> {
    const std::optional<double> b = bottom[static_cast<std::size_t>(columns / 2)];
    if (!b) return std::nullopt;
    return on_ground(frame.pixel(column_u(columns / 2), *b - 0.5));
  };
  // The headings are the camera's; the robot's, which the localisation needs, differ by the
  // camera's offset from the body (about 6 degrees for a post 1.5 m away to the side with the
  // head panned to it). A post's foot is a point of the robot's own frame: its heading is the
  // post's bearing from the body.
  if (left_foot) goal.left_edge_heading_deg = league::local_heading_deg(*left_foot);
  if (right_foot) goal.right_edge_heading_deg = league::local_heading_deg(*right_foot);
  if (left_foot && right_foot) {
    goal.local = {(left_foot->x_cm + right_foot->x_cm) / 2.0, (left_foot->y_cm + right_foot->y_cm) / 2.0};
    goal.centre_heading_deg = league::local_heading_deg(goal.local);
  } else if (left_foot || right_foot) {
    goal.local = left_foot ? *left_foot : *right_foot;
  } else if (const auto p = middle_bottom()) {
    // Neither post is in view: the bottom of the goal's middle column (its back wall, up to a
    // goal depth behind the mouth).
    goal.local = *p;
  }
  goal.distance_cm = std::hypot(goal.local.x_cm, goal.local.y_cm);
  // A camera heading of a point of the mouth, about the goal's distance away, from the body.
  const auto body_heading = [&](double camera_heading_deg) {
    if (!(goal.distance_cm > 0.0)) return camera_heading_deg;
    const double h = league::deg_to_rad(camera_heading_deg);
    return league::local_heading_deg({geometry.camera.position_cm.x() - goal.distance_cm * std::sin(h),
                                      geometry.camera.position_cm.y() + goal.distance_cm * std::cos(h)});
  };
  if (!left_foot) goal.left_edge_heading_deg = body_heading(goal.left_edge_heading_deg);
  if (!right_foot) goal.right_edge_heading_deg = body_heading(goal.right_edge_heading_deg);
  if (!(left_foot && right_foot)) {
    goal.centre_heading_deg = (goal.left_edge_heading_deg + goal.right_edge_heading_deg) / 2.0;
  }

  // The best gap: the widest run of free columns (4.2.3).
  int best_begin = -1;
  int best_length = 0;
  for (int c = 0; c < columns;) {
    if (!free[static_cast<std::size_t>(c)]) {
      ++c;
      continue;
    }
    int end = c;
    while (end < columns && free[static_cast<std::size_t>(end)]) ++end;
    if (end - c > best_length) {
      best_length = end - c;
      best_begin = c;
    }
    c = end;
  }
  if (best_begin >= 0) {
    GoalGap gap;
    gap.left_heading_deg = body_heading(heading_at_u(extent.u_min + best_begin));
    gap.right_heading_deg = body_heading(heading_at_u(extent.u_min + best_begin + best_length));
    goal.best_gap = gap;
  }
  return goal;
}

}  // namespace

void detect_landmarks(const cv::Mat& classes, Segmentation& segmentation, const FrameGeometry& geometry,
                      Percepts& percepts) {
  const std::vector<Blob>& blobs = segmentation.blobs;
  const UprightFrame frame(geometry);
  const std::vector<UprightBlob> bands = upright_blobs(segmentation, frame, geometry.width, geometry.height);
  std::vector<char> is_band(blobs.size(), 0);
  std::vector<char> beacon_seen(league::kBeaconsWorld.size(), 0);
  for (std::size_t p = 0; p < blobs.size(); ++p) {
    const Blob& pink = blobs[p];
    if (pink.colour != ColourClass::Pink || pink.area_px < kMinBandPixels) continue;
    // The best partner: the largest stacking sky-blue or yellow band.
    std::size_t partner = blobs.size();
    bool pink_on_top = false;
    for (std::size_t q = 0; q < blobs.size(); ++q) {
      const Blob& other = blobs[q];
      if ((other.colour != ColourClass::SkyBlue && other.colour != ColourClass::Yellow) ||
          other.area_px < kMinBandPixels) {
        continue;
      }
      const bool above = bands_stack(bands[p], bands[q]);
      const bool below = bands_stack(bands[q], bands[p]);
      if ((above || below) && (partner == blobs.size() || other.area_px > blobs[partner].area_px)) {
        partner = q;
        pink_on_top = above;
      }
    }
    if (partner == blobs.size()) continue;
    const Blob& other = blobs[partner];
    const league::Colour top = pink_on_top ? league::Colour::Pink : *league_colour_of(other.colour);
    const league::Colour bottom = pink_on_top ? *league_colour_of(other.colour) : league::Colour::Pink;
    int index = -1;
    for (std::size_t b = 0; b < league::kBeaconsWorld.size(); ++b) {
      if (league::kBeaconsWorld[b].top == top && league::kBeaconsWorld[b].bottom == bottom) index = static_cast<int>(b);
    }
    if (index < 0 || beacon_seen[static_cast<std::size_t>(index)]) continue;
    const std::size_t upper = pink_on_top ? p : partner;
    const std::size_t lower = pink_on_top ? partner : p;
    if (auto beacon = measure_beacon(blobs[upper], blobs[lower], bands[upper], bands[lower], index, geometry, frame)) {
      beacon_seen[static_cast<std::size_t>(index)] = 1;
      is_band[p] = 1;
      is_band[partner] = 1;
      percepts.beacons.push_back(*beacon);
    }
  }

  for (const ColourClass colour : {ColourClass::SkyBlue, ColourClass::Yellow}) {
    std::vector<std::size_t> parts;
    for (std::size_t i = 0; i < blobs.size(); ++i) {
      if (blobs[i].colour == colour && !is_band[i] && blobs[i].area_px >= kMinBandPixels &&
          !on_white_base(classes, bands[i], frame)) {
        parts.push_back(i);
      }
    }
    if (parts.empty()) continue;
    GoalPercept goal = measure_goal(classes, colour, parts, segmentation, bands, geometry, frame);
    (colour == ColourClass::SkyBlue ? percepts.blue_goal : percepts.yellow_goal) = goal;
  }
}

}  // namespace fourlegs::perception
