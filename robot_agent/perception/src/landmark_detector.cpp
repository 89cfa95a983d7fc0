// Goals and beacons. A beacon is a pink band directly above or below a sky-blue or yellow band
// of about its size (reference-facts: two 10 cm bands on a white base); every other sky-blue
// or yellow blob belongs to a goal. The goal's mouth is scanned column by column for robots in
// front of it, giving the best gap to shoot at (thesis 4.2.3 Lining Up To Best Gap, 4.2.4,
// 4.3.5).

#include "detectors.hpp"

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
struct UprightBand {
  double u_min = 0.0;
  double u_max = 0.0;
  double v_min = 0.0;
  double v_max = 0.0;
  double v_max_inside = -1e9;  // the highest corner not on the image border
  double v_min_inside = 1e9;
  double u_centroid = 0.0;
  double v_centroid = 0.0;
  bool seen = false;
  double width_px() const { return u_max - u_min; }
  double height_px() const { return v_max - v_min; }
  // A half-pixel step is the corner next to the extreme one: the edge is the band's own.
  bool top_is_own() const { return v_max_inside >= v_max - 0.5; }
  bool bottom_is_own() const { return v_min_inside <= v_min + 0.5; }
};

// The upright extents of every band-coloured blob, from the corners of its runs (a linear
// coordinate is extreme at a run's end).
std::vector<UprightBand> upright_bands(Segmentation& segmentation, const UprightFrame& frame, int width, int height) {
  std::vector<UprightBand> bands(segmentation.blobs.size());
  for (std::size_t i = 0; i < segmentation.runs.size(); ++i) {
    const Run& run = segmentation.runs[i];
    if (run.colour != ColourClass::Pink && run.colour != ColourClass::SkyBlue && run.colour != ColourClass::Yellow) {
      continue;
    }
    UprightBand& band = bands[static_cast<std::size_t>(segmentation.blob_of_run(static_cast<int>(i)))];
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

bool bands_stack(const UprightBand& upper, const UprightBand& lower) {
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
std::optional<BeaconPercept> measure_beacon(const Blob& upper_blob, const Blob& lower_blob, const UprightBand& upper,
                                            const UprightBand& lower, int beacon_index, const FrameGeometry& geometry,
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
// where a goal stands on green: most of the columns under its bottom (along the image's up)
// are white. A band with nothing of the image under it cannot tell.
bool on_white_base(const cv::Mat& classes, const UprightBand& band, const UprightFrame& frame) {
  const auto white = static_cast<std::uint8_t>(ColourClass::White);
  const int columns = std::max(1, static_cast<int>(std::lround(band.width_px())));
  int white_columns = 0;
  for (int c = 0; c < columns; ++c) {
    const double u = band.u_min + 0.5 + c * band.width_px() / columns;
    for (int dv = 1; dv <= kBaseLookPx; ++dv) {
      const Eigen::Vector2d p = frame.pixel(u, band.v_min + 0.5 - dv);
      const int x = static_cast<int>(std::lround(p.x()));
      const int y = static_cast<int>(std::lround(p.y()));
      if (x < 0 || y < 0 || x >= classes.cols || y >= classes.rows) return false;
      if (classes.at<std::uint8_t>(y, x) == white) {
        ++white_columns;
        break;
      }
    }
  }
  return white_columns >= kMinBaseFraction * band.width_px();
}

GoalPercept measure_goal(const cv::Mat& classes, ColourClass colour, const std::vector<const Blob*>& parts,
                         const FrameGeometry& geometry) {
  GoalPercept goal;
  goal.colour = colour == ColourClass::SkyBlue ? GoalColour::Blue : GoalColour::Yellow;
  int area = 0;
  int x_min = geometry.width;
  int x_max = -1;
  int y_min = geometry.height;
  int y_max = -1;
  for (const Blob* blob : parts) {
    area += blob->area_px;
    x_min = std::min(x_min, blob->x_min);
    x_max = std::max(x_max, blob->x_max);
    y_min = std::min(y_min, blob->y_min);
    y_max = std::max(y_max, blob->y_max);
  }
  if (area < kMinGoalPixels) return goal;
  goal.seen = true;
  goal.pixel_count = area;
  const auto code = static_cast<std::uint8_t>(colour);
  const int width = geometry.width;

  // Per column of the goal: its lowest goal pixel, and whether a robot stands in front of it
  // (robot colours between the goal's top and its bottom).
  std::vector<int> bottom(static_cast<std::size_t>(x_max - x_min + 1), -1);
  std::vector<char> free(bottom.size(), 0);
  for (int x = x_min; x <= x_max; ++x) {
    bool goal_pixel = false;
    bool robot_pixel = false;
    int lowest = -1;
    for (int y = y_min; y <= y_max; ++y) {
      const std::uint8_t c = classes.at<std::uint8_t>(y, x);
      if (c == code) {
        goal_pixel = true;
        lowest = y;
      } else if (is_robot_colour(static_cast<ColourClass>(c))) {
        robot_pixel = true;
      }
    }
    bottom[static_cast<std::size_t>(x - x_min)] = lowest;
    free[static_cast<std::size_t>(x - x_min)] = goal_pixel && !robot_pixel;
  }

  const double heading_row = y_max + 0.5;
  goal.left_edge_heading_deg = geometry.heading_deg(x_min - 0.5, heading_row);
  goal.right_edge_heading_deg = geometry.heading_deg(x_max + 0.5, heading_row);
  goal.centre_heading_deg = (goal.left_edge_heading_deg + goal.right_edge_heading_deg) / 2.0;
  goal.left_post_visible = x_min > 0;
  goal.right_post_visible = x_max < width - 1;

  // Distance from the bottom edge: the feet of the posts (the goal's outermost columns) on the
  // ground; the mouth's middle lies between them.
  const auto foot = [&](int from_x, int step) -> std::optional<league::Point> {
    int lowest = -1;
    int lowest_x = from_x;
    for (int i = 0; i < kPostFootColumns; ++i) {
      const int x = from_x + i * step;
      if (x < x_min || x > x_max) break;
      const int b = bottom[static_cast<std::size_t>(x - x_min)];
      if (b > lowest) {
        lowest = b;
        lowest_x = x;
      }
    }
    if (lowest < 0) return std::nullopt;
    return geometry.on_plane(lowest_x, lowest + 0.5, 0.0);
  };
  const auto left_foot = goal.left_post_visible ? foot(x_min, 1) : std::nullopt;
  const auto right_foot = goal.right_post_visible ? foot(x_max, -1) : std::nullopt;
  if (left_foot && right_foot) {
    goal.local = {(left_foot->x_cm + right_foot->x_cm) / 2.0, (left_foot->y_cm + right_foot->y_cm) / 2.0};
  } else if (left_foot || right_foot) {
    goal.local = left_foot ? *left_foot : *right_foot;
  } else {
    // Neither post is in view: the bottom of the goal's middle column (its back wall, up to a
    // goal depth behind the mouth).
    const int middle = (x_min + x_max) / 2;
    const int b = bottom[static_cast<std::size_t>(middle - x_min)];
    if (const auto p = b >= 0 ? geometry.on_plane(middle, b + 0.5, 0.0) : std::nullopt) goal.local = *p;
  }
  goal.distance_cm = std::hypot(goal.local.x_cm, goal.local.y_cm);

  // The best gap: the widest run of free columns (4.2.3).
  int best_begin = -1;
  int best_length = 0;
  for (int x = x_min; x <= x_max;) {
    if (!free[static_cast<std::size_t>(x - x_min)]) {
      ++x;
      continue;
    }
    int end = x;
    while (end <= x_max && free[static_cast<std::size_t>(end - x_min)]) ++end;
    if (end - x > best_length) {
      best_length = end - x;
      best_begin = x;
    }
    x = end;
  }
  if (best_begin >= 0) {
    GoalGap gap;
    gap.left_heading_deg = geometry.heading_deg(best_begin - 0.5, heading_row);
    gap.right_heading_deg = geometry.heading_deg(best_begin + best_length - 0.5, heading_row);
    goal.best_gap = gap;
  }
  return goal;
}

}  // namespace

void detect_landmarks(const cv::Mat& classes, Segmentation& segmentation, const FrameGeometry& geometry,
                      Percepts& percepts) {
  const std::vector<Blob>& blobs = segmentation.blobs;
  const UprightFrame frame(geometry);
  const std::vector<UprightBand> bands = upright_bands(segmentation, frame, geometry.width, geometry.height);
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
    std::vector<const Blob*> parts;
    for (std::size_t i = 0; i < blobs.size(); ++i) {
      if (blobs[i].colour == colour && !is_band[i] && blobs[i].area_px >= kMinBandPixels &&
          !on_white_base(classes, bands[i], frame)) {
        parts.push_back(&blobs[i]);
      }
    }
    if (parts.empty()) continue;
    GoalPercept goal = measure_goal(classes, colour, parts, geometry);
    (colour == ColourClass::SkyBlue ? percepts.blue_goal : percepts.yellow_goal) = goal;
  }
}

}  // namespace fourlegs::perception
