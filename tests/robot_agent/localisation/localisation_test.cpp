// Localisation and the world model, fed by a small fake vision of the test's own: from a true
// pose it produces the beacon, goal and ball percepts a camera with the ERS-7's field of view
// would, with seeded noise.

#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/localisation/world_model_builder.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

namespace fourlegs::localisation {
namespace {

using league::Point;
using league::Pose;

constexpr double kHalfFieldOfViewDeg = 56.9 / 2.0;  // reference-facts, "Head"
constexpr double kLandmarkRangeCm = 450.0;
constexpr double kBallRangeCm = 300.0;
constexpr double kLineRangeCm = 150.0;

double heading_error_deg(const Pose& a, const Pose& b) {
  return std::abs(league::normaliseAngle_180(a.heading_deg - b.heading_deg));
}
double position_error_cm(const Pose& a, const Pose& b) { return std::hypot(a.x_cm - b.x_cm, a.y_cm - b.y_cm); }

class FakeVision {
 public:
  FakeVision(league::Team team, std::uint32_t seed) : team_(team), rng_(seed) {}

  double distance_noise_fraction = 0.06;
  double bearing_noise_deg = 2.0;
  double misread_beacon_rate = 0.0;  // a beacon reported with another beacon's index
  bool bearings_only = false;        // beacons cut by the image edge, goals never whole
  bool landmarks = true;             // beacons and goals at all
  bool field_lines = false;          // points of the painted lines within kLineRangeCm

  perception::Percepts see(const Pose& truth, double pan_deg, std::optional<Point> ball, std::uint64_t frame) {
    perception::Percepts percepts;
    percepts.frame = frame;
    percepts.image_valid = true;
    percepts.green_feature_count = 40;
    if (field_lines) see_field_lines(truth, pan_deg, percepts.field_line_points);
    const auto beacons = league::beacons_in_team_frame(team_);
    for (int i = 0; landmarks && i < 4; ++i) {
      const Point p = beacons[static_cast<std::size_t>(i)].position;
      const double heading = league::relative_heading_deg(truth, p);
      const double distance = league::distance_cm(Point{truth.x_cm, truth.y_cm}, p);
      if (!in_view(heading, pan_deg) || distance > kLandmarkRangeCm) continue;
      perception::BeaconPercept beacon;
      beacon.beacon_index = i;
      beacon.distance_cm = distance * (1.0 + distance_noise_fraction * normal_(rng_));
      beacon.heading_deg = heading + bearing_noise_deg * normal_(rng_);
      beacon.touches_image_edge = bearings_only;
      if (uniform_(rng_) < misread_beacon_rate)
        beacon.beacon_index = (i + 1 + static_cast<int>(3.0 * uniform_(rng_))) % 4;
      percepts.beacons.push_back(beacon);
    }
    const bool blue_is_own = league::own_goal_colour(team_) == league::Colour::Blue;
    if (landmarks)
      see_goal(truth, pan_deg, league::OWN_GOAL_Y, true, blue_is_own ? percepts.blue_goal : percepts.yellow_goal,
               blue_is_own ? perception::GoalColour::Blue : perception::GoalColour::Yellow);
    if (landmarks)
      see_goal(truth, pan_deg, league::TARGET_GOAL_Y, false, blue_is_own ? percepts.yellow_goal : percepts.blue_goal,
               blue_is_own ? perception::GoalColour::Yellow : perception::GoalColour::Blue);
    if (ball) {
      const Point local = league::global_to_local(truth, *ball);
      const double distance = std::hypot(local.x_cm, local.y_cm);
      if (in_view(league::local_heading_deg(local), pan_deg) && distance < kBallRangeCm) {
        percepts.ball.seen = true;
        const double noisy_distance = distance * (1.0 + 0.03 * normal_(rng_));
        const double noisy_heading = league::local_heading_deg(local) + 1.0 * normal_(rng_);
        percepts.ball.distance_cm = noisy_distance;
        percepts.ball.heading_deg = noisy_heading;
        const double h = league::deg_to_rad(noisy_heading);
        percepts.ball.local = {-noisy_distance * std::sin(h), noisy_distance * std::cos(h)};
      }
    }
    return percepts;
  }

 private:
  static bool in_view(double heading_deg, double pan_deg) {
    return std::abs(league::normaliseAngle_180(heading_deg - pan_deg)) < kHalfFieldOfViewDeg;
  }

  // Points every 10 cm along the painted lines (the centre circle every 10 degrees), those in
  // view between 20 cm and kLineRangeCm, with 4 % distance and 1 cm sideways noise.
  void see_field_lines(const Pose& truth, double pan_deg, std::vector<perception::FieldLinePoint>& points) {
    std::vector<Point> painted;
    for (const league::LineSegment& line : league::kFieldLines) {
      const double length = league::distance_cm(line.from, line.to);
      for (double along = 0.0; along <= length; along += 10.0) {
        const double t = along / length;
        painted.push_back({line.from.x_cm + t * (line.to.x_cm - line.from.x_cm),
                           line.from.y_cm + t * (line.to.y_cm - line.from.y_cm)});
      }
    }
    for (int deg = 0; deg < 360; deg += 10) {
      const double a = league::deg_to_rad(deg);
      painted.push_back({league::kCentreCircle.centre.x_cm + league::kCentreCircle.radius_cm * std::cos(a),
                         league::kCentreCircle.centre.y_cm + league::kCentreCircle.radius_cm * std::sin(a)});
    }
    for (const Point& p : painted) {
      const Point local = league::global_to_local(truth, p);
      const double distance = std::hypot(local.x_cm, local.y_cm);
      if (distance < 20.0 || distance > kLineRangeCm || !in_view(league::local_heading_deg(local), pan_deg)) continue;
      const double radial = 1.0 + 0.04 * normal_(rng_);
      const double sideways = 1.0 * normal_(rng_);
      const Point noisy{local.x_cm * radial + sideways * local.y_cm / distance,
                        local.y_cm * radial - sideways * local.x_cm / distance};
      points.push_back({noisy});
    }
  }

  void see_goal(const Pose& truth, double pan_deg, double line_y_cm, bool own, perception::GoalPercept& goal,
                perception::GoalColour colour) {
    // Seen from the field the target goal's left post has the smaller x, the own goal's the larger.
    const Point left{own ? league::kRightPostXCm : league::kLeftPostXCm, line_y_cm};
    const Point right{own ? league::kLeftPostXCm : league::kRightPostXCm, line_y_cm};
    const Point centre{league::kFieldWidthCm / 2.0, line_y_cm};
    double left_heading = league::relative_heading_deg(truth, left);
    double right_heading = league::relative_heading_deg(truth, right);
    const double centre_distance = league::distance_cm(Point{truth.x_cm, truth.y_cm}, centre);
    if (centre_distance > kLandmarkRangeCm || std::abs(left_heading - right_heading) > 170.0) return;
    const double view_left = pan_deg + kHalfFieldOfViewDeg;
    const double view_right = pan_deg - kHalfFieldOfViewDeg;
    if (right_heading > view_left || left_heading < view_right) return;
    goal.seen = true;
    goal.colour = colour;
    goal.left_post_visible = left_heading <= view_left;
    goal.right_post_visible = right_heading >= view_right && !(bearings_only && goal.left_post_visible);
    left_heading = std::min(left_heading, view_left) + bearing_noise_deg * normal_(rng_);
    right_heading = std::max(right_heading, view_right) + bearing_noise_deg * normal_(rng_);
    goal.left_edge_heading_deg = left_heading;
    goal.right_edge_heading_deg = right_heading;
    goal.centre_heading_deg = (left_heading + right_heading) / 2.0;
    goal.distance_cm = centre_distance * (1.0 + 2.0 * distance_noise_fraction * normal_(rng_));
  }

  league::Team team_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

// A robot on the field with the fake vision, a head that scans, and the builder under test.
struct Robot {
  explicit Robot(Pose start, league::Team team = league::Team::Blue, std::uint32_t seed = 7)
      : truth(start), builder(team, 2), vision(team, seed), odometry_rng(seed + 1) {}

  // Moves the true robot by `step` (exact), reports it with `odometry_noise` relative error.
  const WorldModel& frame(OdometryStep step = {}, double odometry_noise = 0.0, std::optional<Point> ball = {},
                          GameInfo game = {}, bool scan = true) {
    truth = apply_odometry(truth, step);
    ++frame_number;
    const double pan_deg = scan ? 80.0 * std::sin(2.0 * league::kPi * static_cast<double>(frame_number) / 60.0) : 0.0;
    perception::Percepts percepts = vision.see(truth, pan_deg, ball, frame_number);
    if (game.penalised) {
      percepts.beacons.clear();  // held off the field, looking at the referee's legs
      percepts.blue_goal.seen = percepts.yellow_goal.seen = percepts.ball.seen = false;
    }
    BodySensors body;
    body.head.pan_deg = pan_deg;
    body.odometry_forward_cm = step.forward_cm * (1.0 + odometry_noise * normal(odometry_rng));
    body.odometry_left_cm = step.left_cm * (1.0 + odometry_noise * normal(odometry_rng));
    body.odometry_turn_ccw_deg = step.turn_ccw_deg * (1.0 + odometry_noise * normal(odometry_rng));
    return builder.update(percepts, body, reports, game);
  }

  double position_error() const { return position_error_cm(builder.model().self.pose, truth); }
  double heading_error() const { return heading_error_deg(builder.model().self.pose, truth); }

  Pose truth;
  WorldModelBuilder builder;
  FakeVision vision;
  std::mt19937 odometry_rng;
  std::normal_distribution<double> normal{0.0, 1.0};
  std::vector<TeammateReport> reports;
  std::uint64_t frame_number = 0;
};

const Pose kReturnPose = kPenaltyReturnPoses[0];

TEST(SelfLocalisation, ConvergesFromTheCentreFacingTheWrongWay) {
  Robot robot(Pose{100.0, 150.0, 45.0});
  robot.builder.reset_pose(Pose{league::kFieldCentre.x_cm, league::kFieldCentre.y_cm, 270.0}, 10.0, 10.0);
  robot.frame();
  ASSERT_GT(robot.position_error(), 100.0);  // confidently wrong at the start
  int converged_at = -1;
  for (int i = 1; i < 150; ++i) {
    robot.frame();
    if (converged_at < 0 && robot.position_error() < 15.0 && robot.heading_error() < 10.0) converged_at = i;
  }
  RecordProperty("frames_to_converge", converged_at);
  EXPECT_GE(converged_at, 0);
  EXPECT_GT(robot.builder.model().self.reseeds, 0u);  // the wrong start was not just drifted out of
  EXPECT_LT(robot.position_error(), 15.0);
  EXPECT_LT(robot.heading_error(), 10.0);
  // And it stays there while the head keeps scanning.
  double worst_cm = 0.0;
  double worst_deg = 0.0;
  for (int i = 0; i < 60; ++i) {
    robot.frame();
    worst_cm = std::max(worst_cm, robot.position_error());
    worst_deg = std::max(worst_deg, robot.heading_error());
  }
  EXPECT_LT(worst_cm, 15.0);
  EXPECT_LT(worst_deg, 10.0);
  EXPECT_LE(robot.builder.model().self.hypotheses, SelfLocalisation::kMaxHypotheses);
  EXPECT_LT(robot.builder.model().self.position_variance_cm2, 15.0 * 15.0);
}

TEST(SelfLocalisation, ConvergesWithNoStartAtAllForTheRedTeam) {
  Robot robot(Pose{300.0, 420.0, 200.0}, league::Team::Red, 11);
  for (int i = 0; i < 150; ++i) robot.frame();
  EXPECT_LT(robot.position_error(), 15.0);
  EXPECT_LT(robot.heading_error(), 10.0);
}

TEST(SelfLocalisation, TracksWhileWalkingWithNoisyOdometry) {
  // A circle of radius 137 cm about the centre, walked at 36 cm/s, odometry 10 % off per
  // component (world_sim's walk engine).
  const OdometryStep step{1.2, 0.0, 0.5};
  const double radius_cm = step.forward_cm / league::deg_to_rad(step.turn_ccw_deg);
  Robot robot(Pose{league::kFieldCentre.x_cm + radius_cm, league::kFieldCentre.y_cm, 90.0}, league::Team::Blue, 3);
  robot.builder.reset_pose(robot.truth);
  double worst_cm = 0.0;
  double worst_deg = 0.0;
  double sum_cm = 0.0;
  constexpr int kFrames = 900;
  for (int i = 0; i < kFrames; ++i) {
    robot.frame(step, 0.10);
    worst_cm = std::max(worst_cm, robot.position_error());
    worst_deg = std::max(worst_deg, robot.heading_error());
    sum_cm += robot.position_error();
  }
  EXPECT_LT(worst_cm, 25.0);
  EXPECT_LT(worst_deg, 12.0);
  EXPECT_LT(sum_cm / kFrames, 10.0);
  RecordProperty("mean_error_cm_x100", static_cast<int>(100.0 * sum_cm / kFrames));
  RecordProperty("worst_error_cm_x100", static_cast<int>(100.0 * worst_cm));
  RecordProperty("worst_error_deg_x100", static_cast<int>(100.0 * worst_deg));
}

TEST(SelfLocalisation, MisreadBeaconsDoNotThrowItOff) {
  // One beacon in ten reported as another one: the gate refuses them and the hypotheses they
  // would seed lose against the ones the other landmarks agree with.
  const OdometryStep step{1.2, 0.0, 0.5};
  const double radius_cm = step.forward_cm / league::deg_to_rad(step.turn_ccw_deg);
  Robot robot(Pose{league::kFieldCentre.x_cm + radius_cm, league::kFieldCentre.y_cm, 90.0}, league::Team::Blue, 5);
  robot.vision.misread_beacon_rate = 0.1;
  robot.builder.reset_pose(robot.truth);
  int frames_off = 0;
  for (int i = 0; i < 900; ++i) {
    robot.frame(step, 0.10);
    if (robot.position_error() > 25.0 || robot.heading_error() > 15.0) ++frames_off;
  }
  RecordProperty("frames_off", frames_off);
  EXPECT_LT(frames_off, 20);
  EXPECT_LT(robot.position_error(), 15.0);
}

TEST(SelfLocalisation, OdometryAloneWouldDrift) {
  // The same walk without landmarks: the filter follows odometry and its variance grows, so the
  // tracking above is the landmarks' doing.
  const OdometryStep step{1.2, 0.0, 0.5};
  WorldModelBuilder builder(league::Team::Blue, 2);
  builder.reset_pose(Pose{300.0, 271.0, 90.0});
  perception::Percepts nothing;
  nothing.image_valid = true;
  const double start_variance = builder.update(nothing, {}, {}, {}).self.position_variance_cm2;
  BodySensors body;
  body.odometry_forward_cm = step.forward_cm;
  body.odometry_turn_ccw_deg = step.turn_ccw_deg;
  for (int i = 0; i < 300; ++i) {
    nothing.frame = static_cast<std::uint64_t>(i + 1);
    builder.update(nothing, body, {}, {});
  }
  EXPECT_GT(builder.model().self.position_variance_cm2, 4.0 * start_variance);
}

TEST(SelfLocalisation, RecoversAfterBeingMovedWithoutTheGameHint) {
  // To the penalty return pose, and to a kick-off pose (player 2 defending, world_sim's
  // kickoff_pose) as a referee's placement before a kick-off.
  for (const Pose& destination : {kReturnPose, Pose{181.5, 200.0, 90.0}}) {
    Robot robot(Pose{100.0, 150.0, 45.0});
    robot.builder.reset_pose(robot.truth);
    for (int i = 0; i < 60; ++i) robot.frame();
    ASSERT_LT(robot.position_error(), 15.0);
    const std::uint64_t reseeds_before = robot.builder.model().self.reseeds;
    robot.truth = destination;  // carried there, and nobody said so
    int frames_to_recover = -1;
    for (int i = 0; i < 150; ++i) {
      robot.frame();
      if (frames_to_recover < 0 && robot.position_error() < 15.0 && robot.heading_error() < 10.0) frames_to_recover = i;
    }
    RecordProperty(destination == kReturnPose ? "frames_to_recover_return" : "frames_to_recover_kick_off",
                   frames_to_recover);
    EXPECT_GE(frames_to_recover, 0);
    EXPECT_LT(frames_to_recover, 120);
    EXPECT_LT(robot.position_error(), 15.0);
    EXPECT_LT(robot.heading_error(), 10.0);
    EXPECT_GT(robot.builder.model().self.reseeds, reseeds_before);
  }
}

TEST(SelfLocalisation, RecoversWhenTurnedByACollisionItsOdometryMissed) {
  // Pushed round by 40 degrees and 15 cm; the walk engine reports nothing of it. Beacons seen
  // touching the image edge (bearing only) and goals never whole: nothing to seed from, so the
  // disagreement must widen the covariance until the landmarks pull the pose back.
  Robot robot(Pose{120.0, 200.0, 70.0});
  robot.builder.reset_pose(robot.truth);
  robot.vision.bearings_only = true;
  for (int i = 0; i < 30; ++i) robot.frame();
  const std::uint64_t reseeds_before = robot.builder.model().self.reseeds;
  robot.truth = Pose{robot.truth.x_cm + 10.0, robot.truth.y_cm - 11.0, robot.truth.heading_deg + 40.0};
  int frames_to_recover = -1;
  for (int i = 0; i < 150; ++i) {
    robot.frame();
    if (frames_to_recover < 0 && robot.position_error() < 15.0 && robot.heading_error() < 10.0) frames_to_recover = i;
  }
  RecordProperty("frames_to_recover_collision", frames_to_recover);
  EXPECT_EQ(robot.builder.model().self.reseeds, reseeds_before);  // no seed: the EKF itself came back
  EXPECT_GE(frames_to_recover, 0);
  EXPECT_LT(robot.position_error(), 15.0);
  EXPECT_LT(robot.heading_error(), 10.0);
}

// Field lines (thesis 1.4.2): with no beacon or goal in view, the painted lines alone pull a
// pose that is 25 cm and 6 degrees off back onto them, and hold it while the robot walks.
TEST(SelfLocalisation, FieldLinesAloneCorrectAnOffsetPoseAndTrackAWalk) {
  // Near the own goal box's corner, facing the own goal: the box front, its side and the goal
  // line are in view as the head scans.
  const Pose truth{140.0, 120.0, 270.0};
  for (const bool lines : {false, true}) {
    Robot robot(truth, league::Team::Blue, 5);
    robot.vision.landmarks = false;
    robot.vision.field_lines = lines;
    robot.builder.reset_pose(Pose{truth.x_cm + 20.0, truth.y_cm - 15.0, truth.heading_deg + 6.0}, 25.0, 8.0);
    for (int i = 0; i < 90; ++i) robot.frame();
    if (!lines) {
      // Nothing else corrects it: the offset stays.
      EXPECT_GT(robot.position_error(), 20.0);
      continue;
    }
    RecordProperty("line_only_error_cm", std::to_string(robot.position_error()));
    EXPECT_LT(robot.position_error(), 5.0);
    EXPECT_LT(robot.heading_error(), 3.0);
    EXPECT_GT(robot.builder.model().self.field_line_points_accepted, 0);
    // A slow walk toward the centre with 10 % odometry noise: the lines keep it on track.
    double worst_cm = 0.0;
    for (int i = 0; i < 150; ++i) {
      robot.frame(OdometryStep{0.6, 0.3, 0.0}, 0.1);
      worst_cm = std::max(worst_cm, robot.position_error());
    }
    RecordProperty("line_only_walk_worst_cm", std::to_string(worst_cm));
    EXPECT_LT(worst_cm, 12.0);
  }
}

TEST(SelfLocalisation, FieldLinesDoNotMoveAHypothesisThatDoesNotKnowWhereItIs) {
  // 150 cm of spread: which line a point belongs to cannot be told, so nothing is matched.
  SelfLocalisation localisation(league::Team::Blue);
  const Pose start{200.0, 300.0, 90.0};
  localisation.reset(start, 150.0, 30.0);
  perception::Percepts percepts;
  percepts.image_valid = true;
  percepts.field_line_points = {{{10.0, 40.0}}, {{-20.0, 60.0}}};
  localisation.update(percepts, 1);
  EXPECT_EQ(localisation.field_line_points_accepted(), 0);
  EXPECT_NEAR(localisation.best_pose().x_cm, start.x_cm, 1e-9);
  EXPECT_NEAR(localisation.best_pose().y_cm, start.y_cm, 1e-9);
}

TEST(SelfLocalisation, RecoversAtOnceWithThePenaltyHint) {
  for (const Pose& put_back : kPenaltyReturnPoses) {
    Robot robot(Pose{100.0, 400.0, 300.0});
    robot.builder.reset_pose(robot.truth);
    for (int i = 0; i < 60; ++i) robot.frame();
    GameInfo game;
    game.penalised = true;
    // Carried off: odometry keeps reporting the walk it was doing.
    for (int i = 0; i < 60; ++i) robot.frame(OdometryStep{1.0, 0.0, 0.0}, 0.0, {}, game);
    robot.truth = put_back;
    game.penalised = false;
    robot.frame({}, 0.0, {}, game);
    // Seeded at the return poses before a single landmark is seen.
    const WorldModel& model = robot.builder.model();
    bool seeded_near_truth = false;
    for (const PoseHypothesis& h : robot.builder.self_localisation().hypotheses()) {
      seeded_near_truth |= std::hypot(h.mean.x() - put_back.x_cm, h.mean.y() - put_back.y_cm) < 20.0;
    }
    EXPECT_TRUE(seeded_near_truth);
    EXPECT_GE(model.self.hypotheses, 1);
    int frames_to_recover = -1;
    for (int i = 0; i < 40; ++i) {
      robot.frame({}, 0.0, {}, game);
      if (frames_to_recover < 0 && robot.position_error() < 15.0 && robot.heading_error() < 10.0) frames_to_recover = i;
    }
    RecordProperty(put_back.x_cm > league::kFieldCentre.x_cm ? "frames_to_recover_right" : "frames_to_recover_left",
                   frames_to_recover);
    EXPECT_LT(robot.position_error(), 15.0) << "put back at x " << put_back.x_cm;
    EXPECT_LT(robot.heading_error(), 10.0) << "put back at x " << put_back.x_cm;
  }
}

TEST(SelfLocalisation, EachEffortDiscountsItsOwnPartOfTheMotion) {
  const OdometryStep commanded{2.0, 1.0, 3.0};
  // Unblocked: reported as commanded.
  const OdometryStep free = discount_blocked_motion(commanded, 0.1, 0.1, false);
  EXPECT_EQ(free.forward_cm, 2.0);
  EXPECT_EQ(free.turn_ccw_deg, 3.0);
  EXPECT_EQ(free.blocked_sigma_cm, 0.0);
  EXPECT_EQ(free.blocked_sigma_deg, 0.0);
  // The rear legs' effort 0.7: 30 % of the walk is believed, the rest becomes uncertainty; the
  // turn, which the body makes, is kept.
  const OdometryStep pushing = discount_blocked_motion(commanded, 0.7, 0.0, false);
  EXPECT_NEAR(pushing.forward_cm, 0.6, 1e-12);
  EXPECT_NEAR(pushing.left_cm, 0.3, 1e-12);
  EXPECT_NEAR(pushing.blocked_sigma_cm, 0.7 * std::hypot(2.0, 1.0), 1e-12);
  EXPECT_EQ(pushing.turn_ccw_deg, 3.0);
  EXPECT_EQ(pushing.blocked_sigma_deg, 0.0);
  // The turn effort 0.7: the walk is kept, 30 % of the turn is believed.
  const OdometryStep blocked = discount_blocked_motion(commanded, 0.0, 0.7, false);
  EXPECT_EQ(blocked.forward_cm, 2.0);
  EXPECT_EQ(blocked.blocked_sigma_cm, 0.0);
  EXPECT_NEAR(blocked.turn_ccw_deg, 0.9, 1e-12);
  EXPECT_NEAR(blocked.blocked_sigma_deg, 2.1, 1e-12);
  // Paws pressed count as effort 0.5 at least, for both.
  const OdometryStep pressed = discount_blocked_motion(commanded, 0.0, 0.0, true);
  EXPECT_NEAR(pressed.turn_ccw_deg, 1.5, 1e-12);
  EXPECT_NEAR(pressed.forward_cm, 1.0, 1e-12);
  // The uncertainty reaches the filter's heading variance.
  SelfLocalisation free_filter(league::Team::Blue);
  SelfLocalisation blocked_filter(league::Team::Blue);
  free_filter.reset(Pose{100.0, 100.0, 90.0}, 5.0, 2.0);
  blocked_filter.reset(Pose{100.0, 100.0, 90.0}, 5.0, 2.0);
  for (int i = 0; i < 10; ++i) {
    free_filter.predict(OdometryStep{0.0, 0.0, 0.9});
    blocked_filter.predict(blocked);
  }
  EXPECT_GT(blocked_filter.heading_variance_deg2(), 4.0 * free_filter.heading_variance_deg2());
}

TEST(SelfLocalisation, ApplyOdometryWalksAnArcInTheRobotFrame) {
  const Pose start{100.0, 100.0, 90.0};
  const Pose forward = apply_odometry(start, {10.0, 0.0, 0.0});
  EXPECT_NEAR(forward.y_cm, 110.0, 1e-9);
  const Pose left = apply_odometry(start, {0.0, 10.0, 0.0});
  EXPECT_NEAR(left.x_cm, 90.0, 1e-9);  // facing +y, left is -x
  const Pose turned = apply_odometry(start, {0.0, 0.0, -100.0});
  EXPECT_NEAR(turned.heading_deg, 350.0, 1e-9);
}

// Ball.

struct RollingBall {
  Point position;
  Point velocity_cm_s;
  void roll() {
    const double speed = std::hypot(velocity_cm_s.x_cm, velocity_cm_s.y_cm);
    const double new_speed = std::max(0.0, speed - (40.0 + 0.5 * speed) * kFrameSeconds);
    const double scale = speed > 0.0 ? new_speed / speed : 0.0;
    velocity_cm_s = {velocity_cm_s.x_cm * scale, velocity_cm_s.y_cm * scale};
    position = {position.x_cm + velocity_cm_s.x_cm * kFrameSeconds, position.y_cm + velocity_cm_s.y_cm * kFrameSeconds};
  }
};

TEST(Ball, EstimatesTheVelocityOfARollingBallAndPredictsThroughLostFrames) {
  Robot robot(Pose{181.5, 150.0, 90.0});
  robot.builder.reset_pose(robot.truth);
  RollingBall ball{{101.5, 330.0}, {150.0, 0.0}};
  for (int i = 0; i < 20; ++i) {
    ball.roll();
    robot.frame({}, 0.0, ball.position, {}, false);
  }
  const BallEstimate& estimate = robot.builder.model().ball;
  ASSERT_TRUE(estimate.visible);
  EXPECT_NEAR(estimate.velocity_global_cm_s.x_cm, ball.velocity_cm_s.x_cm, 15.0);
  EXPECT_NEAR(estimate.velocity_global_cm_s.y_cm, ball.velocity_cm_s.y_cm, 15.0);
  // Facing +y, the ball rolling toward +x rolls to the robot's right (+x local).
  EXPECT_NEAR(estimate.velocity_local_cm_s.x_cm, ball.velocity_cm_s.x_cm, 15.0);
  // Ten frames without the ball (it rolls behind a robot): the GPS ball rolls on.
  for (int i = 0; i < 10; ++i) {
    ball.roll();
    robot.frame({}, 0.0, std::nullopt, {}, false);
  }
  EXPECT_FALSE(estimate.visible);
  EXPECT_EQ(estimate.lost_frames, 10);
  EXPECT_LT(league::distance_cm(estimate.global, ball.position), 12.0);
  const Point last_seen = estimate.visual_global;
  EXPECT_GT(league::distance_cm(last_seen, ball.position), 15.0);  // the visual ball stayed behind
}

TEST(Ball, RejectsAnOutlierAndFollowsAKickedBall) {
  Robot robot(Pose{181.5, 150.0, 90.0});
  robot.builder.reset_pose(robot.truth);
  const Point ball{200.0, 260.0};
  for (int i = 0; i < 20; ++i) robot.frame({}, 0.0, ball, {}, false);
  const BallEstimate& estimate = robot.builder.model().ball;
  ASSERT_LT(league::distance_cm(estimate.global, ball), 8.0);
  // One misread orange blob 90 cm off: refused.
  const Point elsewhere{140.0, 330.0};
  robot.frame({}, 0.0, elsewhere, {}, false);
  ASSERT_TRUE(estimate.visible);
  EXPECT_EQ(estimate.outliers_rejected, 1);
  EXPECT_LT(league::distance_cm(estimate.global, ball), 8.0);
  robot.frame({}, 0.0, ball, {}, false);
  EXPECT_EQ(estimate.outliers_rejected, 0);
  // The ball really went there (kicked): after a few frames in a row the filter follows.
  for (int i = 0; i < 5; ++i) robot.frame({}, 0.0, elsewhere, {}, false);
  EXPECT_LT(league::distance_cm(estimate.global, elsewhere), 10.0);
}

TEST(Ball, StaysPutInTheFieldWhileTheRobotWalksAndTurns) {
  Robot robot(Pose{181.5, 150.0, 90.0});
  robot.builder.reset_pose(robot.truth, 2.0, 1.0);
  const Point ball{181.5, 280.0};
  const OdometryStep step{0.8, 0.3, 0.6};
  double worst_global_cm = 0.0;
  double worst_local_cm = 0.0;
  for (int i = 0; i < 60; ++i) {
    const WorldModel& model = robot.frame(step, 0.0, ball, {}, false);
    if (i < 10) continue;  // let the filter settle
    worst_global_cm = std::max(worst_global_cm, league::distance_cm(model.ball.global, ball));
    worst_local_cm =
        std::max(worst_local_cm, league::distance_cm(model.ball.local, league::global_to_local(robot.truth, ball)));
  }
  EXPECT_LT(worst_global_cm, 12.0);
  EXPECT_LT(worst_local_cm, 12.0);
  EXPECT_LT(std::hypot(robot.builder.model().ball.velocity_global_cm_s.x_cm,
                       robot.builder.model().ball.velocity_global_cm_s.y_cm),
            20.0);
}

perception::Percepts ball_at(Point local, std::uint64_t frame) {
  perception::Percepts percepts;
  percepts.frame = frame;
  percepts.image_valid = true;
  percepts.ball.seen = true;
  percepts.ball.local = local;
  percepts.ball.distance_cm = std::hypot(local.x_cm, local.y_cm);
  percepts.ball.heading_deg = league::local_heading_deg(local);
  return percepts;
}

TEST(Ball, WeightedVisualBallFavoursTheNewestAndMovesWithOdometry) {
  WorldModelBuilder builder(league::Team::Blue, 2);
  builder.reset_pose(Pose{181.5, 100.0, 90.0});
  std::uint64_t frame = 0;
  for (double distance : {100.0, 110.0, 120.0, 130.0, 140.0})
    builder.update(ball_at({0.0, distance}, ++frame), {}, {}, {});
  const BallEstimate& ball = builder.model().ball;
  ASSERT_TRUE(ball.weighted_valid);
  EXPECT_NEAR(ball.weighted_distance_cm, 1900.0 / 15.0, 1e-6);  // weights 1..5, newest heaviest
  EXPECT_NEAR(ball.weighted_heading_deg, 0.0, 1e-6);
  // Lost, the robot walks 10 cm forward: both remembered balls come 10 cm closer.
  perception::Percepts nothing;
  nothing.image_valid = true;
  nothing.frame = ++frame;
  BodySensors body;
  body.odometry_forward_cm = 10.0;
  builder.update(nothing, body, {}, {});
  EXPECT_EQ(ball.lost_frames, 1);
  EXPECT_NEAR(ball.weighted_distance_cm, 1900.0 / 15.0 - 10.0, 1e-6);
  EXPECT_NEAR(ball.last_visual_local.y_cm, 130.0, 1e-6);
  EXPECT_NEAR(ball.last_visual.distance_cm, 140.0, 1e-9);  // the percept as it was seen
  // Too old to weigh anything.
  for (int i = 0; i < 31; ++i) {
    nothing.frame = ++frame;
    builder.update(nothing, {}, {}, {});
  }
  EXPECT_FALSE(ball.weighted_valid);
  EXPECT_EQ(ball.lost_frames, 32);
}

TEST(Ball, AHeldBallIsAtTheChinNotLost) {
  // Seen, then grabbed: under the chin the camera cannot see it, but the robot holds it. While
  // held it counts as just seen at the chin; once released the lost frames count from there.
  WorldModelBuilder builder(league::Team::Blue, 2);
  builder.reset_pose(Pose{181.5, 100.0, 90.0});
  std::uint64_t frame = 0;
  builder.update(ball_at({0.0, 25.0}, ++frame), {}, {}, {});
  perception::Percepts nothing;
  nothing.image_valid = true;
  builder.set_ball_held(true);
  BodySensors walking;
  walking.odometry_forward_cm = 1.0;
  for (int i = 0; i < 90; ++i) {
    nothing.frame = ++frame;
    builder.update(nothing, walking, {}, {});
  }
  const BallEstimate& ball = builder.model().ball;
  EXPECT_FALSE(ball.visible);
  EXPECT_EQ(ball.lost_frames, 0);
  EXPECT_NEAR(ball.last_visual_local.x_cm, 0.0, 1e-9);
  EXPECT_NEAR(ball.last_visual_local.y_cm, kHeldBallAheadCm, 1e-9);
  const Point chin = league::local_to_global(builder.model().self.pose, {0.0, kHeldBallAheadCm});
  EXPECT_NEAR(ball.visual_global.x_cm, chin.x_cm, 1e-6);
  EXPECT_NEAR(ball.visual_global.y_cm, chin.y_cm, 1e-6);
  // Released, and not seen: lost from the release, the chin point moving with the body.
  builder.set_ball_held(false);
  for (int i = 0; i < 5; ++i) {
    nothing.frame = ++frame;
    builder.update(nothing, walking, {}, {});
  }
  EXPECT_EQ(ball.lost_frames, 5);
  EXPECT_NEAR(ball.last_visual_local.y_cm, kHeldBallAheadCm - 5.0, 1e-6);
}

TeammateReport teammate(int player, std::uint64_t frame, Point ball, double variance) {
  TeammateReport report;
  report.player = player;
  report.received_frame = frame;
  report.pose = {100.0, 100.0, 90.0};
  report.ball_valid = true;
  report.ball = ball;
  report.ball_variance_cm2 = variance;
  return report;
}

TEST(Wireless, BallFromTwoTeammatesByInverseVarianceAndExpiryAfter45Frames) {
  WorldModelBuilder builder(league::Team::Blue, 4);
  perception::Percepts nothing;
  nothing.image_valid = true;
  nothing.frame = 10;
  TeammateReport penalised = teammate(1, 10, {300.0, 300.0}, 1.0);
  penalised.penalised = true;
  const std::vector<TeammateReport> reports{teammate(2, 10, {100.0, 200.0}, 100.0),
                                            teammate(3, 10, {200.0, 200.0}, 300.0), penalised,
                                            teammate(4, 10, {0.0, 0.0}, 1.0)};  // own echo: ignored
  const WorldModel& model = builder.update(nothing, {}, reports, {});
  ASSERT_TRUE(model.ball.wireless_valid);
  EXPECT_EQ(model.ball.wireless_teammates, 2);
  EXPECT_NEAR(model.ball.wireless_global.x_cm, 125.0, 1e-9);
  EXPECT_NEAR(model.ball.wireless_global.y_cm, 200.0, 1e-9);
  EXPECT_NEAR(model.ball.wireless_variance_cm2, 75.0, 1e-9);
  EXPECT_EQ(model.valid_teammate_count(), 3);  // 1, 2 and 3; never itself
  EXPECT_FALSE(model.teammates[3].has_value());
  nothing.frame = 10 + kTeammateValidFrames;
  builder.update(nothing, {}, {}, {});
  EXPECT_TRUE(model.ball.wireless_valid);
  nothing.frame = 10 + kTeammateValidFrames + 1;
  builder.update(nothing, {}, {}, {});
  EXPECT_FALSE(model.ball.wireless_valid);
  EXPECT_EQ(model.valid_teammate_count(), 0);
  // A fresh message brings one teammate back.
  builder.update(nothing, {}, {teammate(3, nothing.frame, {50.0, 60.0}, 10.0)}, {});
  EXPECT_TRUE(model.ball.wireless_valid);
  EXPECT_NEAR(model.ball.wireless_global.x_cm, 50.0, 1e-9);
}

// Obstacles.

perception::Percepts obstacles_at(const std::vector<Point>& locals, std::uint64_t frame) {
  perception::Percepts percepts;
  percepts.frame = frame;
  percepts.image_valid = true;
  for (Point p : locals) percepts.obstacles.push_back({p, false, true});
  return percepts;
}

TEST(GpsObstacles, CachedGloballyDecayAndCountBetween) {
  WorldModelBuilder builder(league::Team::Blue, 2);
  builder.reset_pose(Pose{181.5, 100.0, 90.0}, 1.0, 0.5);
  std::uint64_t frame = 1;
  // Two frames of the same robot ahead: one feature, not two.
  builder.update(obstacles_at({{0.0, 50.0}, {1.0, 52.0}}, frame++), {}, {}, {});
  const WorldModel& model = builder.update(obstacles_at({{0.5, 50.5}}, frame++), {}, {}, {});
  ASSERT_EQ(model.gps_obstacles.size(), 1u);
  EXPECT_NEAR(model.gps_obstacles[0].global.x_cm, 181.5, 2.0);
  EXPECT_NEAR(model.gps_obstacles[0].global.y_cm, 150.0, 2.0);
  EXPECT_EQ(model.visual_obstacles_in_box(-25.0, 25.0, 20.0, 100.0), 1);  // the dodge box of 4.2.4
  EXPECT_EQ(model.visual_obstacles_in_box(-25.0, 25.0, 60.0, 100.0), 0);
  // Out of sight: the cached feature stays, fading.
  for (int i = 0; i < 10; ++i) builder.update(obstacles_at({}, frame++), {}, {}, {});
  EXPECT_EQ(model.visual_obstacles.size(), 0u);
  ASSERT_EQ(model.gps_obstacles.size(), 1u);
  EXPECT_NEAR(model.gps_obstacles[0].confidence, std::pow(GpsObstacleMap::kDecayPerFrame, 10), 1e-9);
  EXPECT_EQ(model.gps_obstacles_between({181.5, 100.0}, {181.5, 250.0}, 40.0), 1);
  EXPECT_EQ(model.gps_obstacles_between({231.5, 100.0}, {231.5, 250.0}, 40.0), 0);       // 50 cm aside
  EXPECT_EQ(model.gps_obstacles_between({181.5, 100.0}, {181.5, 130.0}, 40.0), 0);       // beyond the ball
  EXPECT_EQ(model.gps_obstacles_between({181.5, 100.0}, {181.5, 250.0}, 40.0, 0.9), 0);  // too faint
  for (int i = 0; i < 80; ++i) builder.update(obstacles_at({}, frame++), {}, {}, {});
  EXPECT_TRUE(model.gps_obstacles.empty());
}

TEST(GpsObstacles, PointsOffTheCarpetAreNotCached) {
  WorldModelBuilder builder(league::Team::Blue, 2);
  builder.reset_pose(Pose{181.5, 100.0, 90.0}, 1.0, 0.5);
  // 30 m ahead (a feature at the horizon) and 3 m to the right, off the carpet; one on it.
  const WorldModel& model = builder.update(obstacles_at({{0.0, 3000.0}, {300.0, 0.0}, {0.0, 80.0}}, 1), {}, {}, {});
  ASSERT_EQ(model.gps_obstacles.size(), 1u);
  EXPECT_NEAR(model.gps_obstacles[0].global.y_cm, 180.0, 1.0);
  EXPECT_EQ(model.visual_obstacles.size(), 3u) << "what is seen this frame is still reported";
}

TEST(GpsObstacles, CacheIsBounded) {
  WorldModelBuilder builder(league::Team::Blue, 2);
  builder.reset_pose(Pose{181.5, 100.0, 90.0});
  std::vector<Point> many;
  for (int i = 0; i < 20; ++i) many.push_back({-150.0 + 16.0 * i, 100.0});
  std::uint64_t frame = 1;
  for (int row = 0; row < 10; ++row) {
    std::vector<Point> shifted = many;
    for (Point& p : shifted) p.y_cm += 16.0 * row;
    builder.update(obstacles_at(shifted, frame++), {}, {}, {});
  }
  EXPECT_EQ(builder.model().gps_obstacles.size(), GpsObstacleMap::kMaxObstacles);
}

// DDS liveliness: a teammate whose process was lost is forgotten at once, reports of it still
// in flight are ignored, and its next message brings it back.
TEST(Wireless, ALostTeammateIsForgottenAtOnceUntilItSpeaksAgain) {
  WorldModelBuilder builder(league::Team::Blue, 3);
  perception::Percepts nothing;
  nothing.image_valid = true;
  nothing.frame = 10;
  const WorldModel& model = builder.update(nothing, {}, {teammate(2, 10, {100.0, 200.0}, 100.0)}, {});
  ASSERT_TRUE(model.teammates[1].has_value());
  nothing.frame = 12;
  builder.forget_teammate(2, 12);
  builder.update(nothing, {}, {teammate(2, 11, {100.0, 200.0}, 100.0)}, {});  // arrived before the loss
  EXPECT_FALSE(model.teammates[1].has_value());
  EXPECT_EQ(model.valid_teammate_count(), 0);
  nothing.frame = 13;
  builder.update(nothing, {}, {teammate(2, 13, {100.0, 200.0}, 100.0)}, {});  // the restarted robot
  EXPECT_TRUE(model.teammates[1].has_value());
  // Not a teammate: refused and counted, nothing forgotten.
  builder.forget_teammate(3, 13);
  builder.forget_teammate(9, 13);
  EXPECT_EQ(model.rejected_inputs, 2u);
  EXPECT_TRUE(model.teammates[1].has_value());
}

TEST(WorldModel, GreenAverageOverThirtyFrames) {
  WorldModelBuilder builder(league::Team::Blue, 2);
  perception::Percepts percepts;
  percepts.image_valid = true;
  std::uint64_t frame = 0;
  for (int i = 0; i < 30; ++i) {
    percepts.frame = ++frame;
    percepts.green_feature_count = 0;
    builder.update(percepts, {}, {}, {});
  }
  EXPECT_DOUBLE_EQ(builder.model().green_feature_average, 0.0);
  for (int i = 0; i < 15; ++i) {
    percepts.frame = ++frame;
    percepts.green_feature_count = 90;
    builder.update(percepts, {}, {}, {});
  }
  EXPECT_EQ(builder.model().green_feature_count, 90);
  EXPECT_DOUBLE_EQ(builder.model().green_feature_average, 45.0);
  // A dropped image is no vision frame: it changes nothing.
  perception::Percepts dropped;
  dropped.frame = ++frame;
  builder.update(dropped, {}, {}, {});
  EXPECT_DOUBLE_EQ(builder.model().green_feature_average, 45.0);
  for (int i = 0; i < 15; ++i) {
    percepts.frame = ++frame;
    builder.update(percepts, {}, {}, {});
  }
  EXPECT_DOUBLE_EQ(builder.model().green_feature_average, 90.0);
}

TEST(WorldModel, GoalsAreOwnAndTargetByTeamColour) {
  for (league::Team team : {league::Team::Blue, league::Team::Red}) {
    WorldModelBuilder builder(team, 2);
    perception::Percepts percepts;
    percepts.image_valid = true;
    percepts.yellow_goal.seen = true;
    percepts.yellow_goal.colour = perception::GoalColour::Yellow;
    percepts.yellow_goal.distance_cm = 200.0;
    const WorldModel& model = builder.update(percepts, {}, {}, {});
    // Blue defends blue, so yellow is its target; red defends yellow.
    EXPECT_EQ(model.target_goal.visible, team == league::Team::Blue);
    EXPECT_EQ(model.own_goal.visible, team == league::Team::Red);
  }
}

TEST(WorldModel, InvalidImageOnlyPredicts) {
  Robot robot(Pose{100.0, 150.0, 45.0});
  robot.builder.reset_pose(robot.truth);
  for (int i = 0; i < 30; ++i) robot.frame({}, 0.0, Point{150.0, 250.0});
  perception::Percepts dropped;
  dropped.frame = ++robot.frame_number;
  dropped.ball.seen = true;  // whatever a dropped frame holds is not looked at
  dropped.beacons.push_back({0, 1.0, 90.0});
  BodySensors body;
  body.odometry_forward_cm = 5.0;
  const Pose before = robot.builder.model().self.pose;
  const WorldModel& model = robot.builder.update(dropped, body, {}, {});
  EXPECT_FALSE(model.ball.visible);
  EXPECT_TRUE(model.beacons.empty());
  EXPECT_NEAR(position_error_cm(model.self.pose, apply_odometry(before, {5.0, 0.0, 0.0})), 0.0, 1e-6);
  EXPECT_EQ(model.rejected_inputs, 0u);
}

TEST(WorldModel, NanInputsAreRejectedAndCounted) {
  Robot robot(Pose{100.0, 150.0, 45.0});
  robot.builder.reset_pose(robot.truth);
  for (int i = 0; i < 30; ++i) robot.frame({}, 0.0, Point{150.0, 250.0});
  const Pose before = robot.builder.model().self.pose;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  perception::Percepts bad = robot.vision.see(robot.truth, 0.0, Point{150.0, 250.0}, ++robot.frame_number);
  bad.beacons.push_back({2, nan, 10.0});
  bad.beacons.push_back({7, 100.0, 10.0});  // no such beacon
  bad.ball.local.x_cm = nan;
  bad.obstacles.push_back({{nan, 40.0}});
  bad.field_line_points.push_back({{10.0, nan}});
  BodySensors body;
  body.odometry_turn_ccw_deg = nan;
  TeammateReport broken = teammate(3, robot.frame_number, {nan, 10.0}, 10.0);
  const WorldModel& model = robot.builder.update(bad, body, {broken}, {});
  EXPECT_EQ(model.rejected_inputs, 7u);
  EXPECT_FALSE(model.last_rejected_input.empty());
  EXPECT_TRUE(std::isfinite(model.self.pose.x_cm) && std::isfinite(model.self.pose.y_cm) &&
              std::isfinite(model.self.pose.heading_deg));
  EXPECT_LT(position_error_cm(model.self.pose, before), 5.0);
  EXPECT_TRUE(std::isfinite(model.ball.global.x_cm) && std::isfinite(model.ball.global.y_cm));
  EXPECT_FALSE(model.ball.visible);
  EXPECT_TRUE(model.gps_obstacles.empty());
  EXPECT_FALSE(model.ball.wireless_valid);
  // Good frames afterwards are used as before.
  for (int i = 0; i < 10; ++i) robot.frame({}, 0.0, Point{150.0, 250.0});
  EXPECT_LT(robot.position_error(), 15.0);
  EXPECT_EQ(robot.builder.model().rejected_inputs, 7u);
}

}  // namespace
}  // namespace fourlegs::localisation
