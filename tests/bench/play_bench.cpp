// Whole-team play in lock step, without processes: the thesis's team (blue) against an opponent
// (red, the baseline by default) on the simulator (experiments::SimTeam, every robot's full
// stack), under the real referee (experiments::SimReferee: kick-offs, throw-ins, penalties), for
// a few minutes of game time per seed. It measures blue's localisation against the truth as the
// evaluation bench does for full matches (docs/evaluation.md), in seconds rather than minutes a
// game, so a change to the localisation or the behaviour can be tried over many seeds:
//
//   build/bin/play_bench [--seeds 1-8] [--seconds 360] [--red baseline|thesis|strong]
//
// Per seed and in total: blue's median and 95th percentile pose error (cm, unpenalised robots
// while PLAYING), the frames over 1 m, the runs over 1 m longer than 3 s and the longest, the
// score, and blue's penalties by kind. Lock-step play is not a match: no DDS, no wireless delay,
// every frame on time, so its figures are a guide between evaluation_bench runs, not a
// replacement for them.

#include "support/accuracy_harness.hpp"

#include <fourlegs/experiments/sim_referee.hpp>
#include <fourlegs/experiments/sim_team.hpp>
#include <fourlegs/league/penalties.hpp>
#include <fourlegs/world_sim/physics.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace fourlegs;
using fourlegs::testing::percentile;

constexpr double kLostCm = 100.0;
constexpr double kLongLostS = 3.0;
constexpr int kBlueSlots = 4;

struct SeedFigures {
  std::vector<double> errors_cm;
  int frames_over_1m = 0;
  int long_lost_runs = 0;
  double longest_lost_s = 0.0;
  std::array<int, 2> score{};
  std::map<std::string, int> blue_penalties;
};

SeedFigures play(std::uint32_t seed, int frames, player::BehaviourKind red) {
  experiments::SimTeam team(seed, {0, 1, 2, 3, 4, 5, 6, 7}, player::BehaviourKind::Thesis, red);
  game_controller::RulesConfig rules = experiments::scenario_rules();
  rules.auto_advance = true;
  rules.set_s = 1;
  experiments::SimReferee referee(team, rules);
  for (int slot = 0; slot < world_sim::kRobotSlots; ++slot) {
    const league::Team side = slot < kBlueSlots ? league::Team::Blue : league::Team::Red;
    team.place_robot(slot, world_sim::kickoff_pose(side, slot % kBlueSlots + 1, side == league::Team::Blue));
  }
  team.place_ball(league::kFieldCentre);

  SeedFigures figures;
  std::array<std::optional<double>, kBlueSlots> lost_since_s{};
  auto end_run = [&](int slot, double now_s) {
    if (!lost_since_s[static_cast<std::size_t>(slot)]) return;
    const double run_s = now_s - *lost_since_s[static_cast<std::size_t>(slot)];
    figures.longest_lost_s = std::max(figures.longest_lost_s, run_s);
    if (run_s > kLongLostS) ++figures.long_lost_runs;
    lost_since_s[static_cast<std::size_t>(slot)].reset();
  };
  for (int frame = 0; frame < frames; ++frame) {
    team.step();
    referee.judge();
    const auto& status = referee.referee().status();
    const double now_s = frame / 30.0;
    for (int slot = 0; slot < kBlueSlots; ++slot) {
      const bool penalised = status.players[0][static_cast<std::size_t>(slot)].penalty != league::Penalty::None;
      if (penalised || status.phase != game_controller::Phase::Playing) {
        end_run(slot, now_s);
        continue;
      }
      // Blue's team frame is the world frame.
      const league::Pose truth = team.pose_world(slot);
      const league::Pose& believed = team.robot(slot).stack->world_model().self.pose;
      const double error = std::hypot(believed.x_cm - truth.x_cm, believed.y_cm - truth.y_cm);
      figures.errors_cm.push_back(error);
      if (error > kLostCm) {
        ++figures.frames_over_1m;
        if (!lost_since_s[static_cast<std::size_t>(slot)]) lost_since_s[static_cast<std::size_t>(slot)] = now_s;
      } else {
        end_run(slot, now_s);
      }
    }
  }
  for (int slot = 0; slot < kBlueSlots; ++slot) end_run(slot, frames / 30.0);
  const auto& status = referee.referee().status();
  figures.score = {status.score[0], status.score[1]};
  for (const auto& decision : referee.decisions()) {
    if (decision.kind != game_controller::Decision::Penalty || decision.team != 0) continue;
    ++figures.blue_penalties[std::string(league::penalty_name(static_cast<league::Penalty>(decision.penalty)))];
  }
  return figures;
}

std::string penalties_text(const std::map<std::string, int>& penalties) {
  std::string text;
  for (const auto& [name, count] : penalties) text += (text.empty() ? "" : ", ") + name + " " + std::to_string(count);
  return text.empty() ? "none" : text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"play_bench: the thesis's team in lock-step play under the referee, blue's localisation"};
  std::string seeds_text = "1-8";
  double seconds = 360.0;
  std::string red_name = "baseline";
  app.add_option("--seeds", seeds_text, "seeds A-B (or one seed)");
  app.add_option("--seconds", seconds, "game seconds per seed")->check(CLI::Range(10.0, 3600.0));
  app.add_option("--red", red_name, "red's behaviour")->check(CLI::IsMember({"baseline", "thesis", "strong"}));
  CLI11_PARSE(app, argc, argv);

  unsigned first = 0;
  unsigned last = 0;
  char tail = 0;
  const int fields = std::sscanf(seeds_text.c_str(), "%u-%u%c", &first, &last, &tail);
  if (fields == 1) last = first;
  if ((fields != 1 && fields != 2) || first < 1 || last < first) {
    std::fprintf(stderr, "play_bench: --seeds \"%s\" is not A-B or A with 1 <= A <= B\n", seeds_text.c_str());
    return 2;
  }
  const player::BehaviourKind red = red_name == "thesis"   ? player::BehaviourKind::Thesis
                                    : red_name == "strong" ? player::BehaviourKind::Strong
                                                           : player::BehaviourKind::Baseline;
  const int frames = static_cast<int>(seconds * 30.0);

  std::vector<double> all_errors;
  int frames_over_1m = 0;
  int long_lost_runs = 0;
  double longest_lost_s = 0.0;
  std::map<std::string, int> penalties;
  double worst_p95 = 0.0;
  std::printf("seed  score  blue median  p95 cm  frames>1m  runs>1m>3s  longest s  blue penalties\n");
  for (unsigned seed = first; seed <= last; ++seed) {
    const SeedFigures f = play(seed, frames, red);
    const double p95 = percentile(f.errors_cm, 0.95);
    worst_p95 = std::max(worst_p95, p95);
    std::printf("%4u  %2d-%-2d  %11.1f  %6.1f  %9d  %10d  %9.1f  %s\n", seed, f.score[0], f.score[1],
                percentile(f.errors_cm, 0.5), p95, f.frames_over_1m, f.long_lost_runs, f.longest_lost_s,
                penalties_text(f.blue_penalties).c_str());
    std::fflush(stdout);  // one line a seed as it ends, through a pipe too
    all_errors.insert(all_errors.end(), f.errors_cm.begin(), f.errors_cm.end());
    frames_over_1m += f.frames_over_1m;
    long_lost_runs += f.long_lost_runs;
    longest_lost_s = std::max(longest_lost_s, f.longest_lost_s);
    for (const auto& [name, count] : f.blue_penalties) penalties[name] += count;
  }
  std::printf(
      "all   median %.1f cm, p95 %.1f cm (worst seed %.1f), frames over 1 m %d, runs over 1 m longer than 3 s %d "
      "(longest %.1f s); blue penalties: %s\n",
      percentile(all_errors, 0.5), percentile(all_errors, 0.95), worst_p95, frames_over_1m, long_lost_runs,
      longest_lost_s, penalties_text(penalties).c_str());
  return 0;
}
