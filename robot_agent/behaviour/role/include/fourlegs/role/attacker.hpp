#pragma once

#include <array>
#include <optional>

#include "fourlegs/ers7/walk.hpp"
#include "fourlegs/league/field.hpp"
#include "fourlegs/league/frames.hpp"

// The attacker's sub-behaviours, thesis 6.2, as decision functions: back off (6.2.1), own goal
// box avoidance (6.2.2), active localisation (6.2.3), the action reselection exceptions
// (6.2.4) and the dodgy dog triggers (6.2.5). Team frame, cm.

namespace fourlegs::role {

// 6.2.1's ball distances: the attacker only backs off from a ball that is far away.
inline constexpr double kAttackerBackOffMinBallDistanceCm = 200.0;
// 6.2.1: "must not have tried to grab the ball in the last 5 vision frames".
inline constexpr int kAttackerBackOffGrabAttemptFrames = 5;

struct AttackerBackOffInput {
  bool stuck = false;                             // 6.3.2's detection
  std::optional<double> visual_ball_distance_cm;  // none: the ball is not seen (counts as far)
  double gps_ball_distance_cm = 0.0;
  bool has_grabbed_ball = false;
  std::optional<int> frames_since_grab_attempt;  // none: never tried
};

// 6.2.1 Back Off Mechanism: the attacker's (stronger) back off trigger criteria, all five.
bool should_attacker_back_off(const AttackerBackOffInput& input);

// 6.2.2 Own Goal Box Avoidance: the three cases of Figure 6.2. None = not triggered (the ball
// is not in the own goal box, or the attacker has grabbed it).
enum class GoalBoxAvoidanceCase { None = 0, FarAway = 1, NextToBox = 2, InFrontOfBox = 3 };

// "Far away from its own goal" = outside the goal box grown by this much on its sides and front.
inline constexpr double kGoalBoxAvoidanceNearCm = 50.0;
// Case 2 walks to the box's front corner on its side, this far outside it along each axis.
inline constexpr double kGoalBoxAvoidanceCornerMarginCm = 15.0;
// Case 3 stands beside the ball, this far to the side, this far in front of the box line.
inline constexpr double kGoalBoxAvoidanceBesideBallCm = 35.0;
inline constexpr double kGoalBoxAvoidanceFrontMarginCm = 15.0;

struct GoalBoxAvoidance {
  GoalBoxAvoidanceCase avoidance_case = GoalBoxAvoidanceCase::None;
  league::Point target;  // where to walk; the ball itself in case 1 (and None)
};

struct GoalBoxAvoidanceInput {
  league::Point self;
  league::Point ball;  // global
  bool has_grabbed_ball = false;
};

// 6.2.2 Own Goal Box Avoidance: which case applies and the point to walk to. A robot inside the
// box (x between its sides) counts as in front of it, so case 3 walks it out forwards.
GoalBoxAvoidance own_goal_box_avoidance(const GoalBoxAvoidanceInput& input);

// 6.2.3's triggers. The thesis gives no numbers; these are ours.
inline constexpr int kActiveLocaliseMinBallSeenFrames = 3;         // "the past 3 vision frames" (thesis)
inline constexpr int kActiveLocaliseMinFramesSinceLast = 90;       // "not recently": 3 s
inline constexpr double kActiveLocaliseMinBallDistanceCm = 100.0;  // "still far away"
inline constexpr double kActiveLocaliseMaxBallHeadingDeg = 20.0;   // "straight ahead"
inline constexpr double kActiveLocaliseMaxBallSpeedCmS = 30.0;     // "not moving fast"
inline constexpr int kActiveLocaliseMaxObstaclePoints = 5;         // "not too many obstacle features"
// "A beacon which the attacker can look at": within the head's pan range (reference-facts,
// ERS-7 pan -93..93) less a margin for the beacon's width in the image.
inline constexpr double kActiveLocaliseMaxBeaconHeadingDeg = 85.0;

struct ActiveLocalisationInput {
  league::Pose self;  // global
  int ball_seen_frames_in_row = 0;
  std::optional<int> frames_since_active_localisation;  // none: never
  double ball_distance_cm = 0.0;
  double ball_heading_deg = 0.0;  // relative, positive left
  double ball_speed_cm_s = 0.0;
  int obstacle_points_to_ball = 0;
  std::array<league::Point, 4> beacons{};  // global, in the team frame
};

// The beacon the attacker can look at (smallest |relative heading| within the pan range).
std::optional<league::Point> lookable_beacon(const ActiveLocalisationInput& input);

// 6.2.3 Active Localisation: all six triggers.
bool should_actively_localise(const ActiveLocalisationInput& input);

// 6.2.4's "ball is close to the attacker": ApproachBall's CLOSE_DISTANCE (reference-facts).
inline constexpr double kReselectCloseBallCm = 40.0;

struct ActionReselectionInput {
  bool action_finished = true;  // no action in progress counts as finished
  double ball_distance_cm = 0.0;
  bool action_requires_grab = false;
  double grab_activate_distance_cm = 0.0;  // the selected action's activate distance (AAS)
  bool has_grabbed_ball = false;
  bool started_kicking = false;
};

// 6.2.4 Action Selection: the attacker reselects its action every frame except while one of the
// four exceptional conditions holds, when it keeps the selected action until that finishes.
bool reselection_exception_holds(const ActionReselectionInput& input);
bool should_reselect_action(const ActionReselectionInput& input);

// 6.2.5 criterion 5: half of the maximum forward speed (Skelliptical fast forward, 40.6 cm/s).
inline constexpr double kDefaultMaxForwardCmS = ers7::kSkellipticalFastLimits.forward_cm_s;

struct DodgyDogTriggerInput {
  bool has_grabbed_ball = false;
  bool started_grab_motion = false;
  double ball_distance_cm = 0.0;
  double grab_activate_distance_cm = 0.0;
  double forward_cm_s = 0.0;  // the walk components the attacker has specified
  double left_cm_s = 0.0;
  double max_forward_cm_s = kDefaultMaxForwardCmS;
};

// 6.2.5 Dodgy Dog: the five attacker-specific trigger criteria (the obstacle check itself is the
// dodgy dog skill's).
bool should_attacker_dodgy_dog(const DodgyDogTriggerInput& input);

}  // namespace fourlegs::role
