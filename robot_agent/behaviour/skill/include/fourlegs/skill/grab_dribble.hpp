#pragma once
// Grab dribbling (thesis chapter 4): PerformToTargetGoal (Algorithms 4.1, 4.2), PerformToDAD
// (4.3, 4.4), PerformDodge (4.5, 4.6), PerformEdge (4.7) and PerformTimeElapsedAction (4.8,
// 4.9) with the ball release of 4.2.7. The thesis's gForceTimeElapsedAction,
// gForceToTargetGoal, gEdgeCounter, gLastEdgeFrame, gDodgeCounter and gGapAimCounter are the
// state of a GrabDribbler. The grab status (gIsGrabbed) and the grabbing timer are the
// Grabber's.
//
// The ball is never held 3 s (4.1, the 2005 rule): the ball counts as held from the frame the
// grab motion first closes the head over it (Grabber::closure_frame) until the kick or release
// motion's frame that lets it go; no action is started, and none is left running, that would
// make that 3 s.

#include <fourlegs/actuation/actuator.hpp>
#include <fourlegs/actuation/kick.hpp>
#include <fourlegs/localisation/world_model.hpp>
#include <fourlegs/skill/ball_tracking.hpp>
#include <fourlegs/skill/grab.hpp>

#include <cstdint>
#include <optional>
#include <string_view>

namespace fourlegs::skill {

// Section 4.3's constants (reference-facts, "Grab, approach and dribble constants").
inline constexpr double MIN_TIME_TO_DRIBBLE_MS = 1900.0;
inline constexpr double MAX_TIME_TO_DRIBBLE_MS = 3000.0;
inline constexpr int MIN_GAP_AIM = 3;
inline constexpr int kDodgeFrames = 15;  // the thesis's half second (the original code: 23)
inline constexpr int kEdgeFrames = 15;
// Algorithm 4.7: the edge behaviour triggers again only 90 frames after it last ran (the
// original code's 2500 was a defect, reference-facts).
inline constexpr int kEdgeRetriggerFrames = 90;
inline constexpr int kAvoidOwnGoalFrames = 30;
// 4.3.1: "has seen it in the last 15 vision frames", "has not turned with the ball in the last
// 15 vision frames".
inline constexpr int kTargetGoalRecentFrames = 15;
inline constexpr int kTurnedWithBallRecentFrames = 15;
// A dribble frame counts as turning with the ball when its turn is at least this fast.
inline constexpr double kTurnedWithBallMinDegS = 30.0;

// The 2005 ball-holding rule: 3 s = 90 frames. The last frames are a margin for the motion's
// timing in the simulator (its lagging head closes later than commanded, never earlier).
inline constexpr int kBallHoldingLimitFrames = 90;
inline constexpr int kBallHoldingMarginFrames = 2;
// The motion frame (1 = the frame the kick is sent) in which each kick lets the ball go: its
// strike frame (ers7::kick_motion), where the simulator strikes the ball too.
int kick_ball_free_frame(actuation::Kick kick);

// 4.2.4: the dodge box (robot-local) and the obstacle features that trigger a dodge.
inline constexpr double kDodgeBoxMinXCm = -25.0;
inline constexpr double kDodgeBoxMaxXCm = 25.0;
inline constexpr double kDodgeBoxMinYCm = 20.0;
inline constexpr double kDodgeBoxMaxYCm = 100.0;
inline constexpr int kDodgeObstacleFeatureThreshold = 4;  // more than this many features
// A visual dodge needs the robot lined up with where it is going (4.2.4): within this of the
// best gap when dribbling to the goal.
inline constexpr double kDodgeLinedUpMaxAbsHeadingDeg = 20.0;

// 4.2.5: "near the field edge" is within 60 cm of it.
inline constexpr double kEdgeNearDistanceCm = 60.0;
inline constexpr double kEdgeDiagonalMaxYFraction = 0.8;

// Lined up with the best gap (4.2.3, 4.3.1, Algorithm 4.8): the robot's heading inside the gap,
// this far from its edges (less for a narrow gap: a quarter of its width).
inline constexpr double kLinedUpGapEdgeMarginDeg = 3.0;
// Algorithm 4.8: the best gap far to the side is swiped to.
inline constexpr double kUpennGapHeadingDeg = 45.0;
// Algorithm 4.3 line 15 and 4.4 line 7: the offensive and defensive parts of the field.
inline constexpr double kToTargetGoalMinYFraction = 0.6;
inline constexpr double kDefensiveMaxYFraction = 0.4;
// 4.4 line 2: lined up with the DAD.
inline constexpr double kDadLinedUpMaxAbsTurnDeg = 5.0;

// Algorithm 4.9's "obstacles in front of a robot and a good gap between them": obstacle features
// in the forward sector, and an open lane straight ahead (the gap kick goes straight) at least
// this wide between the nearest features either side of it.
inline constexpr double kObstacleSectorMaxAbsHeadingDeg = 45.0;
inline constexpr double kObstacleSectorMaxDistanceCm = 150.0;
inline constexpr int kObstaclesInFrontMinFeatures = 5;
inline constexpr double kGapKickMinGapDeg = 20.0;

// The walks (4.2.1: the grab dribble walk; it cannot walk backwards, so the backward moves use
// the default walk).
inline constexpr double kDribbleForwardCmS = ers7::kGrabDribbleLimits.forward_cm_s;  // 33.2, full speed
inline constexpr double kDribbleMaxTurnStepDeg = 30.0;  // per full step: 104 deg/s, below the slip limit
inline constexpr double kDribbleSlowHeadingDeg = 45.0;  // beyond it, dribble at half speed
inline constexpr double kDodgeForwardCmS = 20.0;
inline constexpr double kDodgeSideCmS = 20.0;
inline constexpr double kBackwardCmS = 15.0;
inline constexpr double kEdgeSideCmS = 18.0;
inline constexpr double kEdgeDiagonalForwardCmS = 15.0;
inline constexpr double kAvoidOwnGoalTurnDegS = 120.0;
// A grabbed ball sits under the chin, out of view (Algorithm 3.2's check): seen this far from the
// neck for this many frames in a row, it has slipped out (2.2.8's spin hint: "when the ball slips
// out from a robot's chin while it is grab turning").
inline constexpr double kSlippedBallMinDistanceCm = 30.0;
inline constexpr int kSlippedBallFrames = 2;
// 2.2.8: where a kicked ball is hinted to (robot-local, along the kick).
inline constexpr double kKickHintDistanceCm = 100.0;

enum class TimeElapsedArgument : std::uint8_t { Offensive, Middle, Defensive, Release };
enum class TimeElapsedAction : std::uint8_t {
  HeadTap,
  UpennLeft,
  UpennRight,
  Release,
  AvoidOwnGoal,
  GapKick,
  NubotKick,
};
std::string_view time_elapsed_action_name(TimeElapsedAction action);

enum class DodgeDirection : std::uint8_t { Backward, Left, Right, ForwardLeft, ForwardRight };
std::string_view dodge_direction_name(DodgeDirection direction);

enum class EdgeStep : std::uint8_t { Back, Left, Right, DiagonalLeft, DiagonalRight };
std::string_view edge_step_name(EdgeStep step);

// 4.2.5's field edges, in the team frame.
struct NearEdges {
  bool left = false;
  bool right = false;
  bool bottom = false;
  bool top = false;
};
NearEdges near_edges(const league::Pose& self);
// 4.2.5 the criteria of the edge behaviour: which step, if any. Checked as Algorithm 4.7 lists
// them (back, left, right, diagonal) except that the diagonal comes before the side steps, whose
// windows contain it; the side steps lead away from the edge (docs/traceability_chapters2_4.md).
std::optional<EdgeStep> edge_step_criteria(const league::Pose& self, bool target_goal_visible);

// 4.2.4 the direction of a visual dodge (Algorithm 4.6 lines 2-20).
DodgeDirection visual_dodge_direction(const localisation::WorldModel& world);
// 4.2.4 the paw sensors (Algorithm 4.5 lines 5-12); nullopt when neither is pressed.
std::optional<DodgeDirection> paw_dodge_direction(const localisation::BodySensors& body);
int dodge_box_obstacle_features(const localisation::WorldModel& world);

// Lined up with the best gap of a visible target goal.
bool lined_up_to_best_gap(const localisation::WorldModel& world);
// The heading to aim at in the target goal: the best gap's centre, or the goal's centre.
std::optional<double> target_gap_heading_deg(const localisation::WorldModel& world);
// Algorithm 4.9's "obstacles in front and a good gap between obstacles to kick through".
bool obstacles_in_front_with_gap(const localisation::WorldModel& world);
// Algorithms 4.8 and 4.9: the decision tree that chooses the time elapsed action.
TimeElapsedAction select_time_elapsed_action(const localisation::WorldModel& world, TimeElapsedArgument argument);

// Inputs the world model does not carry (yet).
struct DribbleInput {
  // 4.2 line 7, "step is completed": the walk engine's half-step boundary. Without it the
  // dribbler counts half steps of the grab dribble walk from the start of the dribble.
  std::optional<bool> step_completed;
};

// How the robot lines up with the best gap while it holds the ball (4.2.3, 4.4.1): by dribbling
// towards it, forward and turn together (the thesis's choice, Table 4.2), or by turning on the
// spot (the "grab turn kick with gap lock" of Table 4.1, the approach 4.2.3 argues against). An
// option of the behaviour, so the experiment of 4.4.1 compares the one dribbler with itself.
enum class LineUp : std::uint8_t { Dribble, TurnOnly };
std::string_view line_up_name(LineUp line_up);

struct DribbleOptions {
  LineUp line_up = LineUp::Dribble;
};

enum class DribbleStatus : std::uint8_t {
  NotGrabbed,     // nothing to dribble: the grabber's status is "not grabbed"
  Dribbling,      // the ball is under the chin
  ActionRunning,  // a time elapsed action is running and the ball is still held
  BallReleased,   // this frame the action let the ball go: the grab status is "not grabbed"
  BallSlipped,    // the ball is seen away from the chin: the grab status is "not grabbed"
  BallOut,        // a new ball-out signal (2.2.9): the referee has the ball; "not grabbed"
};
std::string_view dribble_status_name(DribbleStatus status);

class GrabDribbler {
 public:
  explicit GrabDribbler(const DribbleOptions& options = {}) : options_(options) {}
  const DribbleOptions& options() const { return options_; }

  // The entry points: one frame of grab dribbling to the target goal or along the desired
  // attack direction (global heading, degrees). They guard the 3 s rule, run the thesis's
  // algorithm, and reset the grab status once the chosen action has let the ball go.
  DribbleStatus dribble_to_target_goal(const localisation::WorldModel& world, Grabber& grabber, BallTracker& tracker,
                                       actuation::Actuator& actuator, const DribbleInput& input = {});
  DribbleStatus dribble_to_dad(const localisation::WorldModel& world, Grabber& grabber, BallTracker& tracker,
                               actuation::Actuator& actuator, double dad_deg, const DribbleInput& input = {});
  // To be called in frames the dribbler is not run, so "seen in the last 15 frames" holds and a
  // ball-out signal is told from the one before it.
  void observe(const localisation::WorldModel& world);
  // Whether the last frame observed brought a new ball-out signal (2.2.9): one where there was
  // none, or a drop-in time that started again. A grabbed ball that the referee takes away to
  // its throw-in point leaves nothing under the chin: a robot that dribbled on walked 15 cm over
  // the goal line after the ball and was called for leaving the field.
  bool new_ball_out() const { return new_ball_out_; }

  // Algorithms 4.1 and 4.2 PerformToTargetGoal.
  bool perform_to_target_goal(const localisation::WorldModel& world, actuation::Actuator& actuator);
  // Algorithms 4.3 and 4.4 PerformToDAD.
  bool perform_to_dad(const localisation::WorldModel& world, actuation::Actuator& actuator, double dad_deg);
  // Algorithms 4.5 and 4.6 PerformDodge. `lined_up`: the robot is lined up with where it is
  // going, which the visual trigger needs (the paw sensors do not).
  bool perform_dodge(const localisation::WorldModel& world, actuation::Actuator& actuator, bool lined_up);
  // Algorithm 4.7 PerformEdge.
  bool perform_edge(const localisation::WorldModel& world, actuation::Actuator& actuator);
  // Algorithms 4.8 and 4.9 PerformTimeElapsedAction; without an argument it continues the
  // action already chosen.
  bool perform_time_elapsed_action(const localisation::WorldModel& world, actuation::Actuator& actuator,
                                   std::optional<TimeElapsedArgument> argument = std::nullopt);

  // The state, for the log and the tests.
  bool force_time_elapsed_action() const { return force_time_elapsed_action_; }
  bool force_to_target_goal() const { return force_to_target_goal_; }
  int edge_counter() const { return edge_counter_; }
  int dodge_counter() const { return dodge_counter_; }
  int gap_aim_counter() const { return gap_aim_counter_; }
  std::optional<std::uint64_t> last_edge_frame() const { return last_edge_frame_; }
  std::optional<DodgeDirection> dodge_direction() const { return dodge_direction_; }
  std::optional<EdgeStep> edge_step() const { return edge_step_; }
  std::optional<TimeElapsedAction> chosen_action() const { return action_; }
  std::optional<actuation::Kick> sent_kick() const { return sent_kick_; }
  std::optional<std::uint64_t> kick_sent_frame() const { return kick_sent_frame_; }
  // The frame from which the ball is no longer held (the frame after the kick's free frame).
  std::optional<std::uint64_t> ball_free_frame() const { return ball_free_frame_; }
  // Where the 3 s guard had to step in (a release the algorithms would have sent later).
  std::uint64_t holding_guard_releases() const { return holding_guard_releases_; }

 private:
  void set_grab_context(std::optional<std::uint64_t> closure_frame, double grabbing_timer_ms);
  DribbleStatus run(const localisation::WorldModel& world, Grabber& grabber, BallTracker& tracker,
                    actuation::Actuator& actuator, const DribbleInput& input, std::optional<double> dad_deg);
  void start_new_grab(std::uint64_t frame);
  bool perform_to_target_goal_continue(const localisation::WorldModel& world, actuation::Actuator& actuator);
  bool perform_to_dad_continue(const localisation::WorldModel& world, actuation::Actuator& actuator, double dad_deg);
  bool perform_dodge_continue(const localisation::WorldModel& world, actuation::Actuator& actuator, bool lined_up);
  bool turned_with_ball_recently(std::uint64_t frame) const;
  bool target_goal_seen_recently(std::uint64_t frame) const;
  bool step_completed(const localisation::WorldModel& world) const;
  // The 3 s rule: would a kick sent this frame let the ball go in time?
  bool frees_ball_in_time(actuation::Kick kick, std::uint64_t frame) const;
  void send_kick(actuation::Kick kick, const localisation::WorldModel& world, actuation::Actuator& actuator);
  void dribble_walk(actuation::Actuator& actuator, const actuation::WalkCommand& walk, std::uint64_t frame);
  void walk_dodge(actuation::Actuator& actuator, DodgeDirection direction, std::uint64_t frame);
  void walk_edge(actuation::Actuator& actuator, EdgeStep step, std::uint64_t frame);
  void hold_ball_head(actuation::Actuator& actuator);

  // The walk that lines up with the gap at `heading_deg` (robot-local), as options_.line_up says.
  actuation::WalkCommand line_up_walk(double heading_deg) const;

  DribbleOptions options_;
  bool force_time_elapsed_action_ = false;
  bool force_to_target_goal_ = false;
  int edge_counter_ = 0;
  int dodge_counter_ = 0;
  int gap_aim_counter_ = 0;
  std::optional<std::uint64_t> last_edge_frame_;
  std::optional<DodgeDirection> dodge_direction_;
  std::optional<EdgeStep> edge_step_;
  std::optional<TimeElapsedAction> action_;
  std::uint64_t action_start_frame_ = 0;
  std::optional<actuation::Kick> sent_kick_;
  std::optional<std::uint64_t> kick_sent_frame_;
  std::optional<std::uint64_t> ball_free_frame_;
  double avoid_own_goal_turn_sign_ = 1.0;
  std::optional<std::uint64_t> last_turn_with_ball_frame_;
  std::optional<std::uint64_t> last_target_goal_seen_frame_;
  std::optional<std::uint64_t> dribble_start_frame_;
  std::optional<std::uint64_t> current_grab_start_frame_;
  std::optional<std::uint64_t> closure_frame_;
  double grabbing_timer_ms_ = 0.0;
  std::uint64_t holding_guard_releases_ = 0;
  std::optional<bool> step_completed_input_;  // DribbleInput::step_completed of this frame
  int slipped_ball_frames_ = 0;
  std::optional<int> last_drop_in_time_s_;  // the ball-out signal's drop-in time last observed
  bool new_ball_out_ = false;
  // Hints for the tracker once the ball is kicked (2.2.8): set by send_kick, handed over by run.
  std::optional<league::Point> kick_hint_global_;
};

}  // namespace fourlegs::skill
