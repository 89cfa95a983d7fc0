// Perception and localisation accuracy over simulated play (issue 5, "Accuracy benchmark"),
// against the simulator's ground truth, with the per-frame cost of vision + world model.
//
//   build/bin/perception_accuracy_bench [--seconds 120] [--seed 1] [--scripted]
//
// By default the robots play (each runs its whole stack, thesis's team against the baseline);
// --scripted drives them by a scripted walk and head instead and runs vision and the world
// model only, which is the cost figure of those two modules alone.
//
// Targets while playing: median pose error at most 15 cm and 10 degrees; an unoccluded ball
// within 150 cm detected in at least 95 % of frames; fewer than one false ball per minute;
// vision + localisation median at most 0.5 ms a frame. Exit status 1 when a target is missed.

#include "support/accuracy_harness.hpp"

#include <fourlegs/world_sim/types.hpp>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  using namespace fourlegs::testing;
  CLI::App app{"perception_accuracy_bench: vision and localisation against ground truth"};
  double seconds = 120.0;
  unsigned seed = 1;
  app.add_option("--seconds", seconds, "simulated seconds of play")->check(CLI::Range(5.0, 3600.0));
  app.add_option("--seed", seed, "simulation seed");
  bool scripted = false;
  app.add_flag("--scripted", scripted, "scripted walk and head instead of the robots' behaviour");
  std::string trace_csv;
  app.add_option("--trace", trace_csv, "write one CSV row per evaluated robot and frame to this file");
  CLI11_PARSE(app, argc, argv);

  AccuracyOptions options;
  options.seed = seed;
  options.frames = static_cast<int>(seconds * 30.0);
  options.trace_csv = trace_csv;
  AccuracyReport report;
  try {
    report = scripted ? run_accuracy(options) : run_accuracy_in_play(options);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "perception_accuracy_bench: %s\n", error.what());
    return 2;
  }

  const double pose_median = percentile(report.pose_error_cm, 0.5);
  const double pose_p90 = percentile(report.pose_error_cm, 0.9);
  const double heading_median = percentile(report.heading_error_deg, 0.5);
  const double heading_p90 = percentile(report.heading_error_deg, 0.9);
  const double detection_150 = detection_rate(report, 150.0);
  const double false_per_minute = report.false_balls / report.evaluated_minutes;
  const double stack_median_ms = percentile(report.stack_us, 0.5) / 1000.0;

  std::printf("seed %u, %.0f s of %s, %zu robots evaluated (%.1f robot-minutes)\n", seed, seconds,
              scripted ? "scripted walking" : "play", options.evaluated.size(), report.evaluated_minutes);
  std::printf("self pose error: median %.1f cm, p90 %.1f cm; heading median %.1f deg, p90 %.1f deg\n", pose_median,
              pose_p90, heading_median, heading_p90);
  for (const auto& [slot, errors] : report.pose_error_cm_by_slot) {
    std::printf("  slot %d (%s %d): median %.1f cm, p90 %.1f cm\n", slot,
                fourlegs::world_sim::team_of_slot(slot) == 0 ? "blue" : "red",
                fourlegs::world_sim::player_of_slot(slot), percentile(errors, 0.5), percentile(errors, 0.9));
  }
  std::printf("%-12s %10s %10s %9s %14s %14s\n", "ball band", "in view", "detected", "rate", "visual med cm",
              "model med cm");
  double lower = 0.0;
  for (int band = 0; band < kBallBands; ++band) {
    char name[32];
    if (band == kBallBands - 1) {
      std::snprintf(name, sizeof name, "%.0f+", lower);
    } else {
      std::snprintf(name, sizeof name, "%.0f-%.0f", lower, kBallBandUpperCm[band]);
    }
    const int in_view = report.unoccluded_frames[band];
    std::printf("%-12s %10d %10d %8.1f%% %14.1f %14.1f\n", name, in_view, report.detected_frames[band],
                in_view == 0 ? 0.0 : 100.0 * report.detected_frames[band] / in_view,
                percentile(report.visual_ball_error_cm[band], 0.5), percentile(report.model_ball_error_cm[band], 0.5));
    lower = kBallBandUpperCm[band];
  }
  std::printf("false balls: %d (%.2f per robot-minute); dropped images: %llu\n", report.false_balls, false_per_minute,
              static_cast<unsigned long long>(report.dropped_images));
  std::printf("%s per frame: median %.3f ms, p90 %.3f ms, max %.3f ms\n",
              scripted ? "vision + world model" : "whole stack (vision, world model, behaviour)", stack_median_ms,
              percentile(report.stack_us, 0.9) / 1000.0, percentile(report.stack_us, 1.0) / 1000.0);

  bool pass = true;
  auto check = [&](bool ok, const char* what) {
    std::printf("%s %s\n", ok ? "PASS" : "FAIL", what);
    pass = pass && ok;
  };
  check(pose_median <= 15.0, "median pose error <= 15 cm");
  check(heading_median <= 10.0, "median heading error <= 10 deg");
  check(detection_150 >= 0.95, "unoccluded ball within 150 cm detected in >= 95 % of frames");
  check(false_per_minute < 1.0, "fewer than 1 false ball per minute");
  if (scripted) check(stack_median_ms <= 0.5, "vision + localisation median <= 0.5 ms");
  return pass ? 0 : 1;
}
