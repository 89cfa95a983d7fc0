#include <fourlegs/experiments/attacker.hpp>
#include <fourlegs/experiments/sim_team.hpp>

#include <fourlegs/ers7/body.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace fourlegs::experiments {

namespace {

constexpr int kLoneAttacker = 1;  // blue 2
constexpr int kLabGoalie = 4;     // red 1
// Out of reach again: this much beyond GRAB_DIST, so a ball at the edge of the reach does not
// count as many hesitations.
constexpr double kReachHysteresisCm = 10.0;

// The throw-in points of the attacker's half (reference-facts), world = blue's team frame.
constexpr std::array<league::Point, 4> kThrowInPoints{{
    {40.0, league::kFieldLengthCm / 2.0},
    {league::kFieldWidthCm - 40.0, league::kFieldLengthCm / 2.0},
    {40.0, league::kFieldLengthCm - 100.0},
    {league::kFieldWidthCm - 40.0, league::kFieldLengthCm - 100.0},
}};
constexpr league::Point kStartPoint{league::kFieldCentre.x_cm, league::kFieldCentre.y_cm + kStartPointAheadCm};

struct AttackerThesisTable {
  bool with_goalie;
  int samples, goals, success, failed, hesitated;  // Tables 6.1 and 6.2, summed over their samples
};
constexpr AttackerThesisTable kAttackerThesis[] = {
    {true, 5, 5 + 0 + 7 + 3 + 6, 12 + 12 + 13 + 17 + 16, 1 + 3 + 1 + 5 + 0, 1 + 4 + 1 + 2 + 1},
    {false, 3, 9 + 10 + 6, 13 + 12 + 12, 1 + 4 + 3, 2 + 2 + 1},
};
// Table 3.1 (the attacker's grabs without a goalie, 7 samples): 91 successes, 18 failures, 13
// hesitations, 74.6 %.
constexpr int kTable31Success = 91;
constexpr int kTable31Attempts = 91 + 18 + 13;

league::Point closer_throw_in_point(league::Point exit) {
  league::Point best = kThrowInPoints.front();
  double best_cm = std::numeric_limits<double>::infinity();
  for (const league::Point& point : kThrowInPoints) {
    const double d = league::distance_cm(point, exit);
    if (d < best_cm) {
      best_cm = d;
      best = point;
    }
  }
  return best;
}

bool scored(league::Point ball) {
  return ball.y_cm >= league::kFieldLengthCm + league::kBallWhollyOverLineCm && ball.x_cm > league::kLeftPostXCm &&
         ball.x_cm < league::kRightPostXCm;
}

bool out_of_the_half(league::Point ball) {
  const double over = league::kBallWhollyOverLineCm;
  return ball.x_cm < -over || ball.x_cm > league::kFieldWidthCm + over || ball.y_cm > league::kFieldLengthCm + over ||
         ball.y_cm < league::kFieldLengthCm / 2.0 - over;
}

// The ball seen from the attacker's grab origin (ers7/body.hpp): its distance, when in front.
double reach_distance_cm(const league::Pose& robot, league::Point ball) {
  const league::Point local = league::global_to_local(robot, ball);
  const double forward_cm = local.y_cm - ers7::kGrabOriginForwardCm;
  if (forward_cm < 0.0) return std::numeric_limits<double>::infinity();
  return std::hypot(local.x_cm, forward_cm);
}

}  // namespace

AttackerRunCounts attacker_run(std::uint32_t seed, bool with_goalie, const world_sim::RealityGap& gap) {
  std::vector<int> slots{kLoneAttacker};
  if (with_goalie) slots.push_back(kLabGoalie);
  SimTeam team(seed, slots, player::BehaviourKind::Thesis, player::BehaviourKind::Thesis, {}, gap);
  team.place_robot(kLoneAttacker, {kStartPoint.x_cm, league::kFieldLengthCm / 2.0 - 20.0, 90.0});
  if (with_goalie) team.place_robot(kLabGoalie, {league::TARGET_GOAL_X, league::kFieldLengthCm - 30.0, 270.0});
  team.place_ball(kStartPoint);
  const player::Player& attacker = team.robot(kLoneAttacker).stack->player();

  AttackerRunCounts counts;
  std::uint64_t attempts_before = 0;
  int in_reach_frames = 0;  // frames of the current time in reach without a grab motion
  bool in_reach = false;
  for (int frame = 0; frame < kAttackerRunFrames; ++frame) {
    team.step();
    const league::Point ball = team.ball_world();
    if (scored(ball)) {
      ++counts.goals;
      team.place_ball(kStartPoint);
      in_reach = false;
    } else if (out_of_the_half(ball)) {
      ++counts.balls_out;
      team.place_ball(closer_throw_in_point(ball));
      in_reach = false;
    }
    const bool going_for_grab = attacker.activity().rfind("attacker: GRAB_DRIBBLE", 0) == 0;
    const bool grab_started = attacker.grab_attempts() > attempts_before;
    attempts_before = attacker.grab_attempts();
    const double reach_cm = reach_distance_cm(team.pose_world(kLoneAttacker), team.ball_world());
    if (grab_started || team.sim().physics().ball_holder().has_value()) {
      in_reach = false;
      in_reach_frames = 0;
      continue;
    }
    if (going_for_grab && reach_cm <= ers7::GRAB_DIST) {
      in_reach = true;
      ++in_reach_frames;
    } else if (in_reach && reach_cm > ers7::GRAB_DIST + kReachHysteresisCm) {
      if (in_reach_frames >= kHesitationFrames) ++counts.grab_hesitated;
      in_reach = false;
      in_reach_frames = 0;
    }
  }
  counts.grab_success = static_cast<int>(attacker.grabs());
  counts.grab_failed = static_cast<int>(attacker.grab_attempts() - attacker.grabs());
  return counts;
}

ExperimentResult run_attacker(const ExperimentOptions& options) {
  const int runs = options.runs > 0 ? options.runs : 10;
  ExperimentResult result;
  result.name = "attacker-3min";
  result.title = "6.6.1 one attacker for 3 minutes (Tables 6.1, 6.2 and 3.1)";
  result.x_label = "goalie in front of the target goal";
  result.outcomes = {"grab success", "grab failed", "grab hesitated"};
  result.thesis_outcomes = result.outcomes;
  result.figures = {"goals per run"};
  result.runs_per_condition = runs;
  result.seed = options.seed;
  RunCounter counter(options, static_cast<int>(std::size(kAttackerThesis)) * runs);
  for (const AttackerThesisTable& thesis : kAttackerThesis) {
    ConditionRow row;
    row.variant = "grab success";  // the plot's line: goals per run are a figure of the table
    row.x = thesis.with_goalie ? 1.0 : 2.0;
    row.condition = thesis.with_goalie ? "with goalie (6.1)" : "without goalie (6.2)";
    row.counts.assign(result.outcomes.size(), 0);
    row.thesis_counts = {thesis.success, thesis.failed, thesis.hesitated};
    row.thesis_figures = {static_cast<double>(thesis.goals) / thesis.samples};
    int goals = 0;
    counter.each(runs, [&](std::uint32_t seed) {
      const AttackerRunCounts run = attacker_run(seed, thesis.with_goalie, options.gap);
      goals += run.goals;
      row.counts[0] += run.grab_success;
      row.counts[1] += run.grab_failed;
      row.counts[2] += run.grab_hesitated;
    });
    row.figures = {static_cast<double>(goals) / runs};
    result.rows.push_back(std::move(row));
  }
  const ConditionRow& with = result.rows[0];
  const ConditionRow& without = result.rows[1];
  const int attempts = with.runs() + without.runs();
  const double grab_rate = attempts > 0 ? static_cast<double>(with.counts[0] + without.counts[0]) / attempts : 0.0;
  char table31[160];
  std::snprintf(table31, sizeof table31,
                "grab success between 60 %% and 90 %% over both (ours %.1f %%; Table 3.1: %.1f %%)", 100.0 * grab_rate,
                100.0 * kTable31Success / kTable31Attempts);
  result.checks = {
      {"fewer goals with a goalie than without (Table 6.1 against 6.2)", with.figures[0] < without.figures[0], true},
      {table31, grab_rate >= 0.6 && grab_rate <= 0.9, false},
  };
  return result;
}

}  // namespace fourlegs::experiments
