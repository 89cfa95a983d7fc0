#pragma once
// The walk engine as the simulator sees it: the walk command interface of thesis 3.2.3 turned
// into target velocities, clamped to each walk type's maximum speeds (reference-facts, "Walk
// types"), and latched only at half-step boundaries (thesis 3.2.1). Pure logic, no ODE, so it
// is unit-testable on its own; Physics drives each robot's body toward its target with bounded
// forces.

#include <fourlegs/world_sim/types.hpp>

#include <cstdint>
#include <optional>

namespace fourlegs::world_sim {

// One locus point of the walk takes a joint frame of 8 ms (thesis 3.2.1); a walk's "period"
// counts the locus points of one half step, so a full step lasts period x 16 ms.
inline constexpr double kJointFrameSeconds = ers7::kJointFrameMs / 1000.0;

// The speed limits and the turn limit while walking fast are the ERS-7's (ers7/walk.hpp), which
// the robot limits its commands to.
using ers7::kTurnWhileWalkingFastDegS;
using ers7::WalkSpeedLimits;

struct WalkTypeParameters {
  int half_step_period_joint_frames = 0;  // the thesis's "half step period"
  WalkSpeedLimits limits;

  double half_step_s() const { return half_step_period_joint_frames * kJointFrameSeconds; }
  double full_step_s() const { return 2.0 * half_step_s(); }
};

// ers7's periods and limits: skelliptical fast forward period 22, grab dribble 18; the short
// step walk (thesis 3.2.1) is the default walk with half steps of half the period (11), so it
// answers commands twice as fast; its speed limits are the default walk's.
WalkTypeParameters walk_type_parameters(WalkType walk_type);
// The walk type for a command's walk_type number; nullopt when it names no walk.
using ers7::walk_type_from_code;

// What the walk engine does for one command: velocities in the robot frame (+y forward, +x
// right, so left_cm_s is -x), turn positive counter-clockwise.
struct WalkVelocity {
  double forward_cm_s = 0;
  double left_cm_s = 0;
  double turn_ccw_deg_s = 0;
  friend bool operator==(const WalkVelocity&, const WalkVelocity&) = default;
};

struct WalkTarget {
  WalkVelocity velocity;
  WalkType walk_type = WalkType::SkellipticalFast;
  friend bool operator==(const WalkTarget&, const WalkTarget&) = default;
};

enum class CommandVerdict : uint8_t {
  Accepted,  // used as given
  Clamped,   // a value beyond the joint or speed limits was limited to them
  Rejected,  // not a number, an unknown walk type or cmd_type: replaced by standing still
};

struct ConvertedWalk {
  WalkTarget target;
  CommandVerdict verdict = CommandVerdict::Accepted;
};

// Thesis 3.2.3: per component, 's' = a speed (cm/s, deg/s), 'd' = a step size (cm or deg per
// full step), converted with the walk type's full step (period x 16 ms). An empty cmd_type is
// the interface's default "ssd" (a default-constructed network command means "stand"). A
// rejected command (NaN or infinite value, cmd_type not three letters of 's'/'d', unknown
// walk type) becomes standing still in the default walk.
ConvertedWalk convert_walk_request(const WalkRequest& request);

// One robot's walk engine. command() may be called every vision frame; the newest command
// waits until the current half step ends (thesis 3.2.1), then becomes active and the next half
// step takes the new walk type's length. The half-step clock runs while standing too, as the
// 2005 walk engine kept stepping through its locus with zero step size.
class WalkModel {
 public:
  void command(const WalkRequest& request);
  // Advances the walk engine's clock; latches the pending command at each half-step boundary
  // passed. Physics advances it by one ODE substep (1/180 s), so a command takes effect on the
  // first substep that ends at or after the boundary.
  void advance(double dt_s);
  // Drops any pending command and stands still at once (the robot was picked up).
  void reset();

  const WalkTarget& active() const { return active_; }
  double time_into_half_step_s() const { return time_into_half_step_s_; }
  double half_step_s() const { return walk_type_parameters(active_.walk_type).half_step_s(); }
  uint64_t half_steps_completed() const { return half_steps_completed_; }

  uint64_t rejected_commands() const { return rejected_commands_; }
  uint64_t clamped_commands() const { return clamped_commands_; }

 private:
  WalkTarget active_;
  std::optional<WalkTarget> pending_;
  double time_into_half_step_s_ = 0;
  uint64_t half_steps_completed_ = 0;
  uint64_t rejected_commands_ = 0;
  uint64_t clamped_commands_ = 0;
};

}  // namespace fourlegs::world_sim
