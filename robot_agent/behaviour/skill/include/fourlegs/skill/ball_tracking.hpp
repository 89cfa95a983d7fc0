#pragma once
// Ball tracking and finding (thesis chapter 2): the skill every other behaviour leans on. The
// thesis's g... globals of the finding routine (hints, the running action hint, the scan
// phase, what the robot did last frame) are the state of a BallTracker.
//
// Frames: robot-local (+x right, +y forward, origin at the body centre on the ground); global =
// the robot's team frame. Counters are vision frames (30 Hz).

#include <fourlegs/actuation/actuator.hpp>
#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/localisation/world_model.hpp>
#include <fourlegs/perception/percepts.hpp>

#include <cstdint>
#include <optional>
#include <string_view>

namespace fourlegs::skill {

// The find-ball routine's thresholds: frames since the ball was last seen (reference-facts,
// "Find-ball routine thresholds"; thesis 2.2.4, Algorithm 2.2).
inline constexpr int LAST_VISUAL = 4;
inline constexpr int LOST_BALL_HINT = 11;
inline constexpr int LOST_BALL_GPS = 11;
inline constexpr int LOST_BALL_SCAN = 66;
// An attacker gives up on the wireless ball and spins after this many frames (reference-facts).
inline constexpr int kAttackerSpinAfterLostFrames = 166;
// Ball hints and action hints stay valid for 15 frames after they were set (2.2.7, 2.2.8).
inline constexpr int kHintValidFrames = 15;

// 2.2.6: while spinning the look-at heading is clipped so the IK never drops the tilt to -80.
inline constexpr double kSpinningHeadingClipDeg = 80.0;
// The robot counts as spinning (2.2.6) when its odometry turns at least this much in a frame
// (60 deg/s) or when the tracker itself commands a turn this large.
inline constexpr double kSpinningOdometryDegPerFrame = 2.0;
inline constexpr double kLargeTurnDeg = 30.0;

// 2.2.4 step 2: "last seen ball was right in front of the robot" (look down) and "close" (look
// at the weighted visual ball), measured on the last visual ball moved by odometry.
inline constexpr double kRightInFrontMaxDistanceCm = 25.0;
inline constexpr double kRightInFrontMaxAbsHeadingDeg = 30.0;
inline constexpr double kCloseBallMaxDistanceCm = 60.0;
// findByLookingDown looks at the ground this far ahead of the body centre: under the chin.
inline constexpr double kLookDownForwardCm = 18.0;

// findByLastVisual (Algorithm 2.1): each lost frame the head moves this much further in the
// reacquiring direction from the last visual ball.
inline constexpr double kReacquirePanStepDeg = 4.0;
inline constexpr double kReacquireCraneStepDeg = 3.0;

// The head scan (findByScan): the pan sweeps between the limits, alternating a high row
// (looking across the field) and a low row (the near field) at each end.
inline constexpr double kScanPanLimitDeg = 85.0;
inline constexpr double kScanPanStepDegPerFrame = 8.0;
inline constexpr double kScanHighTiltDeg = 0.0;
inline constexpr double kScanLowTiltDeg = -30.0;
inline constexpr double kScanCraneDeg = 0.0;

// 2.2.5: the "no green" back off. "Looking straight forward" is relaxed to |pan| <= 45; "no
// green features" is at most this many green features in the image.
inline constexpr double kNoGreenMaxAbsPanDeg = 45.0;
inline constexpr int kNoGreenMaxGreenFeatures = 0;
inline constexpr double kBackOffSpeedCmS = 20.0;

// findBySpin: turn on the spot, looking ahead into the turn.
inline constexpr double kSpinTurnDegS = 180.0;
inline constexpr double kSpinLookHeadingDeg = 60.0;
inline constexpr double kSpinLookDistanceCm = 100.0;
// A freeze guard (docs/traceability_chapters2_4.md): looking 100 cm out, the image's lower edge
// meets the ground 35 to 45 cm away, so a spin never sees a ball at its feet (an attacker span
// 36 s beside a ball 23 cm away on the goal line). Every other turn looks this near instead,
// which shows the ground 15 to 36 cm out to the side.
inline constexpr double kSpinNearLookDistanceCm = 30.0;
inline constexpr int kSpinTurnFrames = static_cast<int>(360.0 / kSpinTurnDegS * 30.0);

// The follow action hint (2.2.8): walk straight forward, looking at the world-model ball for
// the first frames, then scanning.
inline constexpr double kFollowForwardCmS = ers7::kSkellipticalFastLimits.forward_cm_s;  // 40.6, full speed
inline constexpr int kFollowLookFrames = 10;
// The spin hint (2.2.8) spins once around: 360 degrees at kSpinTurnDegS.
inline constexpr int kSpinHintFrames = kSpinTurnFrames;

// 2.2.9: a ball-out signal counts as received while the game controller's dropInTime is at
// most this many seconds.
inline constexpr int kBallOutSignalValidS = 5;

// Algorithm 2.1's result: where on the image the ball was when it was lost.
enum class ReacquiringDirection : std::uint8_t { TopLeft, TopRight, BottomLeft, BottomRight };
std::string_view reacquiring_direction_name(ReacquiringDirection direction);

// Algorithm 2.1 CalculateReacquiringDirection: the ball's image position against the world's
// vertical (from the head joints) and the horizon (from its two image points; when the horizon
// is not valid, the perpendicular of the vertical).
ReacquiringDirection calculate_reacquiring_direction(const ers7::HeadJoints& head, const perception::Horizon& horizon,
                                                     perception::ImagePoint ball_image);

// 2.2.1: the ray through the top of the ball in the image, met with the ground, robot-local.
// nullopt when the ray does not come down to the ground (at or above the horizon).
std::optional<league::Point> project_ball_top_to_ground(const perception::BallPercept& ball,
                                                        const ers7::HeadJoints& head);
// 2.2.2: adding one frame of ball velocity at the projected point (twice as far as the ball)
// moves the ball by half a frame of velocity: the half velocity adjustment.
league::Point half_velocity_adjustment(league::Point look_at_local, league::Point velocity_local_cm_s);
// 2.2.6: the look-at point's heading from the neck base (the head kinematics' origin) clipped
// to +-max_abs_heading_deg, its distance kept.
league::Point clip_look_at_heading(league::Point look_at_local, double max_abs_heading_deg = kSpinningHeadingClipDeg);

// 2.2.5: the three criteria of the "no green" back off.
bool no_green_back_off(const localisation::WorldModel& world);

// 2.2.9: the throw-in point the ball will likely be placed on, in the team frame, when a
// ball-out signal has been received; nullopt otherwise.
bool ball_out_signal_received(const localisation::WorldModel& world);
std::optional<league::Point> likely_throw_in_point(const localisation::WorldModel& world);

// 3.2.4: the head placed forward. The neck leans further forward and the crane takes back the
// same angle, so the gaze stays near the look-at point while the chin is already over the ball.
inline constexpr double kHeadForwardLeanDeg = 15.0;
ers7::HeadJoints lean_head_forward(const ers7::HeadJoints& joints);

enum class FindAction : std::uint8_t {
  TrackVisualBall,
  ActionHintSpin,
  ActionHintFollow,
  ActionHintScan,
  LastVisual,
  BallHint,
  BallOutSignal,
  LookingDown,
  WeightedVisualBall,
  Gps,
  ScanBackingOff,
  Scan,
  WirelessBall,
  Spin,
};
std::string_view find_action_name(FindAction action);

// 2.2.8: the special searches other behaviours can ask for.
enum class ActionHint : std::uint8_t { None, Spin, Follow, Scan };

struct TrackOptions {
  bool spinning = false;      // the caller is spinning or turning through a large angle (2.2.6)
  bool heading_clip = true;   // 2.2.6; off only for the comparison of 2.4.1
  bool attacker = true;       // spin after kAttackerSpinAfterLostFrames even with a wireless ball
  bool head_forward = false;  // 3.2.4: track with the head placed forward
  // The caller walks the body (to a position, a back off, an escape): the routine moves the
  // head only. Where it would turn or spin the body (2.2.4 steps 3-5, the hints of 2.2.8 and
  // 2.2.9) the head scans, or looks at the wireless ball or the throw-in point, instead: a
  // head held to the side for a spin the body never makes sees nothing (robots
  // walking to their ball-finding positions passed the ball with the head turned away).
  bool head_only = false;
};

struct TrackResult {
  FindAction action = FindAction::TrackVisualBall;
  // The move also commanded the body (back off, turn, spin, walk); otherwise only the head
  // was set and the caller owns the walk.
  bool body_controlled = false;
  std::optional<league::Point> look_at_local;  // the point the head was pointed at, if any
  bool heading_clipped = false;
};

class BallTracker {
 public:
  // Algorithm 2.2 PerformTrackAndFindBall.
  TrackResult perform_track_and_find_ball(const localisation::WorldModel& world, actuation::Actuator& actuator,
                                          const TrackOptions& options = {});

  // 2.2.7: a point (team frame) to look at in frames LAST_VISUAL .. LOST_BALL_HINT - 1.
  void set_ball_hint(league::Point global, std::uint64_t frame);
  // 2.2.8: run a special search if the ball is lost within kHintValidFrames of this.
  void set_action_hint(ActionHint hint, std::uint64_t frame);

  ActionHint running_action_hint() const { return running_hint_; }
  FindAction last_action() const { return last_action_; }
  bool ball_hint_valid(const localisation::WorldModel& world) const;
  std::optional<ReacquiringDirection> reacquiring_direction() const { return reacquiring_; }

  // trackVisualBall (2.2.1, 2.2.2, 2.2.6): the point to look at for a visible ball.
  struct VisualTrackPoint {
    league::Point look_at_local;
    bool heading_clipped = false;
  };
  static VisualTrackPoint visual_track_point(const localisation::WorldModel& world, bool spinning, bool heading_clip);

 private:
  TrackResult track_visual_ball(const localisation::WorldModel& world, actuation::Actuator& actuator,
                                const TrackOptions& options, bool spinning);
  TrackResult find_by_action_hint(const localisation::WorldModel& world, actuation::Actuator& actuator,
                                  const TrackOptions& options);
  TrackResult find_by_last_visual(const localisation::WorldModel& world, actuation::Actuator& actuator,
                                  const TrackOptions& options);
  TrackResult find_by_ball_hint(const localisation::WorldModel& world, actuation::Actuator& actuator,
                                const TrackOptions& options, bool spinning);
  TrackResult find_by_ball_out_signal(const localisation::WorldModel& world, actuation::Actuator& actuator,
                                      const TrackOptions& options, bool spinning);
  TrackResult find_by_looking_down(actuation::Actuator& actuator);
  TrackResult find_by_weighted_visual_ball(const localisation::WorldModel& world, actuation::Actuator& actuator,
                                           const TrackOptions& options, bool spinning);
  TrackResult find_by_gps(const localisation::WorldModel& world, actuation::Actuator& actuator,
                          const TrackOptions& options, bool spinning);
  TrackResult find_by_scan(actuation::Actuator& actuator, bool backing_off, bool head_only = false);
  TrackResult find_by_wireless_ball(const localisation::WorldModel& world, actuation::Actuator& actuator,
                                    const TrackOptions& options);
  TrackResult find_by_spin(const localisation::WorldModel& world, actuation::Actuator& actuator,
                           const TrackOptions& options);
  TrackResult look_at_point(actuation::Actuator& actuator, league::Point local, const TrackOptions& options, bool clip,
                            FindAction action);
  void scan_head(actuation::Actuator& actuator);
  bool action_hint_startable(const localisation::WorldModel& world) const;

  std::optional<league::Point> ball_hint_global_;
  std::uint64_t ball_hint_frame_ = 0;
  ActionHint pending_hint_ = ActionHint::None;
  std::uint64_t pending_hint_frame_ = 0;
  ActionHint running_hint_ = ActionHint::None;
  std::uint64_t running_hint_start_frame_ = 0;
  FindAction last_action_ = FindAction::TrackVisualBall;
  // What Algorithm 2.1 needs from the last frame the ball was seen.
  ers7::HeadJoints last_visual_head_{};
  perception::Horizon last_visual_horizon_{};
  perception::ImagePoint last_visual_image_{};
  bool have_last_visual_ = false;
  std::optional<ReacquiringDirection> reacquiring_;
  // Scan state: pan position, sweep direction, row.
  double scan_pan_deg_ = 0.0;
  double scan_direction_ = 1.0;
  bool scan_low_row_ = false;
  double spin_direction_ = 1.0;  // +1 CCW
  int spin_frames_ = 0;          // frames into the running spin
};

}  // namespace fourlegs::skill
