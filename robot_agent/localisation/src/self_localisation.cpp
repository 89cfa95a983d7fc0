#include "fourlegs/localisation/self_localisation.hpp"

#include <fourlegs/league/angles.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "square.hpp"

namespace fourlegs::localisation {

using detail::sq;

namespace {

// Odometry noise: the walk engine's dead reckoning is off by about 10 % of each component
// (world_sim's odometry model, and the 2005 walk on carpet); the filter assumes 15 % so a
// blocked or pushed robot stays inside its covariance, plus a floor per frame for pushes
// while standing.
constexpr double kOdometryNoiseFraction = 0.15;
constexpr double kOdometryFloorSigmaCm = 0.5;
constexpr double kOdometryFloorSigmaDeg = 0.3;
constexpr double kTurnPerTranslationSigmaDeg = 0.05;  // a straight walk drifts in heading too

// Vision noise. A beacon's distance comes from its height in pixels, so a pixel of error is a
// fixed fraction of the distance; the bearing from the pan joint and the image column.
constexpr double kBeaconDistanceSigmaFraction = 0.12;
constexpr double kBeaconDistanceSigmaFloorCm = 5.0;
constexpr double kBeaconBearingSigmaDeg = 3.0;
constexpr double kClippedBeaconBearingSigmaDeg = 6.0;  // cut by the image border: its centre moves
// A goal's distance comes from the bottom edge of its blob, which robots and the goalie hide.
constexpr double kGoalDistanceSigmaFraction = 0.20;
constexpr double kGoalDistanceSigmaFloorCm = 10.0;
// A goal's edges are found less sharply than a beacon's centre (robots and the goalie in the
// mouth, the edge at the image border): 5 degrees.
constexpr double kGoalBearingSigmaDeg = 5.0;
constexpr double kPostBearingSigmaDeg = 5.0;

// Field line points (thesis 1.4.2). A point's distance comes from the ray through one pixel,
// so its error grows with distance; across the line of sight it is the column's angle. The
// points of one frame share the head's errors (a tilt error moves them all), so each counts
// for less than an independent measurement: its variance is multiplied by the inflation. Line
// points refine a hypothesis but do not weigh it: the lines repeat across the field, so they
// cannot tell one place from another the way a beacon does, and a hypothesis too wide to match
// them (kLineMaxPositionSigmaCm) would otherwise be judged on other terms than the rest.
constexpr double kLineRadialSigmaFloorCm = 2.0;
constexpr double kLineRadialSigmaFraction = 0.06;
constexpr double kLineTangentialSigmaFloorCm = 1.5;
constexpr double kLineTangentialSigmaFraction = 0.02;
constexpr double kLineVarianceInflation = 2.0;
constexpr std::size_t kMaxLinePointsPerFrame = 12;
// Which line a point lies on is decided by the pose: only a hypothesis that knows its place
// better than the lines are apart may match them (the goal box lines are 65 cm from the goal line).
constexpr double kLineMaxPositionSigmaCm = 40.0;
// Chi-square at 99 % for one degree of freedom: a point is matched to the nearest line only,
// so a point of another line must not drag the pose.
constexpr double kLineGate = 6.63;

// Innovation gates: chi-square at 99.9 % for one and two degrees of freedom.
constexpr double kGate1Dof = 10.83;
constexpr double kGate2Dof = 13.82;

// A disagreeing frame: at least half of the best hypothesis's measurements failed the gate, or
// those it passed fit badly: a mean normalised innovation squared per degree of freedom above
// kDisagreementNisPerDof (a right pose exceeds it in under 5 % of frames; a wrong one that
// weak bearings cannot refute, near a corner, exceeds it most of the time).
constexpr double kDisagreementNisPerDof = 4.0;
// Four such frames in a row (about 0.13 s of looking at landmarks) and the robot is taken to
// have been moved: new hypotheses are seeded from what it has seen since the disagreement began.
constexpr int kReseedDisagreementFrames = 4;
// While the disagreement persists the hypotheses' covariances grow by this much a frame, so that
// the landmarks the gate refused are taken again and pull the pose back even when no two of
// them are seen together to seed from (a robot turned by a collision, its odometry unaware).
constexpr double kInflatePositionSigmaCm = 4.0;
constexpr double kInflateHeadingSigmaDeg = 4.0;
// Above this the best hypothesis is lost anyway and seeding is always allowed.
constexpr double kLostPositionVarianceCm2 = 60.0 * 60.0;
constexpr int kSeedIntervalFrames = 5;
// Landmarks are remembered this long (with the odometry since) to pair them into seeds: a head
// scan passes two landmarks in well under this.
constexpr std::uint64_t kSeedMemoryFrames = 45;
// Two remembered landmarks make a seed only when the distance between them as seen matches
// the real one: a pair seen across a teleport (or one misread landmark) fails this.
constexpr double kSeedBaselineToleranceCm = 40.0;
constexpr double kSeedBaselineToleranceFraction = 0.2;
constexpr double kSeedPositionSigmaCm = 30.0;  // at least; more when the landmarks are far
constexpr double kSeedHeadingSigmaDeg = 15.0;
constexpr double kSeedWeight = 0.2;  // of the normalised total: it must earn the rest
// Each candidate is checked against every landmark remembered: only those that explain them
// (mean squared normalised residual per landmark, two degrees of freedom, below chi-square 99 %)
// are kept, and of those the kSeedsPerFrame best.
constexpr double kSeedConsistencyGate = 9.21;
constexpr std::size_t kSeedsPerFrame = 2;
// Sensor resetting while nothing looks wrong: every kExploreIntervalFrames the best seed the
// memory offers is added with a small weight if it is far from every hypothesis. A wrong pose
// that weak bearings cannot refute (one goal seen from a corner, its heading absorbing every
// innovation) then loses to the seed the landmarks prefer; a right one keeps its weight.
constexpr int kExploreIntervalFrames = 15;
constexpr double kExploreSeedWeight = 0.05;
constexpr double kExploreDistanceCm = 40.0;
constexpr double kExploreHeadingDeg = 20.0;

// Merge hypotheses closer than this; drop those whose weight fell below kMinWeight.
constexpr double kMergeDistanceCm = 20.0;
constexpr double kMergeHeadingDeg = 12.0;
constexpr double kMinWeight = 1e-4;

constexpr double kPi = league::kPi;

double wrap_rad(double angle_rad) {
  angle_rad = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (angle_rad <= 0.0) angle_rad += 2.0 * kPi;
  return angle_rad - kPi;
}

league::Pose to_pose(const Eigen::Vector3d& mean) {
  return {mean.x(), mean.y(), league::normaliseAngle_0_360(league::rad_to_deg(mean.z()))};
}

Eigen::Vector3d to_state(const league::Pose& pose) {
  return {pose.x_cm, pose.y_cm, wrap_rad(league::deg_to_rad(pose.heading_deg))};
}

PoseHypothesis make_hypothesis(const league::Pose& pose, double position_sigma_cm, double heading_sigma_deg,
                               double weight) {
  PoseHypothesis hypothesis;
  hypothesis.mean = to_state(pose);
  hypothesis.covariance =
      Eigen::Vector3d(sq(position_sigma_cm), sq(position_sigma_cm), sq(league::deg_to_rad(heading_sigma_deg)))
          .asDiagonal();
  hypothesis.weight = weight;
  return hypothesis;
}

// The landmark's place in the robot-local frame from its distance and relative heading.
league::Point local_point(double distance_cm, double bearing_rad) {
  return {-distance_cm * std::sin(bearing_rad), distance_cm * std::cos(bearing_rad)};
}

// A local point as (forward, left): the axes in which the local-to-global map is a rotation.
Eigen::Vector2d forward_left(league::Point local) { return {local.y_cm, -local.x_cm}; }

}  // namespace

league::Pose apply_odometry(const league::Pose& pose, const OdometryStep& step) {
  const double mid_rad = league::deg_to_rad(pose.heading_deg + step.turn_ccw_deg / 2.0);
  const double c = std::cos(mid_rad);
  const double s = std::sin(mid_rad);
  return {pose.x_cm + step.forward_cm * c - step.left_cm * s, pose.y_cm + step.forward_cm * s + step.left_cm * c,
          league::normaliseAngle_0_360(pose.heading_deg + step.turn_ccw_deg)};
}

SelfLocalisation::SelfLocalisation(league::Team team) {
  const auto beacons = league::beacons_in_team_frame(team);
  for (int i = 0; i < 4; ++i)
    landmark_positions_[static_cast<std::size_t>(i)] = beacons[static_cast<std::size_t>(i)].position;
  landmark_positions_[static_cast<std::size_t>(Landmark::OwnGoal)] = {league::OWN_GOAL_X, league::OWN_GOAL_Y};
  landmark_positions_[static_cast<std::size_t>(Landmark::TargetGoal)] = {league::TARGET_GOAL_X, league::TARGET_GOAL_Y};
  own_goal_colour_ = league::own_goal_colour(team) == league::Colour::Blue ? perception::GoalColour::Blue
                                                                           : perception::GoalColour::Yellow;
  // Nothing known yet: one wide hypothesis at the centre, so seeding starts at the first pair
  // of landmarks (it counts as lost).
  reset(league::Pose{league::kFieldCentre.x_cm, league::kFieldCentre.y_cm, 90.0}, 150.0, 90.0);
}

void SelfLocalisation::reset(const league::Pose& pose, double position_sigma_cm, double heading_sigma_deg) {
  hypotheses_.clear();
  hypotheses_.push_back(make_hypothesis(pose, position_sigma_cm, heading_sigma_deg, 1.0));
  memory_ = {};
  disagreement_frames_ = 0;
}

void SelfLocalisation::seed_at(const std::vector<league::Pose>& poses, double position_sigma_cm,
                               double heading_sigma_deg) {
  if (poses.empty()) return;
  hypotheses_.clear();
  for (const league::Pose& pose : poses) {
    hypotheses_.push_back(
        make_hypothesis(pose, position_sigma_cm, heading_sigma_deg, 1.0 / static_cast<double>(poses.size())));
  }
  memory_ = {};
  disagreement_frames_ = 0;
  ++reseeds_;
}

namespace {

// An effort sensor's reading as the share of the motion blocked: 0 below kBlockedEffortFloor.
double blocked_share(double effort, bool paw_pressed) {
  double blocked = std::isfinite(effort) ? std::clamp(effort, 0.0, 1.0) : 0.0;
  if (paw_pressed) blocked = std::max(blocked, kPawsPressedEffort);
  return blocked < kBlockedEffortFloor ? 0.0 : blocked;
}

}  // namespace

OdometryStep discount_blocked_motion(OdometryStep step, double rear_leg_effort, double turn_effort, bool paw_pressed) {
  const double walk_blocked = blocked_share(rear_leg_effort, paw_pressed);
  if (walk_blocked > 0.0) {
    step.blocked_sigma_cm = walk_blocked * std::hypot(step.forward_cm, step.left_cm);
    step.forward_cm *= 1.0 - walk_blocked;
    step.left_cm *= 1.0 - walk_blocked;
  }
  const double turn_blocked = blocked_share(turn_effort, paw_pressed);
  if (turn_blocked > 0.0) {
    step.blocked_sigma_deg = turn_blocked * std::abs(step.turn_ccw_deg);
    step.turn_ccw_deg *= 1.0 - turn_blocked;
  }
  return step;
}

void SelfLocalisation::predict(const OdometryStep& step) {
  odometry_pose_ = apply_odometry(odometry_pose_, step);
  const double translation_cm = std::hypot(step.forward_cm, step.left_cm);
  const double forward_sigma_cm =
      kOdometryNoiseFraction * std::abs(step.forward_cm) + kOdometryFloorSigmaCm + step.blocked_sigma_cm;
  const double left_sigma_cm =
      kOdometryNoiseFraction * std::abs(step.left_cm) + kOdometryFloorSigmaCm + step.blocked_sigma_cm;
  const double turn_sigma_rad = league::deg_to_rad(kOdometryNoiseFraction * std::abs(step.turn_ccw_deg) +
                                                   kTurnPerTranslationSigmaDeg * translation_cm +
                                                   kOdometryFloorSigmaDeg + step.blocked_sigma_deg);
  const double turn_rad = league::deg_to_rad(step.turn_ccw_deg);
  for (PoseHypothesis& hypothesis : hypotheses_) {
    const double mid_rad = hypothesis.mean.z() + turn_rad / 2.0;
    const double c = std::cos(mid_rad);
    const double s = std::sin(mid_rad);
    const double dx = step.forward_cm * c - step.left_cm * s;
    const double dy = step.forward_cm * s + step.left_cm * c;
    hypothesis.mean += Eigen::Vector3d(dx, dy, turn_rad);
    hypothesis.mean.z() = wrap_rad(hypothesis.mean.z());
    hypothesis.mean.x() = std::clamp(hypothesis.mean.x(), league::kCarpetRect.min_x_cm, league::kCarpetRect.max_x_cm);
    hypothesis.mean.y() = std::clamp(hypothesis.mean.y(), league::kCarpetRect.min_y_cm, league::kCarpetRect.max_y_cm);
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Identity();
    jacobian(0, 2) = -dy;
    jacobian(1, 2) = dx;
    // The forward/left noise rotated into the team frame.
    Eigen::Matrix2d rotation;
    rotation << c, -s, s, c;
    Eigen::Matrix3d noise = Eigen::Matrix3d::Zero();
    noise.topLeftCorner<2, 2>() =
        rotation * Eigen::Vector2d(sq(forward_sigma_cm), sq(left_sigma_cm)).asDiagonal() * rotation.transpose();
    noise(2, 2) = sq(turn_sigma_rad);
    hypothesis.covariance = jacobian * hypothesis.covariance * jacobian.transpose() + noise;
  }
}

void SelfLocalisation::collect_measurements(const perception::Percepts& percepts) {
  measurements_.clear();
  for (const perception::BeaconPercept& beacon : percepts.beacons) {
    if (beacon.beacon_index < 0 || beacon.beacon_index >= 4) continue;
    Measurement m{static_cast<Landmark>(beacon.beacon_index),
                  landmark_positions_[static_cast<std::size_t>(beacon.beacon_index)],
                  league::deg_to_rad(league::normaliseAngle_180(beacon.heading_deg))};
    if (beacon.touches_image_edge) {
      // Partly outside the image: its distance is only a lower bound, so bearing only.
      m.bearing_sigma_rad = league::deg_to_rad(kClippedBeaconBearingSigmaDeg);
    } else {
      m.distance_cm = beacon.distance_cm;
      m.distance_sigma_cm = kBeaconDistanceSigmaFraction * beacon.distance_cm + kBeaconDistanceSigmaFloorCm;
      m.bearing_sigma_rad = league::deg_to_rad(kBeaconBearingSigmaDeg);
      m.memorable = true;
    }
    measurements_.push_back(m);
  }
  for (const perception::GoalPercept* goal : {&percepts.blue_goal, &percepts.yellow_goal}) {
    if (!goal->seen) continue;
    const bool own = goal->colour == own_goal_colour_;
    const Landmark landmark = own ? Landmark::OwnGoal : Landmark::TargetGoal;
    const league::Point centre = landmark_positions_[static_cast<std::size_t>(landmark)];
    if (goal->left_post_visible && goal->right_post_visible && goal->distance_cm > 0.0) {
      // The whole mouth is in the image: its middle, with distance, is a landmark of its own.
      Measurement m{landmark, centre, league::deg_to_rad(league::normaliseAngle_180(goal->centre_heading_deg))};
      m.distance_cm = goal->distance_cm;
      m.distance_sigma_cm = kGoalDistanceSigmaFraction * goal->distance_cm + kGoalDistanceSigmaFloorCm;
      m.bearing_sigma_rad = league::deg_to_rad(kGoalBearingSigmaDeg);
      m.memorable = true;
      measurements_.push_back(m);
    }
    // Each post seen (not an image border) is a bearing. Seen from the field, the target goal's
    // left post has the smaller x and the own goal's the larger.
    const double left_post_x_cm = own ? league::kRightPostXCm : league::kLeftPostXCm;
    const double right_post_x_cm = own ? league::kLeftPostXCm : league::kRightPostXCm;
    if (goal->left_post_visible) {
      Measurement m{landmark,
                    {left_post_x_cm, centre.y_cm},
                    league::deg_to_rad(league::normaliseAngle_180(goal->left_edge_heading_deg))};
      m.bearing_sigma_rad = league::deg_to_rad(kPostBearingSigmaDeg);
      measurements_.push_back(m);
    }
    if (goal->right_post_visible) {
      Measurement m{landmark,
                    {right_post_x_cm, centre.y_cm},
                    league::deg_to_rad(league::normaliseAngle_180(goal->right_edge_heading_deg))};
      m.bearing_sigma_rad = league::deg_to_rad(kPostBearingSigmaDeg);
      measurements_.push_back(m);
    }
  }
}

double SelfLocalisation::update_hypothesis(PoseHypothesis& hypothesis, const Measurement& measurement, bool& accepted,
                                           double& nis_per_dof) const {
  const double dx = measurement.position.x_cm - hypothesis.mean.x();
  const double dy = measurement.position.y_cm - hypothesis.mean.y();
  const double range_sq = std::max(dx * dx + dy * dy, 1.0);
  const double range = std::sqrt(range_sq);
  const double bearing_innovation = wrap_rad(measurement.bearing_rad - (std::atan2(dy, dx) - hypothesis.mean.z()));
  const Eigen::RowVector3d bearing_row(dy / range_sq, -dx / range_sq, -1.0);
  if (measurement.distance_cm) {
    Eigen::Matrix<double, 2, 3> h;
    h.row(0) << -dx / range, -dy / range, 0.0;
    h.row(1) = bearing_row;
    const Eigen::Vector2d innovation(*measurement.distance_cm - range, bearing_innovation);
    const Eigen::Matrix2d r =
        Eigen::Vector2d(sq(measurement.distance_sigma_cm), sq(measurement.bearing_sigma_rad)).asDiagonal();
    const Eigen::Matrix2d s = h * hypothesis.covariance * h.transpose() + r;
    const Eigen::Matrix2d s_inverse = s.inverse();
    const double mahalanobis_sq = innovation.dot(s_inverse * innovation);
    accepted = std::isfinite(mahalanobis_sq) && mahalanobis_sq < kGate2Dof;
    nis_per_dof = accepted ? mahalanobis_sq / 2.0 : kGate2Dof / 2.0;
    // The Gaussian's density, normaliser included: a wide hypothesis that explains everything
    // loosely must not outweigh a tight one that explains it well. A refused measurement
    // scores as if it lay on the gate.
    const double normaliser = 1.0 / std::sqrt(s.determinant());
    if (!accepted) return normaliser * std::exp(-0.5 * kGate2Dof);
    const Eigen::Matrix<double, 3, 2> gain = hypothesis.covariance * h.transpose() * s_inverse;
    const Eigen::Matrix3d i_kh = Eigen::Matrix3d::Identity() - gain * h;
    hypothesis.mean += gain * innovation;
    // Joseph form: stays symmetric positive definite with the small covariances of a settled filter.
    hypothesis.covariance = i_kh * hypothesis.covariance * i_kh.transpose() + gain * r * gain.transpose();
    hypothesis.mean.z() = wrap_rad(hypothesis.mean.z());
    return normaliser * std::exp(-0.5 * mahalanobis_sq);
  }
  const double r = sq(measurement.bearing_sigma_rad);
  const double s = bearing_row * hypothesis.covariance * bearing_row.transpose() + r;
  const double mahalanobis_sq = bearing_innovation * bearing_innovation / s;
  accepted = std::isfinite(mahalanobis_sq) && mahalanobis_sq < kGate1Dof;
  nis_per_dof = accepted ? mahalanobis_sq : kGate1Dof;
  const double normaliser = 1.0 / std::sqrt(s);
  if (!accepted) return normaliser * std::exp(-0.5 * kGate1Dof);
  const Eigen::Vector3d gain = hypothesis.covariance * bearing_row.transpose() / s;
  const Eigen::Matrix3d i_kh = Eigen::Matrix3d::Identity() - gain * bearing_row;
  hypothesis.mean += gain * bearing_innovation;
  hypothesis.covariance = i_kh * hypothesis.covariance * i_kh.transpose() + gain * r * gain.transpose();
  hypothesis.mean.z() = wrap_rad(hypothesis.mean.z());
  return normaliser * std::exp(-0.5 * mahalanobis_sq);
}

void SelfLocalisation::remember(const Measurement& measurement, std::uint64_t frame) {
  Observation& observation = memory_[static_cast<std::size_t>(measurement.landmark)];
  observation.valid = true;
  observation.frame = frame;
  observation.odometry_frame_point =
      league::local_to_global(odometry_pose_, local_point(*measurement.distance_cm, measurement.bearing_rad));
  observation.distance_sigma_cm = measurement.distance_sigma_cm;
  observation.bearing_sigma_rad = measurement.bearing_sigma_rad;
}

std::vector<SelfLocalisation::Seed> SelfLocalisation::seeds_from_memory(std::uint64_t frame,
                                                                        std::uint64_t since_frame) const {
  auto usable = [&](const Observation& o) {
    return o.valid && o.frame >= since_frame && o.frame + kSeedMemoryFrames >= frame;
  };
  // Every usable landmark as it stands now in the robot frame, moved by the odometry since seen.
  std::array<Eigen::Vector2d, kLandmarkCount> now{};
  for (int i = 0; i < kLandmarkCount; ++i) {
    const Observation& o = memory_[static_cast<std::size_t>(i)];
    if (usable(o))
      now[static_cast<std::size_t>(i)] = forward_left(league::global_to_local(odometry_pose_, o.odometry_frame_point));
  }
  std::vector<Seed> seeds;
  for (int i = 0; i < kLandmarkCount; ++i) {
    const Observation& first = memory_[static_cast<std::size_t>(i)];
    if (!usable(first)) continue;
    for (int j = i + 1; j < kLandmarkCount; ++j) {
      const Observation& second = memory_[static_cast<std::size_t>(j)];
      if (!usable(second)) continue;
      const Eigen::Vector2d& a = now[static_cast<std::size_t>(i)];
      const Eigen::Vector2d& b = now[static_cast<std::size_t>(j)];
      const league::Point field_a = landmark_positions_[static_cast<std::size_t>(i)];
      const league::Point field_b = landmark_positions_[static_cast<std::size_t>(j)];
      const Eigen::Vector2d A(field_a.x_cm, field_a.y_cm);
      const Eigen::Vector2d B(field_b.x_cm, field_b.y_cm);
      const double field_baseline_cm = (B - A).norm();
      const double seen_baseline_cm = (b - a).norm();
      if (std::abs(seen_baseline_cm - field_baseline_cm) >
          std::max(kSeedBaselineToleranceCm, kSeedBaselineToleranceFraction * field_baseline_cm)) {
        continue;
      }
      // The rotation that turns the seen baseline into the field's, then the position that puts
      // both landmarks where they are, each weighted by how well its distance is known.
      const double heading_rad =
          wrap_rad(std::atan2(B.y() - A.y(), B.x() - A.x()) - std::atan2(b.y() - a.y(), b.x() - a.x()));
      const Eigen::Rotation2Dd rotation(heading_rad);
      const double weight_a = 1.0 / sq(first.distance_sigma_cm);
      const double weight_b = 1.0 / sq(second.distance_sigma_cm);
      const Eigen::Vector2d position =
          (weight_a * (A - rotation * a) + weight_b * (B - rotation * b)) / (weight_a + weight_b);
      const league::Point p{position.x(), position.y()};
      if (!league::kCarpetRect.contains(p)) continue;
      double residual_sum = 0.0;
      int residual_count = 0;
      for (int k = 0; k < kLandmarkCount; ++k) {
        const Observation& o = memory_[static_cast<std::size_t>(k)];
        if (!usable(o)) continue;
        const league::Point field = landmark_positions_[static_cast<std::size_t>(k)];
        const Eigen::Vector2d predicted = rotation.inverse() * (Eigen::Vector2d(field.x_cm, field.y_cm) - position);
        const Eigen::Vector2d& seen = now[static_cast<std::size_t>(k)];
        const double distance_residual = seen.norm() - predicted.norm();
        const double bearing_residual =
            wrap_rad(std::atan2(seen.y(), seen.x()) - std::atan2(predicted.y(), predicted.x()));
        residual_sum += sq(distance_residual / o.distance_sigma_cm) + sq(bearing_residual / o.bearing_sigma_rad);
        ++residual_count;
      }
      const double score = residual_sum / residual_count;
      if (score > kSeedConsistencyGate) continue;
      // The seed is as uncertain as its worse landmark's distance, and its heading as the
      // baseline's direction through that error.
      const double sigma_cm = std::max({kSeedPositionSigmaCm, first.distance_sigma_cm, second.distance_sigma_cm});
      const double heading_sigma_deg =
          std::max(kSeedHeadingSigmaDeg, league::rad_to_deg(std::atan2(sigma_cm, field_baseline_cm)));
      seeds.push_back({{p.x_cm, p.y_cm, league::normaliseAngle_0_360(league::rad_to_deg(heading_rad))},
                       sigma_cm,
                       heading_sigma_deg,
                       score});
    }
  }
  std::sort(seeds.begin(), seeds.end(), [](const Seed& x, const Seed& y) { return x.score < y.score; });
  if (seeds.size() > kSeedsPerFrame) seeds.resize(kSeedsPerFrame);
  return seeds;
}

void SelfLocalisation::add_seeds(const std::vector<Seed>& seeds, double weight) {
  for (const Seed& seed : seeds) {
    hypotheses_.push_back(make_hypothesis(seed.pose, seed.position_sigma_cm, seed.heading_sigma_deg, weight));
  }
}

void SelfLocalisation::update(const perception::Percepts& percepts, std::uint64_t frame) {
  update_with_landmarks(percepts, frame);
  update_with_field_lines(percepts.field_line_points);
}

namespace {

// One field line point seen from one hypothesis: matched to the nearest painted line, its
// innovation (the point should lie on the line), Jacobian and noise.
struct LinePointInnovation {
  double distance_cm = 0.0;  // from the nearest line: the innovation is -distance_cm
  Eigen::RowVector3d jacobian = Eigen::RowVector3d::Zero();
  double r = 0.0;         // measurement variance along the line's normal
  double s = 0.0;         // innovation variance
  bool accepted = false;  // passed kLineGate
};

LinePointInnovation line_point_innovation(const PoseHypothesis& hypothesis, const perception::FieldLinePoint& point) {
  LinePointInnovation out;
  const double range_cm = point.distance_cm();  // from the robot
  const Eigen::Vector2d relative = Eigen::Rotation2Dd(hypothesis.mean.z()) * forward_left(point.local);
  const Eigen::Vector2d global = hypothesis.mean.head<2>() + relative;
  const league::FieldLineMatch match = league::nearest_field_line({global.x(), global.y()});
  const Eigen::Vector2d normal(match.normal.x_cm, match.normal.y_cm);
  // The point's noise along and across the line of sight, seen along the line's normal.
  const double along_sight = range_cm > 1e-9 ? normal.dot(relative) / range_cm : 0.0;
  const double radial_sigma_cm = kLineRadialSigmaFloorCm + kLineRadialSigmaFraction * range_cm;
  const double tangential_sigma_cm = kLineTangentialSigmaFloorCm + kLineTangentialSigmaFraction * range_cm;
  out.distance_cm = match.distance_cm;
  out.r = kLineVarianceInflation *
          (sq(radial_sigma_cm) * sq(along_sight) + sq(tangential_sigma_cm) * (1.0 - sq(along_sight)));
  out.jacobian << normal.x(), normal.y(), normal.dot(Eigen::Vector2d(-relative.y(), relative.x()));
  out.s = out.jacobian * hypothesis.covariance * out.jacobian.transpose() + out.r;
  const double mahalanobis_sq = sq(out.distance_cm) / out.s;
  out.accepted = std::isfinite(mahalanobis_sq) && mahalanobis_sq < kLineGate;
  return out;
}

void apply_line_point(PoseHypothesis& hypothesis, const LinePointInnovation& innovation) {
  const Eigen::Vector3d gain = hypothesis.covariance * innovation.jacobian.transpose() / innovation.s;
  const Eigen::Matrix3d i_kh = Eigen::Matrix3d::Identity() - gain * innovation.jacobian;
  hypothesis.mean += gain * -innovation.distance_cm;
  hypothesis.mean.z() = wrap_rad(hypothesis.mean.z());
  hypothesis.covariance = i_kh * hypothesis.covariance * i_kh.transpose() + gain * innovation.r * gain.transpose();
}

}  // namespace

void SelfLocalisation::update_with_field_lines(const std::vector<perception::FieldLinePoint>& points) {
  field_line_points_accepted_ = 0;
  // While the landmarks say the pose is wrong, the lines must not hold it: near a wrong pose
  // they are as easily matched to a wrong line, and their updates would shrink the covariance
  // the disagreement is widening to let the landmarks back in.
  if (points.empty() || disagreement_frames_ >= kReseedDisagreementFrames) return;
  // An even spread of at most kMaxLinePointsPerFrame of the frame's points.
  const std::size_t used = std::min(points.size(), kMaxLinePointsPerFrame);
  const auto point = [&](std::size_t k) -> const perception::FieldLinePoint& {
    return points[k * points.size() / used];
  };
  const std::size_t best_index = static_cast<std::size_t>(&best() - hypotheses_.data());
  bool any_updated = false;
  for (std::size_t h = 0; h < hypotheses_.size(); ++h) {
    PoseHypothesis& hypothesis = hypotheses_[h];
    if ((hypothesis.covariance(0, 0) + hypothesis.covariance(1, 1)) / 2.0 > sq(kLineMaxPositionSigmaCm)) continue;
    // The frame's points must fit the pose as it stands: if most miss every line, the pose is
    // off by more than the lines can tell (a turn the odometry missed), and updating point by
    // point would let the first few drag it onto a wrong line that the rest then confirm.
    std::size_t fitting = 0;
    for (std::size_t k = 0; k < used; ++k) {
      fitting += line_point_innovation(hypothesis, point(k)).accepted ? 1 : 0;
    }
    if (2 * fitting < used) continue;
    any_updated = true;
    for (std::size_t k = 0; k < used; ++k) {
      // Recomputed after each update: the mean moved, so the match and the Jacobian may have.
      const LinePointInnovation innovation = line_point_innovation(hypothesis, point(k));
      if (!innovation.accepted) continue;
      if (h == best_index) ++field_line_points_accepted_;
      apply_line_point(hypothesis, innovation);
    }
  }
  if (any_updated) normalise_merge_prune();
}

void SelfLocalisation::update_with_landmarks(const perception::Percepts& percepts, std::uint64_t frame) {
  collect_measurements(percepts);
  if (measurements_.empty()) return;
  const std::size_t best_index = static_cast<std::size_t>(&best() - hypotheses_.data());
  int best_rejected = 0;
  double best_nis_sum = 0.0;
  for (std::size_t h = 0; h < hypotheses_.size(); ++h) {
    PoseHypothesis& hypothesis = hypotheses_[h];
    double likelihood = 1.0;
    for (const Measurement& measurement : measurements_) {
      bool accepted = false;
      double nis_per_dof = 0.0;
      likelihood *= update_hypothesis(hypothesis, measurement, accepted, nis_per_dof);
      if (h == best_index) {
        best_rejected += accepted ? 0 : 1;
        best_nis_sum += nis_per_dof;
      }
    }
    hypothesis.weight *= likelihood;
  }
  for (const Measurement& measurement : measurements_) {
    if (measurement.memorable) remember(measurement, frame);
  }
  // A leaky count: an agreeing frame takes one off, so a few landmarks that the wrong pose
  // happens to explain (a post's bearing along the line of sight) do not hide the move.
  const double best_mean_nis = best_nis_sum / static_cast<double>(measurements_.size());
  if (2 * best_rejected >= static_cast<int>(measurements_.size()) || best_mean_nis > kDisagreementNisPerDof) {
    if (disagreement_frames_ == 0) disagreement_since_frame_ = frame;
    ++disagreement_frames_;
  } else if (disagreement_frames_ > 0) {
    --disagreement_frames_;
  }
  normalise_merge_prune();

  const bool disagreeing = disagreement_frames_ >= kReseedDisagreementFrames;
  if (disagreeing) {
    const Eigen::Matrix3d inflation = Eigen::Vector3d(sq(kInflatePositionSigmaCm), sq(kInflatePositionSigmaCm),
                                                      sq(league::deg_to_rad(kInflateHeadingSigmaDeg)))
                                          .asDiagonal();
    for (PoseHypothesis& hypothesis : hypotheses_) hypothesis.covariance += inflation;
  }
  const bool lost = position_variance_cm2() > kLostPositionVarianceCm2;
  if ((disagreeing || lost) && (!seeded_once_ || frame >= last_seed_frame_ + kSeedIntervalFrames)) {
    // A moved robot's memory from before the move is wrong: use only what it saw since.
    const std::vector<Seed> seeds = seeds_from_memory(frame, disagreeing ? disagreement_since_frame_ : 0);
    if (!seeds.empty()) {
      add_seeds(seeds, kSeedWeight);
      ++reseeds_;
      last_seed_frame_ = frame;
      seeded_once_ = true;
      normalise_merge_prune();
    }
  } else if (frame >= last_seed_frame_ + kExploreIntervalFrames) {
    std::vector<Seed> seeds = seeds_from_memory(frame, 0);
    const double explore_heading_rad = league::deg_to_rad(kExploreHeadingDeg);
    std::erase_if(seeds, [&](const Seed& seed) {
      const Eigen::Vector3d state = to_state(seed.pose);
      return std::any_of(hypotheses_.begin(), hypotheses_.end(), [&](const PoseHypothesis& h) {
        return (state.head<2>() - h.mean.head<2>()).norm() < kExploreDistanceCm &&
               std::abs(wrap_rad(state.z() - h.mean.z())) < explore_heading_rad;
      });
    });
    last_seed_frame_ = frame;
    if (!seeds.empty()) {
      seeds.resize(1);
      add_seeds(seeds, kExploreSeedWeight);
      normalise_merge_prune();
    }
  }
}

void SelfLocalisation::normalise_merge_prune() {
  // A robot is always on the carpet: a correction that carries a hypothesis beyond it (a far
  // landmark seen at a wrong distance) is pulled back to its edge.
  for (PoseHypothesis& hypothesis : hypotheses_) {
    hypothesis.mean.x() = std::clamp(hypothesis.mean.x(), league::kCarpetRect.min_x_cm, league::kCarpetRect.max_x_cm);
    hypothesis.mean.y() = std::clamp(hypothesis.mean.y(), league::kCarpetRect.min_y_cm, league::kCarpetRect.max_y_cm);
  }
  double total = 0.0;
  for (const PoseHypothesis& hypothesis : hypotheses_) total += hypothesis.weight;
  if (!(total > 0.0) || !std::isfinite(total)) {
    for (PoseHypothesis& hypothesis : hypotheses_) hypothesis.weight = 1.0;
    total = static_cast<double>(hypotheses_.size());
  }
  for (PoseHypothesis& hypothesis : hypotheses_) hypothesis.weight /= total;
  std::stable_sort(hypotheses_.begin(), hypotheses_.end(),
                   [](const PoseHypothesis& a, const PoseHypothesis& b) { return a.weight > b.weight; });
  const double merge_heading_rad = league::deg_to_rad(kMergeHeadingDeg);
  for (std::size_t i = 0; i < hypotheses_.size(); ++i) {
    for (std::size_t j = i + 1; j < hypotheses_.size();) {
      PoseHypothesis& a = hypotheses_[i];
      const PoseHypothesis& b = hypotheses_[j];
      Eigen::Vector3d difference = b.mean - a.mean;
      difference.z() = wrap_rad(difference.z());
      if (difference.head<2>().norm() > kMergeDistanceCm || std::abs(difference.z()) > merge_heading_rad) {
        ++j;
        continue;
      }
      // Moment matching: the merged Gaussian has the pair's mean and spread.
      const double weight = a.weight + b.weight;
      const double share_b = weight > 0.0 ? b.weight / weight : 0.5;
      const Eigen::Vector3d mean_offset = share_b * difference;
      const Eigen::Vector3d a_offset = -mean_offset;
      const Eigen::Vector3d b_offset = difference - mean_offset;
      a.covariance = (1.0 - share_b) * (a.covariance + a_offset * a_offset.transpose()) +
                     share_b * (b.covariance + b_offset * b_offset.transpose());
      a.mean += mean_offset;
      a.mean.z() = wrap_rad(a.mean.z());
      a.weight = weight;
      hypotheses_.erase(hypotheses_.begin() + static_cast<std::ptrdiff_t>(j));
    }
  }
  while (hypotheses_.size() > 1 &&
         (hypotheses_.size() > static_cast<std::size_t>(kMaxHypotheses) || hypotheses_.back().weight < kMinWeight)) {
    hypotheses_.pop_back();
  }
  total = 0.0;
  for (const PoseHypothesis& hypothesis : hypotheses_) total += hypothesis.weight;
  for (PoseHypothesis& hypothesis : hypotheses_) hypothesis.weight /= total;
}

const PoseHypothesis& SelfLocalisation::best() const {
  return *std::max_element(hypotheses_.begin(), hypotheses_.end(),
                           [](const PoseHypothesis& a, const PoseHypothesis& b) { return a.weight < b.weight; });
}

league::Pose SelfLocalisation::best_pose() const { return to_pose(best().mean); }

double SelfLocalisation::position_variance_cm2() const {
  const Eigen::Matrix3d& p = best().covariance;
  return (p(0, 0) + p(1, 1)) / 2.0;
}

double SelfLocalisation::heading_variance_deg2() const { return sq(league::rad_to_deg(1.0)) * best().covariance(2, 2); }

double SelfLocalisation::best_weight() const { return best().weight; }

}  // namespace fourlegs::localisation
