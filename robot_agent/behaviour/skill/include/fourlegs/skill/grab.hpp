#pragma once
// Ball grabbing (thesis chapter 3): the grabbing criteria (3.2.7), the approach with its ball
// distance hysteresis and side step adjustment (3.2.2, 3.2.6, Algorithm 3.3), the head placed
// forward (3.2.4) and the grab motion (Algorithm 3.2). The thesis's gIsGrabbed,
// gGrabbingCounter, gLastCloseFrame and gLastReallyCloseFrame are the state of a Grabber.
//
// The thesis's ball coordinates for grabbing are relative to the robot's neck (4.2.4 measures
// headings "relative to the robot's neck"): a ball against the chest is then about 6 cm ahead,
// which its "ball's y value is less than 8" expects. The world model's are relative to the body
// centre, so this module moves them forward by ers7::kNeckBaseForwardOfCentreCm.

#include <fourlegs/actuation/actuator.hpp>
#include <fourlegs/ers7/body.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/localisation/world_model.hpp>
#include <fourlegs/skill/ball_tracking.hpp>

#include <cstdint>
#include <optional>
#include <string_view>

namespace fourlegs::skill {

// Reference-facts, "Grab, approach and dribble constants". GRAB_DIST is the ERS-7's reach
// (ers7/body.hpp), which the simulator's grab reads too.
using ers7::GRAB_DIST;
inline constexpr double CLOSE_DISTANCE = 40.0;
inline constexpr double REALLY_CLOSE_DISTANCE = 17.0;
inline constexpr int GRAB_FORWARD_TIME = 7;
inline constexpr int GRAB_CHECK_TIME = 15;  // the thesis's value (the original code used 11)
inline constexpr int GRAB_COMPLETE_TIME = 25;

// 3.2.7, criteria set 1: lined up straight ahead.
inline constexpr double kGrabLinedUpMaxAbsXCm = 0.5;
inline constexpr double kGrabLinedUpMaxYCm = 8.0;
// 3.2.7, criteria set 2: by heading.
inline constexpr double kGrabMaxAbsHeadingDeg = 8.0;
inline constexpr double kGrabMaxAbsWeightedHeadingDeg = 8.0;
inline constexpr double kGrabMaxAbsHeadingDifferenceDeg = 6.0;
// "The robot has not recently made a big turn": no frame in the last kBigTurnRecentFrames turned
// (odometry) by kBigTurnDegPerFrame or more (90 deg/s).
inline constexpr double kBigTurnDegPerFrame = 3.0;
inline constexpr int kBigTurnRecentFrames = 5;

// Algorithm 3.3: a phase holds this many frames after its distance was last met (3.2.6).
inline constexpr int kApproachHysteresisFrames = 5;
// Algorithm 3.3 line 12: side step when the ball is within 8 cm of the centre line.
inline constexpr double kSideStepMaxAbsXCm = 8.0;

// Algorithm 3.2's head positions (pan, tilt, crane).
struct GrabHeadPose {
  double pan_deg;
  double tilt_deg;
  double crane_deg;
};
inline constexpr GrabHeadPose kGrabForwardHead{0.0, -25.0, 30.0};
inline constexpr GrabHeadPose kGrabSlideHead{0.0, -45.0, 50.0};
inline constexpr GrabHeadPose kGrabCheckHead{0.0, -50.0, 40.0};
inline constexpr GrabHeadPose kGrabbedHead{0.0, -45.0, 50.0};

// The walk of the approach and the grab. During Algorithm 3.2 the robot keeps walking slowly
// forward in the grab dribble walk (4.2.5: "a robot continues to walk a few steps forward just
// after it grabs the ball"); the close phases use the short step walk (3.2.1) in step sizes at
// maximum speed ("ddd", 3.2.3).
inline constexpr double kGrabWalkForwardCmS = 10.0;
inline constexpr double kApproachForwardCmS = ers7::kSkellipticalFastLimits.forward_cm_s;  // 40.6
inline constexpr double kApproachSlowTurnHeadingDeg = 30.0;  // beyond it, walk at half speed
inline constexpr double kApproachCloseForwardCmS = 25.0;     // phase 2, within CLOSE_DISTANCE
inline constexpr double kSideStepStepPerCm = 1.0;            // step size (cm) per cm off the line
inline constexpr double kSideStepForwardStepCm = 2.0;        // creep towards the ball meanwhile

// The ball relative to the neck: x right, y forward (cm), distance and heading (positive left).
struct NeckBall {
  double x_cm = 0.0;
  double y_cm = 0.0;
  double distance_cm = 0.0;
  double heading_deg = 0.0;
};
NeckBall neck_relative(league::Point robot_local);

// The ball the grab uses: the visual ball when seen, else the world-model ball.
NeckBall grab_ball_position(const localisation::WorldModel& world);

enum class GrabCriteria : std::uint8_t { None, LinedUp, Heading };
// 3.2.7: which of the two criteria sets holds (the first one checked first).
GrabCriteria grabbing_criteria(const localisation::WorldModel& world, bool recently_made_big_turn);

enum class GrabStatus : std::uint8_t { Executing, Success, Failed };
std::string_view grab_status_name(GrabStatus status);

enum class ApproachPhase : std::uint8_t { TrackAndFindBall, WalkTowardsBall, SideStep, TurnToLineUp };
std::string_view approach_phase_name(ApproachPhase phase);

class Grabber {
 public:
  // Algorithm 3.1 PerformGrab.
  GrabStatus perform_grab(const localisation::WorldModel& world, BallTracker& tracker, actuation::Actuator& actuator);
  // Algorithm 3.2 GrabBall.
  GrabStatus grab_ball(const localisation::WorldModel& world, actuation::Actuator& actuator);
  // Algorithm 3.3 ApproachBall.
  ApproachPhase approach_ball(const localisation::WorldModel& world, BallTracker& tracker,
                              actuation::Actuator& actuator);

  bool is_grabbed() const { return is_grabbed_; }
  int grabbing_counter() const { return grabbing_counter_; }
  // The frame Algorithm 3.2 started (counter 1) and the frame it first closed the head over
  // the ball (counter GRAB_FORWARD_TIME): from then the ball may be held.
  std::optional<std::uint64_t> grab_start_frame() const { return grab_start_frame_; }
  std::optional<std::uint64_t> closure_frame() const { return closure_frame_; }
  // The grabbing timer of chapter 4, from the start of the grab motion.
  double grabbing_timer_ms(std::uint64_t frame) const;
  bool recently_made_big_turn(std::uint64_t frame) const;
  // 4.3.5: the grab status back to "not grabbed" once the ball has left the chin.
  void release();

 private:
  void observe_turn(const localisation::WorldModel& world);

  bool is_grabbed_ = false;
  int grabbing_counter_ = 0;
  std::optional<std::uint64_t> last_close_frame_;
  std::optional<std::uint64_t> last_really_close_frame_;
  std::optional<std::uint64_t> last_big_turn_frame_;
  std::optional<std::uint64_t> grab_start_frame_;
  std::optional<std::uint64_t> closure_frame_;
};

}  // namespace fourlegs::skill
