#include <fourlegs/experiments/sim_team.hpp>
#include <fourlegs/experiments/spin_tracking.hpp>

#include <fourlegs/actuation/actuator.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/game_phase.hpp>
#include <fourlegs/localisation/world_model_builder.hpp>
#include <fourlegs/perception/vision_pipeline.hpp>
#include <fourlegs/skill/ball_tracking.hpp>
#include <fourlegs/world_sim/simulation.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace fourlegs::experiments {

namespace {

constexpr int kSlot = 1;  // blue 2
// 2.4.1: "280cm is a rough estimate of the distance limit which the robot can visually detect
// the ball ... the robot could not detect the ball at all while it was spinning around": a row of
// ours without a thesis table.
constexpr double kDetectionLimitCm = 280.0;

struct SpinThesisRow {
  double distance_cm;
  int without_success, without_failed;  // Table 2.2 (not measured beyond 130 cm: -1)
  int with_success, with_failed;        // Table 2.3
};
constexpr SpinThesisRow kSpinThesis[] = {
    {50, 28, 0, 50, 1},
    {80, 41, 13, 31, 0},
    {130, 11, 56, 50, 1},
    {180, -1, -1, 55, 4},
    {230, -1, -1, 52, 21},
    {250, -1, -1, 38, 29},
    {kDetectionLimitCm, -1, -1, -1, -1},
};

}  // namespace

SpinOutcome spin_and_track(std::uint32_t seed, double ball_distance_cm, bool heading_clip,
                           const perception::ColourTable& colour_table, const world_sim::RealityGap& gap) {
  world_sim::Simulation sim(seed, {kSlot}, gap);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> bearing(180.0 - kBallBehindSpreadDeg, 180.0 + kBallBehindSpreadDeg);
  const league::Pose start{league::kFieldCentre.x_cm, league::kFieldCentre.y_cm, 90.0};
  world_sim::ControlRequest place;
  place.kind = world_sim::ControlRequest::Kind::PlaceRobot;
  place.slot = kSlot;
  place.place = start;
  sim.control(place);
  const double ball_rad = league::deg_to_rad(start.heading_deg + bearing(rng));
  place.kind = world_sim::ControlRequest::Kind::PlaceBall;
  place.place = {start.x_cm + ball_distance_cm * std::cos(ball_rad), start.y_cm + ball_distance_cm * std::sin(ball_rad),
                 0.0};
  sim.control(place);

  perception::VisionPipeline vision(colour_table, league::Team::Blue);
  localisation::WorldModelBuilder world(league::Team::Blue, league::player_of_slot(kSlot));
  world.reset_pose(start);
  skill::BallTracker tracker;
  actuation::Actuator actuator;
  localisation::GameInfo game;
  game.heard = true;
  game.state = static_cast<int>(league::GamePhase::Playing);
  tracker.set_action_hint(skill::ActionHint::Spin, 1);
  skill::TrackOptions options;
  options.heading_clip = heading_clip;
  std::vector<std::uint8_t> image;
  int first_seen_frame = 0;
  int lost_in_a_row = 0;
  for (int frame = 1; frame <= kSearchFrames + kTrackFrames; ++frame) {
    sim.render_camera(kSlot, image);
    const world_sim::RobotState state = sim.robot(kSlot);
    const auto percepts =
        vision.process(image, ers7::kImageWidth, ers7::kImageHeight, state.head, static_cast<std::uint64_t>(frame));
    game.last_heard_frame = static_cast<std::uint64_t>(frame);
    const auto& model = world.update(percepts, body_of(state), {}, game);
    if (first_seen_frame == 0 && model.ball.visible) first_seen_frame = frame;
    if (first_seen_frame == 0 && frame > kSearchFrames) return SpinOutcome::Unseen;
    tracker.perform_track_and_find_ball(model, actuator, options);
    if (first_seen_frame > 0) {
      lost_in_a_row = model.ball.visible ? 0 : lost_in_a_row + 1;
      if (lost_in_a_row > skill::LAST_VISUAL) return SpinOutcome::Lost;
      const auto ball = sim.physics().ball_position_cm();
      const double truth_heading_deg = league::relative_heading_deg(state.pose, {ball.x(), ball.y()});
      if (model.ball.visible && std::abs(truth_heading_deg) < kFacingDeg) return SpinOutcome::Success;
      if (frame - first_seen_frame > kTrackFrames) return SpinOutcome::Slow;
      actuator.walk(actuation::WalkCommand::turn(model.ball.heading_deg));
    }
    const auto out = actuator.end_frame();
    sim.command(kSlot, to_sim(out));
    sim.step();
  }
  return first_seen_frame == 0 ? SpinOutcome::Unseen : SpinOutcome::Slow;
}

ExperimentResult run_spin_tracking(const ExperimentOptions& options) {
  const int runs = options.runs > 0 ? options.runs : 50;
  const auto table = perception::ColourTable::load(perception::default_colour_table_path());
  ExperimentResult result;
  result.name = "spin-tracking";
  result.title = "2.4.1 tracking the ball when turning (Tables 2.2 and 2.3)";
  result.x_label = "ball distance (cm)";
  result.outcomes = {"success", "lost", "slow", "unseen"};
  result.thesis_outcomes = {"success", "failed"};
  result.runs_per_condition = runs;
  result.seed = options.seed;
  RunCounter counter(options, 2 * static_cast<int>(std::size(kSpinThesis)) * runs);
  for (const bool clip : {false, true}) {
    for (const SpinThesisRow& thesis : kSpinThesis) {
      ConditionRow row;
      row.variant = clip ? "with clip" : "without clip";
      row.x = thesis.distance_cm;
      row.condition = std::to_string(static_cast<int>(thesis.distance_cm)) + " cm";
      row.counts.assign(result.outcomes.size(), 0);
      const int success = clip ? thesis.with_success : thesis.without_success;
      const int failed = clip ? thesis.with_failed : thesis.without_failed;
      if (success >= 0) row.thesis_counts = {success, failed};
      counter.count(row, runs, [&](std::uint32_t seed) {
        return static_cast<std::size_t>(spin_and_track(seed, thesis.distance_cm, clip, table, options.gap));
      });
      result.rows.push_back(std::move(row));
    }
  }
  const auto row_of = [&](bool clip, double distance_cm) -> const ConditionRow& {
    for (const ConditionRow& row : result.rows) {
      if (row.x == distance_cm && (row.variant == "with clip") == clip) return row;
    }
    return result.rows.front();
  };
  const auto rate = [&](bool clip, double distance_cm) { return row_of(clip, distance_cm).success_rate(); };
  const ConditionRow& limit = row_of(true, kDetectionLimitCm);
  const double unseen_at_limit =
      static_cast<double>(limit.counts[static_cast<std::size_t>(SpinOutcome::Unseen)]) / std::max(1, limit.runs());
  result.checks = {
      {"the clip tracks better at 130 cm (Table 2.3 against 2.2)", rate(true, 130) > rate(false, 130), true},
      {"with the clip, tracking falls from 130 to 250 cm", rate(true, 250) < rate(true, 130), true},
      {"without the clip, at most 50 % at 130 cm (Table 2.2: 16.4 %)", rate(false, 130) <= 0.5, false},
      {"with the clip, at least 85 % at 130 cm (Table 2.3: 98.0 %)", rate(true, 130) >= 0.85, false},
      {"with the clip, at most 75 % at 250 cm (Table 2.3: 56.7 %)", rate(true, 250) <= 0.75, false},
      {"at 280 cm the spinning robot does not see the ball in most runs (2.4.1: not at all)", unseen_at_limit >= 0.5,
       false},
  };
  return result;
}

}  // namespace fourlegs::experiments
