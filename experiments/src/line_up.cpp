#include <fourlegs/experiments/line_up.hpp>
#include <fourlegs/experiments/sim_team.hpp>

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>

#include <cmath>
#include <optional>
#include <random>
#include <string>

namespace fourlegs::experiments {

namespace {

constexpr int kLineUpAttacker = 1;  // blue 2
constexpr int kMouthRobot = 4;      // red 1
// A shot's ball at rest: slower than this.
constexpr double kBallAtRestCmS = 3.0;

struct LineUpThesisRow {
  skill::LineUp line_up;
  int success, missed_left, missed_centre, missed_right, turned_less, turned_far;  // Tables 4.1, 4.2
};
constexpr LineUpThesisRow kLineUpThesis[] = {
    {skill::LineUp::TurnOnly, 14, 9, 10, 6, 0, 15},
    {skill::LineUp::Dribble, 29, 4, 12, 0, 9, 0},
};

// Where a shot went, from the ball's place where it crossed the goal line or came to rest: left
// is the attacker's left as it faces the target goal (smaller x).
LineUpOutcome shot_outcome(league::Point ball) {
  const bool over_line = ball.y_cm >= league::kFieldLengthCm + league::kBallWhollyOverLineCm;
  const bool between_posts = ball.x_cm > league::kLeftPostXCm && ball.x_cm < league::kRightPostXCm;
  if (over_line && between_posts) return LineUpOutcome::Success;
  if (ball.x_cm <= league::kLeftPostXCm) return LineUpOutcome::MissedLeft;
  if (ball.x_cm >= league::kRightPostXCm) return LineUpOutcome::MissedRight;
  return LineUpOutcome::MissedCentre;
}

double heading_to_goal_deg(const league::Pose& pose) {
  return league::relative_heading_deg(pose, {league::TARGET_GOAL_X, league::TARGET_GOAL_Y});
}

}  // namespace

LineUpOutcome line_up_run(std::uint32_t seed, skill::LineUp line_up, const world_sim::RealityGap& gap) {
  player::BehaviourOptions options;
  options.dribble.line_up = line_up;
  SimTeam team(seed, {kLineUpAttacker}, player::BehaviourKind::Thesis, player::BehaviourKind::Baseline, {kMouthRobot},
               gap, options);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> side(-kBallSideSpreadCm, kBallSideSpreadCm);
  std::uniform_real_distribution<double> spread(-kAttackerSpreadDeg, kAttackerSpreadDeg);
  team.place_robot(kMouthRobot, {league::TARGET_GOAL_X, league::kFieldLengthCm - kKeeperInFrontOfLineCm, 270.0});
  const league::Point ball{league::kFieldCentre.x_cm + side(rng),
                           league::kFieldLengthCm - league::kGoalBoxDepthCm - kBallOutsideBoxCm};
  team.place_ball(ball);
  const double from_ball_deg = 270.0 + spread(rng);
  const double from_ball_rad = league::deg_to_rad(from_ball_deg);
  team.place_robot(kLineUpAttacker, {ball.x_cm + kAttackerFromBallCm * std::cos(from_ball_rad),
                                     ball.y_cm + kAttackerFromBallCm * std::sin(from_ball_rad),
                                     league::normaliseAngle_0_360(from_ball_deg + 180.0)});

  std::optional<int> grab_frame;
  double turn_needed_deg = 0.0;  // the goal's heading from the attacker when it grabbed
  std::optional<int> shot_frame;
  bool released = false;
  double release_heading_deg = 0.0;
  bool kicked = false;
  for (int frame = 0; frame < kNoGrabFrames || grab_frame; ++frame) {
    ers7::Kick kick = ers7::Kick::None;
    team.step([&](const SimRobot& robot) {
      if (robot.slot == kLineUpAttacker) kick = robot.last_output.command.kick;
    });
    const auto holder = team.sim().physics().ball_holder();
    const league::Pose pose = team.pose_world(kLineUpAttacker);
    if (!grab_frame) {
      if (holder == kLineUpAttacker) {
        grab_frame = frame;
        turn_needed_deg = heading_to_goal_deg(pose);
      }
      continue;
    }
    if (!kicked && kick != ers7::Kick::None) {
      kicked = true;
      if (kick == ers7::Kick::Release) {
        released = true;
        release_heading_deg = heading_to_goal_deg(pose);
      } else {
        shot_frame = frame;
      }
    }
    if (released) {
      return release_heading_deg * turn_needed_deg > 0.0 ? LineUpOutcome::TurnedLess : LineUpOutcome::TurnedFar;
    }
    if (!kicked && holder != kLineUpAttacker) return LineUpOutcome::Lost;
    if (!shot_frame) continue;
    const league::Point now = team.ball_world();
    const bool free = holder != kLineUpAttacker;
    const bool at_rest = free && team.sim().physics().ball_velocity_cm_s().head<2>().norm() < kBallAtRestCmS;
    const bool over_line = now.y_cm >= league::kFieldLengthCm + league::kBallWhollyOverLineCm;
    if (over_line || at_rest || frame - *shot_frame > kShotFollowFrames) return shot_outcome(now);
  }
  return LineUpOutcome::NoGrab;
}

ExperimentResult run_line_up(const ExperimentOptions& options) {
  const int runs = options.runs > 0 ? options.runs : 54;
  ExperimentResult result;
  result.name = "line-up";
  result.title = "4.4.1 lining up with the best gap (Tables 4.1 and 4.2)";
  result.x_label = "how the attacker lines up";
  result.outcomes = {"success",     "missed left", "missed centre", "missed right",
                     "turned less", "turned far",  "lost",          "no grab"};
  result.thesis_outcomes = {"success", "missed left", "missed centre", "missed right", "turned less", "turned far"};
  result.runs_per_condition = runs;
  result.seed = options.seed;
  RunCounter counter(options, static_cast<int>(std::size(kLineUpThesis)) * runs);
  for (const LineUpThesisRow& thesis : kLineUpThesis) {
    ConditionRow row;
    row.variant = "line-up";
    const bool turn_only = thesis.line_up == skill::LineUp::TurnOnly;
    row.x = turn_only ? 1.0 : 2.0;
    row.condition = std::string(skill::line_up_name(thesis.line_up)) + (turn_only ? " (4.1)" : " (4.2)");
    row.counts.assign(result.outcomes.size(), 0);
    row.thesis_counts = {thesis.success,      thesis.missed_left, thesis.missed_centre,
                         thesis.missed_right, thesis.turned_less, thesis.turned_far};
    counter.count(row, runs, [&](std::uint32_t seed) {
      return static_cast<std::size_t>(line_up_run(seed, thesis.line_up, options.gap));
    });
    result.rows.push_back(std::move(row));
  }
  const double turn_only = result.rows[0].success_rate();
  const double dribble = result.rows[1].success_rate();
  const auto within = [](double rate) { return rate >= 0.15 && rate <= 0.75; };
  result.checks = {
      {"lining up by dribbling scores more often than by turning only (Table 4.2 against 4.1)", dribble > turn_only,
       true},
      {"turning only between 15 % and 75 % (Table 4.1: 25.9 %)", within(turn_only), false},
      {"dribbling between 15 % and 75 % (Table 4.2: 53.7 %)", within(dribble), false},
  };
  return result;
}

}  // namespace fourlegs::experiments
