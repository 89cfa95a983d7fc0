#pragma once
// Ball handling of the simulator (docs/simulator.md, "Grab and kicks"): grabbing the ball under the chin,
// holding it, losing it, and kicks. Pure logic, no ODE: the physics calls one BallHandler per
// robot once per vision frame (1/30 s) and applies what it answers.
//
// Frames and units (reference-facts, "Units and frames"): world = the blue team's frame, cm,
// cm/s, headings in degrees CCW from +x. Robot-local: origin = the body centre on the ground
// (the robot's league::Pose), +x to the right, +y forward, z up; a relative heading is
// positive to the left.
//
// The ball is measured from the grab origin of ers7/body.hpp (kGrabOriginForwardCm in front of
// the body centre, where the thesis's BALL_AGAINST_CHEST_DIST and GRAB_DIST start); ballX /
// ballY in the comments are the ball centre relative to it (+x right, +y forward), the thesis's
// local ball position.
//
// Per frame, in this order (see BallHandler::update):
//   1. a kick request starts a kick motion, or is rejected when one runs (busy);
//   2. a running kick advances one frame; at its strike frame it strikes the ball if the ball is
//      in its strike region (a held ball is released by the strike);
//   3. otherwise a held ball stays under the chin or slips out (turn, push, head lifted);
//   4. otherwise, when the actual head closes as in Algorithm 3.2, the grab is tried.

#include <fourlegs/ers7/body.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frame_clock.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/world_sim/reality_gap.hpp>
#include <fourlegs/world_sim/types.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <string>

namespace fourlegs::world_sim {

// ---------------------------------------------------------------------------------------------
// Geometry and the grab's reach: the ERS-7's body (ers7/body.hpp), which the physics' robot box
// (physics.hpp) is made of too.
// ---------------------------------------------------------------------------------------------
using ers7::BALL_AGAINST_CHEST_DIST;
using ers7::GRAB_DIST;
using ers7::kChestFrontForwardCm;
using ers7::kGrabOriginForwardCm;
using ers7::kGrabReachMaxForwardCm;
using ers7::kGrabReachMaxHeightCm;
using ers7::kGrabReachMaxSideCm;
using ers7::kGrabReachMinForwardCm;
using ers7::kHeldBallForwardCm;
using league::kBallRadiusCm;  // 4.2, reference-facts "Field"

// ---------------------------------------------------------------------------------------------
// Grab (thesis 3.2.7, 3.3.2 Algorithm 3.2, 3.1.4; reference-facts "Grab, approach and dribble").
// ---------------------------------------------------------------------------------------------
// Algorithm 3.2 sets tilt -25 / crane 30 in its first phase (GRAB_FORWARD_TIME), then tilt -45
// / crane 50 and tilt -50 / crane 40: the head has closed over the ball once the ACTUAL tilt is
// below -40 and the crane above 35, i.e. past the first phase and into the second.
inline constexpr double kGrabClosedTiltDeg = -40.0;
inline constexpr double kGrabClosedMinCraneDeg = 35.0;
inline constexpr double kGrabClosedMaxAbsPanDeg = 15.0;  // the algorithm's pan is 0; allow lag
// A new grab can be tried only after the head has come back up past this tilt (a new
// Algorithm 3.2 starts with tilt -25), so a head that hovers at -40 is one attempt, not many.
inline constexpr double kGrabRearmTiltDeg = -30.0;
// A held ball falls out once the actual tilt is above this: well above every grab and dribble
// pose (-45..-50) and above the algorithm's first phase (-25), which never holds a ball.
inline constexpr double kHeadLiftTiltDeg = -20.0;
// Where a closing head lands on the ball even though it cannot trap it: half a head width
// (about 4.5 cm) plus a ball radius to the side, a ball radius past the reach window ahead.
inline constexpr double kHeadFootprintMaxSideCm = 4.5 + kBallRadiusCm;
inline constexpr double kHeadFootprintMaxForwardCm = GRAB_DIST + kBallRadiusCm;
// Thesis 3.1.4: a moving ball is harder to grab. Success probability for a ball in reach:
//   p = kGrabStillSuccessProbability * exp(-max(0, v_eff - kGrabEasySpeedCmS) / kGrabSpeedScaleCmS)
// with v_eff = |(2 * lateral, forward)| of the ball's velocity relative to the robot (a ball
// crossing under the chin escapes sideways more easily than one met head on). A still ball under
// a walking robot (v_eff = the walk speed, ~40 cm/s) succeeds about 74% of the time, the thesis's
// in-lab rate (Table 3.1, 63-87%); a ball crossing at 30 cm/s about 61%, at 60 cm/s about 33%.
inline constexpr double kGrabStillSuccessProbability = 0.95;
inline constexpr double kGrabEasySpeedCmS = 15.0;
inline constexpr double kGrabSpeedScaleCmS = 100.0;
inline constexpr double kGrabLateralSpeedWeight = 2.0;
// A failed grab whose head came down on the ball knocks it away with this probability.
inline constexpr double kKnockProbability = 0.6;
inline constexpr double kKnockMinSpeedCmS = 15.0;
inline constexpr double kKnockMaxSpeedCmS = 40.0;
inline constexpr double kKnockDirectionNoiseDeg = 20.0;  // about the line from the grab origin

// ---------------------------------------------------------------------------------------------
// Holding (thesis 4.2.1: the grab dribble walk turns as fast as the normal walk, 209/222 deg/s in
// reference-facts, and 2.2.8: the ball "slips out from a robot's chin while it is grab turning").
// ---------------------------------------------------------------------------------------------
// Below this turn rate a held ball never slips; above it the chance per frame grows linearly:
// p = kTurnSlipProbabilityPerDegS * (|turn| - limit). At the grab dribble's full turn (~220
// deg/s) that is 2.1% per frame, so a 180-degree grab turn (26 frames) loses the ball about 42%
// of the time; at 300 deg/s 4.5% per frame.
inline constexpr double kGrabTurnSlipLimitDegS = 150.0;
inline constexpr double kTurnSlipProbabilityPerDegS = 0.0003;
inline constexpr double kTurnSlipOutwardSpeedCmS = 10.0;  // to the outside of the turn
// Thesis 3.1: a grabbing robot "is unlikely to lose the ball when pushed". Chance per frame
// of contact with another robot: a one-second shove (30 frames) takes the ball 54% of the time.
inline constexpr double kPushSlipProbabilityPerFrame = 0.025;
inline constexpr double kPushSlipMinSpeedCmS = 15.0;
inline constexpr double kPushSlipMaxSpeedCmS = 40.0;
// A ball let go by lifting the head rolls out in front at this speed relative to the robot.
inline constexpr double kHeadLiftDropSpeedCmS = 5.0;
// A held ball the physics could not keep (or the referee moved) is no longer held once it is this
// far from the chin point, after the first kHoldSettleFrames of the hold (the ball is still being
// drawn in from as far as GRAB_DIST during those).
inline constexpr double kHoldLostDistanceCm = 10.0;
inline constexpr int kHoldSettleFrames = 10;
inline constexpr double kFrameMs = league::kFrameMs;

// ---------------------------------------------------------------------------------------------
// Kicks (thesis chapter 5 action types, Algorithms 4.8/4.9). The motion (name, length, strike
// frame, direction) is the ERS-7 kick catalogue's (ers7/kicks.hpp); the rest is how the
// simulator strikes the ball.
// ---------------------------------------------------------------------------------------------
// A kick is a motion of length_frames updates, starting with the update that accepts it. On its
// strike_frame-th update (1-based) it strikes: a free ball whose centre is in the strike region
// (ballX, ballY from the grab origin, z up to kGrabReachMaxHeightCm), or a held ball when
// strikes_held_ball, gets the velocity
//   robot velocity + speed * (direction in the robot frame), both with uniform noise,
// and a held ball is released by it. direction_deg is a relative heading (0 ahead, +90 left).
struct KickSpec {
  Kick kick = Kick::None;
  const char* name = "";              // ers7::KickMotion
  int length_frames = 0;              // ers7::KickMotion
  int strike_frame = 0;               // ers7::KickMotion: 1..length_frames
  double min_x_cm = 0, max_x_cm = 0;  // ballX range; for PawKick, |ballX| (either paw)
  double min_y_cm = 0, max_y_cm = 0;  // ballY range
  bool either_side = false;           // region mirrored about the centre line (paw kick)
  bool strikes_free_ball = true;
  bool strikes_held_ball = true;
  double speed_cm_s = 0;
  double speed_noise_fraction = 0;  // speed uniform in speed * [1 - f, 1 + f]
  double direction_deg = 0;         // ers7::KickMotion
  double direction_noise_deg = 0;   // direction uniform in direction +- noise
};

// The table (ball_handling.cpp documents each row). kick_spec(Kick::None) has length 0.
const KickSpec& kick_spec(Kick kick);

// ---------------------------------------------------------------------------------------------
// Per-frame input and output.
// ---------------------------------------------------------------------------------------------
struct BallHandlingInput {
  league::Pose robot_pose;                                        // world, body centre
  Eigen::Vector2d robot_velocity_cm_s = Eigen::Vector2d::Zero();  // world frame
  double robot_turn_deg_s = 0;                                    // CCW positive
  HeadJoints head_actual;                                         // the joints' actual angles
  Eigen::Vector3d ball_cm = Eigen::Vector3d::Zero();              // ball centre, world
  Eigen::Vector3d ball_velocity_cm_s = Eigen::Vector3d::Zero();   // world
  Kick kick_request = Kick::None;                                 // this frame's kick command
  bool pushed = false;                                            // contact with another robot this frame
  bool ball_held_by_other = false;                                // another robot holds the ball
};

struct BallHandlingOutput {
  enum class Action : uint8_t {
    None,         // leave the ball to the physics
    Hold,         // keep the ball centre at chin_offset_cm (robot frame), moving with the robot
    Release,      // the ball is no longer held: free it with ball_velocity_cm_s
    SetVelocity,  // a free ball was struck: set its velocity to ball_velocity_cm_s
  };
  // What happened, for the ground truth, the referee and tests; reason says it in words.
  enum class Event : uint8_t {
    None,
    InvalidInput,
    GrabSucceeded,  // Hold: the ball is now held (holding_ms() == 0)
    Holding,        // Hold: still held
    GrabFailed,     // None: the head closed but did not trap the ball
    GrabKnocked,    // SetVelocity: the failed grab knocked the ball away
    SlipTurn,       // Release
    SlipPush,       // Release
    HeadLifted,     // Release
    HeldByOther,    // Release: another robot holds the ball, so this one does not
    BallDisplaced,  // Release: the ball is no longer at the chin (physics or referee)
    Released,       // Release: Kick::Release let go of the ball
    Kicked,         // Release (held ball) or SetVelocity (free ball): a kick struck it
    KickMissed,     // None: the strike frame came and the ball was not in the strike region
  };
  Action action = Action::None;
  Event event = Event::None;
  Eigen::Vector3d chin_offset_cm = Eigen::Vector3d::Zero();      // Hold: robot frame, x right
  Eigen::Vector3d ball_velocity_cm_s = Eigen::Vector3d::Zero();  // Release/SetVelocity (Hold:
                                                                 // the chin point's velocity)
  bool kick_started = false;                                     // this frame's request started a kick motion
  bool kick_rejected = false;  // this frame's request was ignored: a kick motion runs (busy)
  std::string reason;
};

// One per robot. Deterministic for a given seed and input sequence.
class BallHandler {
 public:
  // `kick`: the reality gap's kick variability, added to the catalogue's spread of every kick.
  explicit BallHandler(uint32_t seed, const KickGap& kick = {});

  BallHandlingOutput update(const BallHandlingInput& input);

  // The referee's hands: the ball was placed elsewhere (Physics::place_ball releases it), so this
  // robot no longer holds it. Without this the handler would answer Hold for up to
  // kHoldSettleFrames more frames before noticing the ball is gone.
  void ball_taken_away();
  // The robot was removed (penalised) or placed: no ball held, no kick running. The random
  // stream and the counters carry on.
  void reset();

  bool holding() const { return holding_; }
  // Time the ball has been held, for the referee's 3 s rule (ball holding, thesis 4.1):
  // 0 on the frame of the grab, then one frame (33.3 ms, so 33 or 34 ms) more per held frame;
  // 0 when not holding.
  uint32_t holding_ms() const;
  Kick active_kick() const { return active_kick_; }
  // Updates the running kick still takes after the last one; 0 when none runs.
  int kick_frames_left() const;
  uint64_t kicks_rejected() const { return kicks_rejected_; }
  uint64_t invalid_inputs() const { return invalid_inputs_; }
  // The thesis's gGrabbingCounter has no counterpart here (the robot's behaviour owns it); this
  // counts the head closures that were tried as grabs.
  uint64_t grab_attempts() const { return grab_attempts_; }

 private:
  struct Local;  // the ball seen from the robot, computed once per update

  double uniform01();
  // A standard normal draw from two uniform ones (Box-Muller), the same on every library.
  double normal01();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  bool chance(double probability) { return uniform01() < probability; }

  void start_kick(Kick kick, BallHandlingOutput& out);
  bool strike(const BallHandlingInput& in, const Local& local, BallHandlingOutput& out);
  void update_held(const BallHandlingInput& in, const Local& local, BallHandlingOutput& out);
  void try_grab(const BallHandlingInput& in, const Local& local, BallHandlingOutput& out);
  void release(BallHandlingOutput& out, BallHandlingOutput::Event event, const Eigen::Vector3d& velocity,
               std::string reason);
  void hold(const BallHandlingInput& in, BallHandlingOutput& out, BallHandlingOutput::Event event, std::string reason);

  KickGap kick_gap_;
  std::mt19937 rng_;
  bool holding_ = false;
  uint32_t held_frames_ = 0;
  bool grab_armed_ = true;
  Kick active_kick_ = Kick::None;
  int kick_frame_ = 0;  // 1-based frame of the running kick, 0 when none
  uint64_t kicks_rejected_ = 0;
  uint64_t invalid_inputs_ = 0;
  uint64_t grab_attempts_ = 0;
};

// Helpers, exposed for the physics and tests.
// The world velocity of a point fixed to the robot at `offset_cm` (robot frame), from the robot's
// linear velocity (world) and turn rate (CCW).
Eigen::Vector2d robot_point_velocity_cm_s(const league::Pose& pose, const Eigen::Vector2d& robot_velocity_cm_s,
                                          double turn_deg_s, const Eigen::Vector2d& offset_cm);
// Turns a robot-frame vector (x right, y forward) into the world frame.
Eigen::Vector2d robot_to_world_vector(const league::Pose& pose, const Eigen::Vector2d& local);
// The success probability of a grab (thesis 3.1.4) for a ball velocity relative to the robot,
// in the robot frame (x right, y forward).
double grab_success_probability(const Eigen::Vector2d& relative_velocity_local_cm_s);

}  // namespace fourlegs::world_sim
