// Perception and localisation accuracy on 60 s of simulated play: eight robots, the thesis's
// team against the baseline, each with its whole stack; four of them measured
// (perception_accuracy_bench runs the long version, prints the tables and checks issue 5's
// targets). Every figure is held to issue 5's target: median self pose error at most 15 cm and
// 10 degrees, an unoccluded ball within 150 cm detected in 95 % of frames, fewer than one false
// ball per robot-minute (the figures are in docs/localisation.md).

#include "support/accuracy_harness.hpp"

#include <gtest/gtest.h>

namespace {

using namespace fourlegs::testing;

class PerceptionAccuracy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    AccuracyOptions options;
    options.seed = 3;
    options.frames = 30 * 60;
    report_ = new AccuracyReport(run_accuracy_in_play(options));
  }
  static void TearDownTestSuite() {
    delete report_;
    report_ = nullptr;
  }
  static AccuracyReport* report_;
};

AccuracyReport* PerceptionAccuracy::report_ = nullptr;

TEST_F(PerceptionAccuracy, MedianSelfPoseErrorWithinFifteenCentimetresAndTenDegrees) {
  EXPECT_LE(percentile(report_->pose_error_cm, 0.5), 15.0);
  EXPECT_LE(percentile(report_->heading_error_deg, 0.5), 10.0);
}

TEST_F(PerceptionAccuracy, UnoccludedBallWithinOneAndAHalfMetresIsDetected) {
  int in_view = 0;
  for (int band = 0; band < 3; ++band) in_view += report_->unoccluded_frames[band];
  ASSERT_GT(in_view, 100) << "too few frames with the ball in view to measure a rate";
  EXPECT_GE(detection_rate(*report_, 150.0), 0.95);
}

TEST_F(PerceptionAccuracy, FewerThanOneFalseBallPerMinute) {
  ASSERT_GT(report_->evaluated_minutes, 1.0);
  EXPECT_LT(report_->false_balls / report_->evaluated_minutes, 1.0);
}

TEST_F(PerceptionAccuracy, NearBallPositionErrorIsSmall) {
  // Within a metre the visual ball is within a few centimetres (docs/perception.md).
  for (int band = 0; band < 2; ++band) {
    ASSERT_FALSE(report_->visual_ball_error_cm[band].empty());
    EXPECT_LT(percentile(report_->visual_ball_error_cm[band], 0.5), 10.0) << "band " << band;
  }
}

}  // namespace
