#pragma once
// Attacker action selection (thesis chapter 5, "AAS"): which action the attacker takes on the
// ball, with its desired attack direction (DAD) and activate distance. Pure functions of small
// input structs, so the attacker role fills them from the world model and tests from hand-made
// situations. Frames are the team frame of reference-facts: own goal at (W/2, 0), target goal at
// (W/2, L), headings CCW from +x (90 faces the target goal); a relative heading is positive to
// the left. Every reading of an unclear point is listed in docs/traceability_chapter5.md.

#include <fourlegs/ers7/body.hpp>
#include <fourlegs/league/frames.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fourlegs::skill {

// The action types the algorithms of 5.3 return (5.2.1). GRAB_DRIBBLE and GRAB_DRIBBLE_DAD
// are one action: both grab dribble toward the returned DAD, PerformToDAD (Algorithm 4.3); the
// DAD of every action but GRAB_DRIBBLE_TARGET_GOAL is meaningful (5.2.1). Dodge, edge and the
// time elapsed action are not selected here: PerformToDAD and PerformToTargetGoal enter them
// from inside a grab (Algorithms 4.1, 4.3).
enum class AttackerActionType : std::uint8_t {
  Dribble,                  // DRIBBLE: walk straight into the ball, the chest bumps it (5.2.1)
  UpennLeft,                // UPENN_LEFT: left-leg side swipe, the ball goes to the robot's right
  UpennRight,               // UPENN_RIGHT: right-leg side swipe, the ball goes to the robot's left
  GrabDribbleToDad,         // GRAB_DRIBBLE / GRAB_DRIBBLE_DAD: grab, PerformToDAD (Algorithm 4.3)
  GrabDribbleToTargetGoal,  // GRAB_DRIBBLE_TARGET_GOAL: grab, PerformToTargetGoal (Algorithm 4.1)
  AvoidOwnGoal,             // AVOID_OWN_GOAL: get behind the ball, off the line to the own goal
};

// The thesis's name ("DRIBBLE", "UPENN_LEFT", "GRAB_DRIBBLE_DAD", ...).
std::string_view attacker_action_name(AttackerActionType type);
// The grab dribble actions start with a grab (chapter 3).
bool requires_grab(AttackerActionType type);

// Every algorithm returns AUTO as the activate distance, "the ball distance to be reached before
// a desired action should be invoked" (5.2.1): the action's own distance, which these are.
// The grab fires within GRAB_DIST (3.2.7, reference-facts); a side swipe hits only a ball in
// reach, as close as a grab; dribble and own goal avoidance take over from the approach at
// ApproachBall's CLOSE_DISTANCE (3.3, reference-facts), where the robot starts lining up.
inline constexpr double kGrabActivateDistanceCm = ers7::GRAB_DIST;
inline constexpr double kUpennKickActivateDistanceCm = ers7::GRAB_DIST;
inline constexpr double kDribbleActivateDistanceCm = 40.0;       // CLOSE_DISTANCE
inline constexpr double kAvoidOwnGoalActivateDistanceCm = 40.0;  // CLOSE_DISTANCE
double auto_activate_distance_cm(AttackerActionType type);

struct AttackerAction {
  AttackerActionType type = AttackerActionType::GrabDribbleToDad;
  double dad_deg = 0.0;  // desired attack direction: global heading in [0, 360)
  // AUTO (every algorithm of 5.3) resolved by auto_activate_distance_cm.
  bool activate_distance_auto = true;
  double activate_distance_cm = 0.0;
  // The line of the thesis's pseudo-code that returned it, e.g. "Algorithm 5.3 line 12", so a
  // probe or a test can tell branches with the same action apart.
  std::string_view selected_by;
};

// What the algorithms of 5.3 read, in the team frame.
struct AttackerSituation {
  double self_heading_deg = 90.0;  // selfH, global; any value, normalised to [0, 360)
  league::Point ball;              // ballX, ballY, global
  double ball_heading_deg = 0.0;   // ballH, relative to the robot, positive to the left
  bool grabbed = false;            // "a robot has grabbed the ball already"
  bool contested = false;          // 5.2.5, from is_ball_contested()
  bool own_goal_visible = false;   // "the own goal is visible" (Algorithms 5.2, 5.4)
};

// Empty when every number is finite, else what is wrong and how to fix it.
std::optional<std::string> validate(const AttackerSituation& situation);

// 5.2.2 Field division. The two red lines of Figure 5.1 at 0.4 L and 0.6 L (Algorithm 5.1).
inline constexpr double kDefensiveThirdEndFraction = 0.4;
inline constexpr double kMiddleThirdEndFraction = 0.6;
enum class FieldThird : std::uint8_t { Defensive, Middle, Offensive };
FieldThird field_third(double ball_y_cm);

// Near the left or right edge: "within 60 cm" of it (4.2.5, reference-facts). Figure 5.1's
// blue lines widen the edge area in the offensive third; the thesis gives no width for it, so
// it is the 2005 code's 100 cm, from the offensive third's start (0.6 L) on.
inline constexpr double kEdgeWidthCm = 60.0;
inline constexpr double kOffensiveEdgeWidthCm = 100.0;
double edge_width_cm(double ball_y_cm);
bool ball_near_left_edge(league::Point ball);
bool ball_near_right_edge(league::Point ball);
bool ball_near_edge(league::Point ball);

// The top left and top right corners of Figure 5.1, where the attacker crosses the ball into
// the goal box: the triangles cut off by lines at 45 degrees through the points kCornerLegCm
// from the corner along the touch line and along the goal line (the 2005 code's triangle, with
// the top right one mirrored, which reference-facts lists as a defect of that code).
inline constexpr double kCornerLegCm = 100.0;
bool ball_in_top_left_corner(league::Point ball);
bool ball_in_top_right_corner(league::Point ball);
bool ball_in_top_corner(league::Point ball);

// 5.2.5 Contested ball detection: contested when one of the three criteria holds. The thesis
// says "enough" obstacle features without a number; one robot leaves about two GPS obstacle
// features (the obstacle map merges points within 15 cm; a robot is about 30 cm long), so
// "enough" is two, between robot and ball and behind the robot alike. The counting areas are
// the 2005 code's: a 50 cm wide corridor from the robot to 30 cm beyond the ball, and one from
// 35 cm behind the robot to the robot.
inline constexpr int kMinGpsObstaclesBetweenRobotAndBall = 2;
inline constexpr int kMinGpsObstaclesBehindRobot = 2;
inline constexpr double kContestedCorridorWidthCm = 50.0;
inline constexpr double kContestedCorridorBeyondBallCm = 30.0;
inline constexpr double kContestedBehindRobotCm = 35.0;
// Criterion 2: "both left and right rear rotator joints' max step PWM values exceed a
// threshold. Currently, the threshold is set to 800."
inline constexpr double kRearRotatorPwmThreshold = 800.0;

struct ContestedBallInputs {
  int gps_obstacles_between_robot_and_ball = 0;
  int gps_obstacles_behind_robot = 0;
  double left_rear_rotator_max_step_pwm = 0.0;
  double right_rear_rotator_max_step_pwm = 0.0;
  bool left_front_paw_hit = false;  // front paw (feet) sensors
  bool right_front_paw_hit = false;
};

struct ContestedBall {
  bool contested = false;
  bool by_gps_obstacles = false;    // criterion 1
  bool by_rear_leg_effort = false;  // criterion 2
  bool by_front_paws = false;       // criterion 3
};

std::optional<std::string> validate(const ContestedBallInputs& inputs);
// A criterion whose inputs are invalid (negative counts, non-finite PWM) does not hold.
ContestedBall is_ball_contested(const ContestedBallInputs& inputs);

// The angles of 5.3, by the thesis's names. Global headings are in [0, 360), the differences
// selfH2...H in (-180, 180]; a difference below 0 means the heading lies to the robot's left.
double selfH2BallH(double selfH_deg, double ballH_deg);  // normaliseAngle_0_360(selfH + ballH)
// normaliseAngle_180(selfH2BallH - ballH2...H): selfH2OGoalH, selfH2TGoalH, selfH2CenterH, ...
double selfH2(double selfH2BallH_deg, double ballH2Target_deg);
double ballH2OGoalH(league::Point ball);        // to (OWN_GOAL_X, OWN_GOAL_Y)
double ballH2MinOGoalBoxH(league::Point ball);  // to (MIN_GOALBOX_EDGE_X, OWN_GOAL_Y)
double ballH2MaxOGoalBoxH(league::Point ball);  // to (MAX_GOALBOX_EDGE_X, OWN_GOAL_Y)
// Up the field and toward the middle: to (FIELD_WIDTH / 2, ballY + 200).
inline constexpr double kCenterAheadCm = 200.0;
double ballH2CenterH(league::Point ball);
// The target goal aim differs per section of 5.3: TARGET_GOAL_Y - 50 before Algorithms 5.4-5.5,
// tGoalY = TARGET_GOAL_Y + 20 before 5.6-5.9, TARGET_GOAL_Y before 5.10.
inline constexpr double kMiddleThirdTGoalYOffsetCm = -50.0;
inline constexpr double kOffensiveTGoalYOffsetCm = 20.0;
inline constexpr double kCrossingBeforeTGoalYCm = 40.0;   // ballH2CrossingH aims at tGoalY - 40
double ballH2TGoalH_middle_third(league::Point ball);     // to (TARGET_GOAL_X, TARGET_GOAL_Y - 50)
double ballH2TGoalH_offensive_third(league::Point ball);  // to (TARGET_GOAL_X, tGoalY)
double ballH2CrossingH(league::Point ball);               // to (TARGET_GOAL_X, tGoalY - 40)
double ballH2TGoalH_in_edge(league::Point ball);          // to (TARGET_GOAL_X, TARGET_GOAL_Y)

// The angle lists before each algorithm, evaluated for one situation.
struct DefensiveThirdAngles {  // before Algorithms 5.2 and 5.3
  double selfH2BallH, ballH2OGoalH, ballH2MinOGoalBoxH, ballH2MaxOGoalBoxH, selfH2OGoalH;
  double ballH2CenterH, selfH2CenterH;
  // Algorithm 5.2 lines 8-21 use these, which its list does not define: 5.4's definitions.
  double ballH2TGoalH, selfH2TGoalH;
};
struct MiddleThirdAngles {  // before Algorithms 5.4 and 5.5
  double selfH2BallH, ballH2OGoalH, selfH2OGoalH, ballH2TGoalH, selfH2TGoalH, ballH2CenterH, selfH2CenterH;
};
struct OffensiveThirdAngles {  // before Algorithms 5.6 to 5.9
  double selfH2BallH, ballH2TGoalH, selfH2TGoalH, ballH2CrossingH, selfH2CrossingH, ballH2CenterH, selfH2CenterH;
};
struct EdgeAngles {  // before Algorithm 5.10
  double selfH2BallH, ballH2TGoalH;
  double selfH2TGoalH;  // the algorithm's selfH2GoalH, which its list does not define
};
DefensiveThirdAngles defensive_third_angles(const AttackerSituation& s);
MiddleThirdAngles middle_third_angles(const AttackerSituation& s);
OffensiveThirdAngles offensive_third_angles(const AttackerSituation& s);
EdgeAngles edge_angles(const AttackerSituation& s);

// 5.2.3 Desired attack direction, by region: the DAD the selection gives for a free ball (not
// grabbed, not contested) when the robot is not facing its own goal. Defensive third: up the
// field toward the middle (ballH2CenterH); middle third: the target goal (5.4's ballH2TGoalH);
// near an edge of either: SelectInEdge's target goal heading, which points into the field;
// offensive corners: across into the goal box (ballH2CrossingH); rest of the offensive third:
// the target goal (tGoalY). Algorithm 5.5's side swipes are the one exception: ballH2CenterH.
double desired_attack_direction_deg(league::Point ball);

// The decision thresholds of 5.3, in degrees of |selfH2...H| (and of selfH for "facing down").
inline constexpr double kUpennMinDeg = 45.0;  // 45 <= |angle| < 60: side swipe
inline constexpr double kUpennMaxDeg = 60.0;
inline constexpr double kDefensiveOwnGoalDeg = 60.0;     // Algorithm 5.2 line 3
inline constexpr double kMiddleOwnGoalDeg = 40.0;        // Algorithm 5.4 line 7
inline constexpr double kContestedEdgeFacingDeg = 10.0;  // Algorithms 5.2 / 5.4: "> 10"
inline constexpr double kFacingDownSelfHDeg = 180.0;     // selfH >= 180
inline constexpr double kGrabRangeDeg = 90.0;            // Algorithms 5.3 / 5.5: "< 90"
inline constexpr double kDefensiveDribbleDeg = 20.0;     // Algorithm 5.3 line 11
inline constexpr double kMiddleDribbleDeg = 10.0;        // Algorithm 5.5 line 11
inline constexpr double kCrossingDribbleDeg = 10.0;      // Algorithm 5.8 line 2
inline constexpr double kGoalMouthDribbleDeg = 45.0;     // Algorithm 5.9 line 5
inline constexpr double kFarDribbleDeg = 15.0;           // Algorithm 5.9 line 10
// Algorithm 5.9's areas near the target goal.
inline constexpr double kGoalMouthDepthCm = 30.0;         // ballY > FIELD_LENGTH - 30
inline constexpr double kGoalMouthPostInsetCm = 15.0;     // 15 inside each post
inline constexpr double kNearGoalBoxPostOutsetCm = 50.0;  // 50 outside each post
inline constexpr double kFarDribbleEndFraction = 0.65;    // ballY < FIELD_LENGTH * 0.65

// The decision tree. Each function is one algorithm of 5.3; the "continue" parts are the
// else-branches of the part before. The offensive parts 5.6-5.8 return nullopt where the
// pseudo-code falls through to the next part. Inputs are assumed valid (validate()); an
// invalid number gives some action and never undefined behaviour.
AttackerAction select_action(const AttackerSituation& s);                                       // Algorithm 5.1
AttackerAction select_in_defensive_third(const AttackerSituation& s);                           // Algorithm 5.2
AttackerAction select_in_defensive_third_continue(const AttackerSituation& s);                  // Algorithm 5.3
AttackerAction select_in_middle_third(const AttackerSituation& s);                              // Algorithm 5.4
AttackerAction select_in_middle_third_continue(const AttackerSituation& s);                     // Algorithm 5.5
AttackerAction select_in_offensive_third(const AttackerSituation& s);                           // Algorithms 5.6-5.9
std::optional<AttackerAction> select_in_offensive_third_grabbed(const AttackerSituation& s);    // 5.6
std::optional<AttackerAction> select_in_offensive_third_contested(const AttackerSituation& s);  // 5.7
std::optional<AttackerAction> select_in_offensive_third_corner_and_edge(const AttackerSituation& s);  // 5.8
AttackerAction select_in_offensive_third_other(const AttackerSituation& s);                           // Algorithm 5.9
AttackerAction select_in_edge(const AttackerSituation& s);                                            // Algorithm 5.10

// A freeze guard (docs/traceability_chapters6_7.md), with thesis 6.2.4: an attacker whose action has made no progress
// with the ball for kNoProgressFrames (the ball within kNoProgressRadiusCm of one spot, the attacker near it, no grab)
// does something else for kNoProgressFallbackFrames: a grab dribble gives way to a dribble (walking the ball on), a
// dribble or a swipe to a grab dribble toward the same DAD. Near a touch line (ball_near_left_edge / right) a grab
// keeps its place (nullopt): a dribble there walks the ball out (keep the ball in near an edge: 13 of 20 runs without
// the dribble, 11 with). The fallback is shorter than the ball-holding rule's 3 s: a dribble pushes the ball on with
// the chest, the ball before the chin all the while.
inline constexpr int kNoProgressFrames = 90;          // 3 s
inline constexpr int kNoProgressFallbackFrames = 60;  // 2 s
inline constexpr double kNoProgressRadiusCm = 20.0;
inline constexpr double kNoProgressBallDistanceCm = 60.0;  // farther away, the robot is still going there
std::optional<AttackerAction> no_progress_alternative(const AttackerAction& stuck, league::Point ball);

// The query of 5.2.1 with the input checks. select() refuses a situation with a non-finite
// number (nullopt: the caller keeps its last action); contested() evaluates only the criteria
// whose inputs are valid. Both count what they refused and keep the last message.
class AttackerActionSelector {
 public:
  std::optional<AttackerAction> select(const AttackerSituation& situation);
  ContestedBall contested(const ContestedBallInputs& inputs);
  std::uint64_t rejected_inputs() const { return rejected_inputs_; }
  const std::string& last_error() const { return last_error_; }

 private:
  std::uint64_t rejected_inputs_ = 0;
  std::string last_error_;
};

}  // namespace fourlegs::skill
