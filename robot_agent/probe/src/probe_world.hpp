#pragma once
// The probe's world: every key of a request's "world" object, read strictly (an unknown key, a
// wrong type or an out-of-range value is a ProbeError naming the key), with the defaults of
// docs/probe.md. Team frame, cm, degrees.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fourlegs/formation/formation.hpp"
#include "fourlegs/league/field.hpp"
#include "fourlegs/league/frames.hpp"
#include "fourlegs/localisation/world_model.hpp"
#include "fourlegs/role/role.hpp"
#include "fourlegs/skill/action_selection.hpp"

namespace fourlegs::probe {

// What is wrong with a request and how to fix it; becomes an {"ok": false} answer.
class ProbeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The default robot: a field player in its own half, facing the target goal; the default ball
// lies on the centre spot and is seen.
inline constexpr int kDefaultPlayer = 2;
inline constexpr league::Pose kDefaultSelf{league::FIELD_WIDTH / 2, league::FIELD_LENGTH / 4, 90.0};
inline constexpr league::Point kDefaultBall{league::FIELD_WIDTH / 2, league::FIELD_LENGTH / 2};
// A teammate that reports no time to reach ball is the slowest possible (the message's clip).
inline constexpr double kDefaultTeammateTimeToReachBallMs = 32767.0;

struct ProbeTeammate {
  int player = 0;
  league::Pose pose{kDefaultSelf};
  double time_to_reach_ball_ms = kDefaultTeammateTimeToReachBallMs;
  bool lost_ball = false;
  bool grabbed = false;
  role::Role role = role::Role::None;
  bool penalised = false;
  bool valid = true;
};

// Which of the contested-ball inputs (5.2.5) the request gave; the others are derived.
struct ProbeContested {
  std::optional<bool> contested;  // "contested": true/false overrides the criteria
  std::optional<int> gps_obstacles_between;
  std::optional<int> gps_obstacles_behind;
  double rear_leg_effort_left = 0.0;
  double rear_leg_effort_right = 0.0;
  bool paw_left = false;
  bool paw_right = false;
};

struct LookAtPoint {
  double x_cm = 0.0;  // robot-local: right
  double y_cm = 0.0;  // forward
  double z_cm = 0.0;  // up, above the ground
};

struct ProbeWorld {
  league::Team team = league::Team::Blue;
  int player = kDefaultPlayer;
  league::Pose self{kDefaultSelf};
  double position_variance_cm2 = 0.0;
  double heading_variance_deg2 = 0.0;
  league::Point ball{kDefaultBall};
  bool ball_seen = true;
  double ball_distance_cm = 0.0;  // given, or from self and ball x/y
  double ball_heading_deg = 0.0;  // relative, positive left; given, or from self and ball x/y
  bool ball_distance_given = false;
  bool ball_heading_given = false;
  league::Point ball_velocity_cm_per_frame;  // global
  bool grabbed = false;
  ProbeContested contested;
  bool own_goal_visible = false;
  bool target_goal_visible = false;
  std::vector<league::Point> obstacles;  // global GPS obstacle points
  std::optional<int> obstacle_points_to_ball;
  std::vector<ProbeTeammate> teammates;
  int lost_ball_frames = 0;
  formation::Formation formation = formation::Formation::SupporterDefender;
  bool attacker_last_frame = false;
  std::optional<double> dad_deg;
  std::optional<double> time_to_reach_ball_ms;  // this robot's, overriding the computed one
  // null in the request = never received (std::nullopt); omitted = just received (0).
  std::optional<int> frames_since_teammate_message = 0;
  std::optional<double> ms_since_game_controller = 0.0;
  std::optional<LookAtPoint> look_at;
};

// Reads `world` (an object; null or absent gives every default). Throws ProbeError.
ProbeWorld parse_world(const nlohmann::json& world);

// The ball in the robot-local frame (+x right, +y forward) from the ball distance and heading.
league::Point ball_local(const ProbeWorld& world);
// A global vector (the ball velocity) in the robot-local frame.
league::Point velocity_local(const ProbeWorld& world);

// The world model the Player would read in this world, for the one path from world model to
// behaviour inputs (player/behaviour_inputs.hpp): the pose; the ball as the world-model ball
// (seen or not) with its distance, heading, robot-local position and velocity; the goals'
// visibility; the obstacles as GPS obstacles at full confidence; the paws; the lost-ball frames;
// the formation signal. The teammates stay in the probe's list (formation reports): a request
// may hold reports a world model never keeps (invalid ones, duplicates, this robot's number),
// and the role decision counts those.
localisation::WorldModel world_model(const ProbeWorld& world);

// 5.2.5's inputs as the Player builds them from `model`; the counts the request gives replace
// the counted ones, and its rear-leg max step PWMs (per side) replace the one effort the world
// model holds.
skill::ContestedBallInputs contested_inputs(const ProbeWorld& world, const localisation::WorldModel& model);
// Algorithm 5.1's situation as the Player builds it; a given "contested" replaces 5.2.5.
skill::AttackerSituation attacker_situation(const ProbeWorld& world, const localisation::WorldModel& model);

}  // namespace fourlegs::probe
