#include <fourlegs/experiments/dodge.hpp>
#include <fourlegs/experiments/sim_team.hpp>

#include <fourlegs/league/field.hpp>
#include <fourlegs/world_sim/camera.hpp>

#include <random>
#include <string>

namespace fourlegs::experiments {

namespace {

constexpr int kAttacker = 1;  // blue 2
constexpr int kObstacle = 5;  // red 2
constexpr double kBallYCm = 400.0;
constexpr double kAttackerBehindBallCm = 25.0;
constexpr double kAttackerSideSpreadCm = 10.0;

struct DodgeThesisRow {
  double distance_cm;
  int success, dodge_failed, trigger_failed;  // Table 4.3
};
constexpr DodgeThesisRow kDodgeThesis[] = {{40, 32, 8, 14}, {50, 38, 10, 5}};

}  // namespace

DodgeOutcome dodge_run(std::uint32_t seed, double ball_to_obstacle_cm, const world_sim::RealityGap& gap) {
  SimTeam team(seed, {kAttacker}, player::BehaviourKind::Thesis, player::BehaviourKind::Baseline, {kObstacle}, gap);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> side(-kAttackerSideSpreadCm, kAttackerSideSpreadCm);
  const double x = league::kFieldCentre.x_cm + side(rng);
  team.place_robot(kAttacker, {x, kBallYCm - kAttackerBehindBallCm, 90.0});
  team.place_ball({x, kBallYCm});
  const league::Pose obstacle{league::kFieldCentre.x_cm,
                              kBallYCm + ball_to_obstacle_cm + world_sim::kRobotBodyLengthCm / 2.0, 270.0};
  team.place_robot(kObstacle, obstacle);
  bool grabbed = false;
  bool passed = false;
  const player::Player& attacker = team.robot(kAttacker).stack->player();
  for (int frame = 0; frame < kDodgeRunFrames && !passed; ++frame) {
    team.step();
    grabbed = grabbed || team.sim().physics().ball_holder() == kAttacker;
    const league::Pose now = team.pose_world(kObstacle);
    const bool stood = league::distance_cm({now.x_cm, now.y_cm}, {obstacle.x_cm, obstacle.y_cm}) < kShovedCm;
    passed = grabbed && stood && team.ball_world().y_cm > obstacle.y_cm;
  }
  const bool dodged = attacker.dodges() > 0;
  if (!grabbed) return DodgeOutcome::NoGrab;
  if (passed) return dodged ? DodgeOutcome::Success : DodgeOutcome::PassedWithoutDodge;
  return dodged ? DodgeOutcome::DodgeFailed : DodgeOutcome::TriggerFailed;
}

ExperimentResult run_dodge(const ExperimentOptions& options) {
  const int runs = options.runs > 0 ? options.runs : 50;
  ExperimentResult result;
  result.name = "dodge";
  result.title = "4.4.2 dodging a stationary robot (Table 4.3)";
  result.x_label = "ball to obstacle (cm)";
  result.outcomes = {"success", "dodge failed", "trigger failed", "passed without dodge", "no grab"};
  result.thesis_outcomes = {"success", "dodge failed", "trigger failed"};
  result.runs_per_condition = runs;
  result.seed = options.seed;
  RunCounter counter(options, static_cast<int>(std::size(kDodgeThesis)) * runs);
  for (const DodgeThesisRow& thesis : kDodgeThesis) {
    ConditionRow row;
    row.variant = "dodge";
    row.x = thesis.distance_cm;
    row.condition = std::to_string(static_cast<int>(thesis.distance_cm)) + " cm";
    row.counts.assign(result.outcomes.size(), 0);
    row.thesis_counts = {thesis.success, thesis.dodge_failed, thesis.trigger_failed};
    counter.count(row, runs, [&](std::uint32_t seed) {
      return static_cast<std::size_t>(dodge_run(seed, thesis.distance_cm, options.gap));
    });
    result.rows.push_back(std::move(row));
  }
  const double near = result.rows[0].success_rate();
  const double far = result.rows[1].success_rate();
  const auto within = [](double rate) { return rate >= 0.4 && rate <= 0.9; };
  result.checks = {
      {"the dodge works better with the ball 50 cm from the robot than 40 cm (Table 4.3)", far > near, true},
      {"at 40 cm between 40 % and 90 % (Table 4.3: 59.3 %)", within(near), false},
      {"at 50 cm between 40 % and 90 % (Table 4.3: 71.7 %)", within(far), false},
  };
  return result;
}

}  // namespace fourlegs::experiments
