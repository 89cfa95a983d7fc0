#include <fourlegs/actuation/actuator.hpp>

#include <cmath>
#include <utility>

namespace fourlegs::actuation {

WalkVerdict Actuator::walk(const WalkCommand& command) {
  LimitedWalk limited = limit_walk(command);
  if (limited.verdict == WalkVerdict::Clamped) ++clamped_walks_;
  if (limited.verdict == WalkVerdict::Rejected) ++rejected_walks_;
  if (!limited.problem.empty()) last_problem_ = std::move(limited.problem);
  walk_ = limited.command;
  return limited.verdict;
}

HeadVerdict Actuator::head_joints(double tilt_deg, double pan_deg, double crane_deg) {
  ers7::LookAtSolution solution;
  solution.unlimited = {tilt_deg, pan_deg, crane_deg, 0.0};
  if (!std::isfinite(tilt_deg) || !std::isfinite(pan_deg) || !std::isfinite(crane_deg)) {
    solution.rejected = true;
  } else {
    solution.joints = ers7::limit_to_joint_ranges(solution.unlimited, solution.limited);
  }
  return set_head(solution, "head joints");
}

HeadVerdict Actuator::look_at(const Eigen::Vector3d& look_at_point_cm, const BodyPosture& posture) {
  return set_head(ers7::solve_look_at(look_at_point_cm, posture.shoulder_height_cm, posture.body_tilt_deg),
                  "look-at point");
}

HeadVerdict Actuator::look_at_robot_local(league::Point robot_local_cm, double height_cm, const BodyPosture& posture) {
  return look_at(ers7::look_at_point_from_robot_local(robot_local_cm, height_cm), posture);
}

HeadVerdict Actuator::set_head(const ers7::LookAtSolution& solution, const char* what) {
  if (solution.rejected) {
    ++rejected_heads_;
    last_problem_ = std::string(what) + " not finite: the head keeps its previous target";
    return HeadVerdict::Rejected;
  }
  head_ = solution.joints;
  if (solution.limited) {
    ++limited_heads_;
    last_problem_ = std::string(what) + " beyond the joint ranges (tilt " +
                    std::to_string(solution.unlimited.tilt_deg) + ", pan " +
                    std::to_string(solution.unlimited.pan_deg) + ", crane " +
                    std::to_string(solution.unlimited.crane_deg) + "): limited";
    return HeadVerdict::Limited;
  }
  return HeadVerdict::Accepted;
}

ActuatorOutput Actuator::end_frame() {
  ActuatorOutput out;
  out.walk = walk_;
  out.head = head_;
  out.head.mouth_deg = mouth_deg_;
  out.kick = kicks_.end_frame();
  walk_ = WalkCommand::stand();
  return out;
}

}  // namespace fourlegs::actuation
