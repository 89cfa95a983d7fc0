#include <fourlegs/formation/formation.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frame_clock.hpp>
#include <fourlegs/league/roles.hpp>
#include <fourlegs/player/behaviour_inputs.hpp>
#include <fourlegs/player/locomotion.hpp>

#include <algorithm>

namespace fourlegs::player {

using league::Point;
using league::Role;
using localisation::WorldModel;

Point self_point(const WorldModel& model) { return {model.self.pose.x_cm, model.self.pose.y_cm}; }

Point best_ball(const WorldModel& model) {
  if (model.ball.gps_valid) return model.ball.global;
  if (model.ball.wireless_valid) return model.ball.wireless_global;
  return league::kFieldCentre;
}

Point ball_velocity_local_cm_per_frame(const WorldModel& model) {
  return {model.ball.velocity_local_cm_s.x_cm / league::kFramesPerSecond,
          model.ball.velocity_local_cm_s.y_cm / league::kFramesPerSecond};
}

void fill_teammate_reports(const WorldModel& model, std::vector<formation::TeammateReport>& reports) {
  reports.clear();
  for (const auto& mate : model.teammates) {
    if (!mate) continue;
    formation::TeammateReport report;
    report.player = mate->player;
    report.pose = mate->pose;
    report.time_to_reach_ball_ms = mate->time_to_reach_ball_ms;
    report.has_grabbed_ball = mate->has_grabbed_ball;
    report.has_lost_ball = mate->has_lost_ball;
    report.role = league::role_from_code(static_cast<std::uint8_t>(mate->role)).value_or(Role::None);
    report.penalised = mate->penalised || teammate_penalised(model.game, mate->player);
    report.valid = true;
    reports.push_back(report);
  }
}

formation::TimeToReachBallInput time_to_reach_ball_input(const WorldModel& model, bool was_attacker_last_frame,
                                                         bool has_grabbed_ball) {
  formation::TimeToReachBallInput input;
  input.self = model.self.pose;
  input.ball = best_ball(model);
  input.dad_deg = skill::desired_attack_direction_deg(input.ball);
  input.obstacle_points_to_ball = model.gps_obstacles_between(self_point(model), input.ball, kDodgyDogCorridorWidthCm);
  input.was_attacker_last_frame = was_attacker_last_frame;
  input.has_grabbed_ball = has_grabbed_ball;
  input.lost_ball_frames = model.ball.lost_frames;
  return input;
}

void fill_role_decision_input(const WorldModel& model, const RoleDecisionSelf& self,
                              formation::RoleDecisionInput& input) {
  input.formation = formation::formation_from_signal(static_cast<std::uint8_t>(model.game.formation))
                        .value_or(formation::Formation::SupporterDefender);
  input.self_player = self.player;
  input.self_pose = model.self.pose;
  input.self_time_to_reach_ball_ms = self.time_to_reach_ball_ms;
  input.self_has_grabbed_ball = self.has_grabbed_ball;
  input.ball = best_ball(model);
  input.wireless_down = self.wireless_down;
}

skill::ContestedBallInputs contested_ball_inputs(const WorldModel& model) {
  skill::ContestedBallInputs contested;
  const Point ball = best_ball(model);
  const Point self = self_point(model);
  const double ball_distance = std::max(1.0, league::distance_cm(self, ball));
  const double beyond = (ball_distance + skill::kContestedCorridorBeyondBallCm) / ball_distance;
  const Point past_ball{self.x_cm + (ball.x_cm - self.x_cm) * beyond, self.y_cm + (ball.y_cm - self.y_cm) * beyond};
  contested.gps_obstacles_between_robot_and_ball =
      model.gps_obstacles_between(self, past_ball, skill::kContestedCorridorWidthCm);
  const Point behind = league::local_to_global(model.self.pose, {0.0, -skill::kContestedBehindRobotCm});
  contested.gps_obstacles_behind_robot = model.gps_obstacles_between(self, behind, skill::kContestedCorridorWidthCm);
  contested.left_rear_rotator_max_step_pwm = kRearLegPwmPerEffort * model.body.rear_leg_effort;
  contested.right_rear_rotator_max_step_pwm = kRearLegPwmPerEffort * model.body.rear_leg_effort;
  contested.left_front_paw_hit = model.body.paw_left;
  contested.right_front_paw_hit = model.body.paw_right;
  return contested;
}

skill::AttackerSituation attacker_situation(const WorldModel& model, bool grabbed, bool contested) {
  skill::AttackerSituation situation;
  situation.self_heading_deg = model.self.pose.heading_deg;
  situation.ball = best_ball(model);
  situation.ball_heading_deg = model.ball.heading_deg;
  situation.grabbed = grabbed;
  situation.contested = contested;
  situation.own_goal_visible = model.own_goal.visible;
  return situation;
}

const formation::TeammateReport* attacker_mate(std::span<const formation::TeammateReport> teammates) {
  const formation::TeammateReport* found = nullptr;
  for (const formation::TeammateReport& mate : teammates) {
    if (mate.valid && mate.role == Role::Attacker) found = &mate;
  }
  return found;
}

role::SupporterPositionInput supporter_position_input(const WorldModel& model,
                                                      std::span<const formation::TeammateReport> teammates) {
  role::SupporterPositionInput input;
  input.ball = best_ball(model);
  input.can_see_ball = model.ball.visible;
  if (const formation::TeammateReport* mate = attacker_mate(teammates)) {
    input.attacker_mate = role::AttackerMate{{mate->pose.x_cm, mate->pose.y_cm}, mate->has_grabbed_ball};
  }
  return input;
}

role::BallBlockInput defender_block_input(const WorldModel& model, Point defending_position) {
  role::BallBlockInput block;
  block.self = model.self.pose;
  block.defending_position = defending_position;
  block.own_goal_visible = model.own_goal.visible;
  block.ball_visible = model.ball.visible;
  block.ball_local = model.ball.local;
  block.ball_velocity_local_cm_per_frame = ball_velocity_local_cm_per_frame(model);
  return block;
}

role::GoalieInput goalie_input(const WorldModel& model) {
  role::GoalieInput input;
  input.self = model.self.pose;
  input.ball_visible = model.ball.visible;
  input.ball_global = best_ball(model);
  input.ball_local = model.ball.local;
  input.ball_velocity_local_cm_per_frame = ball_velocity_local_cm_per_frame(model);
  return input;
}

}  // namespace fourlegs::player
