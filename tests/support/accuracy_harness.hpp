#pragma once
// Perception and localisation accuracy over simulated play (issue 5, "Accuracy benchmark"):
// robots of both teams walk the field between random waypoints with their heads scanning,
// the ball is moved every few seconds as play would move it, and every evaluated robot runs
// its own vision and world model on its rendered camera image and sensors. The figures are
// compared with the simulator's ground truth, which the robots never see.
//
// In run_accuracy the driver steers robots from ground truth: it stands in for behaviour, not
// for perception. run_accuracy_in_play uses the robots' own behaviour instead.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace fourlegs::testing {

struct AccuracyOptions {
  std::uint32_t seed = 1;
  int frames = 30 * 60;                            // one minute of play
  std::vector<int> slots{0, 1, 2, 3, 4, 5, 6, 7};  // robots on the field
  std::vector<int> evaluated{1, 2, 5, 6};          // whose perception is measured
  int ball_move_every_frames = 150;
  int warmup_frames = 30;  // frames before errors are counted (start-up convergence)
  // When set, one CSV row per evaluated robot and frame: the true and estimated pose, the
  // filter's state and what vision saw (for finding where the error comes from).
  std::string trace_csv;
};

// Distance bands of the ball (cm): [0,50), [50,100), [100,150), [150,200), [200,280), [280, inf).
inline constexpr int kBallBands = 6;
inline constexpr double kBallBandUpperCm[kBallBands] = {50, 100, 150, 200, 280, 1e9};

struct AccuracyReport {
  std::vector<double> pose_error_cm;
  std::vector<double> heading_error_deg;
  std::map<int, std::vector<double>> pose_error_cm_by_slot;  // the same, per evaluated robot
  // Per distance band: frames with the ball unoccluded in view, those where vision saw it,
  // and the errors of the visual ball (local) and the world-model ball (global) when seen.
  int unoccluded_frames[kBallBands] = {};
  int detected_frames[kBallBands] = {};
  std::vector<double> visual_ball_error_cm[kBallBands];
  std::vector<double> model_ball_error_cm[kBallBands];
  int false_balls = 0;             // ball reported where there is none (or far from the truth)
  double evaluated_minutes = 0.0;  // robot-minutes of evaluated frames
  std::vector<double> stack_us;    // vision + world model per frame, microseconds
  std::uint64_t dropped_images = 0;
};

// Robots driven by a scripted walk and head (the driver above), each running vision and the
// world model only: the cost figures are those two modules alone.
AccuracyReport run_accuracy(const AccuracyOptions& options);
// Real play: every robot runs its whole stack (the thesis's team against the baseline), so the
// head goes where the behaviours send it. The ball is put back at a random point when it
// leaves the field or enters a goal. stack_us is then the whole stack's time per frame.
AccuracyReport run_accuracy_in_play(const AccuracyOptions& options);

double percentile(std::vector<double> values, double fraction);  // fraction in [0, 1]
double detection_rate(const AccuracyReport& report, double max_distance_cm);

}  // namespace fourlegs::testing
