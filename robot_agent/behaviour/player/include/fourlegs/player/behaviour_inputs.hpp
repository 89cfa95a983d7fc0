#pragma once
// The one path from the world model to the behaviours' inputs: what the Player assembles from
// its WorldModel and its own state each frame before it calls the formation (chapter 7), role
// (chapter 6) and skill (chapter 5) functions. The Player and the behaviour probe
// (docs/probe.md) both build their inputs here, so the probe answers what the robot computes.
// What the Player keeps from frame to frame (its last role, the ball in its mouth, the wireless
// monitor of 7.5) comes in as explicit arguments.

#include <fourlegs/formation/role_decision.hpp>
#include <fourlegs/formation/team_report.hpp>
#include <fourlegs/formation/time_to_reach.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/localisation/world_model.hpp>
#include <fourlegs/role/defender.hpp>
#include <fourlegs/role/goalie.hpp>
#include <fourlegs/role/supporter.hpp>
#include <fourlegs/skill/action_selection.hpp>

#include <span>
#include <vector>

namespace fourlegs::player {

// The rear-leg PWM of 5.2.5 (threshold 800) from the simulator's 0..1 rear-leg effort.
inline constexpr double kRearLegPwmPerEffort = 1000.0;

league::Point self_point(const localisation::WorldModel& model);

// The ball the behaviours position by: the world-model ball once the filter has one, else the
// wireless ball, else the field centre.
league::Point best_ball(const localisation::WorldModel& model);

// The world-model ball's velocity in the robot's axes, per vision frame (the unit of 6.5.2's
// block and the goalie's).
league::Point ball_velocity_local_cm_per_frame(const localisation::WorldModel& model);

// This frame's teammates as the role decision (7.4) and ball finding (7.6) read them, into
// `reports` (cleared first; its capacity is kept, so a frame allocates nothing). A teammate
// penalised by the controller (gc/state) counts as penalised although its last message says
// otherwise: a penalised robot stops sending.
void fill_teammate_reports(const localisation::WorldModel& model, std::vector<formation::TeammateReport>& reports);

// 7.4.1's inputs. The DAD is 5.2.3's DAD of the ball's region (skill::desired_attack_direction_deg):
// the direction the robot will attack in once it reaches the ball, whichever action it picks
// then. The obstacle points are the GPS obstacles in dodgy dog's corridor to the ball (6.2.5).
formation::TimeToReachBallInput time_to_reach_ball_input(const localisation::WorldModel& model,
                                                         bool was_attacker_last_frame, bool has_grabbed_ball);

// This robot's part of the role decision (7.4, 7.5); the teammates are fill_teammate_reports'.
struct RoleDecisionSelf {
  int player = 0;  // 1..4
  double time_to_reach_ball_ms = 32767.0;
  bool has_grabbed_ball = false;
  bool wireless_down = false;
};

// Every field of 7.4's input but `teammates`, set in place (the caller keeps its teammate list
// and its capacity). The formation is the controller's signal, supporter/defender when unknown.
void fill_role_decision_input(const localisation::WorldModel& model, const RoleDecisionSelf& self,
                              formation::RoleDecisionInput& input);

// 5.2.5's contested-ball inputs: the GPS obstacles between the robot and a point
// kContestedCorridorBeyondBallCm past the ball, and within kContestedBehindRobotCm behind it,
// in a kContestedCorridorWidthCm corridor; the rear-leg effort as PWM on both sides; the paws.
skill::ContestedBallInputs contested_ball_inputs(const localisation::WorldModel& model);

// Algorithm 5.1's situation for the ball the behaviours position by.
skill::AttackerSituation attacker_situation(const localisation::WorldModel& model, bool grabbed, bool contested);

// Algorithm 6.2's attacker mate: the last valid teammate report whose role is attacker (in
// player-number order, as the world model holds them); nullptr when there is none.
const formation::TeammateReport* attacker_mate(std::span<const formation::TeammateReport> teammates);

// Algorithm 6.2's input: the ball, whether it is seen, and attacker_mate's position.
role::SupporterPositionInput supporter_position_input(const localisation::WorldModel& model,
                                                      std::span<const formation::TeammateReport> teammates);

// 6.5.2's ball-blocking input for a defender whose Algorithm 6.4 position is `defending_position`.
role::BallBlockInput defender_block_input(const localisation::WorldModel& model, league::Point defending_position);

// The goalie's input (role/goalie.hpp).
role::GoalieInput goalie_input(const localisation::WorldModel& model);

}  // namespace fourlegs::player
