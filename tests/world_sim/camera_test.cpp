// The camera renderer against the pinhole model of the ERS-7 camera (reference-facts: 208 x 160
// pixels, 56.9 x 45.2 degrees). Expected pixels are worked out here from the field's geometry
// and the fields of view, not taken from the renderer.

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/world_sim/camera.hpp>
#include <fourlegs/world_sim/palette.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <vector>

namespace fourlegs::world_sim {
namespace {

using league::deg_to_rad;

// The pinhole model written out: fx = (208 / 2) / tan(56.9 / 2), fy = (160 / 2) / tan(45.2 / 2),
// pixel centres at integers, so the optical axis meets the image at (103.5, 79.5).
const double kFxPx = 104.0 / std::tan(deg_to_rad(56.9 / 2.0));
const double kFyPx = 80.0 / std::tan(deg_to_rad(45.2 / 2.0));
constexpr double kCxPx = 103.5;
constexpr double kCyPx = 79.5;

Scene empty_scene() {
  Scene scene;
  scene.ball_on_field = false;
  for (RobotAppearance& robot : scene.robots) robot.on_field = false;
  return scene;
}

PaletteColour class_at(const cv::Mat& classes, int x_px, int y_px) {
  return static_cast<PaletteColour>(classes.at<std::uint8_t>(y_px, x_px));
}

int count_class(const cv::Mat& classes, PaletteColour colour) {
  return cv::countNonZero(classes == static_cast<std::uint8_t>(colour));
}

// Renders without noise and returns the class image.
cv::Mat render_classes(const CameraPose& camera, const Scene& scene, int self_slot = -1) {
  CameraRenderer renderer(1, false);
  std::vector<std::uint8_t> image;
  renderer.render(camera, scene, self_slot, image);
  return renderer.last_classes().clone();
}

struct Blob {
  int count = 0;
  double centre_x_px = 0.0;
  double centre_y_px = 0.0;
  int min_x_px = 1 << 20;
  int max_x_px = -1;
  int min_y_px = 1 << 20;
  int max_y_px = -1;
};

Blob blob_of(const cv::Mat& classes, PaletteColour colour) {
  Blob blob;
  for (int y = 0; y < classes.rows; ++y) {
    for (int x = 0; x < classes.cols; ++x) {
      if (class_at(classes, x, y) != colour) continue;
      ++blob.count;
      blob.centre_x_px += x;
      blob.centre_y_px += y;
      blob.min_x_px = std::min(blob.min_x_px, x);
      blob.max_x_px = std::max(blob.max_x_px, x);
      blob.min_y_px = std::min(blob.min_y_px, y);
      blob.max_y_px = std::max(blob.max_y_px, y);
    }
  }
  if (blob.count > 0) {
    blob.centre_x_px /= blob.count;
    blob.centre_y_px /= blob.count;
  }
  return blob;
}

TEST(CameraModel, IntrinsicsFollowFromTheFieldsOfView) {
  const CameraIntrinsics k = ers7_intrinsics();
  EXPECT_NEAR(k.fx_px, kFxPx, 1e-9);
  EXPECT_NEAR(k.fy_px, kFyPx, 1e-9);
  EXPECT_DOUBLE_EQ(k.cx_px, kCxPx);
  EXPECT_DOUBLE_EQ(k.cy_px, kCyPx);
}

TEST(CameraModel, CameraPoseLooksAlongHeadingPlusPanAndTiltsDown) {
  const CameraPose level = camera_pose_from({100.0, 50.0, 90.0}, 20.0, 0.0, 0.0);
  EXPECT_TRUE(level.position_cm.isApprox(Eigen::Vector3d(100.0, 50.0, 20.0)));
  EXPECT_TRUE(level.world_from_camera.col(2).isApprox(Eigen::Vector3d(0.0, 1.0, 0.0)));   // forward
  EXPECT_TRUE(level.world_from_camera.col(0).isApprox(Eigen::Vector3d(1.0, 0.0, 0.0)));   // right
  EXPECT_TRUE(level.world_from_camera.col(1).isApprox(Eigen::Vector3d(0.0, 0.0, -1.0)));  // image down
  const CameraPose panned = camera_pose_from({0.0, 0.0, 90.0}, 20.0, 30.0, -30.0);
  const Eigen::Vector3d forward = panned.world_from_camera.col(2);
  EXPECT_NEAR(forward.z(), -0.5, 1e-12);                                        // 30 degrees down
  EXPECT_NEAR(std::atan2(forward.y(), forward.x()), deg_to_rad(120.0), 1e-12);  // pan is to the left
  EXPECT_TRUE((panned.world_from_camera.transpose() * panned.world_from_camera).isIdentity(1e-12));
  EXPECT_NEAR(panned.world_from_camera.determinant(), 1.0, 1e-12);
}

TEST(CameraModel, ProjectsPointsInFrontAndRejectsPointsBehind) {
  const CameraIntrinsics k = ers7_intrinsics();
  const CameraPose camera = camera_pose_from({100.0, 100.0, 90.0}, 20.0, 0.0, 0.0);
  const auto on_axis = project(k, camera, {100.0, 200.0, 20.0});
  ASSERT_TRUE(on_axis.has_value());
  EXPECT_NEAR(on_axis->x(), kCxPx, 1e-9);
  EXPECT_NEAR(on_axis->y(), kCyPx, 1e-9);
  // 10 cm right and 5 cm down at 100 cm.
  const auto off_axis = project(k, camera, {110.0, 200.0, 15.0});
  ASSERT_TRUE(off_axis.has_value());
  EXPECT_NEAR(off_axis->x(), kCxPx + kFxPx * 0.1, 1e-9);
  EXPECT_NEAR(off_axis->y(), kCyPx + kFyPx * 0.05, 1e-9);
  EXPECT_FALSE(project(k, camera, {100.0, 50.0, 20.0}).has_value());
  EXPECT_FALSE(project(k, camera, {150.0, 100.0, 20.0}).has_value());  // in the camera plane
}

TEST(CameraRenderer, OutputIsOneYuyvImage) {
  CameraRenderer renderer(3);
  std::vector<std::uint8_t> image(17, 0);
  renderer.render(camera_pose_from({181.5, 271.0, 90.0}, 20.0, 0.0, -10.0), Scene{}, -1, image);
  EXPECT_EQ(image.size(), 66560u);
  EXPECT_EQ(kYuyvImageBytes, 66560u);
}

TEST(CameraRenderer, BallOnTheAxisLandsAtTheCentreWithItsApparentRadius) {
  Scene scene = empty_scene();
  scene.ball_on_field = true;
  scene.ball_cm = {181.5, 200.0, 20.0};  // 100 cm ahead at the camera's height
  const cv::Mat classes = render_classes(camera_pose_from({181.5, 100.0, 90.0}, 20.0, 0.0, 0.0), scene);
  const Blob ball = blob_of(classes, PaletteColour::Orange);
  ASSERT_GT(ball.count, 0);
  // A sphere of radius r at distance d subtends asin(r / d); on the axis its image has radius
  // f tan(asin(r / d)) = f r / sqrt(d^2 - r^2).
  const double r_cm = league::kBallRadiusCm;
  const double expected_radius_px = (kFxPx + kFyPx) / 2.0 * r_cm / std::sqrt(100.0 * 100.0 - r_cm * r_cm);
  EXPECT_NEAR(ball.centre_x_px, kCxPx, 1.0);
  EXPECT_NEAR(ball.centre_y_px, kCyPx, 1.0);
  EXPECT_NEAR(std::sqrt(ball.count / league::kPi), expected_radius_px, 1.0);
  EXPECT_NEAR((ball.max_x_px - ball.min_x_px + 1) / 2.0, expected_radius_px, 1.0);
  EXPECT_NEAR((ball.max_y_px - ball.min_y_px + 1) / 2.0, expected_radius_px, 1.0);
}

TEST(CameraRenderer, BallOnTheGroundLandsWhereThePinholeModelPutsIt) {
  Scene scene = empty_scene();
  scene.ball_on_field = true;
  scene.ball_cm = {130.0, 180.0, league::kBallRadiusCm};
  const double tilt_rad = deg_to_rad(-20.0);
  const cv::Mat classes = render_classes(camera_pose_from({100.0, 100.0, 90.0}, 20.0, 0.0, -20.0), scene);
  // Camera looking along +y tilted 20 degrees down: right = +x, forward = (0, cos, sin),
  // image down = forward x right = (0, sin, -cos).
  const Eigen::Vector3d offset = scene.ball_cm - Eigen::Vector3d(100.0, 100.0, 20.0);
  const double x_cm = offset.x();
  const double y_cm = offset.y() * std::sin(tilt_rad) - offset.z() * std::cos(tilt_rad);
  const double z_cm = offset.y() * std::cos(tilt_rad) + offset.z() * std::sin(tilt_rad);
  const double expected_u_px = kCxPx + kFxPx * x_cm / z_cm;
  const double expected_v_px = kCyPx + kFyPx * y_cm / z_cm;
  const double distance_cm = offset.norm();
  const double r_cm = league::kBallRadiusCm;
  const double expected_radius_px = (kFxPx + kFyPx) / 2.0 * r_cm / std::sqrt(distance_cm * distance_cm - r_cm * r_cm);
  const Blob ball = blob_of(classes, PaletteColour::Orange);
  ASSERT_GT(ball.count, 0);
  EXPECT_NEAR(ball.centre_x_px, expected_u_px, 1.0);
  EXPECT_NEAR(ball.centre_y_px, expected_v_px, 1.0);
  EXPECT_NEAR(std::sqrt(ball.count / league::kPi), expected_radius_px, 1.0);
}

TEST(CameraRenderer, LevelCameraOnTheOwnGoalLineSeesGreenBelowAndBackgroundAbove) {
  const cv::Mat classes = render_classes(camera_pose_from({181.5, 0.0, 90.0}, 20.0, 0.0, 0.0), empty_scene());
  // Nothing on the field reaches higher than 10 cm above the camera, and the nearest such
  // top (a beacon at y = 406) is at row 79.5 - fy * 10 / 406 = 74.8.
  for (int y = 0; y <= 72; ++y) {
    for (int x = 0; x < kImageWidth; ++x)
      ASSERT_EQ(class_at(classes, x, y), PaletteColour::Background) << x << "," << y;
  }
  // Just below the horizon the ground lies beyond the carpet's far end (y = 571): floor.
  EXPECT_EQ(class_at(classes, 0, 82), PaletteColour::Floor);
  EXPECT_EQ(class_at(classes, 207, 82), PaletteColour::Floor);
  // Rows 120 and 150 see the carpet 95 and 54 cm ahead, between the goal box's side lines.
  for (const int y : {120, 150}) {
    for (int x = 0; x < kImageWidth; ++x)
      ASSERT_EQ(class_at(classes, x, y), PaletteColour::FieldGreen) << x << "," << y;
  }
  // The goal box's front line, 65 cm ahead: row 79.5 + fy * 20 / 65 = 138.6.
  const double line_row_px = kCyPx + kFyPx * 20.0 / league::kGoalBoxDepthCm;
  EXPECT_EQ(class_at(classes, 103, static_cast<int>(std::lround(line_row_px))), PaletteColour::White);
}

TEST(CameraRenderer, FieldLinesAppearWhereProjected) {
  // Straight down from 100 cm, heading +y: image right = +x, image up = +y.
  const cv::Mat classes = render_classes(camera_pose_from({20.0, 240.0, 90.0}, 100.0, 0.0, -90.0), empty_scene());
  // The halfway line (y = 271) is 31 cm ahead: row 79.5 - fy * 31 / 100, 4.8 pixels wide.
  const double halfway_row_px = kCyPx - kFyPx * (league::kFieldCentre.y_cm - 240.0) / 100.0;
  const double half_line_px = kFyPx * league::kLineWidthCm / 2.0 / 100.0;
  for (const int x : {120, 150, 200}) {
    EXPECT_EQ(class_at(classes, x, static_cast<int>(std::lround(halfway_row_px))), PaletteColour::White) << x;
    EXPECT_EQ(class_at(classes, x, static_cast<int>(std::lround(halfway_row_px - half_line_px - 2))),
              PaletteColour::FieldGreen);
    EXPECT_EQ(class_at(classes, x, static_cast<int>(std::lround(halfway_row_px + half_line_px + 2))),
              PaletteColour::FieldGreen);
  }
  // The left touch line (x = 0) is 20 cm to the left: column 103.5 - fx * 20 / 100; beyond it
  // the 19 cm carpet margin, then floor.
  const double touch_column_px = kCxPx - kFxPx * 20.0 / 100.0;
  const int row = 120;
  EXPECT_EQ(class_at(classes, static_cast<int>(std::lround(touch_column_px)), row), PaletteColour::White);
  EXPECT_EQ(class_at(classes, static_cast<int>(std::lround(touch_column_px + 5)), row), PaletteColour::FieldGreen);
  EXPECT_EQ(class_at(classes, static_cast<int>(std::lround(touch_column_px - 5)), row), PaletteColour::FieldGreen);
  const double carpet_edge_column_px = kCxPx - kFxPx * (20.0 + league::kCarpetSideMarginCm) / 100.0;
  EXPECT_EQ(class_at(classes, static_cast<int>(std::lround(carpet_edge_column_px + 2)), row),
            PaletteColour::FieldGreen);
  EXPECT_EQ(class_at(classes, static_cast<int>(std::lround(carpet_edge_column_px - 2)), row), PaletteColour::Floor);

  // Tilted 30 degrees down from 20 cm, 71 cm before the halfway line: the line is
  // 30 - atan(20 / 71) degrees above the optical axis.
  const cv::Mat tilted = render_classes(camera_pose_from({100.0, 200.0, 90.0}, 20.0, 0.0, -30.0), empty_scene());
  const double above_axis_rad = deg_to_rad(30.0) - std::atan2(20.0, 71.0);
  const double tilted_row_px = kCyPx - kFyPx * std::tan(above_axis_rad);
  EXPECT_EQ(class_at(tilted, 103, static_cast<int>(std::lround(tilted_row_px))), PaletteColour::White);
  EXPECT_EQ(class_at(tilted, 103, static_cast<int>(std::lround(tilted_row_px)) + 4), PaletteColour::FieldGreen);
}

TEST(CameraRenderer, RobotInFrontOfTheBallHidesIt) {
  const CameraPose camera = camera_pose_from({181.5, 100.0, 90.0}, 20.0, 0.0, 0.0);
  Scene scene = empty_scene();
  scene.ball_on_field = true;
  scene.ball_cm = {181.5, 250.0, league::kBallRadiusCm};
  const int visible_ball_px = count_class(render_classes(camera, scene), PaletteColour::Orange);
  ASSERT_GT(visible_ball_px, 20);

  // 80 cm ahead (the ball is 150), turned so that its flank with the uniform patch shows.
  scene.robots[5] = RobotAppearance{{181.5, 180.0, 45.0}, 1, true};
  const cv::Mat hidden = render_classes(camera, scene);
  EXPECT_EQ(count_class(hidden, PaletteColour::Orange), 0);
  EXPECT_GT(count_class(hidden, PaletteColour::RobotBody), 0);
  EXPECT_GT(count_class(hidden, PaletteColour::RobotRed), 0);

  scene.robots[5].pose.y_cm = 320.0;  // now behind the ball
  EXPECT_EQ(count_class(render_classes(camera, scene), PaletteColour::Orange), visible_ball_px);
}

TEST(CameraRenderer, ObjectsBehindTheCameraAreNotDrawn) {
  const CameraPose camera = camera_pose_from({181.5, 200.0, 90.0}, 20.0, 0.0, -10.0);
  const cv::Mat empty = render_classes(camera, empty_scene());
  Scene scene = empty_scene();
  scene.ball_on_field = true;
  scene.ball_cm = {181.5, 150.0, league::kBallRadiusCm};
  scene.robots[0] = RobotAppearance{{181.5, 140.0, 90.0}, 0, true};
  scene.robots[4] = RobotAppearance{{150.0, 170.0, 0.0}, 1, true};
  const cv::Mat behind = render_classes(camera, scene);
  EXPECT_EQ(cv::countNonZero(behind != empty), 0);
}

TEST(CameraRenderer, RobotAcrossTheCameraPlaneIsClippedToItsFrontPart) {
  // The body spans y 185..215 and x 184.5..202.5: it reaches behind the camera (y = 200) on the
  // right. Its chest, 15 cm ahead, starts 3 cm right of the axis: column 103.5 + fx * 3 / 15.
  const CameraPose camera = camera_pose_from({181.5, 200.0, 90.0}, 20.0, 0.0, 0.0);
  Scene scene = empty_scene();
  scene.robots[2] = RobotAppearance{{193.5, 200.0, 90.0}, 0, true};
  const cv::Mat classes = render_classes(camera, scene);
  const Blob body = blob_of(classes, PaletteColour::RobotBody);
  ASSERT_GT(body.count, 0);
  EXPECT_GE(body.min_x_px, static_cast<int>(kCxPx + kFxPx * 3.0 / 15.0) - 1);
  EXPECT_EQ(body.max_x_px, kImageWidth - 1);
}

TEST(CameraRenderer, OwnBodyIsNotDrawn) {
  const CameraPose camera = camera_pose_from({181.5, 100.0, 90.0}, 20.0, 0.0, -10.0);
  Scene scene = empty_scene();
  scene.robots[3] = RobotAppearance{{181.5, 160.0, 0.0}, 0, true};
  EXPECT_GT(count_class(render_classes(camera, scene, -1), PaletteColour::RobotBlue), 0);
  EXPECT_EQ(count_class(render_classes(camera, scene, 3), PaletteColour::RobotBody), 0);
  EXPECT_EQ(count_class(render_classes(camera, scene, 3), PaletteColour::RobotBlue), 0);
}

// The first row from the top holding `colour` in a column, or -1.
int first_row_of(const cv::Mat& classes, int x_px, PaletteColour colour) {
  for (int y = 0; y < classes.rows; ++y) {
    if (class_at(classes, x_px, y) == colour) return y;
  }
  return -1;
}

TEST(CameraRenderer, BeaconBandsShowTheTopColourAboveTheBottomColour) {
  // Facing -x from the middle of the own half towards the pink-over-blue beacon (-13, 136),
  // 194.5 cm away at the camera's height of 20 cm: the pink band (20..30 cm) lies above the
  // horizon, the blue band (10..20 cm) just below it, the white base below that.
  const cv::Mat pink_blue = render_classes(camera_pose_from({181.5, 136.0, 180.0}, 20.0, 0.0, 0.0), empty_scene());
  const int pink_row = first_row_of(pink_blue, 103, PaletteColour::Pink);
  const int blue_row = first_row_of(pink_blue, 103, PaletteColour::SkyBlue);
  const int white_row = first_row_of(pink_blue, 103, PaletteColour::White);
  ASSERT_GE(pink_row, 0);
  ASSERT_GE(blue_row, 0);
  EXPECT_LT(pink_row, blue_row);
  EXPECT_LT(blue_row, white_row);
  EXPECT_NEAR(blue_row, kCyPx, 1.5);  // the band edge at the camera's height is the horizon
  EXPECT_NEAR(pink_row, kCyPx - kFyPx * 10.0 / (194.5 - league::kBeaconRadiusCm), 1.5);

  // Facing +x towards yellow over pink (376, 406), seen from above its top.
  const cv::Mat yellow_pink = render_classes(camera_pose_from({181.5, 406.0, 0.0}, 50.0, 0.0, -10.0), empty_scene());
  const int yellow_row = first_row_of(yellow_pink, 103, PaletteColour::Yellow);
  const int lower_pink_row = first_row_of(yellow_pink, 103, PaletteColour::Pink);
  ASSERT_GE(yellow_row, 0);
  ASSERT_GE(lower_pink_row, 0);
  EXPECT_LT(yellow_row, lower_pink_row);
}

TEST(CameraRenderer, GoalsShowTheirColours) {
  // From the centre spot: yellow goal at world y = L, blue goal at y = 0 (field.hpp).
  const cv::Mat yellow = render_classes(camera_pose_from({181.5, 271.0, 90.0}, 20.0, 0.0, 0.0), empty_scene());
  EXPECT_GT(count_class(yellow, PaletteColour::Yellow), 200);
  EXPECT_EQ(class_at(yellow, 103, 82), PaletteColour::Yellow);
  const cv::Mat blue = render_classes(camera_pose_from({181.5, 271.0, 270.0}, 20.0, 0.0, 0.0), empty_scene());
  EXPECT_GT(count_class(blue, PaletteColour::SkyBlue), 200);
  EXPECT_EQ(class_at(blue, 103, 82), PaletteColour::SkyBlue);
}

TEST(CameraRenderer, CameraLookingUpOrUnderTheCarpetStillRenders) {
  const cv::Mat up = render_classes(camera_pose_from({181.5, 271.0, 90.0}, 20.0, 0.0, 80.0), empty_scene());
  EXPECT_EQ(count_class(up, PaletteColour::Background), kImageWidth * kImageHeight);
  CameraRenderer renderer(5);
  std::vector<std::uint8_t> image;
  renderer.render(camera_pose_from({181.5, 271.0, 90.0}, 0.0, 0.0, 0.0), Scene{}, -1, image);
  EXPECT_EQ(image.size(), kYuyvImageBytes);
  renderer.forget_motion();
  renderer.render(camera_pose_from({181.5, 271.0, 90.0}, -5.0, 0.0, -30.0), Scene{}, -1, image);
  EXPECT_EQ(image.size(), kYuyvImageBytes);
  // Rolled 90 degrees: the horizon runs down the image.
  CameraPose rolled = camera_pose_from({181.5, 100.0, 90.0}, 20.0, 0.0, 0.0);
  rolled.world_from_camera = rolled.world_from_camera * Eigen::AngleAxisd(league::kPi / 2.0, Eigen::Vector3d::UnitZ());
  const cv::Mat sideways = render_classes(rolled, empty_scene());
  EXPECT_EQ(class_at(sideways, 10, 80), class_at(sideways, 10, 10));
  EXPECT_NE(class_at(sideways, 10, 80), class_at(sideways, 197, 80));
}

Scene mid_game_scene() {
  Scene scene;
  scene.ball_cm = {200.0, 300.0, league::kBallRadiusCm};
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    scene.robots[static_cast<std::size_t>(slot)] =
        RobotAppearance{{60.0 + 35.0 * slot, 150.0 + 30.0 * slot, 40.0 * slot}, team_of_slot(slot), true};
  }
  return scene;
}

TEST(CameraRenderer, SameSeedSameBytesOtherSeedOtherNoise) {
  const CameraPose camera = camera_pose_from({181.5, 120.0, 80.0}, 20.0, 10.0, -10.0);
  const Scene scene = mid_game_scene();
  std::vector<std::uint8_t> a;
  std::vector<std::uint8_t> b;
  std::vector<std::uint8_t> c;
  std::vector<std::uint8_t> clean;
  CameraRenderer(7).render(camera, scene, 0, a);
  CameraRenderer(7).render(camera, scene, 0, b);
  CameraRenderer(8).render(camera, scene, 0, c);
  CameraRenderer(7, false).render(camera, scene, 0, clean);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(a, clean);
  // The noise is small: a few YUV steps on average.
  double total_difference = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) total_difference += std::abs(int{a[i]} - int{clean[i]});
  EXPECT_LT(total_difference / static_cast<double>(a.size()), 6.0);
  EXPECT_GT(total_difference / static_cast<double>(a.size()), 1.0);
  // A renderer's next frame gets other noise.
  CameraRenderer renderer(7);
  std::vector<std::uint8_t> first;
  std::vector<std::uint8_t> second;
  renderer.render(camera, scene, 0, first);
  renderer.render(camera, scene, 0, second);
  EXPECT_NE(first, second);
}

TEST(CameraRenderer, NoiseFreeImageHoldsOnlyPaletteColours) {
  const Scene scene = mid_game_scene();
  CameraRenderer renderer(11, false);
  std::vector<std::uint8_t> image;
  std::set<PaletteColour> seen;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const league::Pose& body = scene.robots[static_cast<std::size_t>(slot)].pose;
    renderer.forget_motion();  // each robot's camera, not one camera moving
    renderer.render(camera_pose_from(body, 20.0, 0.0, -15.0), scene, slot, image);
    const cv::Mat& classes = renderer.last_classes();
    for (int y = 0; y < kImageHeight; ++y) {
      for (int x = 0; x < kImageWidth; ++x) {
        const YuvColour pixel = yuyv_pixel(image, x, y);
        // Each pixel pair carries the chroma of its left pixel (BT.601 co-siting).
        const PaletteColour own = class_at(classes, x, y);
        const PaletteColour left = class_at(classes, x & ~1, y);
        seen.insert(own);
        ASSERT_EQ(pixel.y, yuv_of(own).y);
        ASSERT_EQ(pixel.u, yuv_of(left).u);
        ASSERT_EQ(pixel.v, yuv_of(left).v);
        ASSERT_LT(static_cast<std::size_t>(own), kPaletteColourCount);
      }
    }
  }
  EXPECT_GE(seen.size(), 5u);
}

// The palette entry nearest to a YUV triple, as a colour table built from the palette would
// classify it.
std::size_t nearest_palette_entry(const YuvColour& pixel) {
  std::size_t best = 0;
  double best_distance = 1e9;
  for (std::size_t i = 0; i < kPaletteColourCount; ++i) {
    const YuvColour& p = kPaletteYuv[i];
    const double distance = std::hypot(pixel.y - p.y, pixel.u - p.u, pixel.v - p.v);
    if (distance < best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  return best;
}

TEST(CameraRenderer, NoiseKeepsPixelsInTheirColourClass) {
  const CameraPose camera = camera_pose_from({181.5, 120.0, 80.0}, 20.0, 10.0, -10.0);
  const Scene scene = mid_game_scene();
  std::vector<std::uint8_t> noisy;
  std::vector<std::uint8_t> clean;
  CameraRenderer(21).render(camera, scene, 0, noisy);
  CameraRenderer(21, false).render(camera, scene, 0, clean);
  int changed = 0;
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      if (nearest_palette_entry(yuyv_pixel(noisy, x, y)) != nearest_palette_entry(yuyv_pixel(clean, x, y))) ++changed;
    }
  }
  EXPECT_EQ(changed, 0);
}

TEST(CameraRenderer, NearerRobotHidesTheFartherOne) {
  const CameraPose camera = camera_pose_from({181.5, 100.0, 90.0}, 20.0, 0.0, 0.0);
  Scene scene = empty_scene();
  scene.robots[0] = RobotAppearance{{181.5, 250.0, 0.0}, 0, true};  // blue, 150 cm ahead, flank on
  scene.robots[4] = RobotAppearance{{181.5, 170.0, 0.0}, 1, true};  // red, 70 cm ahead, flank on
  const cv::Mat classes = render_classes(camera, scene);
  EXPECT_EQ(count_class(classes, PaletteColour::RobotBlue), 0);
  EXPECT_GT(count_class(classes, PaletteColour::RobotRed), 0);
  scene.robots[4].on_field = false;
  EXPECT_GT(count_class(render_classes(camera, scene), PaletteColour::RobotBlue), 0);
}

// The reality gap's motion blur (reality_gap.hpp): the camera's turn since the last image,
// times the exposure, smears the image.
int orange_pixels(const std::vector<std::uint8_t>& image) {
  const YuvColour orange = yuv_of(PaletteColour::Orange);
  int count = 0;
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      const YuvColour pixel = yuyv_pixel(image, x, y);
      if (std::abs(pixel.u - orange.u) + std::abs(pixel.v - orange.v) < 12) ++count;
    }
  }
  return count;
}

Scene ball_ahead_scene(double distance_cm) {
  Scene scene = empty_scene();
  scene.ball_on_field = true;
  scene.ball_cm = {181.5, 100.0 + distance_cm, league::kBallRadiusCm};
  return scene;
}

TEST(MotionBlur, AStillCameraIsNotBlurred) {
  CameraRenderer still(1, false, calibrated_gap().camera);
  CameraRenderer ideal(1, false, ideal_world().camera);
  const Scene scene = ball_ahead_scene(150.0);
  const CameraPose camera = camera_pose_from({181.5, 100.0, 90.0}, 20.0, 0.0, -5.0);
  std::vector<std::uint8_t> first, second, reference;
  still.render(camera, scene, -1, first);
  still.render(camera, scene, -1, second);
  ideal.render(camera, scene, -1, reference);
  EXPECT_EQ(still.last_blur_px().norm(), 0.0);
  EXPECT_EQ(second, reference);
}

TEST(MotionBlur, ASpinningCameraSmearsAcrossByTurnTimesExposure) {
  CameraRenderer renderer(1, false, calibrated_gap().camera);
  const Scene scene = ball_ahead_scene(150.0);
  const double turn_per_frame_deg = 6.0;  // 180 deg/s, the finding routine's spin
  std::vector<std::uint8_t> image;
  renderer.render(camera_pose_from({181.5, 100.0, 90.0 - turn_per_frame_deg}, 20.0, 0.0, -5.0), scene, -1, image);
  renderer.render(camera_pose_from({181.5, 100.0, 90.0}, 20.0, 0.0, -5.0), scene, -1, image);
  const double expected_px = ers7_intrinsics().fx_px * std::tan(league::deg_to_rad(turn_per_frame_deg)) *
                             (calibrated_gap().camera.exposure_ms / league::kFrameMs);
  EXPECT_NEAR(renderer.last_blur_px().x(), expected_px, 0.05);
  EXPECT_NEAR(renderer.last_blur_px().y(), 0.0, 0.05);
  // Orange mixes with the green around it: fewer pixels keep the ball's colour.
  CameraRenderer still(1, false);
  std::vector<std::uint8_t> sharp;
  still.render(camera_pose_from({181.5, 100.0, 90.0}, 20.0, 0.0, -5.0), scene, -1, sharp);
  EXPECT_GT(orange_pixels(sharp), 0);
  EXPECT_LT(orange_pixels(image), orange_pixels(sharp));
  // The idealised camera (the default today) does not blur.
  CameraRenderer ideal(1, false);
  ideal.render(camera_pose_from({181.5, 100.0, 90.0 - turn_per_frame_deg}, 20.0, 0.0, -5.0), scene, -1, image);
  ideal.render(camera_pose_from({181.5, 100.0, 90.0}, 20.0, 0.0, -5.0), scene, -1, image);
  EXPECT_EQ(ideal.last_blur_px().norm(), 0.0);
  EXPECT_EQ(image, sharp);
}

TEST(MotionBlur, AFarBallLosesMoreOfItsColourThanANearOne) {
  // The share of the ball's orange pixels that keep their colour while the camera spins.
  const auto share_kept_while_spinning = [](double distance_cm) {
    const Scene scene = ball_ahead_scene(distance_cm);
    const CameraPose now = camera_pose_from({181.5, 100.0, 90.0}, 20.0, 0.0, -5.0);
    CameraRenderer spinning(1, false, calibrated_gap().camera);
    CameraRenderer still(1, false);
    std::vector<std::uint8_t> image;
    std::vector<std::uint8_t> sharp;
    spinning.render(camera_pose_from({181.5, 100.0, 84.0}, 20.0, 0.0, -5.0), scene, -1, image);
    spinning.render(now, scene, -1, image);
    still.render(now, scene, -1, sharp);
    return static_cast<double>(orange_pixels(image)) / std::max(1, orange_pixels(sharp));
  };
  const double near = share_kept_while_spinning(60.0);
  const double far = share_kept_while_spinning(300.0);
  EXPECT_GT(near, 0.6);
  EXPECT_LT(far, near - 0.2);
}

TEST(MotionBlur, APlacementOrAForgottenPoseIsNotBlurred) {
  CameraRenderer renderer(1, false, calibrated_gap().camera);
  const Scene scene = ball_ahead_scene(150.0);
  std::vector<std::uint8_t> image;
  renderer.render(camera_pose_from({181.5, 100.0, 0.0}, 20.0, 0.0, -5.0), scene, -1, image);
  renderer.render(camera_pose_from({181.5, 100.0, 90.0}, 20.0, 0.0, -5.0), scene, -1, image);
  EXPECT_EQ(renderer.last_blur_px().norm(), 0.0) << "a 90-degree jump is a placement";
  renderer.render(camera_pose_from({181.5, 100.0, 84.0}, 20.0, 0.0, -5.0), scene, -1, image);
  EXPECT_GT(renderer.last_blur_px().norm(), 1.0);
  renderer.forget_motion();
  renderer.render(camera_pose_from({181.5, 100.0, 78.0}, 20.0, 0.0, -5.0), scene, -1, image);
  EXPECT_EQ(renderer.last_blur_px().norm(), 0.0);
}

TEST(Palette, ColoursAreWellSeparated) {
  constexpr double kMinDistance = 40.0;
  for (std::size_t i = 0; i < kPaletteColourCount; ++i) {
    for (std::size_t j = i + 1; j < kPaletteColourCount; ++j) {
      const YuvColour& a = kPaletteYuv[i];
      const YuvColour& b = kPaletteYuv[j];
      const double distance = std::hypot(a.y - b.y, a.u - b.u, a.v - b.v);
      EXPECT_GE(distance, kMinDistance) << "palette entries " << i << " and " << j;
    }
  }
}

TEST(Debugging, YuyvToBgrGivesAGreenField) {
  CameraRenderer renderer(1, false);
  std::vector<std::uint8_t> image;
  renderer.render(camera_pose_from({181.5, 0.0, 90.0}, 20.0, 0.0, 0.0), empty_scene(), -1, image);
  const cv::Mat bgr = yuyv_to_bgr(image);
  ASSERT_EQ(bgr.rows, kImageHeight);
  ASSERT_EQ(bgr.cols, kImageWidth);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  const cv::Vec3b green = bgr.at<cv::Vec3b>(150, 103);
  EXPECT_GT(green[1], green[0]);
  EXPECT_GT(green[1], green[2]);
  EXPECT_THROW(yuyv_to_bgr(std::vector<std::uint8_t>(100)), std::invalid_argument);
  EXPECT_THROW(yuyv_pixel(image, kImageWidth, 0), std::invalid_argument);
}

}  // namespace
}  // namespace fourlegs::world_sim

namespace fourlegs::world_sim {
namespace {

// A camera with no roll at all (pan exactly 0) put the horizon's crossing column at about
// 1e17, beyond an int; the cast was undefined and rows of ground came out as background.
TEST(CameraRenderer, CameraWithoutRollSeesTheGroundBelowItsHorizon) {
  CameraRenderer renderer(1, false);
  Scene scene;
  scene.ball_on_field = false;
  for (auto& robot : scene.robots) robot.on_field = false;
  std::vector<std::uint8_t> image;
  const league::Pose body{181.5, 100.0, 90.0};
  renderer.render(camera_pose_from_head(body, HeadJoints{-20.0, 0.0, -1.4, 0.0}), scene, -1, image);
  const cv::Mat& classes = renderer.last_classes();
  const int last_row = kImageHeight - 1;
  for (int u = 0; u < kImageWidth; u += 13) {
    EXPECT_NE(classes.at<std::uint8_t>(last_row, u), static_cast<std::uint8_t>(PaletteColour::Background))
        << "column " << u;
  }
}

}  // namespace
}  // namespace fourlegs::world_sim
