// The thesis's own experiment of 2.4.1: a robot spins on the spot to find the ball and must
// track it once seen, turning to face it without losing it from its vision, with and without
// the heading clip of 2.2.6. Tables 2.2 (without) and 2.3 (with) give the thesis's success
// rates at 50 to 250 cm; this test prints ours beside them and asserts that the clip does not
// make tracking worse and that near balls are tracked.
//
// One robot, the real vision and world model on the rendered camera, the chapter 2 tracker on
// the head; the body spins at the finding routine's spin speed until the ball is seen, then
// turns toward it.

#include "support/sim_team.hpp"

#include <fourlegs/actuation/actuator.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/localisation/world_model_builder.hpp>
#include <fourlegs/perception/colour_table.hpp>
#include <fourlegs/perception/vision_pipeline.hpp>
#include <fourlegs/skill/ball_tracking.hpp>
#include <fourlegs/world_sim/simulation.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using namespace fourlegs;
using fourlegs::testing::body_of;
using fourlegs::testing::to_sim;

constexpr int kRuns = 20;
constexpr int kSlot = 1;  // blue 2
// The finding routine's spin (ball_tracking.hpp) and the turn toward a seen ball.
constexpr double kTurnGainDegSPerDeg = 2.5;
constexpr double kFacingDeg = 10.0;
// Frames allowed from the first sighting to facing the ball, and frames the ball may be out
// of view in a row after it was first seen (the finding routine's LAST_VISUAL).
constexpr int kTrackFrames = 60;
constexpr int kMaxLostInARow = 4;

struct ThesisRow {
  double distance_cm;
  double without_clip;  // Table 2.2 (not measured beyond 130 cm)
  double with_clip;     // Table 2.3
};
constexpr ThesisRow kThesis[] = {
    {50, 1.000, 0.980}, {80, 0.759, 1.000}, {130, 0.164, 0.980}, {180, -1, 0.932}, {230, -1, 0.712}, {250, -1, 0.567},
};

// One run: true when the robot turned to face the ball within kTrackFrames of first seeing it
// and never lost it for more than kMaxLostInARow frames in a row meanwhile.
bool spin_and_track(std::uint32_t seed, double distance_cm, bool heading_clip, const perception::ColourTable& table) {
  world_sim::Simulation sim(seed, {kSlot});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> bearing(100.0, 260.0);  // the ball somewhere behind
  const league::Pose start{181.5, 271.0, 90.0};
  world_sim::ControlRequest place;
  place.kind = world_sim::ControlRequest::Kind::PlaceRobot;
  place.slot = kSlot;
  place.place = start;
  sim.control(place);
  const double ball_rad = league::deg_to_rad(start.heading_deg + bearing(rng));
  place.kind = world_sim::ControlRequest::Kind::PlaceBall;
  place.place = {start.x_cm + distance_cm * std::cos(ball_rad), start.y_cm + distance_cm * std::sin(ball_rad), 0};
  sim.control(place);

  perception::VisionPipeline vision(table, league::Team::Blue);
  localisation::WorldModelBuilder world(league::Team::Blue, 2);
  world.reset_pose(start);
  skill::BallTracker tracker;
  actuation::Actuator actuator;
  localisation::GameInfo game;
  game.heard = true;
  game.state = 3;
  std::vector<std::uint8_t> image;
  std::optional<int> first_seen_frame;
  int lost_in_a_row = 0;
  const auto& limits = actuation::walk_speed_limits(actuation::WalkType::SkellipticalFast);
  for (int frame = 1; frame <= 30 * 6; ++frame) {
    sim.render_camera(kSlot, image);
    const world_sim::RobotState state = sim.robot(kSlot);
    const auto percepts = vision.process(image, ers7::kImageWidth, ers7::kImageHeight, state.head, frame);
    game.last_heard_frame = static_cast<std::uint64_t>(frame);
    const auto& model = world.update(percepts, body_of(state), {}, game);
    skill::TrackOptions options;
    options.spinning = true;
    options.heading_clip = heading_clip;
    tracker.perform_track_and_find_ball(model, actuator, options);
    if (!first_seen_frame && model.ball.visible) first_seen_frame = frame;
    if (!first_seen_frame) {
      actuator.walk(actuation::WalkCommand::walk(0, 0, skill::kSpinTurnDegS, actuation::kAllSpeeds));
    } else {
      lost_in_a_row = model.ball.visible ? 0 : lost_in_a_row + 1;
      if (lost_in_a_row > kMaxLostInARow) return false;
      const double truth_heading = league::relative_heading_deg(
          sim.robot(kSlot).pose, {sim.physics().ball_position_cm().x(), sim.physics().ball_position_cm().y()});
      if (std::abs(truth_heading) < kFacingDeg && model.ball.visible) return true;
      if (frame - *first_seen_frame > kTrackFrames) return false;
      const double turn =
          std::clamp(kTurnGainDegSPerDeg * model.ball.heading_deg, -limits.turn_cw_deg_s, limits.turn_ccw_deg_s);
      actuator.walk(actuation::WalkCommand::walk(0, 0, turn, actuation::kAllSpeeds));
    }
    sim.command(kSlot, to_sim(actuator.end_frame()));
    sim.step();
  }
  return false;
}

TEST(SpinTracking, HeadingClipOfThesis226AgainstTables22And23) {
  const auto table = perception::ColourTable::load(perception::default_colour_table_path());
  std::printf("[2.4.1] %-8s %18s %18s %14s %14s\n", "distance", "ours without clip", "ours with clip", "Table 2.2",
              "Table 2.3");
  double near_with = 1.0;
  for (const ThesisRow& row : kThesis) {
    int without = 0;
    int with = 0;
    for (std::uint32_t seed = 1; seed <= kRuns; ++seed) {
      if (spin_and_track(seed, row.distance_cm, false, table)) ++without;
      if (spin_and_track(seed, row.distance_cm, true, table)) ++with;
    }
    char thesis_without[16];
    if (row.without_clip < 0) {
      std::snprintf(thesis_without, sizeof thesis_without, "-");
    } else {
      std::snprintf(thesis_without, sizeof thesis_without, "%.1f %%", 100.0 * row.without_clip);
    }
    std::printf("[2.4.1] %5.0f cm %15.1f %% %15.1f %% %14s %12.1f %%\n", row.distance_cm, 100.0 * without / kRuns,
                100.0 * with / kRuns, thesis_without, 100.0 * row.with_clip);
    // The clip may not make tracking worse (a margin of two runs for the seeds' noise).
    EXPECT_GE(with + 2, without) << row.distance_cm << " cm";
    if (row.distance_cm <= 80) near_with = std::min(near_with, static_cast<double>(with) / kRuns);
  }
  EXPECT_GE(near_with, 0.8) << "a near ball is tracked while turning to it";
}

}  // namespace
