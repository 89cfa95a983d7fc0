#pragma once
// Self localisation (thesis 1.4.2: "a multi-modal Kalman Filter for self localisation [that]
// updates its position using landmarks (i.e. beacons and goals)"). Each hypothesis is an
// extended Kalman filter over (x, y, heading) in the robot's team frame; hypotheses are weighted
// by how well they predict what is seen, merged when close, pruned to kMaxHypotheses, and new
// ones are seeded from the landmarks when the filter persistently disagrees with them (the
// referee moved the robot) or from the game state when a penalty ends.

#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/penalties.hpp>
#include <fourlegs/perception/percepts.hpp>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace fourlegs::localisation {

// Odometry of one frame, robot frame (what the walk engine reports).
struct OdometryStep {
  double forward_cm = 0.0;
  double left_cm = 0.0;
  double turn_ccw_deg = 0.0;
  // Extra translational uncertainty (cm, one sigma) of a step the body may not have made: the
  // walk engine reports the commanded motion, which a blocked robot does not carry out.
  double blocked_sigma_cm = 0.0;
  double blocked_sigma_deg = 0.0;  // the same for the turn: a robot pressed against another turns less
};

// A robot whose legs are loaded this hard (the effort sensors, 0..1, ers7/body.hpp) or whose paws
// press against something is blocked: its odometry reports the walk it was told to do, not
// what it did. The rear legs' effort discounts the translation, the turn effort the turn (a robot
// dribbling straight on while another turns it walks as told, and turns as not told); pressed
// paws count as kPawsPressedEffort for both. Each blocked part is scaled by (1 - effort) and what
// was removed is added as uncertainty. (Turned the other way by another robot, with no forward
// effort and no paw, a body made 15 degrees of a reported -120 in 2 s, world_sim's physics_test.
// In simulated play a robot with both paws pressed and effort 0.7 turned at 15 % of its
// commanded rate; the full commanded turn made its heading 100 degrees wrong in 3 s.) The
// discount by the larger of both efforts, for translation and turn alike, took a dribbling
// robot's forward walk away while another held its turn. Heading sigma for a turn effort with no
// turn commanded (effort * ers7::kTurnEffortReferenceDegS a second) was tried: over play_bench's
// 16 seeds it left more runs over 1 m (21 against 17) and a worse worst seed (p95 56 cm against 40).
inline constexpr double kBlockedEffortFloor = 0.3;
inline constexpr double kPawsPressedEffort = 0.5;
OdometryStep discount_blocked_motion(OdometryStep step, double rear_leg_effort, double turn_effort, bool paw_pressed);

// Moves a pose by one odometry step, turning half before and half after the translation (the
// midpoint rule, so a walk on an arc lands where it should).
league::Pose apply_odometry(const league::Pose& pose, const OdometryStep& step);

// Where a penalised robot comes back (league::kPenaltyReturnPoseTeamFrame: own half, beside the
// halfway line, facing the target goal) and its mirror image across the field's long axis,
// where a human referee may just as well put it.
inline constexpr std::array<league::Pose, 2> kPenaltyReturnPoses{{
    league::kPenaltyReturnPoseTeamFrame,
    {league::kFieldWidthCm - league::kPenaltyReturnPoseTeamFrame.x_cm, league::kPenaltyReturnPoseTeamFrame.y_cm,
     league::kPenaltyReturnPoseTeamFrame.heading_deg},
}};

// A landmark of the team frame the filter measures: the four beacons, then the own and the
// target goal (the middle of the mouth, on the goal line).
enum class Landmark : int { Beacon0, Beacon1, Beacon2, Beacon3, OwnGoal, TargetGoal };
inline constexpr int kLandmarkCount = 6;

struct PoseHypothesis {
  Eigen::Vector3d mean;        // x_cm, y_cm, heading_rad (kept in (-pi, pi])
  Eigen::Matrix3d covariance;  // cm^2 and rad^2
  double weight = 1.0;
};

class SelfLocalisation {
 public:
  // At most this many hypotheses survive a frame: enough for the two or three places a robot
  // can be confused between plus a fresh seed, few enough to stay far below 0.1 ms a frame.
  static constexpr int kMaxHypotheses = 6;

  explicit SelfLocalisation(league::Team team);

  // Forgets everything and starts from one hypothesis at `pose` with the given spread.
  void reset(const league::Pose& pose, double position_sigma_cm, double heading_sigma_deg);
  // Replaces the hypotheses by one per pose, equally weighted (the penalty return hint).
  void seed_at(const std::vector<league::Pose>& poses, double position_sigma_cm, double heading_sigma_deg);

  void predict(const OdometryStep& step);
  // One frame of landmarks: the beacons and the goals of `percepts` (the goals by colour), then
  // its field line points, each matched to the nearest painted line of every hypothesis.
  // `frame` stamps the landmark memory the seeds are made from.
  void update(const perception::Percepts& percepts, std::uint64_t frame);

  const PoseHypothesis& best() const;
  const std::vector<PoseHypothesis>& hypotheses() const { return hypotheses_; }
  league::Pose best_pose() const;        // heading in [0, 360)
  double position_variance_cm2() const;  // of the best hypothesis
  double heading_variance_deg2() const;
  double best_weight() const;
  int disagreement_frames() const { return disagreement_frames_; }
  std::uint64_t reseeds() const { return reseeds_; }
  // Field line points of the last frame that the best hypothesis took (passed the gate).
  int field_line_points_accepted() const { return field_line_points_accepted_; }

 private:
  struct Observation {
    bool valid = false;
    std::uint64_t frame = 0;
    league::Point odometry_frame_point;  // the landmark where odometry alone put it then
    double distance_sigma_cm = 0.0;
    double bearing_sigma_rad = 0.0;
  };
  struct Seed {
    league::Pose pose;
    double position_sigma_cm = 0.0;
    double heading_sigma_deg = 0.0;
    double score = 0.0;  // mean squared normalised residual over the remembered landmarks
  };
  struct Measurement {
    Landmark landmark;
    league::Point position;    // the landmark's place in the team frame
    double bearing_rad = 0.0;  // relative heading, positive left
    std::optional<double> distance_cm;
    double bearing_sigma_rad = 0.0;
    double distance_sigma_cm = 0.0;
    bool memorable = false;  // a whole landmark with its distance: seeds are made of it
  };

  void update_with_landmarks(const perception::Percepts& percepts, std::uint64_t frame);
  void update_with_field_lines(const std::vector<perception::FieldLinePoint>& points);
  void collect_measurements(const perception::Percepts& percepts);
  // Updates one hypothesis with one measurement; returns its likelihood, whether the gate
  // accepted it and its normalised innovation squared per degree of freedom.
  double update_hypothesis(PoseHypothesis& hypothesis, const Measurement& measurement, bool& accepted,
                           double& nis_per_dof) const;
  void remember(const Measurement& measurement, std::uint64_t frame);
  std::vector<Seed> seeds_from_memory(std::uint64_t frame, std::uint64_t since_frame) const;
  void add_seeds(const std::vector<Seed>& seeds, double weight);
  void normalise_merge_prune();

  std::array<league::Point, kLandmarkCount> landmark_positions_{};
  perception::GoalColour own_goal_colour_ = perception::GoalColour::Blue;
  std::vector<PoseHypothesis> hypotheses_;
  std::vector<Measurement> measurements_;
  std::array<Observation, kLandmarkCount> memory_{};
  league::Pose odometry_pose_{0.0, 0.0, 90.0};  // dead reckoning alone, in its own frame
  int disagreement_frames_ = 0;
  std::uint64_t disagreement_since_frame_ = 0;
  std::uint64_t last_seed_frame_ = 0;
  bool seeded_once_ = false;
  std::uint64_t reseeds_ = 0;
  int field_line_points_accepted_ = 0;
};

}  // namespace fourlegs::localisation
