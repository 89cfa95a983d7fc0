#include "accuracy_harness.hpp"

#include <fourlegs/ers7/camera_model.hpp>
#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/localisation/world_model_builder.hpp>
#include <fourlegs/perception/colour_table.hpp>
#include <fourlegs/perception/vision_pipeline.hpp>
#include <fourlegs/world_sim/simulation.hpp>

#include <fourlegs/experiments/sim_team.hpp>

#include <opencv2/core.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fourlegs::testing {

namespace {

using experiments::body_of;
using experiments::SimRobot;
using experiments::SimTeam;

using league::Point;
using league::Pose;
using league::Team;

constexpr double kWalkSpeedCmS = 25.0;
constexpr double kMaxTurnDegS = 90.0;
constexpr double kTurnGainPerS = 2.0;  // deg/s of turn per degree of heading error
constexpr double kWaypointReachedCm = 30.0;
constexpr int kWaypointTimeoutFrames = 180;
constexpr double kWaypointMarginCm = 40.0;
// A ball is "unoccluded in view" when its whole disc is inside the image and at least this
// share of the disc's area is painted orange in the ground-truth class image.
constexpr double kUnoccludedShare = 0.7;
// A reported ball farther than this from the true one (or with no orange pixel in the image)
// is a false ball.
constexpr double kFalseBallMinErrorCm = 30.0;
constexpr double kFalseBallRelativeError = 0.3;

struct Driver {
  Point waypoint;
  int frames_on_waypoint = 0;
};

Point random_field_point(std::mt19937& rng, double margin_cm) {
  std::uniform_real_distribution<double> x(margin_cm, league::kFieldWidthCm - margin_cm);
  std::uniform_real_distribution<double> y(margin_cm, league::kFieldLengthCm - margin_cm);
  return {x(rng), y(rng)};
}

// Frames of each head cycle: tracking the ball, then scanning for landmarks, as a playing
// robot alternates between the two (thesis 6.2.3, active localisation).
constexpr int kTrackFrames = 90;
constexpr int kScanFrames = 60;

// Walks toward the waypoint, turning toward it; the head tracks the ball for a while, then
// scans left-right and up-down at rates that differ per robot, as a robot looking for
// landmarks would.
world_sim::RobotCommand drive(Driver& driver, const Pose& truth_world, Point ball_world, int slot, int frame,
                              std::mt19937& rng) {
  if (league::distance_cm({truth_world.x_cm, truth_world.y_cm}, driver.waypoint) < kWaypointReachedCm ||
      ++driver.frames_on_waypoint > kWaypointTimeoutFrames) {
    driver.waypoint = random_field_point(rng, kWaypointMarginCm);
    driver.frames_on_waypoint = 0;
  }
  const double error_deg = league::relative_heading_deg(truth_world, driver.waypoint);
  world_sim::RobotCommand command;
  command.walk.forward = std::abs(error_deg) < 60.0 ? kWalkSpeedCmS : 0.0;
  command.walk.turn_ccw = std::clamp(kTurnGainPerS * error_deg, -kMaxTurnDegS, kMaxTurnDegS);
  const Point ball_local = league::global_to_local(truth_world, ball_world);
  const bool tracking = (frame + slot * 37) % (kTrackFrames + kScanFrames) < kTrackFrames;
  if (tracking && ball_local.y_cm > 0.0) {
    command.head = ers7::look_at_ground(ball_local);
    return command;
  }
  const double t_s = frame * world_sim::kFrameSeconds;
  const double phase = slot * 0.7;
  command.head.pan_deg = 60.0 * std::sin(2.0 * league::kPi * t_s / (2.5 + 0.2 * slot) + phase);
  command.head.tilt_deg = -12.0 + 10.0 * std::sin(2.0 * league::kPi * t_s / 1.7 + phase);
  return command;
}

struct RobotUnderTest {
  int slot = 0;
  Team team = Team::Blue;
  perception::VisionPipeline vision;
  localisation::WorldModelBuilder world_model;
  std::vector<localisation::TeammateReport> no_reports;
  RobotUnderTest(int slot_, Team team_, const perception::ColourTable& table)
      : slot(slot_), team(team_), vision(table, team_), world_model(team_, world_sim::player_of_slot(slot_)) {}
};

// Ground truth of the ball in one robot's image: its projected radius and whether it is
// wholly in view and mostly unoccluded.
struct BallTruth {
  int orange_pixels = 0;
  bool unoccluded = false;
};

BallTruth ball_truth(const world_sim::Simulation& sim, int slot) {
  BallTruth truth;
  const cv::Mat& classes = sim.camera_classes(slot);
  truth.orange_pixels = cv::countNonZero(classes == static_cast<int>(world_sim::PaletteColour::Orange));
  const auto camera = sim.physics().camera_pose(slot);
  const auto intrinsics = ers7::ers7_intrinsics();
  const Eigen::Vector3d ball = sim.physics().ball_position_cm();
  const auto centre = ers7::project(intrinsics, camera, ball);
  if (!centre) return truth;
  const double depth_cm = (camera.world_from_camera.transpose() * (ball - camera.position_cm)).z();
  const double radius_px = intrinsics.fx_px * league::kBallRadiusCm / depth_cm;
  const bool inside = centre->x() - radius_px >= 0 && centre->x() + radius_px <= ers7::kImageWidth - 1 &&
                      centre->y() - radius_px >= 0 && centre->y() + radius_px <= ers7::kImageHeight - 1;
  truth.unoccluded = inside && truth.orange_pixels >= kUnoccludedShare * league::kPi * radius_px * radius_px;
  return truth;
}

int band_of(double distance_cm) {
  for (int band = 0; band < kBallBands; ++band) {
    if (distance_cm < kBallBandUpperCm[band]) return band;
  }
  return kBallBands - 1;
}

// What vision made of each landmark it saw against the truth, one field: the landmark, then
// the distance error (cm, seen minus true) and the bearing error (deg), separated by '/';
// landmarks by ';'. The landmark is the one the localisation measures: "B<beacon index>";
// "Gown" or "Gtarget" for a goal with both posts in view (its mouth); with a trailing 'L' or
// 'R' for a goal with one post in view (that post, its foot and edge); with a trailing '?' for
// a goal with neither (the mouth, against the back wall vision measured).
std::string landmark_errors(const Pose& truth, Team team, const perception::Percepts& percepts) {
  std::ostringstream out;
  out.precision(3);
  const auto add = [&](const std::string& name, Point where, double distance_cm, double heading_deg) {
    if (out.tellp() > 0) out << ';';
    out << name << ':' << distance_cm - league::distance_cm({truth.x_cm, truth.y_cm}, where) << '/'
        << league::normaliseAngle_180(heading_deg - league::relative_heading_deg(truth, where));
  };
  const auto beacons = league::beacons_in_team_frame(team);
  for (const perception::BeaconPercept& beacon : percepts.beacons) {
    if (beacon.beacon_index < 0 || beacon.beacon_index >= static_cast<int>(beacons.size())) continue;
    add("B" + std::to_string(beacon.beacon_index), beacons[static_cast<std::size_t>(beacon.beacon_index)].position,
        beacon.distance_cm, beacon.heading_deg);
  }
  const bool blue_is_own = league::own_goal_colour(team) == league::Colour::Blue;
  for (const perception::GoalPercept* goal : {&percepts.blue_goal, &percepts.yellow_goal}) {
    if (!goal->seen) continue;
    const bool own = (goal->colour == perception::GoalColour::Blue) == blue_is_own;
    const std::string name = own ? "Gown" : "Gtarget";
    const double goal_y = own ? league::OWN_GOAL_Y : league::TARGET_GOAL_Y;
    // Seen from the field, the target goal's left post has the smaller x and the own goal's the
    // larger (self_localisation.cpp measures them so).
    const Point left_post{own ? league::kRightPostXCm : league::kLeftPostXCm, goal_y};
    const Point right_post{own ? league::kLeftPostXCm : league::kRightPostXCm, goal_y};
    const Point mouth{own ? league::OWN_GOAL_X : league::TARGET_GOAL_X, goal_y};
    if (goal->left_post_visible && goal->right_post_visible) {
      add(name, mouth, goal->distance_cm, goal->centre_heading_deg);
    } else if (goal->left_post_visible) {
      add(name + "L", left_post, goal->distance_cm, goal->left_edge_heading_deg);
    } else if (goal->right_post_visible) {
      add(name + "R", right_post, goal->distance_cm, goal->right_edge_heading_deg);
    } else {
      add(name + "?", mouth, goal->distance_cm, goal->centre_heading_deg);
    }
  }
  return out.str();
}

// The trace file's rows (AccuracyOptions::trace_csv).
struct BallRow {
  Point local_truth;
  int orange_pixels = 0;
  bool false_ball = false;
};

class Trace {
 public:
  explicit Trace(const std::string& path) {
    if (path.empty()) return;
    out_.open(path);
    if (!out_) throw std::runtime_error("cannot write the trace file '" + path + "'; fix: give a writable path");
    out_ << "frame,slot,true_x,true_y,true_heading,x,y,heading,error_cm,heading_error_deg,hypotheses,"
            "position_sigma_cm,disagreement,reseeds,beacons,goals,line_points,line_points_accepted,ball_seen,"
            "odometry_turn_deg,true_turn_deg,paws,rear_leg_effort,chest_ir_cm,ball_true_x,ball_true_y,ball_x,ball_y,"
            "ball_radius_px,ball_edge_points,ball_close,orange_pixels,false_ball,landmark_errors\n";
  }
  void row(int frame, int slot, Team team, const Pose& truth, const world_sim::RobotState& state,
           const localisation::WorldModel& model, const perception::Percepts& percepts, double error_cm,
           double heading_error_deg, const BallRow& ball) {
    if (!out_.is_open()) return;
    const localisation::SelfEstimate& self = model.self;
    out_ << frame << ',' << slot << ',' << truth.x_cm << ',' << truth.y_cm << ',' << truth.heading_deg << ','
         << self.pose.x_cm << ',' << self.pose.y_cm << ',' << self.pose.heading_deg << ',' << error_cm << ','
         << heading_error_deg << ',' << self.hypotheses << ',' << std::sqrt(self.position_variance_cm2) << ','
         << self.disagreement_frames << ',' << self.reseeds << ',' << percepts.beacons.size() << ','
         << (percepts.blue_goal.seen ? 1 : 0) + (percepts.yellow_goal.seen ? 1 : 0) << ','
         << percepts.field_line_points.size() << ',' << self.field_line_points_accepted << ','
         << (percepts.ball.seen ? 1 : 0) << ',' << state.odometry_since_last_frame.turn_ccw_deg << ','
         << state.turn_deg_s * world_sim::kFrameSeconds << ',' << (state.paw_left ? 1 : 0) + (state.paw_right ? 1 : 0)
         << ',' << state.rear_leg_effort << ',' << state.chest_ir_cm << ',' << ball.local_truth.x_cm << ','
         << ball.local_truth.y_cm << ',' << percepts.ball.local.x_cm << ',' << percepts.ball.local.y_cm << ','
         << percepts.ball.radius_px << ',' << percepts.ball.edge_points << ',' << (percepts.ball.close_ball ? 1 : 0)
         << ',' << ball.orange_pixels << ',' << (ball.false_ball ? 1 : 0) << ','
         << landmark_errors(truth, team, percepts) << '\n';
  }

 private:
  std::ofstream out_;
};

void evaluate_frame_for(const world_sim::Simulation& sim, int slot, Team team, const perception::Percepts& percepts,
                        const localisation::WorldModel& model, AccuracyReport& report, Trace& trace, int frame) {
  const Pose truth = league::world_to_team(sim.robot(slot).pose, team);
  const double error_cm = league::distance_cm({truth.x_cm, truth.y_cm}, {model.self.pose.x_cm, model.self.pose.y_cm});
  const double heading_error_deg =
      std::abs(league::normaliseAngle_180(model.self.pose.heading_deg - truth.heading_deg));
  report.pose_error_cm.push_back(error_cm);
  report.pose_error_cm_by_slot[slot].push_back(error_cm);
  report.heading_error_deg.push_back(heading_error_deg);

  const Eigen::Vector3d ball_world = sim.physics().ball_position_cm();
  const Point ball_team = league::world_to_team(Point{ball_world.x(), ball_world.y()}, team);
  const Point ball_local_truth = league::global_to_local(truth, ball_team);
  const double ball_distance_cm = std::hypot(ball_local_truth.x_cm, ball_local_truth.y_cm);
  const int band = band_of(ball_distance_cm);
  const BallTruth seen_truth = ball_truth(sim, slot);
  const bool held = sim.physics().ball_holder().has_value();

  if (seen_truth.unoccluded && !held) {
    ++report.unoccluded_frames[band];
    if (percepts.ball.seen) ++report.detected_frames[band];
  }
  // A ball held under the chin is the real ball, however close: not a false ball.
  bool false_ball = false;
  if (percepts.ball.seen && !held) {
    const double ball_error_cm = league::distance_cm(percepts.ball.local, ball_local_truth);
    const bool far_off = ball_error_cm > std::max(kFalseBallMinErrorCm, kFalseBallRelativeError * ball_distance_cm);
    false_ball = seen_truth.orange_pixels == 0 || far_off;
    if (false_ball) {
      ++report.false_balls;
    } else {
      report.visual_ball_error_cm[band].push_back(ball_error_cm);
      report.model_ball_error_cm[band].push_back(league::distance_cm(model.ball.global, ball_team));
    }
  }
  trace.row(frame, slot, team, truth, sim.robot(slot), model, percepts, error_cm, heading_error_deg,
            {ball_local_truth, seen_truth.orange_pixels, false_ball});
}

}  // namespace

AccuracyReport run_accuracy(const AccuracyOptions& options) {
  AccuracyReport report;
  Trace trace(options.trace_csv);
  world_sim::Simulation sim(options.seed, options.slots);
  std::mt19937 rng(options.seed * 7919u + 17u);
  const perception::ColourTable table = perception::ColourTable::load(perception::default_colour_table_path());

  std::vector<Driver> drivers(world_sim::kRobotSlots);
  for (int slot : options.slots)
    drivers[static_cast<std::size_t>(slot)].waypoint = random_field_point(rng, kWaypointMarginCm);
  std::vector<std::unique_ptr<RobotUnderTest>> robots;
  for (int slot : options.evaluated) {
    const Team team = world_sim::team_of_slot(slot) == 0 ? Team::Blue : Team::Red;
    robots.push_back(std::make_unique<RobotUnderTest>(slot, team, table));
    robots.back()->world_model.reset_pose(league::world_to_team(sim.robot(slot).pose, team));
  }

  std::vector<std::uint8_t> image;
  localisation::GameInfo game;
  game.heard = true;
  game.state = 3;  // PLAYING
  for (int frame = 0; frame < options.frames; ++frame) {
    if (frame > 0 && frame % options.ball_move_every_frames == 0) {
      world_sim::ControlRequest place;
      place.kind = world_sim::ControlRequest::Kind::PlaceBall;
      const Point ball = random_field_point(rng, 20.0);
      place.place = {ball.x_cm, ball.y_cm, 0.0};
      sim.control(place);
    }
    for (int slot : options.slots) {
      const Eigen::Vector3d ball = sim.physics().ball_position_cm();
      sim.command(slot, drive(drivers[static_cast<std::size_t>(slot)], sim.robot(slot).pose, {ball.x(), ball.y()}, slot,
                              frame, rng));
    }
    sim.step();
    for (auto& robot : robots) {
      sim.render_camera(robot->slot, image);
      const world_sim::RobotState state = sim.robot(robot->slot);
      const auto start = std::chrono::steady_clock::now();
      const perception::Percepts percepts = robot->vision.process(image, ers7::kImageWidth, ers7::kImageHeight,
                                                                  state.head, static_cast<std::uint64_t>(frame));
      game.last_heard_frame = static_cast<std::uint64_t>(frame);
      const localisation::WorldModel& model =
          robot->world_model.update(percepts, body_of(state), robot->no_reports, game);
      const auto stop = std::chrono::steady_clock::now();
      if (frame < options.warmup_frames) continue;
      report.stack_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
      evaluate_frame_for(sim, robot->slot, robot->team, percepts, model, report, trace, frame);
    }
  }
  for (const auto& robot : robots) report.dropped_images += robot->vision.dropped_images();
  const int counted_frames = std::max(0, options.frames - options.warmup_frames);
  report.evaluated_minutes = counted_frames * world_sim::kFrameSeconds / 60.0 * static_cast<double>(robots.size());
  return report;
}

AccuracyReport run_accuracy_in_play(const AccuracyOptions& options) {
  AccuracyReport report;
  Trace trace(options.trace_csv);
  SimTeam team(options.seed, options.slots);
  std::mt19937 rng(options.seed * 7919u + 29u);
  for (int frame = 0; frame < options.frames; ++frame) {
    const Point ball = team.ball_world();
    if (league::is_ball_out_of_field(ball) || league::ball_in_goal(ball)) {
      world_sim::ControlRequest place;
      place.kind = world_sim::ControlRequest::Kind::PlaceBall;
      const Point spot = random_field_point(rng, 40.0);
      place.place = {spot.x_cm, spot.y_cm, 0.0};
      team.sim().control(place);
    }
    const bool counted = frame >= options.warmup_frames;
    team.step([&](const SimRobot& robot) {
      if (!counted ||
          std::find(options.evaluated.begin(), options.evaluated.end(), robot.slot) == options.evaluated.end()) {
        return;
      }
      report.stack_us.push_back(robot.last_step_us);
      evaluate_frame_for(team.sim(), robot.slot, robot.team, robot.stack->last_percepts(), robot.stack->world_model(),
                         report, trace, frame);
    });
  }
  for (int slot : options.evaluated) report.dropped_images += team.robot(slot).stack->vision().dropped_images();
  const int counted_frames = std::max(0, options.frames - options.warmup_frames);
  report.evaluated_minutes =
      counted_frames * world_sim::kFrameSeconds / 60.0 * static_cast<double>(options.evaluated.size());
  return report;
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double index = std::clamp(fraction, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lower = static_cast<std::size_t>(std::floor(index));
  const auto upper = static_cast<std::size_t>(std::ceil(index));
  return values[lower] + (values[upper] - values[lower]) * (index - static_cast<double>(lower));
}

double detection_rate(const AccuracyReport& report, double max_distance_cm) {
  int unoccluded = 0;
  int detected = 0;
  for (int band = 0; band < kBallBands; ++band) {
    if (kBallBandUpperCm[band] > max_distance_cm) break;
    unoccluded += report.unoccluded_frames[band];
    detected += report.detected_frames[band];
  }
  return unoccluded == 0 ? 0.0 : static_cast<double>(detected) / unoccluded;
}

}  // namespace fourlegs::testing
