// The robot's vision against scenes rendered by the simulator's camera, with pixel noise on
// unless a test says otherwise. Ground truth comes from the scene (world positions turned
// robot-local with league::global_to_local), never from the pipeline. The error bounds are
// those docs/perception.md justifies: one pixel of the 208 x 160 camera is 0.27 degrees, so a
// fitted centre good to a pixel gives headings well within 3 degrees, and the ground projection
// of a ball at distance d from a camera h over the ball's centre moves by about d^2 / (h f) cm
// per pixel, 5 % at 150 cm.

#include <fourlegs/ers7/camera_model.hpp>
#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/perception/colour_table.hpp>
#include <fourlegs/perception/vision_pipeline.hpp>
#include <fourlegs/world_sim/camera.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace fourlegs::perception {
namespace {

using world_sim::PaletteColour;

const ColourTable& table() {
  static const ColourTable t = ColourTable::load(default_colour_table_path());
  return t;
}

world_sim::Scene empty_scene() {
  world_sim::Scene scene;
  scene.ball_on_field = false;
  for (world_sim::RobotAppearance& robot : scene.robots) robot.on_field = false;
  return scene;
}

void place_robot(world_sim::Scene& scene, int slot, league::Pose pose) {
  scene.robots[static_cast<std::size_t>(slot)] = {pose, world_sim::team_of_slot(slot), true};
}

struct Shot {
  league::Pose body;  // world frame
  ers7::HeadJoints head;
  world_sim::Scene scene = empty_scene();
};

// Renders a shot (self_slot -1: the scene holds only the other robots) and runs the pipeline.
class Camera {
 public:
  explicit Camera(std::uint32_t seed = 7, bool noise = true, league::Team team = league::Team::Blue)
      : renderer_(seed, noise), pipeline_(table(), team) {}
  Percepts take(const Shot& shot, std::uint64_t frame = 1) {
    const ers7::HeadJoints head = shot.head;
    renderer_.forget_motion();  // each shot is a still
    renderer_.render(ers7::camera_pose_from_head(shot.body, head), shot.scene, -1, image_);
    return pipeline_.process(image_, ers7::kImageWidth, ers7::kImageHeight, head, frame);
  }
  VisionPipeline& pipeline() { return pipeline_; }
  world_sim::CameraRenderer& renderer() { return renderer_; }
  const std::vector<std::uint8_t>& image() const { return image_; }

 private:
  world_sim::CameraRenderer renderer_;
  VisionPipeline pipeline_;
  std::vector<std::uint8_t> image_;
};

// The robot in the middle of its own half, facing the target goal (+y).
constexpr league::Pose kMidfield{league::kFieldWidthCm / 2.0, 150.0, 90.0};

// Where a robot-local ground point is in the world.
league::Point world_of(const league::Pose& body, league::Point local) { return league::local_to_global(body, local); }

double heading_error_deg(double a, double b) { return std::abs(league::normaliseAngle_180(a - b)); }

TEST(ColourTable, DefaultTableClassifiesEveryPaletteColour) {
  const std::array<std::pair<PaletteColour, ColourClass>, 11> expected{{
      {PaletteColour::FieldGreen, ColourClass::FieldGreen},
      {PaletteColour::White, ColourClass::White},
      {PaletteColour::Orange, ColourClass::Orange},
      {PaletteColour::Pink, ColourClass::Pink},
      {PaletteColour::SkyBlue, ColourClass::SkyBlue},
      {PaletteColour::Yellow, ColourClass::Yellow},
      {PaletteColour::RobotBody, ColourClass::RobotBody},
      {PaletteColour::RobotRed, ColourClass::RobotRed},
      {PaletteColour::RobotBlue, ColourClass::RobotBlue},
      {PaletteColour::Floor, ColourClass::Unknown},
      {PaletteColour::Background, ColourClass::Unknown},
  }};
  for (const auto& [painted, robot_class] : expected) {
    const world_sim::YuvColour yuv = world_sim::yuv_of(painted);
    EXPECT_EQ(table().classify(yuv.y, yuv.u, yuv.v), robot_class) << static_cast<int>(painted);
  }
}

TEST(ColourTable, NoisyImageClassifiedAsTheRendererPaintedIt) {
  Camera camera(11);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(0.0, league::kFieldWidthCm);
  std::uniform_real_distribution<double> y(0.0, league::kFieldLengthCm);
  std::uniform_real_distribution<double> heading(0.0, 360.0);
  std::uniform_real_distribution<double> tilt(-50.0, 0.0);
  std::uniform_real_distribution<double> pan(-60.0, 60.0);
  long interior = 0;
  long wrong = 0;
  for (int i = 0; i < 40; ++i) {
    Shot shot{{x(rng), y(rng), heading(rng)}, {tilt(rng), pan(rng), 0.0, 0.0}};
    const league::Point ball = world_of(shot.body, {0.0, 60.0});
    shot.scene.ball_cm = {ball.x_cm, ball.y_cm, league::kBallRadiusCm};
    shot.scene.ball_on_field = true;
    place_robot(shot.scene, 5, {ball.x_cm + 40.0, ball.y_cm + 40.0, 0.0});
    camera.take(shot);
    const cv::Mat& truth = camera.renderer().last_classes();
    const cv::Mat& classes = camera.pipeline().classes();
    for (int v = 1; v + 1 < truth.rows; ++v) {
      for (int u = 1; u + 1 < truth.cols; ++u) {
        const std::uint8_t t = truth.at<std::uint8_t>(v, u);
        if (truth.at<std::uint8_t>(v, u - 1) != t || truth.at<std::uint8_t>(v, u + 1) != t ||
            truth.at<std::uint8_t>(v - 1, u) != t || truth.at<std::uint8_t>(v + 1, u) != t) {
          continue;
        }
        const auto painted = static_cast<PaletteColour>(t);
        const ColourClass expected = painted == PaletteColour::Floor || painted == PaletteColour::Background
                                         ? ColourClass::Unknown
                                         : static_cast<ColourClass>(t);  // same order up to RobotBody
        ColourClass want = expected;
        if (painted == PaletteColour::RobotBody) want = ColourClass::RobotBody;
        if (painted == PaletteColour::RobotRed) want = ColourClass::RobotRed;
        if (painted == PaletteColour::RobotBlue) want = ColourClass::RobotBlue;
        ++interior;
        if (static_cast<ColourClass>(classes.at<std::uint8_t>(v, u)) != want) ++wrong;
      }
    }
  }
  ASSERT_GT(interior, 100000);
  EXPECT_LT(static_cast<double>(wrong) / interior, 1e-3) << wrong << " of " << interior;
}

class MalformedTable : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("perception_test_table_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml");
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string load_error(const std::string& text) {
    std::ofstream(path_) << text;
    try {
      ColourTable::load(path_);
    } catch (const ColourTableError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path path_;
};

constexpr const char* kGoodOrange =
    "  orange:\n    mean_yuv: [145, 50, 205]\n    covariance_yuv: [16, 0, 0, 0, 9, 0, 0, 0, 9]\n";

TEST_F(MalformedTable, MissingFileNamesTheFileAndTheFix) {
  const std::string message = [&] {
    try {
      ColourTable::load(path_);
    } catch (const ColourTableError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(message.find(path_.string()), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  EXPECT_NE(message.find("fix:"), std::string::npos) << message;
}

TEST_F(MalformedTable, BadYamlIsNamed) {
  const std::string message = load_error("max_mahalanobis: [5\nclasses: {\n");
  EXPECT_NE(message.find(path_.string()), std::string::npos) << message;
  EXPECT_NE(message.find("not valid YAML"), std::string::npos) << message;
}

TEST_F(MalformedTable, MissingKeyIsNamed) {
  // Appended, not std::string + const char*: GCC 12's -Warray-bounds misreads that inlined
  // concatenation in this file.
  std::string yaml = "classes:\n";
  yaml += kGoodOrange;
  const std::string message = load_error(yaml);
  EXPECT_NE(message.find("key 'max_mahalanobis'"), std::string::npos) << message;
}

TEST_F(MalformedTable, BadValuesNameTheirKey) {
  EXPECT_NE(load_error("max_mahalanobis: 5\nclasses:\n  orange:\n    mean_yuv: [145, 50]\n    covariance_yuv: "
                       "[16, 0, 0, 0, 9, 0, 0, 0, 9]\n")
                .find("key 'classes.orange.mean_yuv'"),
            std::string::npos);
  EXPECT_NE(load_error("max_mahalanobis: 5\nclasses:\n  orange:\n    mean_yuv: [145, 50, 300]\n    covariance_yuv: "
                       "[16, 0, 0, 0, 9, 0, 0, 0, 9]\n")
                .find("key 'classes.orange.mean_yuv'"),
            std::string::npos);
  const std::string not_definite = load_error(
      "max_mahalanobis: 5\nclasses:\n  orange:\n    mean_yuv: [145, 50, 205]\n    covariance_yuv: [16, 0, 0, 0, -9, "
      "0, 0, 0, 9]\n");
  EXPECT_NE(not_definite.find("key 'classes.orange.covariance_yuv'"), std::string::npos) << not_definite;
  EXPECT_NE(not_definite.find("positive definite"), std::string::npos) << not_definite;
  const std::string unknown = load_error(std::string("max_mahalanobis: 5\nclasses:\n  purple:\n") +
                                         "    mean_yuv: [1, 2, 3]\n    covariance_yuv: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n");
  EXPECT_NE(unknown.find("key 'classes.purple'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("field_green"), std::string::npos) << unknown;  // the fix lists the names
  EXPECT_NE(load_error(std::string("max_mahalanobis: -1\nclasses:\n") + kGoodOrange).find("key 'max_mahalanobis'"),
            std::string::npos);
  EXPECT_NE(load_error(std::string("max_mahalanobis: five\nclasses:\n") + kGoodOrange).find("key 'max_mahalanobis'"),
            std::string::npos);
}

TEST(Pipeline, WrongImageIsDroppedAndCounted) {
  VisionPipeline pipeline(table(), league::Team::Blue);
  const std::vector<std::uint8_t> short_image(ers7::kYuyvImageBytes - 2, 100);
  const std::vector<std::uint8_t> image(ers7::kYuyvImageBytes, 100);
  const ers7::HeadJoints head{};
  EXPECT_FALSE(pipeline.process(short_image, 208, 160, head, 1).image_valid);
  EXPECT_FALSE(pipeline.process(image, 160, 208, head, 2).image_valid);
  EXPECT_FALSE(pipeline.process(image, 104, 320, head, 3).image_valid);
  EXPECT_FALSE(pipeline.process({}, 208, 160, head, 4).image_valid);
  EXPECT_FALSE(pipeline.process(image, 208, 160, {std::nan(""), 0.0, 0.0, 0.0}, 5).image_valid);
  EXPECT_EQ(pipeline.dropped_images(), 5u);
  const Percepts good = pipeline.process(image, 208, 160, head, 6);
  EXPECT_TRUE(good.image_valid);
  EXPECT_EQ(good.frame, 6u);
  EXPECT_EQ(pipeline.dropped_images(), 5u);
  // Random bytes are a valid image of nothing in particular: processed, no crash.
  std::mt19937 rng(4);
  std::vector<std::uint8_t> random_image(ers7::kYuyvImageBytes);
  for (int i = 0; i < 20; ++i) {
    for (std::uint8_t& byte : random_image) byte = static_cast<std::uint8_t>(rng());
    EXPECT_TRUE(pipeline.process(random_image, 208, 160, {-20.0, 10.0, 0.0, 0.0}, 7).image_valid);
  }
  EXPECT_EQ(pipeline.dropped_images(), 5u);
}

// A ball at a robot-local point; the head looks at a ground point beside it, so the ball
// appears off the image centre.
struct BallCase {
  double forward_cm;
  double right_cm;
  double look_right_cm;  // where the head looks, relative to the ball
  double look_forward_cm;
};

void expect_ball(const BallCase& c, double distance_tolerance, double heading_tolerance_deg) {
  Camera camera(static_cast<std::uint32_t>(c.forward_cm * 10 + c.right_cm));
  Shot shot{kMidfield, ers7::look_at_ground({c.right_cm + c.look_right_cm, c.forward_cm + c.look_forward_cm})};
  const league::Point ball_world = world_of(kMidfield, {c.right_cm, c.forward_cm});
  shot.scene.ball_on_field = true;
  shot.scene.ball_cm = {ball_world.x_cm, ball_world.y_cm, league::kBallRadiusCm};
  const Percepts p = camera.take(shot);
  const double true_distance = std::hypot(c.forward_cm, c.right_cm);
  const double true_heading = league::local_heading_deg({c.right_cm, c.forward_cm});
  SCOPED_TRACE(testing::Message() << "ball at " << c.right_cm << ", " << c.forward_cm << " looking " << c.look_right_cm
                                  << ", " << c.look_forward_cm << " centre " << p.ball.centre.x_px << ", "
                                  << p.ball.centre.y_px << " r " << p.ball.radius_px);
  ASSERT_TRUE(p.ball.seen);
  EXPECT_LT(std::abs(p.ball.distance_cm - true_distance), distance_tolerance * true_distance)
      << p.ball.distance_cm << " vs " << true_distance;
  EXPECT_LT(heading_error_deg(p.ball.heading_deg, true_heading), heading_tolerance_deg) << p.ball.heading_deg;
  EXPECT_LT(league::distance_cm(p.ball.local, {c.right_cm, c.forward_cm}), distance_tolerance * true_distance + 1.0);
  EXPECT_GT(p.ball.distance_from_radius_cm, 0.0);
  EXPECT_GT(p.ball.edge_points, 3);
}

TEST(Ball, DistanceAndHeadingWithin10PercentAnd3DegreesUpTo150Cm) {
  for (const double d : {50.0, 100.0, 150.0}) {
    expect_ball({d, 0.0, 0.0, 0.0}, 0.10, 3.0);
    expect_ball({d, -0.3 * d, 0.0, 0.0}, 0.10, 3.0);
    expect_ball({d, 0.2 * d, 0.12 * d, 0.0}, 0.10, 3.0);   // the ball left of the image centre
    expect_ball({d, 0.0, -0.1 * d, 0.15 * d}, 0.10, 3.0);  // right of and below the centre
  }
}

TEST(Ball, FarBallWithin15PercentAnd3Degrees) {
  expect_ball({250.0, 0.0, 0.0, 0.0}, 0.15, 3.0);
  expect_ball({250.0, 60.0, -20.0, 0.0}, 0.15, 3.0);
}

TEST(Ball, CloseBallSwitchesTheVerificationOff) {
  for (const double d : {20.0, 30.0}) {
    Camera camera(5);
    Shot shot{kMidfield, ers7::look_at_ground({0.0, d})};
    const league::Point ball_world = world_of(kMidfield, {0.0, d});
    shot.scene.ball_on_field = true;
    shot.scene.ball_cm = {ball_world.x_cm, ball_world.y_cm, league::kBallRadiusCm};
    const Percepts p = camera.take(shot);
    ASSERT_TRUE(p.ball.seen) << d;
    EXPECT_TRUE(p.ball.close_ball);
    EXPECT_FALSE(p.ball.edge_verified);
    EXPECT_LT(std::abs(p.ball.distance_cm - d), 0.15 * d) << p.ball.distance_cm;
  }
  // A far ball is verified.
  Camera camera(6);
  Shot shot{kMidfield, ers7::look_at_ground({0.0, 120.0})};
  const league::Point ball_world = world_of(kMidfield, {0.0, 120.0});
  shot.scene.ball_on_field = true;
  shot.scene.ball_cm = {ball_world.x_cm, ball_world.y_cm, league::kBallRadiusCm};
  const Percepts p = camera.take(shot);
  ASSERT_TRUE(p.ball.seen);
  EXPECT_FALSE(p.ball.close_ball);
  EXPECT_TRUE(p.ball.edge_verified);
}

TEST(Ball, CutByTheImageBorder) {
  // The head looks 14 cm to the right of a ball 50 cm ahead: the ball sits on the image's left
  // border, about a third of it outside.
  Camera camera(8);
  Shot shot{kMidfield, ers7::look_at_ground({14.0 + 1.0, 50.0})};
  const league::Point ball_world = world_of(kMidfield, {-14.0 + 14.0 - 0.0, 50.0});
  (void)ball_world;
  // Find a look-at point that puts the ball's centre 2 px inside the left border.
  const league::Point ball_local{0.0, 50.0};
  const league::Point world = world_of(kMidfield, ball_local);
  shot.scene.ball_on_field = true;
  shot.scene.ball_cm = {world.x_cm, world.y_cm, league::kBallRadiusCm};
  const ers7::CameraIntrinsics k = ers7::ers7_intrinsics();
  for (double look = 0.0; look < 40.0; look += 0.25) {
    shot.head = ers7::look_at_ground({look, 50.0});
    const auto px = ers7::project(k, ers7::camera_pose_from_head(kMidfield, shot.head), shot.scene.ball_cm);
    if (px && px->x() < 4.0) break;
  }
  const Percepts p = camera.take(shot);
  ASSERT_TRUE(p.ball.seen);
  EXPECT_TRUE(p.ball.touches_image_edge);
  EXPECT_LT(p.ball.centre.x_px, 10.0);
  EXPECT_LT(std::abs(p.ball.distance_cm - 50.0), 5.0) << p.ball.distance_cm;
  EXPECT_LT(std::abs(p.ball.distance_from_radius_cm - 50.0), 7.5) << p.ball.distance_from_radius_cm;
  EXPECT_LT(heading_error_deg(p.ball.heading_deg, 0.0), 3.0);
}

TEST(Ball, PartlyHiddenByARobot) {
  // A robot 60 cm ahead, its end in front of more than half of a ball 100 cm ahead.
  Camera camera(9);
  const league::Point ball_local{0.0, 100.0};
  Shot shot{kMidfield, ers7::look_at_ground(ball_local)};
  const league::Point ball_world = world_of(kMidfield, ball_local);
  shot.scene.ball_on_field = true;
  shot.scene.ball_cm = {ball_world.x_cm, ball_world.y_cm, league::kBallRadiusCm};
  // Robot heading across the view (0 = +x world = the robot's right), its end at local x =
  // -0.5 cm: the robot hides the ball's right side and its centre.
  const double robot_centre_x = -0.5 + world_sim::kRobotBodyLengthCm / 2.0;
  const league::Point robot_world = world_of(kMidfield, {robot_centre_x, 60.0});
  place_robot(shot.scene, 5, {robot_world.x_cm, robot_world.y_cm, 0.0});
  const Percepts p = camera.take(shot);
  // The robot hides part of the ball's disc.
  const cv::Mat& truth = camera.renderer().last_classes();
  const int orange = cv::countNonZero(truth == static_cast<std::uint8_t>(PaletteColour::Orange));
  const double full_disc = league::kPi * p.ball.radius_px * p.ball.radius_px;
  EXPECT_LT(orange, 0.6 * full_disc);
  EXPECT_GT(orange, 0.15 * full_disc);
  ASSERT_TRUE(p.ball.seen);
  EXPECT_LT(std::abs(p.ball.distance_cm - 100.0), 10.0) << p.ball.distance_cm;
  EXPECT_LT(std::abs(p.ball.distance_from_radius_cm - 100.0), 15.0) << p.ball.distance_from_radius_cm;
  EXPECT_LT(heading_error_deg(p.ball.heading_deg, 0.0), 3.0) << p.ball.heading_deg;
}

// Scenes from simulated play (perception_accuracy_bench --seed 1) where the vision reported a
// ball at the robot's feet while the real one was 140-260 cm away among robots: the circle
// fitted to the few edge points left between them ran off to a radius of thousands of pixels,
// its centre far outside the image, whose ground projection was close, and a close ball has the
// verification off (3.2.5). A reported ball must be near the real one and not close.
struct PlayScene {
  league::Pose body;
  ers7::HeadJoints head;
  league::Point ball;
  std::vector<league::Pose> others;  // slots in order, skipping the camera's robot
};

TEST(Ball, FarBallAmongRobotsIsNeverTakenForAClose) {
  const std::vector<PlayScene> scenes{
      {{267.22, 342.37, 227.94},
       {3.0, -41.0, -1.706, 0.0},
       {182.99, 287.84},
       {{181.58, 28.45, 89.91},
        {182.17, 268.73, 87.04},
        {129.63, 195.84, 44.11},
        {181.28, 105.59, 162.09},
        {181.11, 512.90, 270.23},
        {182.14, 306.95, 273.03},
        {155.27, 427.95, 8.32}}},
      {{105.02, 482.49, 310.12},
       {3.0, 3.472, 8.551, 0.0},
       {277.84, 297.83},
       {{161.11, 34.75, 301.82},
        {203.06, 170.57, 291.44},
        {299.69, 274.46, 96.06},
        {230.20, 212.53, 133.82},
        {153.58, 525.31, 204.73},
        {188.24, 139.09, 21.64},
        {166.75, 454.80, 147.39}}},
      {{195.68, 370.41, 293.20},
       {3.0, -4.704, 2.597, 0.0},
       {241.58, 224.25},
       {{162.60, 33.65, 303.12},
        {229.16, 122.36, 33.21},
        {251.77, 240.51, 241.24},
        {242.31, 181.99, 12.92},
        {153.58, 525.31, 204.73},
        {188.29, 138.85, 359.43},
        {164.60, 457.00, 148.18}}},
      {{201.75, 292.05, 268.44},
       {3.0, 4.583, 0.989, 0.0},
       {198.84, 148.67},
       {{162.60, 33.65, 303.12},
        {190.42, 127.40, 44.27},
        {242.44, 160.92, 228.85},
        {285.16, 173.05, 97.16},
        {153.58, 525.31, 204.73},
        {217.11, 142.94, 224.00},
        {164.60, 457.00, 148.18}}},
  };
  int close_reported = 0;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const PlayScene& scene = scenes[i];
    Shot shot{scene.body, scene.head};
    shot.scene.ball_on_field = true;
    shot.scene.ball_cm = {scene.ball.x_cm, scene.ball.y_cm, league::kBallRadiusCm};
    constexpr int kCameraSlot = 6;  // red 3 in every scene
    for (int slot = 0, other = 0; slot < world_sim::kRobotSlots; ++slot) {
      if (slot == kCameraSlot) continue;
      place_robot(shot.scene, slot, scene.others[static_cast<std::size_t>(other++)]);
    }
    const league::Point truth = league::global_to_local(scene.body, scene.ball);
    const double truth_cm = std::hypot(truth.x_cm, truth.y_cm);
    for (std::uint32_t seed = 40; seed < 50; ++seed) {
      Camera camera(seed);
      const Percepts p = camera.take(shot);
      if (!p.ball.seen) continue;
      SCOPED_TRACE(testing::Message() << "scene " << i << ", noise seed " << seed);
      close_reported += p.ball.close_ball ? 1 : 0;
      EXPECT_FALSE(p.ball.close_ball) << "radius " << p.ball.radius_px << " px, " << p.ball.distance_cm << " cm";
      EXPECT_LT(league::distance_cm(p.ball.local, truth), std::max(30.0, 0.3 * truth_cm))
          << p.ball.distance_cm << " cm seen, " << truth_cm << " cm true";
    }
  }
  EXPECT_EQ(close_reported, 0);
}

TEST(Ball, NoFalseBallInNoisyBallFreeFrames) {
  Camera camera(12);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> x(league::kCarpetRect.min_x_cm, league::kCarpetRect.max_x_cm);
  std::uniform_real_distribution<double> y(league::kCarpetRect.min_y_cm, league::kCarpetRect.max_y_cm);
  std::uniform_real_distribution<double> heading(0.0, 360.0);
  std::uniform_real_distribution<double> tilt(-80.0, 3.0);
  std::uniform_real_distribution<double> pan(-90.0, 90.0);
  std::uniform_real_distribution<double> crane(-20.0, 50.0);
  int false_balls = 0;
  for (int i = 0; i < 400; ++i) {
    Shot shot{{x(rng), y(rng), heading(rng)}, {tilt(rng), pan(rng), crane(rng), 0.0}};
    for (int slot = 1; slot < 4; ++slot) place_robot(shot.scene, slot + 3 * (slot % 2), {x(rng), y(rng), heading(rng)});
    if (camera.take(shot, static_cast<std::uint64_t>(i)).ball.seen) ++false_balls;
  }
  EXPECT_EQ(false_balls, 0);
}

// The target goal (yellow, world y = 542) seen from 200 cm in front of it.
TEST(Goal, HeadingsDistanceAndPosts) {
  Camera camera(13);
  const league::Pose body{league::kFieldWidthCm / 2.0 + 30.0, league::kFieldLengthCm - 200.0, 90.0};
  Shot shot{body, ers7::look_at(ers7::look_at_point_from_robot_local({-30.0, 200.0}, 15.0))};
  const Percepts p = camera.take(shot);
  ASSERT_TRUE(p.yellow_goal.seen);
  EXPECT_FALSE(p.blue_goal.seen);
  EXPECT_TRUE(p.yellow_goal.left_post_visible);
  EXPECT_TRUE(p.yellow_goal.right_post_visible);
  const double left_true = league::relative_heading_deg(body, {league::kLeftPostXCm, league::kFieldLengthCm});
  const double right_true = league::relative_heading_deg(body, {league::kRightPostXCm, league::kFieldLengthCm});
  EXPECT_LT(heading_error_deg(p.yellow_goal.left_edge_heading_deg, left_true), 2.0)
      << p.yellow_goal.left_edge_heading_deg;
  EXPECT_LT(heading_error_deg(p.yellow_goal.right_edge_heading_deg, right_true), 2.0)
      << p.yellow_goal.right_edge_heading_deg;
  const league::Point mouth{league::kFieldWidthCm / 2.0, league::kFieldLengthCm};
  const double true_distance = league::distance_cm({body.x_cm, body.y_cm}, mouth);
  EXPECT_LT(std::abs(p.yellow_goal.distance_cm - true_distance), 0.1 * true_distance) << p.yellow_goal.distance_cm;
  EXPECT_LT(heading_error_deg(p.yellow_goal.centre_heading_deg, league::relative_heading_deg(body, mouth)), 2.0);
  ASSERT_TRUE(p.yellow_goal.best_gap.has_value());
  // Nothing in the mouth: the gap is the whole goal.
  EXPECT_NEAR(p.yellow_goal.best_gap->width_deg(),
              p.yellow_goal.left_edge_heading_deg - p.yellow_goal.right_edge_heading_deg, 1.0);
}

TEST(Goal, SeenUpCloseStandingOnItsGoalLine) {
  // An attacker holding the ball 60 cm before the target goal (the line-up of 4.4.1), its head
  // in the grab's hold: the yellow stands right on the white goal line, thick at this distance.
  // It is the goal, not a beacon's band on its white base.
  Camera camera(15);
  for (const double side_cm : {-20.0, 0.0, 20.0}) {
    const league::Pose body{league::kFieldWidthCm / 2.0 + side_cm, league::kFieldLengthCm - 60.0, 90.0};
    Shot shot{body, {-45.0, 0.0, 50.0, 0.0}};
    const Percepts p = camera.take(shot);
    SCOPED_TRACE(testing::Message() << "side " << side_cm);
    ASSERT_TRUE(p.yellow_goal.seen);
    EXPECT_FALSE(p.blue_goal.seen);
    // The goal fills the view: its edges are the image's, and the mouth's middle lies between them.
    const league::Point mouth{league::kFieldWidthCm / 2.0, league::kFieldLengthCm};
    const double mouth_deg = league::relative_heading_deg(body, mouth);
    EXPECT_GT(p.yellow_goal.left_edge_heading_deg, mouth_deg - 3.0) << p.yellow_goal.left_edge_heading_deg;
    EXPECT_LT(p.yellow_goal.right_edge_heading_deg, mouth_deg + 3.0) << p.yellow_goal.right_edge_heading_deg;
    EXPECT_TRUE(p.yellow_goal.best_gap.has_value());
  }
}

TEST(Goal, PostsAndDistanceInARolledImage) {
  // The yellow goal to the robot's side, the neck tilted down and the head panned to it: the
  // posts lean in the image, and their headings and feet are found along the image's up.
  Camera camera(14);
  const league::Pose body{league::kFieldWidthCm / 2.0 + 10.0, league::kFieldLengthCm - 150.0, 180.0};
  const ers7::CameraIntrinsics k = ers7::ers7_intrinsics();
  const auto in_image = [](const std::optional<Eigen::Vector2d>& p) {
    return p && p->x() > 3.0 && p->y() > 3.0 && p->x() < ers7::kImageWidth - 4.0 && p->y() < ers7::kImageHeight - 4.0;
  };
  ers7::HeadJoints best;
  double best_roll_deg = 0.0;
  for (double tilt = -70.0; tilt <= -20.0; tilt += 5.0) {
    for (double pan = -93.0; pan <= 93.0; pan += 3.0) {
      for (double crane = -20.0; crane <= 40.0; crane += 5.0) {
        const ers7::HeadJoints head{tilt, pan, crane, 0.0};
        const ers7::CameraPose pose = ers7::camera_pose_from_head(body, head);
        bool all_in = true;
        for (const double x : {league::kLeftPostXCm, league::kRightPostXCm}) {
          for (const double z : {0.0, league::kGoalHeightCm}) {
            all_in = all_in && in_image(ers7::project(k, pose, {x, league::kFieldLengthCm, z}));
          }
        }
        if (!all_in) continue;
        const auto foot = ers7::project(k, pose, {league::kLeftPostXCm, league::kFieldLengthCm, 0.0});
        const auto top = ers7::project(k, pose, {league::kLeftPostXCm, league::kFieldLengthCm, league::kGoalHeightCm});
        const Eigen::Vector2d axis = *top - *foot;
        const double roll_deg = league::rad_to_deg(std::atan2(std::abs(axis.x()), -axis.y()));
        if (roll_deg > best_roll_deg && roll_deg < 50.0) {
          best_roll_deg = roll_deg;
          best = head;
        }
      }
    }
  }
  ASSERT_GT(best_roll_deg, 30.0);
  const Percepts p = camera.take({body, best});
  SCOPED_TRACE(testing::Message() << "head " << best.tilt_deg << ", " << best.pan_deg << ", " << best.crane_deg
                                  << ": the posts " << best_roll_deg << " deg from the image's vertical");
  ASSERT_TRUE(p.yellow_goal.seen);
  EXPECT_TRUE(p.yellow_goal.left_post_visible);
  EXPECT_TRUE(p.yellow_goal.right_post_visible);
  const double left_true = league::relative_heading_deg(body, {league::kLeftPostXCm, league::kFieldLengthCm});
  const double right_true = league::relative_heading_deg(body, {league::kRightPostXCm, league::kFieldLengthCm});
  EXPECT_LT(heading_error_deg(p.yellow_goal.left_edge_heading_deg, left_true), 3.0)
      << p.yellow_goal.left_edge_heading_deg << " vs " << left_true;
  EXPECT_LT(heading_error_deg(p.yellow_goal.right_edge_heading_deg, right_true), 3.0)
      << p.yellow_goal.right_edge_heading_deg << " vs " << right_true;
  const league::Point mouth{league::kFieldWidthCm / 2.0, league::kFieldLengthCm};
  const double true_distance = league::distance_cm({body.x_cm, body.y_cm}, mouth);
  EXPECT_LT(std::abs(p.yellow_goal.distance_cm - true_distance), 0.1 * true_distance) << p.yellow_goal.distance_cm;
}

TEST(Goal, BestGapOnTheOpenSideOfAGoalie) {
  Camera camera(14);
  const league::Pose body{league::kFieldWidthCm / 2.0, league::kFieldLengthCm - 180.0, 90.0};
  Shot shot{body, ers7::look_at(ers7::look_at_point_from_robot_local({0.0, 180.0}, 15.0))};
  // A goalie facing the field in the left half of the mouth (world x < centre is the left
  // when facing +y).
  const double goalie_x = league::kLeftPostXCm + 20.0;
  place_robot(shot.scene, 4, {goalie_x, league::kFieldLengthCm - 10.0, 270.0});
  const Percepts p = camera.take(shot);
  ASSERT_TRUE(p.yellow_goal.seen);
  ASSERT_TRUE(p.yellow_goal.best_gap.has_value());
  const GoalGap gap = *p.yellow_goal.best_gap;
  // The open side is between the goalie's right flank and the right post.
  const double goalie_right_edge = league::relative_heading_deg(
      body, {goalie_x + world_sim::kRobotBodyWidthCm / 2.0, league::kFieldLengthCm - 10.0});
  const double right_post = league::relative_heading_deg(body, {league::kRightPostXCm, league::kFieldLengthCm});
  EXPECT_LT(gap.centre_heading_deg(), p.yellow_goal.centre_heading_deg);
  EXPECT_LT(heading_error_deg(gap.right_heading_deg, right_post), 2.0) << gap.right_heading_deg;
  EXPECT_LT(heading_error_deg(gap.left_heading_deg, goalie_right_edge), 2.5) << gap.left_heading_deg;
  // The yellow band of no beacon was taken for the goal, and the goal for no beacon.
  for (const BeaconPercept& b : p.beacons) EXPECT_GE(b.beacon_index, 0);
}

TEST(Goal, OwnBlueGoalFromTheCentre) {
  Camera camera(15);
  const league::Pose body{league::kFieldWidthCm / 2.0 - 40.0, 250.0, 270.0};
  const league::Point mouth{league::kFieldWidthCm / 2.0, 0.0};
  const league::Point local = league::global_to_local(body, mouth);
  Shot shot{body, ers7::look_at(ers7::look_at_point_from_robot_local(local, 15.0))};
  const Percepts p = camera.take(shot);
  ASSERT_TRUE(p.blue_goal.seen);
  EXPECT_FALSE(p.yellow_goal.seen);
  EXPECT_EQ(p.blue_goal.colour, GoalColour::Blue);
  const double true_distance = std::hypot(local.x_cm, local.y_cm);
  EXPECT_LT(std::abs(p.blue_goal.distance_cm - true_distance), 0.1 * true_distance) << p.blue_goal.distance_cm;
  EXPECT_LT(heading_error_deg(p.blue_goal.centre_heading_deg, league::local_heading_deg(local)), 2.0);
  EXPECT_LT(league::distance_cm(p.blue_goal.local, local), 0.1 * true_distance);
}

TEST(Beacon, CutByTheImageBorderIsFlagged) {
  Camera camera(24);
  const league::Beacon& beacon = league::kBeaconsWorld[1];
  const league::Pose body{beacon.position.x_cm - 150.0, beacon.position.y_cm - 20.0, 0.0};
  const league::Point local = league::global_to_local(body, beacon.position);
  const ers7::CameraIntrinsics k = ers7::ers7_intrinsics();
  Shot shot{body, {}};
  // Turn the head until the beacon's axis is 2 px inside the image's right border.
  for (double off = 0.0; off < 80.0; off += 0.5) {
    shot.head = ers7::look_at(ers7::look_at_point_from_robot_local({local.x_cm - off, local.y_cm}, 20.0));
    const auto px = ers7::project(k, ers7::camera_pose_from_head(body, shot.head),
                                  {beacon.position.x_cm, beacon.position.y_cm, 20.0});
    if (px && px->x() > 205.5) break;
  }
  const auto px = ers7::project(k, ers7::camera_pose_from_head(body, shot.head),
                                {beacon.position.x_cm, beacon.position.y_cm, 20.0});
  ASSERT_TRUE(px.has_value());
  SCOPED_TRACE(testing::Message() << "beacon axis at " << px->x() << ", " << px->y());
  const Percepts p = camera.take(shot);
  // Beacon 3 (far, at the left border) may be in view too; beacon 1 must be, flagged.
  const BeaconPercept* cut = nullptr;
  for (const BeaconPercept& b : p.beacons) {
    if (b.beacon_index == 1) cut = &b;
  }
  ASSERT_NE(cut, nullptr);
  EXPECT_TRUE(cut->touches_image_edge);
  // The band heights do not depend on the width cut away.
  EXPECT_LT(std::abs(cut->distance_cm - std::hypot(local.x_cm, local.y_cm)), 15.0) << cut->distance_cm;
  EXPECT_LT(heading_error_deg(cut->heading_deg, league::local_heading_deg(local)), 3.0) << cut->heading_deg;
}

TEST(Beacon, EachOfTheFourIdentifiedWithDistanceAndHeading) {
  for (int index = 0; index < 4; ++index) {
    Camera camera(static_cast<std::uint32_t>(20 + index));
    const league::Beacon& beacon = league::kBeaconsWorld[static_cast<std::size_t>(index)];
    for (const double distance : {120.0, 250.0}) {
      // Stand `distance` from the beacon towards the field's centre, facing a bit beside it.
      const double dx = league::kFieldCentre.x_cm - beacon.position.x_cm;
      const double dy = league::kFieldCentre.y_cm - beacon.position.y_cm;
      const double norm = std::hypot(dx, dy);
      const league::Point at{beacon.position.x_cm + distance * dx / norm, beacon.position.y_cm + distance * dy / norm};
      const double facing = league::rad_to_deg(std::atan2(-dy, -dx)) + 10.0;
      const league::Pose body{at.x_cm, at.y_cm, facing};
      const league::Point local = league::global_to_local(body, beacon.position);
      Shot shot{body, ers7::look_at(ers7::look_at_point_from_robot_local(local, 20.0))};
      const Percepts p = camera.take(shot);
      SCOPED_TRACE(testing::Message() << "beacon " << index << " from " << distance);
      ASSERT_EQ(p.beacons.size(), 1u);
      const BeaconPercept& seen = p.beacons.front();
      EXPECT_EQ(seen.beacon_index, index);
      EXPECT_FALSE(seen.touches_image_edge);
      const double true_distance = std::hypot(local.x_cm, local.y_cm);
      EXPECT_LT(std::abs(seen.distance_cm - true_distance), 0.1 * true_distance) << seen.distance_cm;
      EXPECT_LT(heading_error_deg(seen.heading_deg, league::local_heading_deg(local)), 2.0) << seen.heading_deg;
      EXPECT_FALSE(p.blue_goal.seen);
      EXPECT_FALSE(p.yellow_goal.seen);
    }
  }
}

TEST(Beacon, LoneBandWithItsPartnerCutOffIsNoGoal) {
  // Beacon 0 (pink over sky blue) 100 cm ahead, the head looking down until the pink band is
  // above the image: the sky-blue band alone, on its white base, must not become the blue goal.
  Camera camera(25);
  const league::Beacon& beacon = league::kBeaconsWorld[0];
  const league::Pose body{beacon.position.x_cm + 100.0, beacon.position.y_cm, 180.0};
  const league::Point local = league::global_to_local(body, beacon.position);
  const ers7::CameraIntrinsics k = ers7::ers7_intrinsics();
  Shot shot{body, {}};
  bool found = false;
  for (double height = 20.0; height > -60.0 && !found; height -= 1.0) {
    shot.head = ers7::look_at(ers7::look_at_point_from_robot_local(local, height));
    const ers7::CameraPose pose = ers7::camera_pose_from_head(body, shot.head);
    const auto pink_bottom = ers7::project(k, pose, {beacon.position.x_cm, beacon.position.y_cm, 20.0});
    const auto blue_bottom = ers7::project(k, pose, {beacon.position.x_cm, beacon.position.y_cm, 10.0});
    found = pink_bottom && blue_bottom && pink_bottom->y() < -2.0 && blue_bottom->y() > 8.0;
  }
  ASSERT_TRUE(found);
  const Percepts p = camera.take(shot);
  EXPECT_GT(cv::countNonZero(camera.pipeline().classes() == static_cast<std::uint8_t>(ColourClass::SkyBlue)), 100);
  EXPECT_FALSE(p.blue_goal.seen);
}

TEST(Beacon, IdentifiedInARolledImageAndNeverTakenForAGoal) {
  // Beacon 0 (pink over sky blue) 100 cm to the robot's left, the neck tilted down and the head
  // panned to it: the image is rolled, so the bands lie side by side in the image's rows. They
  // stack along the image's up (the horizon's normal), and the sky-blue band is no blue goal.
  Camera camera(26);
  const league::Beacon& beacon = league::kBeaconsWorld[0];
  const league::Pose body{beacon.position.x_cm + 100.0, beacon.position.y_cm + 20.0, 90.0};
  const league::Point local = league::global_to_local(body, beacon.position);
  const ers7::CameraIntrinsics k = ers7::ers7_intrinsics();
  const auto in_image = [](const std::optional<Eigen::Vector2d>& p) {
    return p && p->x() > 3.0 && p->y() > 3.0 && p->x() < ers7::kImageWidth - 4.0 && p->y() < ers7::kImageHeight - 4.0;
  };
  ers7::HeadJoints best;
  double best_roll_deg = 0.0;
  for (double tilt = -70.0; tilt <= -20.0; tilt += 5.0) {
    for (double pan = 50.0; pan <= 93.0; pan += 3.0) {
      for (double crane = -20.0; crane <= 40.0; crane += 5.0) {
        const ers7::HeadJoints head{tilt, pan, crane, 0.0};
        const ers7::CameraPose pose = ers7::camera_pose_from_head(body, head);
        const auto base = ers7::project(k, pose, {beacon.position.x_cm, beacon.position.y_cm, 0.0});
        const auto band_bottom =
            ers7::project(k, pose, {beacon.position.x_cm, beacon.position.y_cm, league::kBeaconHeightCm / 3.0});
        const auto top = ers7::project(k, pose, {beacon.position.x_cm, beacon.position.y_cm, league::kBeaconHeightCm});
        if (!in_image(base) || !in_image(band_bottom) || !in_image(top)) continue;
        const Eigen::Vector2d axis = *top - *band_bottom;
        const double roll_deg = league::rad_to_deg(std::atan2(std::abs(axis.x()), -axis.y()));
        if (roll_deg > best_roll_deg && roll_deg < 80.0) {
          best_roll_deg = roll_deg;
          best = head;
        }
      }
    }
  }
  ASSERT_GT(best_roll_deg, 40.0);
  const Percepts p = camera.take({body, best});
  SCOPED_TRACE(testing::Message() << "head " << best.tilt_deg << ", " << best.pan_deg << ", " << best.crane_deg
                                  << ": the beacon's axis " << best_roll_deg << " deg from the image's vertical");
  ASSERT_EQ(p.beacons.size(), 1u);
  const BeaconPercept& seen = p.beacons.front();
  EXPECT_EQ(seen.beacon_index, 0);
  const double true_distance = std::hypot(local.x_cm, local.y_cm);
  EXPECT_LT(std::abs(seen.distance_cm - true_distance), 0.1 * true_distance) << seen.distance_cm;
  EXPECT_LT(heading_error_deg(seen.heading_deg, league::local_heading_deg(local)), 2.0) << seen.heading_deg;
  EXPECT_FALSE(p.blue_goal.seen);
  EXPECT_FALSE(p.yellow_goal.seen);
}

TEST(Horizon, PointsLieOnTheTrueHorizon) {
  const ers7::CameraIntrinsics k = ers7::ers7_intrinsics();
  VisionPipeline pipeline(table(), league::Team::Blue);
  const std::vector<std::uint8_t> image(ers7::kYuyvImageBytes, 100);
  for (const ers7::HeadJoints head : {ers7::HeadJoints{0, 0, 0, 0}, ers7::HeadJoints{-30, 40, 10, 0},
                                      ers7::HeadJoints{-60, -70, 30, 0}, ers7::HeadJoints{3, 20, -20, 0}}) {
    const Horizon h = pipeline.process(image, 208, 160, head, 1).horizon;
    ASSERT_TRUE(h.valid);
    EXPECT_DOUBLE_EQ(h.left.x_px, -0.5);
    EXPECT_DOUBLE_EQ(h.right.x_px, 207.5);
    // Far points at the camera's height project onto the horizon.
    const ers7::CameraPose camera = ers7::camera_pose_from_head({0.0, 0.0, 90.0}, head);
    const Eigen::Vector3d axis = camera.world_from_camera.col(2);
    const double axis_heading = std::atan2(axis.y(), axis.x());
    for (const double off_deg : {-20.0, 0.0, 20.0}) {
      const double a = axis_heading + league::deg_to_rad(off_deg);
      const Eigen::Vector3d far = camera.position_cm + 1e7 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      const auto px = ers7::project(k, camera, far);
      ASSERT_TRUE(px.has_value());
      const double t = (px->x() - h.left.x_px) / (h.right.x_px - h.left.x_px);
      const double line_y = h.left.y_px + t * (h.right.y_px - h.left.y_px);
      EXPECT_NEAR(px->y(), line_y, 0.05) << head.tilt_deg << " " << head.pan_deg << " " << off_deg;
    }
  }
}

TEST(GreenFeatures, NoneAtTheSkyOrOffTheFieldManyOnIt) {
  Camera camera(30);
  // Looking up: the horizon lies below the image.
  EXPECT_EQ(camera.take({kMidfield, {3.0, 0.0, 50.0, 0.0}}).green_feature_count, 0);
  // At the carpet's edge looking out at the hall floor.
  const league::Pose edge{league::kCarpetRect.max_x_cm - 2.0, 200.0, 0.0};
  EXPECT_EQ(camera.take({edge, {-20.0, 0.0, 0.0, 0.0}}).green_feature_count, 0);
  // Looking down at the carpet: nearly every grid point below the horizon.
  const int on_field = camera.take({kMidfield, {-40.0, 0.0, 0.0, 0.0}}).green_feature_count;
  EXPECT_GT(on_field, 1500);
  EXPECT_LE(on_field, 52 * 40);
}

TEST(Obstacles, RobotInFrontGivesGroundPointsWithItsUniform) {
  for (const league::Team own : {league::Team::Blue, league::Team::Red}) {
    Camera camera(31, true, own);
    Shot shot{kMidfield, ers7::look_at_ground({0.0, 80.0})};
    // A red robot (slot 4) 80 cm ahead, its flank towards the camera.
    const league::Point centre = world_of(kMidfield, {0.0, 80.0});
    place_robot(shot.scene, 4, {centre.x_cm, centre.y_cm, 0.0});
    const Percepts p = camera.take(shot);
    ASSERT_GE(p.obstacles.size(), 5u);
    const double near_face_cm = 80.0 - world_sim::kRobotBodyWidthCm / 2.0;
    for (const ObstaclePoint& o : p.obstacles) {
      EXPECT_NEAR(o.local.y_cm, near_face_cm, 4.0) << o.local.x_cm;
      EXPECT_LT(std::abs(o.local.x_cm), world_sim::kRobotBodyLengthCm / 2.0 + 3.0);
    }
    int teammate = 0;
    int opponent = 0;
    for (const ObstaclePoint& o : p.obstacles) {
      teammate += o.teammate_colour;
      opponent += o.opponent_colour;
    }
    if (own == league::Team::Red) {
      EXPECT_GT(teammate, 2);
      EXPECT_EQ(opponent, 0);
    } else {
      EXPECT_GT(opponent, 2);
      EXPECT_EQ(teammate, 0);
    }
  }
  // An empty field has no obstacles.
  Camera camera(32);
  EXPECT_TRUE(camera.take({kMidfield, ers7::look_at_ground({0.0, 80.0})}).obstacles.empty());
}

// Field lines (thesis 1.4.2): every line point, put into the world with the true pose, lies on
// a painted line within the ground projection's error (3 cm + 4 % of the distance: a pixel of
// the line's edge, and the line's own 2.5 cm width), and lines in view give points.
struct LineShot {
  const char* what;
  Shot shot;
  std::size_t min_points;
};

void expect_points_on_lines(const LineShot& line_shot, const Percepts& p) {
  SCOPED_TRACE(line_shot.what);
  EXPECT_GE(p.field_line_points.size(), line_shot.min_points);
  for (const FieldLinePoint& point : p.field_line_points) {
    const league::Point world = world_of(line_shot.shot.body, point.local);
    const double off_cm = league::nearest_field_line(world).distance_cm;
    EXPECT_LT(off_cm, 3.0 + 0.04 * point.distance_cm())
        << "point at " << world.x_cm << ", " << world.y_cm << " (" << point.distance_cm() << " cm away)";
    EXPECT_LE(point.distance_cm(), 200.0);
  }
}

TEST(FieldLines, PointsLieOnThePaintedLines) {
  const league::Beacon& beacon = league::kBeaconsWorld[0];
  std::vector<LineShot> shots{
      {"halfway line across the view, 80 cm ahead", {{120.0, 190.0, 90.0}, ers7::look_at_ground({0.0, 80.0})}, 20},
      {"left touch line running away from the camera", {{30.0, 150.0, 90.0}, ers7::look_at_ground({-20.0, 70.0})}, 20},
      {"own goal box corner", {{150.0, 140.0, 270.0}, ers7::look_at_ground({10.0, 70.0})}, 20},
      {"centre circle", {{181.5, 205.0, 90.0}, ers7::look_at_ground({0.0, 66.0})}, 20},
      // The beacon's white base stands on the carpet beside the touch line: not a line.
      {"beacon and its white base behind the touch line",
       {{60.0, beacon.position.y_cm, 180.0},
        ers7::look_at(ers7::look_at_point_from_robot_local({0.0, 60.0 - beacon.position.x_cm}, 8.0))},
       20},
  };
  // A robot and the ball on the halfway line: neither gives line points of its own.
  Shot crowded{{120.0, 190.0, 90.0}, ers7::look_at_ground({0.0, 80.0})};
  place_robot(crowded.scene, 4, {140.0, 271.0, 0.0});
  crowded.scene.ball_on_field = true;
  crowded.scene.ball_cm = {100.0, 265.0, league::kBallRadiusCm};
  shots.push_back({"a robot and the ball on the halfway line", crowded, 10});
  Camera camera(33);
  for (const LineShot& line_shot : shots) expect_points_on_lines(line_shot, camera.take(line_shot.shot));
}

TEST(FieldLines, NoneOnPlainCarpet) {
  // In the target half, facing the right touch line from far off it: only carpet in view.
  Camera camera(34);
  const Percepts p = camera.take({{120.0, 380.0, 0.0}, ers7::look_at_ground({0.0, 50.0})});
  EXPECT_GT(p.green_feature_count, 1000);
  EXPECT_TRUE(p.field_line_points.empty()) << p.field_line_points.size() << " points";
}

}  // namespace
}  // namespace fourlegs::perception
