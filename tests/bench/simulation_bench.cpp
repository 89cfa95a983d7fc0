// One simulator frame as world_sim runs it: ball handling and physics for 8 robots, plus the
// 8 camera images. Targets (issue 3): under 2 ms per frame, under 0.2 ms per image, one core.
//
//   build/bin/simulation_bench

#include <fourlegs/world_sim/simulation.hpp>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace fourlegs::world_sim;

void BM_FrameWithEightCameras(benchmark::State& state) {
  const std::vector<int> slots{0, 1, 2, 3, 4, 5, 6, 7};
  Simulation sim(1, slots);
  std::vector<uint8_t> image;
  int frame = 0;
  for (auto _ : state) {
    for (int slot : slots) {
      RobotCommand command;
      command.walk.forward = 30;
      command.walk.turn_ccw = 30 * std::sin(frame * 0.05 + slot);
      command.head.pan_deg = 40 * std::sin(frame * 0.1);
      command.head.tilt_deg = -15;
      sim.command(slot, command);
    }
    sim.step();
    for (int slot : slots) {
      sim.render_camera(slot, image);
      benchmark::DoNotOptimize(image.data());
    }
    ++frame;
  }
}
BENCHMARK(BM_FrameWithEightCameras)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
