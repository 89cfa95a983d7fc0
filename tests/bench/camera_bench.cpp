// Camera renderer cost (DESIGN.md: well under a millisecond per image; the target is 0.2 ms on
// one core). One iteration renders the 8 robots' images of a mid-game scene, as the simulator
// does each frame; the counter ns_per_image divides by 8.
//
//   camera_bench --benchmark_counters_tabular=true

#include <fourlegs/world_sim/camera.hpp>

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace fourlegs::world_sim {
namespace {

// Four blue robots defending and attacking, four red ones, the ball near the halfway line.
Scene mid_game_scene() {
  Scene scene;
  scene.ball_cm = {200.0, 300.0, league::kBallRadiusCm};
  const std::array<league::Pose, kRobotSlots> poses{{
      {181.5, 40.0, 90.0},    // blue goalie
      {120.0, 250.0, 60.0},   // blue attackers near the ball
      {230.0, 280.0, 100.0},  //
      {90.0, 150.0, 80.0},    // blue defender
      {181.5, 500.0, 270.0},  // red goalie
      {210.0, 330.0, 250.0},  // red attackers contesting the ball
      {150.0, 360.0, 290.0},  //
      {270.0, 420.0, 260.0},  // red defender
  }};
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    scene.robots[static_cast<std::size_t>(slot)] =
        RobotAppearance{poses[static_cast<std::size_t>(slot)], team_of_slot(slot), true};
  }
  return scene;
}

// Each robot looks at the ball, its camera about 20 cm up and tilted down slightly.
std::array<CameraPose, kRobotSlots> mid_game_cameras(const Scene& scene) {
  std::array<CameraPose, kRobotSlots> cameras;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const league::Pose& body = scene.robots[static_cast<std::size_t>(slot)].pose;
    const double pan_deg = league::relative_heading_deg(body, league::Point{scene.ball_cm.x(), scene.ball_cm.y()});
    cameras[static_cast<std::size_t>(slot)] = camera_pose_from(body, 20.0, pan_deg, -10.0);
  }
  return cameras;
}

void render_mid_game(benchmark::State& state, bool noise) {
  const Scene scene = mid_game_scene();
  const auto cameras = mid_game_cameras(scene);
  CameraRenderer renderer(2005, noise);
  std::vector<std::uint8_t> image;
  for (auto _ : state) {
    for (int slot = 0; slot < kRobotSlots; ++slot) {
      renderer.forget_motion();  // eight robots' cameras, each a still
      renderer.render(cameras[static_cast<std::size_t>(slot)], scene, slot, image);
      benchmark::DoNotOptimize(image.data());
    }
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_image"] = benchmark::Counter(static_cast<double>(state.iterations()) * kRobotSlots,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// One robot's camera spinning at the finding routine's 180 deg/s (6 degrees a frame): every
// image carries the calibrated reality gap's motion blur (reality_gap.hpp), its cost over a
// still image.
void BM_RenderSpinningCamera(benchmark::State& state) {
  const Scene scene = mid_game_scene();
  CameraRenderer renderer(2005, true, calibrated_gap().camera);
  std::vector<std::uint8_t> image;
  double heading_deg = 0.0;
  for (auto _ : state) {
    heading_deg = std::fmod(heading_deg + 6.0, 360.0);
    renderer.render(camera_pose_from({181.5, 271.0, heading_deg}, 20.0, 60.0, -10.0), scene, -1, image);
    benchmark::DoNotOptimize(image.data());
  }
  state.counters["blur_px"] = renderer.last_blur_px().norm();
}

void BM_RenderEightImagesMidGame(benchmark::State& state) { render_mid_game(state, true); }
void BM_RenderEightImagesMidGameNoNoise(benchmark::State& state) { render_mid_game(state, false); }

BENCHMARK(BM_RenderEightImagesMidGame)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RenderSpinningCamera)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RenderEightImagesMidGameNoNoise)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fourlegs::world_sim

BENCHMARK_MAIN();
