#pragma once
// The actuator control module as behaviour sees it (thesis 2.2.6, 3.2.3): each vision frame
// behaviour sets the walk, the head (by joints or by a look-at point through the head
// kinematics), the mouth and perhaps a kick; end_frame() hands out the frame's ActuatorOutput,
// which the robot's shell converts to the IDL ActuatorCommand.

#include <fourlegs/actuation/kick.hpp>
#include <fourlegs/actuation/walk_command.hpp>
#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/frames.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace fourlegs::actuation {

// Mouth (ERS-7 jaw, 0 closed .. 55 open). Algorithm 3.2 GrabBall closes the mouth while the
// head slides over the ball and opens it in its check phase and once grabbed.
inline constexpr double kMouthClosedDeg = ers7::kMouthRangeDeg.min_deg;
inline constexpr double kMouthOpenDeg = ers7::kMouthRangeDeg.max_deg;

// The body posture the head kinematics needs (reference-facts, "Head"); while walking, the walk
// engine reports the live values.
struct BodyPosture {
  double shoulder_height_cm = ers7::kShoulderHeightCm;
  double body_tilt_deg = ers7::kBodyTiltDeg;
};

// One frame's command. head.mouth_deg is the mouth.
struct ActuatorOutput {
  WalkCommand walk;
  ers7::HeadJoints head;
  Kick kick = Kick::None;
};

enum class HeadVerdict : std::uint8_t { Accepted, Limited, Rejected };

class Actuator {
 public:
  // The walk of this frame, limited to its walk type (limit_walk). Behaviour sends one every
  // frame (thesis 3.2.3); a frame without one stands.
  WalkVerdict walk(const WalkCommand& command);
  // The walk this frame has so far (stand() until walk() is called).
  const WalkCommand& walk_command() const { return walk_; }

  // The head holds its last target until the next one. By joints: each limited to its range; a
  // non-finite joint rejects the whole target and the head keeps its previous one.
  HeadVerdict head_joints(double tilt_deg, double pan_deg, double crane_deg);
  // By a look-at point (thesis 2.2.6): in the look-at frame of ers7::solve_look_at (x left,
  // y up, z forward, origin on the ground below the neck base) ...
  HeadVerdict look_at(const Eigen::Vector3d& look_at_point_cm, const BodyPosture& posture = {});
  // ... or robot-local (x right, y forward from the body centre), height_cm above the ground.
  HeadVerdict look_at_robot_local(league::Point robot_local_cm, double height_cm = 0.0,
                                  const BodyPosture& posture = {});

  void open_mouth() { mouth_deg_ = kMouthOpenDeg; }
  void close_mouth() { mouth_deg_ = kMouthClosedDeg; }
  bool mouth_open() const { return mouth_deg_ > kMouthClosedDeg; }

  KickVerdict kick(Kick kick) { return kicks_.request(kick); }
  bool kick_busy() const { return kicks_.busy(); }
  Kick active_kick() const { return kicks_.active(); }
  int kick_frames_remaining() const { return kicks_.frames_remaining(); }

  // This frame's output; the walk goes back to standing and the kick clock advances.
  ActuatorOutput end_frame();

  const KickExecutor& kicks() const { return kicks_; }
  std::uint64_t clamped_walks() const { return clamped_walks_; }
  std::uint64_t rejected_walks() const { return rejected_walks_; }
  std::uint64_t limited_heads() const { return limited_heads_; }
  std::uint64_t rejected_heads() const { return rejected_heads_; }
  // The newest clamp or rejection, for the log.
  const std::string& last_problem() const { return last_problem_; }

 private:
  HeadVerdict set_head(const ers7::LookAtSolution& solution, const char* what);

  WalkCommand walk_ = WalkCommand::stand();
  ers7::HeadJoints head_ = ers7::kHeadStraightAhead;
  double mouth_deg_ = kMouthClosedDeg;
  KickExecutor kicks_;
  std::uint64_t clamped_walks_ = 0;
  std::uint64_t rejected_walks_ = 0;
  std::uint64_t limited_heads_ = 0;
  std::uint64_t rejected_heads_ = 0;
  std::string last_problem_;
};

}  // namespace fourlegs::actuation
