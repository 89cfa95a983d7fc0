// The camera renderer works on an image of colour classes (one PaletteColour per pixel) and
// turns it into YUYV only at the end: warping, drawing and packing then move one byte per
// pixel, and a noise-free image holds palette colours only.

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frame_clock.hpp>
#include <fourlegs/world_sim/camera.hpp>

#include <opencv2/imgproc.hpp>

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

namespace fourlegs::world_sim {
namespace {

// Pixel noise of the ERS-7 camera, standard deviations in YUV steps. The thesis gives no
// figure; these keep a noisy pixel inside its colour class of the palette.
constexpr double kNoiseSigmaY = 4.0;
constexpr double kNoiseSigmaChroma = 3.0;
// A smear shorter than this is below a pixel pair's chroma sharing: not blurred.
constexpr double kMinBlurPx = 1.0;
// The table holds this many images' worth of noise beyond one image, and each frame starts
// at a random 4-byte-aligned offset into it (16641 different frames), so Y noise stays on Y
// bytes. One extra image keeps both tables in the cache: more made the noise cost 15 us a
// frame instead of 2.
constexpr std::size_t kNoiseTableExtraImages = 1;

// The field texture: 2 texels per cm keeps a 2.5 cm line 5 texels wide, enough for a camera
// 20 cm over the carpet looking at the ground under its nose.
constexpr double kTexelsPerCm = 2.0;
// A floor margin around the carpet and the goals, so that nearest-texel lookups at the edge
// see floor, as lookups outside the texture do.
constexpr double kTextureFloorMarginCm = 2.0;

// Subpixel bits for OpenCV's polygon and circle rasteriser.
constexpr int kDrawShiftBits = 4;
constexpr double kDrawScale = 1 << kDrawShiftBits;

// Points on each ring of a beacon's prism: the silhouette's radius is off by 1 - cos(180/16),
// under 2 %.
constexpr int kBeaconRingPoints = 16;

// Uniform patch on an ERS-7's flanks and back (the box's top): the middle 20 cm of the body's
// length; on the flanks from 10 to 20 cm above the ground, on the back all but 2 cm of each side.
constexpr double kUniformPatchHalfLengthCm = 10.0;
constexpr double kUniformPatchLowCm = 10.0;
constexpr double kUniformPatchHighCm = 20.0;
constexpr double kUniformPatchSideInsetCm = 2.0;

std::uint8_t class_of(PaletteColour colour) { return static_cast<std::uint8_t>(colour); }

struct FieldTexture {
  cv::Mat classes;  // CV_8UC1; texel (a, b) has its centre at ground (min_x + (a + 0.5) / s, min_y + (b + 0.5) / s)
  double min_x_cm = 0.0;
  double min_y_cm = 0.0;
};

// The static field, painted once per process: carpet (with the goals' floors), field lines and
// the centre circle, each line kLineWidthCm wide about its centre line (field.hpp).
FieldTexture build_field_texture() {
  FieldTexture texture;
  const league::Rect& carpet = league::kCarpetRect;
  texture.min_x_cm = carpet.min_x_cm - kTextureFloorMarginCm;
  texture.min_y_cm = std::min(carpet.min_y_cm, league::kOwnGoalInterior.min_y_cm) - kTextureFloorMarginCm;
  const double max_x_cm = carpet.max_x_cm + kTextureFloorMarginCm;
  const double max_y_cm = std::max(carpet.max_y_cm, league::kTargetGoalInterior.max_y_cm) + kTextureFloorMarginCm;
  const int width = static_cast<int>(std::ceil((max_x_cm - texture.min_x_cm) * kTexelsPerCm));
  const int height = static_cast<int>(std::ceil((max_y_cm - texture.min_y_cm) * kTexelsPerCm));
  texture.classes = cv::Mat(height, width, CV_8UC1, cv::Scalar(class_of(PaletteColour::Floor)));

  const auto texel_x_cm = [&](int a) { return texture.min_x_cm + (a + 0.5) / kTexelsPerCm; };
  const auto texel_y_cm = [&](int b) { return texture.min_y_cm + (b + 0.5) / kTexelsPerCm; };
  // Calls paint(point) -> bool for the texels whose centres lie in a ground rectangle.
  const auto for_texels_in = [&](double x0_cm, double y0_cm, double x1_cm, double y1_cm, auto&& paint) {
    const int a0 = std::max(0, static_cast<int>(std::floor((x0_cm - texture.min_x_cm) * kTexelsPerCm)));
    const int a1 = std::min(width - 1, static_cast<int>(std::ceil((x1_cm - texture.min_x_cm) * kTexelsPerCm)));
    const int b0 = std::max(0, static_cast<int>(std::floor((y0_cm - texture.min_y_cm) * kTexelsPerCm)));
    const int b1 = std::min(height - 1, static_cast<int>(std::ceil((y1_cm - texture.min_y_cm) * kTexelsPerCm)));
    for (int b = b0; b <= b1; ++b) {
      std::uint8_t* row = texture.classes.ptr<std::uint8_t>(b);
      for (int a = a0; a <= a1; ++a) paint(row[a], league::Point{texel_x_cm(a), texel_y_cm(b)});
    }
  };

  const auto paint_green_inside = [&](const league::Rect& rect) {
    for_texels_in(rect.min_x_cm, rect.min_y_cm, rect.max_x_cm, rect.max_y_cm,
                  [&](std::uint8_t& texel, league::Point p) {
                    if (rect.contains(p)) texel = class_of(PaletteColour::FieldGreen);
                  });
  };
  paint_green_inside(carpet);
  paint_green_inside(league::kOwnGoalInterior);
  paint_green_inside(league::kTargetGoalInterior);

  const double half_line_cm = league::kLineWidthCm / 2.0;
  // Straight lines with square ends, so that lines meeting at a corner fill it.
  for (const league::LineSegment& line : league::kFieldLines) {
    const double dx_cm = line.to.x_cm - line.from.x_cm;
    const double dy_cm = line.to.y_cm - line.from.y_cm;
    const double length_cm = std::hypot(dx_cm, dy_cm);
    const double ux = dx_cm / length_cm;
    const double uy = dy_cm / length_cm;
    for_texels_in(std::min(line.from.x_cm, line.to.x_cm) - half_line_cm,
                  std::min(line.from.y_cm, line.to.y_cm) - half_line_cm,
                  std::max(line.from.x_cm, line.to.x_cm) + half_line_cm,
                  std::max(line.from.y_cm, line.to.y_cm) + half_line_cm, [&](std::uint8_t& texel, league::Point p) {
                    const double along_cm = (p.x_cm - line.from.x_cm) * ux + (p.y_cm - line.from.y_cm) * uy;
                    const double across_cm = -(p.x_cm - line.from.x_cm) * uy + (p.y_cm - line.from.y_cm) * ux;
                    if (along_cm >= -half_line_cm && along_cm <= length_cm + half_line_cm &&
                        std::abs(across_cm) <= half_line_cm) {
                      texel = class_of(PaletteColour::White);
                    }
                  });
  }
  const league::Circle& circle = league::kCentreCircle;
  const double outer_cm = circle.radius_cm + half_line_cm;
  for_texels_in(circle.centre.x_cm - outer_cm, circle.centre.y_cm - outer_cm, circle.centre.x_cm + outer_cm,
                circle.centre.y_cm + outer_cm, [&](std::uint8_t& texel, league::Point p) {
                  if (std::abs(league::distance_cm(p, circle.centre) - circle.radius_cm) <= half_line_cm) {
                    texel = class_of(PaletteColour::White);
                  }
                });
  return texture;
}

const FieldTexture& field_texture() {
  static const FieldTexture texture = build_field_texture();
  return texture;
}

// A polygon in camera coordinates (cm), clipped to the near plane. Faces here have at most 4
// corners, and clipping a convex polygon by one plane adds at most one.
struct CameraPolygon {
  std::array<Eigen::Vector3d, 8> corners;
  int count = 0;
};

// Sutherland-Hodgman against the plane z = kCameraNearPlaneCm, keeping the side in front.
CameraPolygon clip_to_near_plane(const CameraPolygon& in) {
  CameraPolygon out;
  for (int i = 0; i < in.count; ++i) {
    const Eigen::Vector3d& a = in.corners[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& b = in.corners[static_cast<std::size_t>((i + 1) % in.count)];
    const bool a_in = a.z() > kCameraNearPlaneCm;
    const bool b_in = b.z() > kCameraNearPlaneCm;
    if (a_in) out.corners[static_cast<std::size_t>(out.count++)] = a;
    if (a_in != b_in) {
      const double t = (kCameraNearPlaneCm - a.z()) / (b.z() - a.z());
      Eigen::Vector3d crossing = a + t * (b - a);
      crossing.z() = kCameraNearPlaneCm;
      out.corners[static_cast<std::size_t>(out.count++)] = crossing;
    }
  }
  return out;
}

// One thing to draw, sorted far to near by the squared distance of its reference point.
struct Drawable {
  enum class Kind : std::uint8_t { Ball, Beacon, GoalFace, Robot };
  double distance_sq_cm2 = 0.0;
  Kind kind = Kind::Ball;
  int index = 0;
};

// The walls of the goals (reference-facts: 80 wide, 30 deep, 30 high): per goal its back and
// its two sides from the posts back, open towards the field, each a vertical rectangle
// standing on its two ground corners.
struct GoalWall {
  Eigen::Vector3d corner0;  // on the ground
  Eigen::Vector3d corner1;  // on the ground
  PaletteColour colour;
};

std::array<GoalWall, 6> goal_walls() {
  std::array<GoalWall, 6> walls{};
  const double left_x_cm = league::kLeftPostXCm;
  const double right_x_cm = league::kRightPostXCm;
  int i = 0;
  for (const league::FieldEnd end : {league::FieldEnd::Own, league::FieldEnd::Target}) {
    const bool own = end == league::FieldEnd::Own;
    const double line_y_cm = own ? 0.0 : league::kFieldLengthCm;
    const double back_y_cm = own ? -league::kGoalDepthCm : league::kFieldLengthCm + league::kGoalDepthCm;
    // The world frame is blue's, so the goal at the own end is blue (field.hpp).
    const PaletteColour colour =
        palette_colour_of(league::own_goal_colour(own ? league::Team::Blue : league::Team::Red));
    walls[static_cast<std::size_t>(i++)] = {{left_x_cm, back_y_cm, 0.0}, {right_x_cm, back_y_cm, 0.0}, colour};
    walls[static_cast<std::size_t>(i++)] = {{left_x_cm, line_y_cm, 0.0}, {left_x_cm, back_y_cm, 0.0}, colour};
    walls[static_cast<std::size_t>(i++)] = {{right_x_cm, line_y_cm, 0.0}, {right_x_cm, back_y_cm, 0.0}, colour};
  }
  return walls;
}

const std::array<GoalWall, 6>& all_goal_walls() {
  static const std::array<GoalWall, 6> walls = goal_walls();
  return walls;
}

// Draws with the pose and intrinsics of one camera into a class image.
class Painter {
 public:
  // hull_input and hull are scratch space that outlives the painter, so that a frame
  // allocates nothing.
  Painter(const CameraIntrinsics& intrinsics, const CameraPose& camera, cv::Mat& classes,
          std::vector<cv::Point>& hull_input, std::vector<cv::Point>& hull)
      : k_(intrinsics),
        camera_from_world_(camera.world_from_camera.transpose()),
        position_cm_(camera.position_cm),
        classes_(classes),
        hull_input_(hull_input),
        hull_(hull) {}

  Eigen::Vector3d to_camera(const Eigen::Vector3d& world_cm) const {
    return camera_from_world_ * (world_cm - position_cm_);
  }

  cv::Point to_shifted_pixel(const Eigen::Vector3d& camera_cm) const {
    const double u_px = k_.fx_px * camera_cm.x() / camera_cm.z() + k_.cx_px;
    const double v_px = k_.fy_px * camera_cm.y() / camera_cm.z() + k_.cy_px;
    return {static_cast<int>(std::lround(u_px * kDrawScale)), static_cast<int>(std::lround(v_px * kDrawScale))};
  }

  // A planar convex polygon given by its world corners.
  void fill_world_polygon(const Eigen::Vector3d* world_corners, int count, PaletteColour colour) {
    CameraPolygon polygon;
    polygon.count = count;
    for (int i = 0; i < count; ++i) polygon.corners[static_cast<std::size_t>(i)] = to_camera(world_corners[i]);
    const CameraPolygon clipped = clip_to_near_plane(polygon);
    if (clipped.count < 3) return;
    std::array<cv::Point, 8> pixels;
    for (int i = 0; i < clipped.count; ++i) {
      pixels[static_cast<std::size_t>(i)] = to_shifted_pixel(clipped.corners[static_cast<std::size_t>(i)]);
    }
    cv::fillConvexPoly(classes_, pixels.data(), clipped.count, cv::Scalar(class_of(colour)), cv::LINE_8,
                       kDrawShiftBits);
  }

  // A convex solid given as a prism between two rings (same count, corresponding corners):
  // its image is the convex hull of the images of its vertices in front of the near plane
  // and of the points where its edges cross that plane.
  using Ring = std::array<Eigen::Vector3d, kBeaconRingPoints>;
  void fill_prism(const Ring& lower_ring_world, const Ring& upper_ring_world, PaletteColour colour) {
    constexpr int ring_count = kBeaconRingPoints;
    Ring lower;
    Ring upper;
    for (std::size_t i = 0; i < lower.size(); ++i) {
      lower[i] = to_camera(lower_ring_world[i]);
      upper[i] = to_camera(upper_ring_world[i]);
    }
    std::vector<cv::Point>& points = hull_input_;
    points.clear();
    const auto add_vertex = [&](const Eigen::Vector3d& p) {
      if (p.z() > kCameraNearPlaneCm) points.push_back(to_shifted_pixel(p));
    };
    const auto add_crossing = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      if ((a.z() > kCameraNearPlaneCm) == (b.z() > kCameraNearPlaneCm)) return;
      const double t = (kCameraNearPlaneCm - a.z()) / (b.z() - a.z());
      Eigen::Vector3d crossing = a + t * (b - a);
      crossing.z() = kCameraNearPlaneCm;
      points.push_back(to_shifted_pixel(crossing));
    };
    for (int i = 0; i < ring_count; ++i) {
      const auto next = static_cast<std::size_t>((i + 1) % ring_count);
      const auto here = static_cast<std::size_t>(i);
      add_vertex(lower[here]);
      add_vertex(upper[here]);
      add_crossing(lower[here], lower[next]);
      add_crossing(upper[here], upper[next]);
      add_crossing(lower[here], upper[here]);
    }
    if (points.size() < 3) return;
    cv::convexHull(points, hull_);
    cv::fillConvexPoly(classes_, hull_, cv::Scalar(class_of(colour)), cv::LINE_8, kDrawShiftBits);
  }

  // The ball as a filled circle of its apparent radius: a sphere of radius r at distance d
  // subtends asin(r / d), which a pinhole images with radius f tan(asin(r / d)) on the axis.
  void draw_ball(const Eigen::Vector3d& ball_world_cm) {
    const Eigen::Vector3d centre = to_camera(ball_world_cm);
    if (centre.z() <= kCameraNearPlaneCm) return;
    const double distance_sq_cm2 = centre.squaredNorm();
    const double r_cm = league::kBallRadiusCm;
    if (distance_sq_cm2 <= r_cm * r_cm) return;  // the camera is inside the ball
    const double focal_px = (k_.fx_px + k_.fy_px) / 2.0;
    constexpr double kMaxRadiusPx = 4.0 * kImageWidth;  // covers the image from anywhere near it
    const double radius_px = std::min(kMaxRadiusPx, focal_px * r_cm / std::sqrt(distance_sq_cm2 - r_cm * r_cm));
    const double u_px = k_.fx_px * centre.x() / centre.z() + k_.cx_px;
    const double v_px = k_.fy_px * centre.y() / centre.z() + k_.cy_px;
    if (u_px + radius_px < -1.0 || u_px - radius_px > kImageWidth || v_px + radius_px < -1.0 ||
        v_px - radius_px > kImageHeight) {
      return;
    }
    cv::circle(
        classes_,
        cv::Point(static_cast<int>(std::lround(u_px * kDrawScale)), static_cast<int>(std::lround(v_px * kDrawScale))),
        static_cast<int>(std::lround(radius_px * kDrawScale)), cv::Scalar(class_of(PaletteColour::Orange)), cv::FILLED,
        cv::LINE_8, kDrawShiftBits);
  }

  // Reference-facts: two coloured bands (top colour first in the table) on a white base.
  // Stacked slabs overlap in the image only about the disc they share, and the slab on the
  // camera's side of that disc is in front, so the slab farthest from the camera's height is
  // drawn first.
  void draw_beacon(const league::Beacon& beacon) {
    struct Band {
      double low_cm;
      PaletteColour colour;
    };
    std::array<Band, 3> bands{{{0.0, PaletteColour::White},
                               {kBeaconBandHeightCm, palette_colour_of(beacon.bottom)},
                               {2.0 * kBeaconBandHeightCm, palette_colour_of(beacon.top)}}};
    const double camera_z_cm = position_cm_.z();
    std::sort(bands.begin(), bands.end(), [&](const Band& a, const Band& b) {
      return std::abs(a.low_cm + kBeaconBandHeightCm / 2.0 - camera_z_cm) >
             std::abs(b.low_cm + kBeaconBandHeightCm / 2.0 - camera_z_cm);
    });
    // The ring's directions, computed once.
    static const std::array<Eigen::Vector2d, kBeaconRingPoints> ring = [] {
      std::array<Eigen::Vector2d, kBeaconRingPoints> directions;
      for (int i = 0; i < kBeaconRingPoints; ++i) {
        const double angle_rad = 2.0 * league::kPi * i / kBeaconRingPoints;
        directions[static_cast<std::size_t>(i)] = {std::cos(angle_rad), std::sin(angle_rad)};
      }
      return directions;
    }();
    Ring lower;
    Ring upper;
    for (const Band& band : bands) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const double x_cm = beacon.position.x_cm + league::kBeaconRadiusCm * ring[i].x();
        const double y_cm = beacon.position.y_cm + league::kBeaconRadiusCm * ring[i].y();
        lower[i] = {x_cm, y_cm, band.low_cm};
        upper[i] = {x_cm, y_cm, band.low_cm + kBeaconBandHeightCm};
      }
      fill_prism(lower, upper, band.colour);
    }
  }

  void draw_goal_wall(const GoalWall& wall) {
    const Eigen::Vector3d up(0.0, 0.0, league::kGoalHeightCm);
    const std::array<Eigen::Vector3d, 4> corners{wall.corner0, wall.corner1, wall.corner1 + up, wall.corner0 + up};
    fill_world_polygon(corners.data(), 4, wall.colour);
  }

  // An ERS-7 as a box on the ground, its faces that look at the camera drawn (a convex box's
  // front faces do not overlap), each with its part of the uniform patch.
  void draw_robot(const RobotAppearance& robot) {
    const double heading_rad = league::deg_to_rad(robot.pose.heading_deg);
    const Eigen::Vector3d forward(std::cos(heading_rad), std::sin(heading_rad), 0.0);
    const Eigen::Vector3d left(-std::sin(heading_rad), std::cos(heading_rad), 0.0);
    const Eigen::Vector3d up(0.0, 0.0, 1.0);
    const Eigen::Vector3d base(robot.pose.x_cm, robot.pose.y_cm, 0.0);
    const double half_length_cm = kRobotBodyLengthCm / 2.0;
    const double half_width_cm = kRobotBodyWidthCm / 2.0;
    const PaletteColour uniform = uniform_colour_of_team(robot.team);
    // A point of the body in its own frame: along the heading, to the left, up.
    const auto at = [&](double along_cm, double left_cm, double up_cm) -> Eigen::Vector3d {
      return base + along_cm * forward + left_cm * left + up_cm * up;
    };
    const auto faces_camera = [&](const Eigen::Vector3d& point_on_face, const Eigen::Vector3d& normal) {
      return normal.dot(point_on_face - position_cm_) < 0.0;
    };
    const double h_cm = kRobotBodyHeightCm;
    const double l_cm = half_length_cm;
    const double w_cm = half_width_cm;
    const double patch_l_cm = kUniformPatchHalfLengthCm;

    for (const double side : {-1.0, 1.0}) {
      // Flanks, with the patch.
      if (faces_camera(at(0.0, side * w_cm, 0.0), side * left)) {
        const std::array<Eigen::Vector3d, 4> face{at(-l_cm, side * w_cm, 0.0), at(l_cm, side * w_cm, 0.0),
                                                  at(l_cm, side * w_cm, h_cm), at(-l_cm, side * w_cm, h_cm)};
        fill_world_polygon(face.data(), 4, PaletteColour::RobotBody);
        const std::array<Eigen::Vector3d, 4> patch{
            at(-patch_l_cm, side * w_cm, kUniformPatchLowCm), at(patch_l_cm, side * w_cm, kUniformPatchLowCm),
            at(patch_l_cm, side * w_cm, kUniformPatchHighCm), at(-patch_l_cm, side * w_cm, kUniformPatchHighCm)};
        fill_world_polygon(patch.data(), 4, uniform);
      }
      // Chest and rear.
      if (faces_camera(at(side * l_cm, 0.0, 0.0), side * forward)) {
        const std::array<Eigen::Vector3d, 4> face{at(side * l_cm, -w_cm, 0.0), at(side * l_cm, w_cm, 0.0),
                                                  at(side * l_cm, w_cm, h_cm), at(side * l_cm, -w_cm, h_cm)};
        fill_world_polygon(face.data(), 4, PaletteColour::RobotBody);
      }
    }
    if (faces_camera(at(0.0, 0.0, h_cm), up)) {
      const std::array<Eigen::Vector3d, 4> face{at(-l_cm, -w_cm, h_cm), at(l_cm, -w_cm, h_cm), at(l_cm, w_cm, h_cm),
                                                at(-l_cm, w_cm, h_cm)};
      fill_world_polygon(face.data(), 4, PaletteColour::RobotBody);
      const double patch_w_cm = w_cm - kUniformPatchSideInsetCm;
      const std::array<Eigen::Vector3d, 4> patch{at(-patch_l_cm, -patch_w_cm, h_cm), at(patch_l_cm, -patch_w_cm, h_cm),
                                                 at(patch_l_cm, patch_w_cm, h_cm), at(-patch_l_cm, patch_w_cm, h_cm)};
      fill_world_polygon(patch.data(), 4, uniform);
    }
  }

 private:
  const CameraIntrinsics& k_;
  Eigen::Matrix3d camera_from_world_;
  Eigen::Vector3d position_cm_;
  cv::Mat& classes_;
  std::vector<cv::Point>& hull_input_;
  std::vector<cv::Point>& hull_;
};

// The pixels whose rays do not reach the ground, as one span per row. A pixel's ray has world
// direction R K^-1 (u, v, 1); it meets the ground ahead only when that direction points down,
// and its vertical component is linear in u and v, so the horizon is a line and each row's
// background is one span.
struct HorizonSpans {
  std::array<std::pair<int, int>, kImageHeight> background;  // [begin, end) per row
  int first_ground_row = kImageHeight;                       // kImageHeight if no ground
};

HorizonSpans horizon_spans(const Eigen::RowVector3d& ray_down_coefficients) {
  const double a = ray_down_coefficients(0);
  const double b = ray_down_coefficients(1);
  const double c = ray_down_coefficients(2);
  HorizonSpans spans;
  for (int v = 0; v < kImageHeight; ++v) {
    const double at_row = b * v + c;  // the ray's vertical component at u = 0
    // Background where a u + at_row >= 0 (the ray is level or points up).
    int begin = 0;
    int end = 0;
    if (a == 0.0) {
      end = at_row >= 0.0 ? kImageWidth : 0;
    } else {
      // Clamped before the cast: with no roll `a` is tiny and the crossing lies far outside the
      // image, beyond what an int holds (a cast of it is undefined).
      const double crossing_u = std::clamp(-at_row / a, -1.0, static_cast<double>(kImageWidth) + 1.0);
      if (a > 0.0) {
        begin = std::clamp(static_cast<int>(std::ceil(crossing_u)), 0, kImageWidth);
        end = kImageWidth;
      } else {
        end = std::clamp(static_cast<int>(std::floor(crossing_u)) + 1, 0, kImageWidth);
      }
    }
    if (end < begin) end = begin;
    spans.background[static_cast<std::size_t>(v)] = {begin, end};
    if (end - begin < kImageWidth && spans.first_ground_row == kImageHeight) spans.first_ground_row = v;
  }
  return spans;
}

void paint_background(const HorizonSpans& spans, cv::Mat& classes) {
  const std::uint8_t background = class_of(PaletteColour::Background);
  for (int v = 0; v < kImageHeight; ++v) {
    const auto [begin, end] = spans.background[static_cast<std::size_t>(v)];
    if (end > begin)
      std::memset(classes.ptr<std::uint8_t>(v) + begin, background, static_cast<std::size_t>(end - begin));
  }
}

// Nearest-texel lookup of each ground pixel through texel_from_pixel (a homography), row by
// row over the ground span only; texels outside the texture are floor, as beyond the carpet.
void warp_ground(const FieldTexture& texture, const Eigen::Matrix3d& texel_from_pixel, const HorizonSpans& spans,
                 cv::Mat& classes) {
  const double width = texture.classes.cols;
  const double height = texture.classes.rows;
  const std::uint8_t floor = class_of(PaletteColour::Floor);
  const std::uint8_t* texels = texture.classes.ptr<std::uint8_t>(0);
  const auto stride = static_cast<std::ptrdiff_t>(texture.classes.step[0]);
  const double dx = texel_from_pixel(0, 0);
  const double dy = texel_from_pixel(1, 0);
  const double dw = texel_from_pixel(2, 0);
  for (int v = spans.first_ground_row; v < kImageHeight; ++v) {
    const auto [background_begin, background_end] = spans.background[static_cast<std::size_t>(v)];
    // The background span touches one side of the row; the ground is the rest.
    int begin = 0;
    int end = kImageWidth;
    if (background_end > background_begin) {
      if (background_begin == 0) {
        begin = background_end;
      } else {
        end = background_begin;
      }
    }
    const Eigen::Vector3d at_row = texel_from_pixel * Eigen::Vector3d(0.0, v, 1.0);
    std::uint8_t* row = classes.ptr<std::uint8_t>(v);
    for (int u = begin; u < end; ++u) {
      const double inverse_w = 1.0 / (at_row.z() + dw * u);
      // Rounding to the nearest texel: texel a covers [a - 0.5, a + 0.5).
      const double a = (at_row.x() + dx * u) * inverse_w + 0.5;
      const double b = (at_row.y() + dy * u) * inverse_w + 0.5;
      row[u] = (a >= 0.0 && a < width && b >= 0.0 && b < height)
                   ? texels[static_cast<std::ptrdiff_t>(b) * stride + static_cast<std::ptrdiff_t>(a)]
                   : floor;
    }
  }
}

}  // namespace

CameraRenderer::CameraRenderer(std::uint32_t seed, bool noise, CameraGap gap)
    : noise_(noise),
      gap_(gap),
      rng_(seed),
      intrinsics_(ers7_intrinsics()),
      classes_(kImageHeight, kImageWidth, CV_8UC1, cv::Scalar(class_of(PaletteColour::Background))) {
  field_texture();  // paint the shared texture now, not in the first frame
  // Approximately Gaussian noise from the sum of four uniform bytes (Irwin-Hall) of one raw
  // engine output, so that it is the same with every standard library.
  const std::size_t table_bytes = kYuyvImageBytes * (1 + kNoiseTableExtraImages);
  noise_up_.assign(table_bytes, 0);
  noise_down_.assign(table_bytes, 0);
  // Four uniform bytes sum to mean 510 and variance 4 (256^2 - 1) / 12.
  const double unit_sigma_scale = 1.0 / std::sqrt(4.0 * (256.0 * 256.0 - 1.0) / 12.0);
  for (std::size_t i = 0; i < table_bytes; ++i) {
    const std::uint32_t bits = rng_();
    const int sum = static_cast<int>((bits & 0xFFu) + ((bits >> 8) & 0xFFu) + ((bits >> 16) & 0xFFu) + (bits >> 24));
    const double sigma = (i % 2 == 0) ? kNoiseSigmaY : kNoiseSigmaChroma;  // YUYV: even bytes are Y
    const long noise_steps = std::lround((sum - 510) * unit_sigma_scale * sigma);
    if (noise_steps > 0) noise_up_[i] = static_cast<std::uint8_t>(std::min(noise_steps, 255L));
    if (noise_steps < 0) noise_down_[i] = static_cast<std::uint8_t>(std::min(-noise_steps, 255L));
  }
}

void CameraRenderer::render(const CameraPose& camera, const Scene& scene, int self_slot,
                            std::vector<std::uint8_t>& yuyv_out) {
  const double height_cm = camera.position_cm.z();
  if (height_cm <= 0.0) {
    // A camera at or under the carpet sees no field; the ground homography would be singular.
    classes_.setTo(cv::Scalar(class_of(PaletteColour::Floor)));
  } else {
    const Eigen::Matrix3d& world_from_camera = camera.world_from_camera;
    Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
    k(0, 0) = intrinsics_.fx_px;
    k(1, 1) = intrinsics_.fy_px;
    k(0, 2) = intrinsics_.cx_px;
    k(1, 2) = intrinsics_.cy_px;
    const Eigen::Matrix3d k_inverse = k.inverse();
    const HorizonSpans spans = horizon_spans(world_from_camera.row(2) * k_inverse);
    const int first_ground_row = spans.first_ground_row;
    if (first_ground_row < kImageHeight) {
      // Ground homography (Hartley and Zisserman, 8.1.1): a ground point (X, Y, 0) images at
      // K R^T [e1 e2 -t] (X, Y, 1); its determinant is -height, so it is regular here.
      const Eigen::Matrix3d camera_from_world = world_from_camera.transpose();
      Eigen::Matrix3d ground_to_camera;
      ground_to_camera.col(0) = camera_from_world.col(0);
      ground_to_camera.col(1) = camera_from_world.col(1);
      ground_to_camera.col(2) = -camera_from_world * camera.position_cm;
      const FieldTexture& texture = field_texture();
      Eigen::Matrix3d ground_from_texel = Eigen::Matrix3d::Identity();
      ground_from_texel(0, 0) = 1.0 / kTexelsPerCm;
      ground_from_texel(1, 1) = 1.0 / kTexelsPerCm;
      ground_from_texel(0, 2) = texture.min_x_cm + 0.5 / kTexelsPerCm;
      ground_from_texel(1, 2) = texture.min_y_cm + 0.5 / kTexelsPerCm;
      const Eigen::Matrix3d texel_from_pixel = (k * ground_to_camera * ground_from_texel).inverse();
      warp_ground(texture, texel_from_pixel, spans, classes_);
    }
    paint_background(spans, classes_);
  }
  draw_objects(camera, scene, self_slot);
  pack_yuyv(yuyv_out);
  last_blur_px_ = blur_extent_px(camera);
  previous_pose_ = camera;
  if (last_blur_px_.norm() >= kMinBlurPx) motion_blur(last_blur_px_, yuyv_out);
  if (noise_) add_noise(yuyv_out);
}

Eigen::Vector2d CameraRenderer::blur_extent_px(const CameraPose& camera) const {
  if (!previous_pose_ || gap_.exposure_ms <= 0.0) return Eigen::Vector2d::Zero();
  // Where the last image's optical axis lies in this image: the scene's travel over one frame.
  const Eigen::Vector3d axis_world = previous_pose_->world_from_camera.col(2);
  const Eigen::Vector3d in_camera = camera.world_from_camera.transpose() * axis_world;
  if (in_camera.z() < std::cos(league::deg_to_rad(kMaxBlurTurnDeg))) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d travel_px(intrinsics_.fx_px * in_camera.x() / in_camera.z(),
                                  intrinsics_.fy_px * in_camera.y() / in_camera.z());
  return travel_px.cwiseAbs() * (gap_.exposure_ms / league::kFrameMs);
}

// The exposure's smear as a box blur along each image axis (a turn blurs across, a tilt up and
// down; both at once blur a rectangle rather than a slanted line, which is close enough for the
// colours it mixes), on full-resolution Y, U and V so that orange mixes with the green around it.
void CameraRenderer::motion_blur(Eigen::Vector2d extent_px, std::vector<std::uint8_t>& yuyv) {
  yuv_.create(kImageHeight, kImageWidth, CV_8UC3);
  for (int v = 0; v < kImageHeight; ++v) {
    const std::uint8_t* in = yuyv.data() + static_cast<std::size_t>(v) * kImageWidth * 2;
    auto* out = yuv_.ptr<cv::Vec3b>(v);
    for (int u = 0; u < kImageWidth; u += 2, in += 4) {
      out[u] = cv::Vec3b(in[0], in[1], in[3]);
      out[u + 1] = cv::Vec3b(in[2], in[1], in[3]);
    }
  }
  const int kernel_x = std::max(1, static_cast<int>(std::lround(extent_px.x())) + 1);
  const int kernel_y = std::max(1, static_cast<int>(std::lround(extent_px.y())) + 1);
  cv::blur(yuv_, yuv_, cv::Size(kernel_x, kernel_y), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  for (int v = 0; v < kImageHeight; ++v) {
    std::uint8_t* out = yuyv.data() + static_cast<std::size_t>(v) * kImageWidth * 2;
    const auto* in = yuv_.ptr<cv::Vec3b>(v);
    for (int u = 0; u < kImageWidth; u += 2, out += 4) {
      out[0] = in[u][0];
      out[1] = static_cast<std::uint8_t>((in[u][1] + in[u + 1][1] + 1) / 2);
      out[2] = in[u + 1][0];
      out[3] = static_cast<std::uint8_t>((in[u][2] + in[u + 1][2] + 1) / 2);
    }
  }
}

void CameraRenderer::draw_objects(const CameraPose& camera, const Scene& scene, int self_slot) {
  std::array<Drawable, 1 + 4 + 6 + kRobotSlots> drawables;
  std::size_t count = 0;
  const auto add = [&](Drawable::Kind kind, int index, const Eigen::Vector3d& reference_world_cm) {
    drawables[count++] = Drawable{(reference_world_cm - camera.position_cm).squaredNorm(), kind, index};
  };
  if (scene.ball_on_field) add(Drawable::Kind::Ball, 0, scene.ball_cm);
  for (int i = 0; i < static_cast<int>(league::kBeaconsWorld.size()); ++i) {
    const league::Beacon& beacon = league::kBeaconsWorld[static_cast<std::size_t>(i)];
    add(Drawable::Kind::Beacon, i, {beacon.position.x_cm, beacon.position.y_cm, league::kBeaconHeightCm / 2.0});
  }
  const auto& walls = all_goal_walls();
  for (int i = 0; i < static_cast<int>(walls.size()); ++i) {
    const GoalWall& wall = walls[static_cast<std::size_t>(i)];
    add(Drawable::Kind::GoalFace, i,
        (wall.corner0 + wall.corner1) / 2.0 + Eigen::Vector3d(0.0, 0.0, league::kGoalHeightCm / 2.0));
  }
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const RobotAppearance& robot = scene.robots[static_cast<std::size_t>(slot)];
    if (slot == self_slot || !robot.on_field) continue;
    add(Drawable::Kind::Robot, slot, {robot.pose.x_cm, robot.pose.y_cm, kRobotBodyHeightCm / 2.0});
  }
  // Painter's algorithm: far to near.
  std::sort(drawables.begin(), drawables.begin() + static_cast<std::ptrdiff_t>(count),
            [](const Drawable& a, const Drawable& b) { return a.distance_sq_cm2 > b.distance_sq_cm2; });

  Painter painter(intrinsics_, camera, classes_, hull_input_, hull_);
  for (std::size_t i = 0; i < count; ++i) {
    const Drawable& d = drawables[i];
    const auto index = static_cast<std::size_t>(d.index);
    switch (d.kind) {
      case Drawable::Kind::Ball: painter.draw_ball(scene.ball_cm); break;
      case Drawable::Kind::Beacon: painter.draw_beacon(league::kBeaconsWorld[index]); break;
      case Drawable::Kind::GoalFace: painter.draw_goal_wall(walls[index]); break;
      case Drawable::Kind::Robot: painter.draw_robot(scene.robots[index]); break;
    }
  }
}

void CameraRenderer::pack_yuyv(std::vector<std::uint8_t>& yuyv_out) const {
  // BT.601 4:2:2 sites chroma with the even luma samples, so a pixel pair takes the chroma of
  // its left pixel; no filtering keeps the noise-free image on palette colours.
  struct PairWords {
    std::array<std::uint32_t, 256> even{};  // Y0, U, -, V (little-endian bytes)
    std::array<std::uint32_t, 256> odd{};   // -, -, Y1, -
  };
  static const PairWords words = [] {
    PairWords w;
    for (std::size_t c = 0; c < 256; ++c) {
      const YuvColour yuv = c < kPaletteColourCount ? kPaletteYuv[c] : yuv_of(PaletteColour::Background);
      w.even[c] = static_cast<std::uint32_t>(yuv.y) | (static_cast<std::uint32_t>(yuv.u) << 8) |
                  (static_cast<std::uint32_t>(yuv.v) << 24);
      w.odd[c] = static_cast<std::uint32_t>(yuv.y) << 16;
    }
    return w;
  }();
  yuyv_out.resize(kYuyvImageBytes);
  std::uint8_t* out = yuyv_out.data();
  for (int v = 0; v < kImageHeight; ++v) {
    const std::uint8_t* row = classes_.ptr<std::uint8_t>(v);
    for (int u = 0; u < kImageWidth; u += 2) {
      const std::uint32_t word = words.even[row[u]] | words.odd[row[u + 1]];
      std::memcpy(out, &word, sizeof word);
      out += sizeof word;
    }
  }
}

void CameraRenderer::add_noise(std::vector<std::uint8_t>& yuyv_out) {
  const std::size_t offsets = (noise_up_.size() - kYuyvImageBytes) / 4 + 1;
  const std::size_t offset = static_cast<std::size_t>(rng_() % offsets) * 4;
  const int bytes = static_cast<int>(kYuyvImageBytes);
  cv::Mat image(1, bytes, CV_8UC1, yuyv_out.data());
  const cv::Mat up(1, bytes, CV_8UC1, noise_up_.data() + offset);
  const cv::Mat down(1, bytes, CV_8UC1, noise_down_.data() + offset);
  cv::add(image, up, image);
  cv::subtract(image, down, image);
}

}  // namespace fourlegs::world_sim
