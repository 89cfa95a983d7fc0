// Cost of the robot's vision per frame (docs/perception.md): VisionPipeline::process on
// rendered, noisy images of typical scenes. Budget: well under 0.5 ms for vision and
// localisation together. Run: perception_bench --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true

#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/perception/vision_pipeline.hpp>
#include <fourlegs/world_sim/camera.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using namespace fourlegs;

enum class SceneKind { BallNear, BallFar, GoalAndBeacons, Empty, RobotsAndBall };

struct Frame {
  std::vector<std::uint8_t> yuyv;
  ers7::HeadJoints head;
};

// Eight noisy frames of a scene (the renderer's noise differs per frame).
std::vector<Frame> render(SceneKind kind) {
  world_sim::Scene scene;
  scene.ball_on_field = false;
  for (world_sim::RobotAppearance& robot : scene.robots) robot.on_field = false;
  league::Pose body{league::kFieldWidthCm / 2.0, 150.0, 90.0};
  ers7::HeadJoints head{};
  const auto ball_at = [&](league::Point local) {
    const league::Point world = league::local_to_global(body, local);
    scene.ball_on_field = true;
    scene.ball_cm = {world.x_cm, world.y_cm, league::kBallRadiusCm};
    head = ers7::look_at_ground(local);
  };
  switch (kind) {
    case SceneKind::BallNear: ball_at({5.0, 30.0}); break;
    case SceneKind::BallFar: ball_at({-20.0, 250.0}); break;
    case SceneKind::GoalAndBeacons:
      // From the centre circle towards the yellow goal and the far beacons, slightly up.
      body = {league::kFieldWidthCm / 2.0, 230.0, 90.0};
      head = {0.0, 20.0, 5.0, 0.0};
      scene.robots[4] = {{league::kFieldWidthCm / 2.0 - 20.0, league::kFieldLengthCm - 15.0, 270.0}, 1, true};
      break;
    case SceneKind::Empty: head = {-30.0, 0.0, 0.0, 0.0}; break;
    case SceneKind::RobotsAndBall:
      ball_at({0.0, 90.0});
      {
        const league::Point a = league::local_to_global(body, {-40.0, 120.0});
        const league::Point b = league::local_to_global(body, {45.0, 150.0});
        scene.robots[4] = {{a.x_cm, a.y_cm, 0.0}, 1, true};
        scene.robots[1] = {{b.x_cm, b.y_cm, 45.0}, 0, true};
      }
      break;
  }
  world_sim::CameraRenderer renderer(99, true);
  std::vector<Frame> frames(8);
  for (Frame& frame : frames) {
    renderer.forget_motion();  // still shots
    renderer.render(ers7::camera_pose_from_head(body, head), scene, -1, frame.yuyv);
    frame.head = head;
  }
  return frames;
}

void process(benchmark::State& state, SceneKind kind) {
  const std::vector<Frame> frames = render(kind);
  perception::VisionPipeline pipeline(perception::ColourTable::load(perception::default_colour_table_path()),
                                      league::Team::Blue);
  std::uint64_t frame = 0;
  for (auto _ : state) {
    const Frame& f = frames[frame % frames.size()];
    perception::Percepts percepts = pipeline.process(f.yuyv, ers7::kImageWidth, ers7::kImageHeight, f.head, frame++);
    benchmark::DoNotOptimize(percepts);
  }
}

BENCHMARK_CAPTURE(process, ball_near, SceneKind::BallNear)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(process, ball_far, SceneKind::BallFar)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(process, goal_and_beacons, SceneKind::GoalAndBeacons)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(process, empty_field, SceneKind::Empty)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(process, robots_and_ball, SceneKind::RobotsAndBall)->Unit(benchmark::kMicrosecond);

// Accuracy, not speed (its time includes rendering): the ball at range(0) cm, at a random
// heading within +-20 degrees, the head aimed at a random point up to a fifth of the distance
// beside it, a new noisy frame each iteration. Counters: mean and worst error of distance_cm
// (% of the distance), mean error of distance_from_radius_cm, mean and worst heading error
// (degrees), and the share of frames with a ball.
void ball_accuracy(benchmark::State& state) {
  const double distance_cm = static_cast<double>(state.range(0));
  perception::VisionPipeline pipeline(perception::ColourTable::load(perception::default_colour_table_path()),
                                      league::Team::Blue);
  world_sim::CameraRenderer renderer(static_cast<std::uint32_t>(distance_cm), true);
  std::mt19937 rng(static_cast<std::uint32_t>(distance_cm) + 1);
  std::uniform_real_distribution<double> side_deg(-20.0, 20.0);
  std::uniform_real_distribution<double> aim(-0.2, 0.2);
  const league::Pose body{league::kFieldWidthCm / 2.0, 100.0, 90.0};
  world_sim::Scene scene;
  for (world_sim::RobotAppearance& robot : scene.robots) robot.on_field = false;
  std::vector<std::uint8_t> yuyv;
  double distance_error_sum = 0.0;
  double distance_error_max = 0.0;
  double heading_error_sum = 0.0;
  double heading_error_max = 0.0;
  double radius_error_sum = 0.0;
  std::uint64_t frames = 0;
  std::uint64_t seen = 0;
  for (auto _ : state) {
    const double a = league::deg_to_rad(side_deg(rng));
    const league::Point local{-distance_cm * std::sin(a), distance_cm * std::cos(a)};
    const league::Point world = league::local_to_global(body, local);
    scene.ball_cm = {world.x_cm, world.y_cm, league::kBallRadiusCm};
    ers7::HeadJoints head =
        ers7::look_at_ground({local.x_cm + aim(rng) * distance_cm, local.y_cm + aim(rng) * distance_cm});
    renderer.forget_motion();  // still shots
    renderer.render(ers7::camera_pose_from_head(body, head), scene, -1, yuyv);
    const perception::Percepts p = pipeline.process(yuyv, ers7::kImageWidth, ers7::kImageHeight, head, frames++);
    if (!p.ball.seen) continue;
    ++seen;
    const double distance_error = std::abs(p.ball.distance_cm - distance_cm) / distance_cm * 100.0;
    const double heading_error =
        std::abs(league::normaliseAngle_180(p.ball.heading_deg - league::local_heading_deg(local)));
    distance_error_sum += distance_error;
    radius_error_sum += std::abs(p.ball.distance_from_radius_cm - distance_cm) / distance_cm * 100.0;
    heading_error_sum += heading_error;
    distance_error_max = std::max(distance_error_max, distance_error);
    heading_error_max = std::max(heading_error_max, heading_error);
  }
  const double n = static_cast<double>(std::max<std::uint64_t>(seen, 1));
  state.counters["dist_err_pct"] = distance_error_sum / n;
  state.counters["dist_err_pct_max"] = distance_error_max;
  state.counters["radius_err_pct"] = radius_error_sum / n;
  state.counters["head_err_deg"] = heading_error_sum / n;
  state.counters["head_err_deg_max"] = heading_error_max;
  state.counters["seen_pct"] =
      100.0 * static_cast<double>(seen) / static_cast<double>(std::max<std::uint64_t>(frames, 1));
}

BENCHMARK(ball_accuracy)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Arg(150)
    ->Arg(250)
    ->Arg(400)
    ->Iterations(300)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
