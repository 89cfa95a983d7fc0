// colour_calibrate: the colour calibration of the robot's vision (thesis 2.1; docs/perception.md).
// Renders seeded, noisy images from random camera poses on the field with the simulator's
// camera, takes the YUV of every pixel whose ground-truth class (CameraRenderer::last_classes)
// is the same in its whole 3x3 neighbourhood (so YUYV's shared chroma at object borders does
// not mix classes), and writes each class's mean and covariance as the colour table.

#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/perception/colour_table.hpp>
#include <fourlegs/runtime/shell.hpp>
#include <fourlegs/world_sim/camera.hpp>

#include <CLI/CLI.hpp>

#include <array>
#include <cstdint>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <vector>

namespace {

using fourlegs::perception::ColourClass;
using fourlegs::world_sim::PaletteColour;

// The robot's class of each painted colour; the floor and the hall are no class (Unknown).
std::optional<ColourClass> robot_class_of(PaletteColour colour) {
  switch (colour) {
    case PaletteColour::FieldGreen: return ColourClass::FieldGreen;
    case PaletteColour::White: return ColourClass::White;
    case PaletteColour::Orange: return ColourClass::Orange;
    case PaletteColour::Pink: return ColourClass::Pink;
    case PaletteColour::SkyBlue: return ColourClass::SkyBlue;
    case PaletteColour::Yellow: return ColourClass::Yellow;
    case PaletteColour::RobotBody: return ColourClass::RobotBody;
    case PaletteColour::RobotRed: return ColourClass::RobotRed;
    case PaletteColour::RobotBlue: return ColourClass::RobotBlue;
    case PaletteColour::Floor:
    case PaletteColour::Background: return std::nullopt;
  }
  return std::nullopt;
}

struct Moments {
  std::uint64_t count = 0;
  std::array<double, 3> sum{};
  std::array<double, 9> sum_products{};
};

}  // namespace

// Only CLI11 setup errors and allocation can escape here; std::terminate with its message is
// the right end for both. NOLINTNEXTLINE(bugprone-exception-escape)
int main(int argc, char** argv) {
  namespace perception = fourlegs::perception;
  namespace world_sim = fourlegs::world_sim;
  namespace league = fourlegs::league;

  CLI::App app{"Writes the vision colour table from rendered, labelled camera images"};
  int images = 600;
  std::uint32_t seed = 2005;
  std::string output = perception::default_colour_table_path().string();
  double max_mahalanobis = 5.0;
  app.add_option("--images", images, "number of images to render")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "seed of the poses, scenes and noise");
  app.add_option("--output", output, "colour table to write");
  app.add_option("--max-mahalanobis", max_mahalanobis, "class threshold written to the table")
      ->check(CLI::PositiveNumber);
  // A bad argument exits 2, as every fourlegs program does (README), not with CLI11's own code.
  if (const auto code = fourlegs::runtime::parse_command_line(app, argc, argv)) return *code;

  std::mt19937 rng(seed);
  world_sim::CameraRenderer renderer(seed, true);
  std::uniform_real_distribution<double> carpet_x(league::kCarpetRect.min_x_cm, league::kCarpetRect.max_x_cm);
  std::uniform_real_distribution<double> carpet_y(league::kCarpetRect.min_y_cm, league::kCarpetRect.max_y_cm);
  std::uniform_real_distribution<double> heading(0.0, 360.0);
  std::uniform_real_distribution<double> tilt(fourlegs::ers7::kTiltRangeDeg.min_deg,
                                              fourlegs::ers7::kTiltRangeDeg.max_deg);
  std::uniform_real_distribution<double> pan(-60.0, 60.0);
  std::uniform_real_distribution<double> crane(-10.0, 40.0);
  std::uniform_real_distribution<double> near_cm(20.0, 250.0);
  std::uniform_real_distribution<double> side_deg(-35.0, 35.0);

  std::array<Moments, perception::kCalibratedClassCount> moments{};
  std::vector<std::uint8_t> yuyv;
  for (int i = 0; i < images; ++i) {
    const league::Pose body{carpet_x(rng), carpet_y(rng), heading(rng)};
    const fourlegs::ers7::HeadJoints head{tilt(rng), pan(rng), crane(rng), 0.0};
    world_sim::Scene scene;
    // The ball and a few robots in front of the camera, so that every class is sampled.
    const auto ahead = [&](double distance_cm, double off_deg) {
      const double a = league::deg_to_rad(body.heading_deg + head.pan_deg + off_deg);
      return league::Point{body.x_cm + distance_cm * std::cos(a), body.y_cm + distance_cm * std::sin(a)};
    };
    const league::Point ball = ahead(near_cm(rng), side_deg(rng));
    scene.ball_cm = {ball.x_cm, ball.y_cm, league::kBallRadiusCm};
    for (int slot = 0; slot < world_sim::kRobotSlots; ++slot) {
      const league::Point p = ahead(near_cm(rng) + 30.0, side_deg(rng));
      scene.robots[static_cast<std::size_t>(slot)] = {
          {p.x_cm, p.y_cm, heading(rng)}, world_sim::team_of_slot(slot), slot % 4 < 2};
    }
    renderer.render(fourlegs::ers7::camera_pose_from_head(body, head), scene, -1, yuyv);
    const cv::Mat& truth = renderer.last_classes();
    for (int y = 1; y + 1 < truth.rows; ++y) {
      for (int x = 1; x + 1 < truth.cols; ++x) {
        const std::uint8_t c = truth.at<std::uint8_t>(y, x);
        bool uniform = true;
        for (int dy = -1; dy <= 1 && uniform; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) uniform = uniform && truth.at<std::uint8_t>(y + dy, x + dx) == c;
        }
        if (!uniform) continue;
        const auto cls = robot_class_of(static_cast<PaletteColour>(c));
        if (!cls) continue;
        const world_sim::YuvColour yuv = world_sim::yuyv_pixel(yuyv, x, y);
        const std::array<double, 3> s{static_cast<double>(yuv.y), static_cast<double>(yuv.u),
                                      static_cast<double>(yuv.v)};
        Moments& m = moments[static_cast<std::size_t>(*cls)];
        ++m.count;
        for (std::size_t a = 0; a < 3; ++a) {
          m.sum[a] += s[a];
          for (std::size_t b = 0; b < 3; ++b) m.sum_products[3 * a + b] += s[a] * s[b];
        }
      }
    }
  }

  perception::ColourCalibration calibration;
  calibration.max_mahalanobis = max_mahalanobis;
  for (std::size_t c = 0; c < perception::kCalibratedClassCount; ++c) {
    const Moments& m = moments[c];
    if (m.count < 2) {
      std::cerr << "colour_calibrate: no samples of " << perception::kColourClassNames[c]
                << "; render more images (--images)\n";
      return 1;
    }
    perception::ColourGaussian& g = calibration.classes[c];
    g.samples = m.count;
    const double n = static_cast<double>(m.count);
    for (std::size_t a = 0; a < 3; ++a) g.mean_yuv[a] = m.sum[a] / n;
    for (std::size_t a = 0; a < 3; ++a) {
      for (std::size_t b = 0; b < 3; ++b) {
        g.covariance_yuv[3 * a + b] = (m.sum_products[3 * a + b] - n * g.mean_yuv[a] * g.mean_yuv[b]) / (n - 1.0);
      }
    }
    // Symmetric to the written precision, as load() demands.
    for (std::size_t a = 0; a < 3; ++a) {
      for (std::size_t b = a + 1; b < 3; ++b) g.covariance_yuv[3 * b + a] = g.covariance_yuv[3 * a + b];
    }
    calibration.present[c] = true;
  }
  // Checks the values before writing them.
  perception::ColourTable::from_calibration(calibration, output);
  std::ostringstream header;
  header << "Colour table of the robot's vision (docs/perception.md): one Gaussian per class in YUV.\n"
         << "Written by: colour_calibrate --images " << images << " --seed " << seed << " --max-mahalanobis "
         << max_mahalanobis << "\n"
         << "A YUV cell joins the class of smallest Mahalanobis distance if it is at most max_mahalanobis,\n"
         << "otherwise it is unknown. covariance_yuv is the 3x3 matrix, row major.";
  perception::write_colour_table(output, calibration, header.str());
  std::cout << "colour_calibrate: wrote " << output << " from " << images << " images\n";
  return 0;
}
