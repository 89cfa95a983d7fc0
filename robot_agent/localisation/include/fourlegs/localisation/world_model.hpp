#pragma once
// The robot's world model (thesis 1.4.2; DESIGN.md, "The onboard stack"): one representation
// of everything the thesis's algorithms read, built each frame by localisation from the
// percepts, the other sensors, the teammates' messages and the game state. Behaviour reads
// only this. Global = the robot's own team frame (reference-facts: own goal at (W/2, 0),
// headings CCW from +x in [0, 360)); local = robot frame (+x right, +y forward).

#include <fourlegs/ers7/head_kinematics.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/robot_id.hpp>
#include <fourlegs/perception/percepts.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::localisation {

// A teammate's data stays valid for 45 frames (reference-facts, "Team wireless message").
inline constexpr int kTeammateValidFrames = 45;
using league::kPlayersPerTeam;

// The other sensors of one frame, as sim/sensors delivers them.
struct BodySensors {
  ers7::HeadJoints head;
  bool paw_left = false;
  bool paw_right = false;
  double chest_ir_cm = 0.0;
  double rear_leg_effort = 0.0;
  double turn_effort = 0.0;          // the legs' load of a turn the body does not make (0..1)
  double odometry_forward_cm = 0.0;  // since the previous frame, robot frame
  double odometry_left_cm = 0.0;
  double odometry_turn_ccw_deg = 0.0;
};

// What a teammate said in its last team message (reference-facts' 2005 message), already in
// this robot's team frame.
struct TeammateReport {
  int player = 0;                    // 1..4
  std::uint64_t received_frame = 0;  // this robot's frame when it arrived
  league::Pose pose;
  double position_variance_cm2 = 0.0;
  double heading_variance_deg2 = 0.0;
  double time_to_reach_ball_ms = 32767.0;
  bool has_grabbed_ball = false;
  bool has_seen_ball = false;
  bool has_lost_ball = true;
  int role = 0;
  int role_counter = 0;
  bool penalised = false;
  bool ball_valid = false;  // the shared ball: only when seen and well localised
  league::Point ball;
  double ball_variance_cm2 = 0.0;
};

// What the game controller says, in this robot's terms.
struct GameInfo {
  bool heard = false;  // any gc/state received
  std::uint64_t last_heard_frame = 0;
  int state = 0;  // GamePhase: INITIAL 0 ... FINISHED 4
  bool first_half = true;
  bool own_kick_off = false;
  int secs_remaining = 0;
  bool penalised = false;
  int secs_till_unpenalised = 0;
  // The own team's penalties by player number - 1 (this robot's included), as gc/state says.
  std::array<bool, 4> player_penalised{};
  int formation = 0;
  std::optional<bool> drop_in_by_own_team;  // ball-out signal (2.2.9): who kicked it out
  int drop_in_time_s = 0;
  int own_score = 0;
  int opponent_score = 0;
};

// Whether gc/state says own-team `player` (1..4) is penalised; false for other numbers.
inline bool teammate_penalised(const GameInfo& game, int player) {
  return league::is_player(player) && game.player_penalised[static_cast<std::size_t>(player - 1)];
}

struct SelfEstimate {
  league::Pose pose;                   // global, heading in [0, 360)
  double position_variance_cm2 = 0.0;  // of the best hypothesis (trace of the x-y block / 2)
  double heading_variance_deg2 = 0.0;
  int hypotheses = 0;
  double best_weight = 0.0;  // the best hypothesis's share of the total weight
  // A leaky count of frames in which the best hypothesis disagreed with what was seen (up one
  // per disagreeing frame, down one per agreeing one); the filter re-seeds from the landmarks
  // once it reaches 4 (the robot was moved).
  int disagreement_frames = 0;
  std::uint64_t reseeds = 0;           // times hypotheses were seeded on disagreement, when lost, or by the game state
  int field_line_points_accepted = 0;  // this frame's field line points the best hypothesis took
};

struct BallEstimate {
  // The visual ball: this frame's percept, and the last one seen.
  bool visible = false;
  int lost_frames = 0;                  // vision frames since the ball was last seen (0 = now), or since start
  perception::BallPercept last_visual;  // the last frame it was seen
  std::uint64_t last_visual_frame = 0;
  bool ever_seen = false;
  league::Point last_visual_local;  // where it was then, moved by odometry since
  league::Point visual_global;      // the last visual ball in the global frame, as then seen
  // The weighted visual ball: the last visual ball's heading and distance smoothed over
  // recent frames (2.2.4 step 2 and the grab checks of 3.2.7).
  bool weighted_valid = false;
  double weighted_distance_cm = 0.0;
  double weighted_heading_deg = 0.0;
  league::Point weighted_local;
  // The world-model ("GPS") ball: a Kalman filter with velocity (2.2.2).
  league::Point global;
  league::Point local;
  double distance_cm = 0.0;
  double heading_deg = 0.0;
  league::Point velocity_global_cm_s;
  league::Point velocity_local_cm_s;  // the same velocity in the robot's axes (+x right, +y forward)
  double variance_cm2 = 0.0;          // position variance (trace of the x-y block / 2)
  bool gps_valid = false;             // the filter has been started by a visual ball
  int outliers_rejected = 0;          // visual balls the filter's gate refused, in a row
  // The wireless ball: from teammates that see it and are well localised.
  bool wireless_valid = false;
  league::Point wireless_global;
  double wireless_variance_cm2 = 0.0;
  int wireless_teammates = 0;  // how many teammates' balls were fused
};

// A goal as seen this frame, named by what it is to this robot.
struct GoalView {
  bool visible = false;
  perception::GoalPercept percept;
};

// A cached obstacle feature ("GPS obstacles", 5.2.5): global, with a confidence that decays
// with time.
struct GpsObstacle {
  league::Point global;
  double confidence = 0.0;  // 1 when just seen, decaying toward 0
};

struct WorldModel {
  std::uint64_t frame = 0;
  int team = 0;    // 0 blue, 1 red
  int player = 0;  // 1..4
  SelfEstimate self;
  BallEstimate ball;
  GoalView own_goal;
  GoalView target_goal;
  std::vector<perception::BeaconPercept> beacons;
  std::vector<perception::ObstaclePoint> visual_obstacles;  // this frame, local
  std::vector<GpsObstacle> gps_obstacles;                   // cached, global
  int green_feature_count = 0;
  double green_feature_average = 0.0;  // over the last 30 frames (2.2.5, 6.3.2)
  perception::Horizon horizon;
  BodySensors body;
  std::array<std::optional<TeammateReport>, kPlayersPerTeam> teammates;  // index player - 1; valid ones only
  GameInfo game;
  // Inputs refused because they were not finite or out of range (a beacon index, a teammate's
  // player number): counted, never used. The text names the last one and how to fix it.
  std::uint64_t rejected_inputs = 0;
  std::string last_rejected_input;

  // Visual obstacle points inside a robot-local box, borders included (the dodge box of 4.2.4).
  int visual_obstacles_in_box(double min_x_cm, double max_x_cm, double min_y_cm, double max_y_cm) const;
  // Cached obstacles (confidence at least min_confidence) inside the corridor of total width
  // corridor_width_cm (half on each side) along the segment from `from` to `to`, global
  // (5.2.5, 6.2.5).
  int gps_obstacles_between(league::Point from, league::Point to, double corridor_width_cm,
                            double min_confidence = 0.3) const;
  // Teammates whose message is at most kTeammateValidFrames old, this robot excluded.
  int valid_teammate_count() const;
};

}  // namespace fourlegs::localisation
