#pragma once
// The simulator's physics core (DESIGN.md "The simulator"): an ODE world with the carpet,
// the two goals, the four beacons, the ball and eight ERS-7-sized robots. SI units inside ODE;
// everything at this boundary is cm, degrees, ms in the world frame (= the blue team's frame).
//
// Robots are rigid bodies kept upright (planar motion: yaw only, height fixed) and driven
// toward their walk engine's target velocity by bounded forces, so pushing, being blocked and
// two robots locking up happen physically. One vision frame is kSubstepsPerFrame fixed ODE
// steps; the world is bit-identical for the same seed and the same calls.
//
// Ball rolling (carpet rolling resistance, a decelerating force of kBallRollingDecelerationCmS2
// plus kBallRollingDragPerS x speed while the ball is on the carpet), measured by
// physics_test's RollingDistance test for a ball kicked on the ground:
//   100 cm/s -> 70 cm, 200 cm/s -> 199 cm, 300 cm/s -> 349 cm (at rest after 1.6 / 2.5 / 3.1 s),
// so a hard kick crosses most of the 542 cm field and a soft tap stays near the robot.

#include <fourlegs/ers7/body.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/world_sim/head_model.hpp>
#include <fourlegs/world_sim/types.hpp>
#include <fourlegs/world_sim/walk_model.hpp>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace fourlegs::world_sim {

inline constexpr int kSubstepsPerFrame = 6;
inline constexpr double kSubstepSeconds = kFrameSeconds / kSubstepsPerFrame;

// ERS-7 sized robot: one box of the ERS-7's footprint (ers7/body.hpp, 30 x 18 cm), legs and trunk
// up to 20 cm, 1.6 kg, its pose the centre of that footprint. Its front face is the chest (where
// the chest IR looks out and a grabbed ball rests, ers7::kChestFrontForwardCm).
inline constexpr double kRobotLengthCm = ers7::kBodyLengthCm;
inline constexpr double kRobotWidthCm = ers7::kBodyWidthCm;
inline constexpr double kRobotChestFrontCm = ers7::kChestFrontForwardCm;  // ahead of the pose
inline constexpr double kRobotBottomCm = 1.0;
inline constexpr double kRobotTopCm = 20.0;
inline constexpr double kRobotMassKg = 1.6;
// The ball: radius (reference-facts), mass of the 2005 league's hollow plastic ball.
inline constexpr double kBallMassKg = 0.055;
inline constexpr double kBallRollingDecelerationCmS2 = 40.0;
inline constexpr double kBallRollingDragPerS = 0.5;
// The chest IR sensor's range; it reads this when nothing is in front.
inline constexpr double kChestIrRangeCm = 90.0;
inline constexpr double kChestIrHeightCm = 10.0;  // on the chest, above the ball (8.4 cm)

// What the robot's walk engine reports as moved since the previous frame, robot frame. Like the
// 2005 robot's dead reckoning it integrates the walk engine's active (latched) command, not the
// body's real motion, so a blocked or pushed robot's odometry is wrong as it was on the field;
// each component carries a seeded normal error of 10 % of its size.
struct Odometry {
  double forward_cm = 0;
  double left_cm = 0;
  double turn_ccw_deg = 0;
};

struct RobotState {
  league::Pose pose;                                        // world frame, body centre on the ground
  Eigen::Vector2d velocity_cm_s = Eigen::Vector2d::Zero();  // world frame
  double turn_deg_s = 0;                                    // counter-clockwise
  HeadJoints head;                                          // actual (lagging) angles
  bool paw_left = false;  // the front of the robot pressed against a robot, goal or beacon
  bool paw_right = false;
  double chest_ir_cm = kChestIrRangeCm;
  double rear_leg_effort = 0;  // 0..1, high while commanding forward but blocked
  double turn_effort = 0;      // 0..1, high while the body does not turn as commanded
  Odometry odometry_since_last_frame;
  bool on_field = true;
};

// A pair of robot slots that touched during the last frame, first < second.
struct RobotContact {
  int first_slot = 0;
  int second_slot = 0;
  friend bool operator==(const RobotContact&, const RobotContact&) = default;
};

struct CommandCounters {
  uint64_t walk_rejected = 0;
  uint64_t walk_clamped = 0;
  uint64_t head_rejected = 0;
  uint64_t head_clamped = 0;
};

// league::kickoff_position of a team's robot, in the world frame.
league::Pose kickoff_pose(league::Team team, int player, bool kicking_off);

// Not thread-safe; step Physics instances from one thread at a time (ODE's solver random
// generator is process-wide; step_frame() reseeds it from this world's seed every step).
class Physics {
 public:
  // seed drives the odometry noise and ODE's solver randomisation; head_servo is the reality
  // gap's head servo of every robot (reality_gap.hpp).
  explicit Physics(uint32_t seed, const HeadServoGap& head_servo = {});
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Commands, applied from the next half-step boundary (walk) or at once (head targets). Each
  // throws std::out_of_range for a slot outside 0..7.
  void set_walk(int slot, const WalkRequest& request);
  void set_head(int slot, const HeadJoints& target);

  // Ball-handling seam (DESIGN.md "Grab"): called by the ball-handling module between
  // robot() and step_frame(). A held ball is kinematic and follows the holder at the chin
  // offset (robot frame: +x right, +y forward, +z up, from the body centre on the ground); the
  // holder does not collide with it. release_ball() lets it go with the holder's velocity at
  // that point; set_ball_velocity() (a kick) releases it too and gives it that velocity,
  // rolling on the carpet when it has no vertical part.
  void hold_ball(int slot, const Eigen::Vector3d& chin_offset_in_robot_frame_cm);
  void release_ball();
  void set_ball_velocity(const Eigen::Vector3d& v_cm_s);
  // A robot's kick moved the ball without its body touching it (a side swipe reaches 19 cm):
  // it is the last touch all the same (the referee's ball-out calls read it).
  void kicked_by(int slot);
  std::optional<int> ball_holder() const;
  uint32_t holding_ms() const;  // how long the current holder has held the ball, 0 when free
  // An optional callback run at the start of every step_frame(), for simulators that prefer
  // a hook to calling the seam themselves.
  void set_before_step_hook(std::function<void(Physics&)> hook);

  // One vision frame (1/30 s) of kSubstepsPerFrame fixed steps.
  void step_frame();

  RobotState robot(int slot) const;
  // The camera pose from the body pose and the actual head joints (head_model.hpp).
  CameraPose camera_pose(int slot) const;
  Eigen::Vector3d ball_position_cm() const;
  Eigen::Vector3d ball_velocity_cm_s() const;
  // What the camera renderer needs (poses, teams, ball).
  Scene scene() const;

  // Ground truth: the last robot whose body touched the ball (or held it), and the robot
  // pairs in contact during the last frame.
  std::optional<int> last_touch() const;
  const std::vector<RobotContact>& contacts() const;
  uint64_t sim_time_ms() const;
  uint64_t frame() const;
  // The ball guard (a solver fault, never play): substeps in which the free ball was faster
  // than any kick and was slowed, and times it left the carpet by a metre and was put back on
  // its edge at rest.
  uint64_t ball_speed_clamps() const;
  uint64_t ball_escapes() const;
  // A robot shot off faster than any walk (ODE separating overlapping bodies) slowed, and one
  // put back on the carpet from beyond where sim/world may state it.
  uint64_t robot_speed_clamps() const;
  uint64_t robot_escapes() const;

  // Referee's hands (sim/control). Positions and velocities that are not finite numbers throw
  // std::invalid_argument and change nothing. The ball is put on the carpet at rest, released
  // if held.
  void place_ball(league::Point position);
  // A placed robot stands at rest; its walk engine stands too. Placing a removed robot sets
  // where it will return.
  void place_robot(int slot, const league::Pose& pose);
  // Takes the robot off the field: its body is disabled and parked away from everything.
  void remove_robot(int slot);
  // Puts it back, at `pose` or where it was taken off.
  void return_robot(int slot, std::optional<league::Pose> pose = std::nullopt);
  // Robots on the field to their kick-off poses (removed ones stay off and return there),
  // the ball to the centre at rest, last touch cleared.
  void reset_kickoff(league::Team kicking_off);

  CommandCounters command_counters(int slot) const;
  CommandCounters command_counters() const;  // all robots

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fourlegs::world_sim
