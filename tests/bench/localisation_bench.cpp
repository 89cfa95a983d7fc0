// The cost of one world-model frame: WorldModelBuilder::update with the percepts of a typical
// frame (two beacons, a goal, the ball and a few obstacle points), the robot walking and its
// head scanning. Budget (issue 5): vision and localisation together at most 0.5 ms median,
// localisation aiming at 0.1 ms.

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/localisation/world_model_builder.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace fourlegs;

// One lap (720 frames, so the loop closes) of a robot walking a circle with the landmarks it would see: two
// beacons and the target goal in view, the ball ahead, three obstacle points, and the points of the
// painted lines within 150 cm in its 57-degree view (every 5 cm along a line, as the vision's scans
// give them; localisation uses 12 of them).
std::vector<perception::Percepts> typical_frames(int count) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  const auto beacons = league::beacons_in_team_frame(league::Team::Blue);
  std::vector<perception::Percepts> frames;
  league::Pose truth{181.5 + 137.0, 271.0, 90.0};
  for (int i = 0; i < count; ++i) {
    truth = localisation::apply_odometry(truth, {1.2, 0.0, 0.5});
    perception::Percepts p;
    p.frame = static_cast<std::uint64_t>(i + 1);
    p.image_valid = true;
    p.green_feature_count = 50;
    for (int b : {2, 3}) {
      const league::Point at = beacons[static_cast<std::size_t>(b)].position;
      perception::BeaconPercept beacon;
      beacon.beacon_index = b;
      beacon.distance_cm = league::distance_cm({truth.x_cm, truth.y_cm}, at) * (1.0 + 0.05 * noise(rng));
      beacon.heading_deg = league::relative_heading_deg(truth, at) + 2.0 * noise(rng);
      p.beacons.push_back(beacon);
    }
    perception::GoalPercept& goal = p.yellow_goal;
    goal.seen = true;
    goal.colour = perception::GoalColour::Yellow;
    goal.left_post_visible = goal.right_post_visible = true;
    goal.left_edge_heading_deg = league::relative_heading_deg(truth, {league::kLeftPostXCm, league::kFieldLengthCm});
    goal.right_edge_heading_deg = league::relative_heading_deg(truth, {league::kRightPostXCm, league::kFieldLengthCm});
    goal.centre_heading_deg = (goal.left_edge_heading_deg + goal.right_edge_heading_deg) / 2.0;
    goal.distance_cm = league::distance_cm({truth.x_cm, truth.y_cm}, {league::TARGET_GOAL_X, league::TARGET_GOAL_Y});
    p.ball.seen = true;
    p.ball.local = {5.0 * noise(rng), 80.0 + 3.0 * noise(rng)};
    p.ball.distance_cm = std::hypot(p.ball.local.x_cm, p.ball.local.y_cm);
    p.ball.heading_deg = league::local_heading_deg(p.ball.local);
    for (double x : {-20.0, 0.0, 20.0}) p.obstacles.push_back({{x, 60.0}, false, true});
    for (const league::LineSegment& line : league::kFieldLines) {
      const double length = league::distance_cm(line.from, line.to);
      for (double along = 0.0; along <= length; along += 5.0) {
        const double t = along / length;
        const league::Point painted{line.from.x_cm + t * (line.to.x_cm - line.from.x_cm),
                                    line.from.y_cm + t * (line.to.y_cm - line.from.y_cm)};
        const league::Point local = league::global_to_local(truth, painted);
        const double distance = std::hypot(local.x_cm, local.y_cm);
        if (distance < 20.0 || distance > 150.0 || std::abs(league::local_heading_deg(local)) > 28.0) continue;
        const double scale = 1.0 + 0.03 * noise(rng);
        p.field_line_points.push_back({{local.x_cm * scale, local.y_cm * scale}});
      }
    }
    frames.push_back(p);
  }
  return frames;
}

// state.range(0) = 1: the robot is told it stands elsewhere every 30 frames, so the filter runs
// with its full set of hypotheses, seeding and re-seeding: the worst case.
void BM_WorldModelUpdate(benchmark::State& state) {
  const bool keep_moving_it = state.range(0) != 0;
  const std::vector<perception::Percepts> frames = typical_frames(720);
  localisation::WorldModelBuilder builder(league::Team::Blue, 2);
  builder.reset_pose({181.5 + 137.0, 271.0, 90.0});
  localisation::BodySensors body;
  body.odometry_forward_cm = 1.2;
  body.odometry_turn_ccw_deg = 0.5;
  std::vector<localisation::TeammateReport> reports;
  localisation::TeammateReport mate;
  mate.player = 3;
  mate.ball_valid = true;
  mate.ball = {150.0, 300.0};
  mate.ball_variance_cm2 = 100.0;
  localisation::GameInfo game;
  std::uint64_t frame = 0;
  std::size_t index = 0;
  double hypotheses = 0.0;
  for (auto _ : state) {
    perception::Percepts p = frames[index];
    p.frame = ++frame;
    // A team message every 5 frames, as the 2005 robots sent them.
    reports.clear();
    if (frame % 5 == 0) {
      mate.received_frame = frame;
      reports.push_back(mate);
    }
    if (keep_moving_it && frame % 30 == 0) builder.reset_pose({60.0, 100.0, 300.0});
    const localisation::WorldModel& model = builder.update(p, body, reports, game);
    benchmark::DoNotOptimize(model.self.pose.x_cm);
    hypotheses += model.self.hypotheses;
    index = (index + 1) % frames.size();
  }
  state.counters["hypotheses"] = benchmark::Counter(hypotheses, benchmark::Counter::kAvgIterations);
  state.counters["reseeds"] = static_cast<double>(builder.model().self.reseeds);
}
BENCHMARK(BM_WorldModelUpdate)->ArgName("reseeding")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
