// physics_bench: one vision frame of the physics core with all eight robots walking and
// turning (cameras excluded). Target: well under 2 ms per frame.
//
//   build/bin/physics_bench

#include <fourlegs/league/angles.hpp>
#include <fourlegs/world_sim/physics.hpp>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace fourlegs::world_sim;

void BM_FrameEightRobotsWalking(benchmark::State& state) {
  Physics physics(1);
  int frame = 0;
  for (auto _ : state) {
    for (int slot = 0; slot < kRobotSlots; ++slot) {
      const double phase = 0.02 * frame + slot;
      WalkRequest walk;
      walk.forward = 40 * std::sin(phase);
      walk.left = 10 * std::cos(phase);
      walk.turn_ccw = 60 * std::sin(0.5 * phase);
      walk.cmd_type = "sss";
      physics.set_walk(slot, walk);
      physics.set_head(slot, {-30 * std::sin(phase), 60 * std::cos(phase), 0, 0});
    }
    physics.step_frame();
    benchmark::DoNotOptimize(physics.robot(0));
    ++frame;
  }
  state.SetLabel("1 frame = " + std::to_string(kSubstepsPerFrame) + " ODE steps");
}
BENCHMARK(BM_FrameEightRobotsWalking)->Unit(benchmark::kMicrosecond);

// The worst case for contacts: all eight walk at the ball from kick-off and meet in a scrum.
void BM_FrameScrum(benchmark::State& state) {
  Physics physics(2);
  int frame = 0;
  for (auto _ : state) {
    if (frame % 300 == 0) physics.reset_kickoff(fourlegs::league::Team::Blue);
    const Eigen::Vector3d ball = physics.ball_position_cm();
    for (int slot = 0; slot < kRobotSlots; ++slot) {
      const RobotState robot = physics.robot(slot);
      const double heading_to_ball_deg =
          fourlegs::league::rad_to_deg(std::atan2(ball.y() - robot.pose.y_cm, ball.x() - robot.pose.x_cm));
      WalkRequest walk;
      walk.forward = 40;
      walk.turn_ccw = 3 * fourlegs::league::normaliseAngle_180(heading_to_ball_deg - robot.pose.heading_deg);
      walk.cmd_type = "sss";
      physics.set_walk(slot, walk);
    }
    physics.step_frame();
    benchmark::DoNotOptimize(physics.contacts());
    ++frame;
  }
}
BENCHMARK(BM_FrameScrum)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
