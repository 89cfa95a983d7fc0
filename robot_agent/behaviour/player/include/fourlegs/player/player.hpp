#pragma once
// The robot's top level, one call per vision frame: the game phase (INITIAL, READY, SET,
// PLAYING, FINISHED, penalised) decides what the robot does; in PLAYING the formation
// (chapter 7) decides its role from its teammates' messages and the role behaviour (chapter 6)
// runs the skills of chapters 2 to 5. Its results are the actuator commands of the frame and
// what the robot tells its teammates.

#include <fourlegs/actuation/actuator.hpp>
#include <fourlegs/league/behaviour.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/roles.hpp>
#include <fourlegs/localisation/world_model.hpp>
#include <fourlegs/skill/grab_dribble.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fourlegs::player {

// Which team plays (league/behaviour.hpp): the thesis's, the strong opponent, or the baseline opponent of the
// evaluation (a plain ball-chasing team with fixed roles and no grabbing, like pre-2005 play).
using BehaviourKind = league::Behaviour;

// A robot has lost the ball once it has not seen it for more than this (thesis 7.6).
inline constexpr int kLostBallFrames = 66;

// What this robot tells its teammates (team/message), in its team frame.
struct TeamShare {
  league::Pose pose;
  double position_variance_cm2 = 0.0;
  double heading_variance_deg2 = 0.0;
  double time_to_reach_ball_ms = 32767.0;
  bool has_grabbed_ball = false;
  bool has_seen_ball = false;
  bool has_lost_ball = true;
  league::Role role = league::Role::None;
  int role_counter = 0;
  int formation = 0;
  bool penalised = false;
  bool wireless_down = false;               // it has taken its wireless-down role (7.5)
  std::array<bool, 4> missing_teammates{};  // index player - 1: teammates it counts as missing
  std::optional<int> game_state;            // the phase it last heard from the controller
  bool ball_valid = false;                  // only when seen and well localised
  league::Point ball;
  double ball_variance_cm2 = 0.0;
  std::string activity;  // Player::activity(), for the controller's log
};

inline constexpr double kStillRadiusCm = 20.0;

// The behaviour's options: the variants the thesis's experiments compare (4.4.1: lining up by
// turning only). Matches play the defaults.
struct BehaviourOptions {
  skill::DribbleOptions dribble;
};

class Player {
 public:
  Player(league::Team team, int player, BehaviourKind behaviour, const BehaviourOptions& options = {});
  ~Player();
  Player(Player&&) noexcept;
  Player& operator=(Player&&) noexcept;

  // Decides this frame and commands the actuator.
  void step(const localisation::WorldModel& model, actuation::Actuator& actuator);
  // The team message of the frame just decided.
  TeamShare share(const localisation::WorldModel& model) const;

  league::Role role() const;
  // What the robot did this frame, for status files and debugging: e.g. "attacker:
  // GRAB_DRIBBLE_TARGET_GOAL (Algorithm 5.9 line 13): grab".
  const std::string& activity() const;
  // The ball is grabbed under the chin (chapter 3) as of the last step.
  bool holds_ball() const;
  // Frames since the activity last changed, and since the robot's believed position last left
  // a circle of kStillRadiusCm: a frozen robot shows in its status file.
  std::uint64_t activity_unchanged_frames() const;
  std::uint64_t still_frames() const;
  // The freeze guards (docs/traceability_chapters6_7.md): escapes from a pin, and actions given up for no progress.
  std::uint64_t escapes() const;
  std::uint64_t no_progress_reselections() const;
  // Grab motions started (Algorithm 3.2's counter leaving 0) and grabs completed, for the
  // evaluation's grab success rate.
  std::uint64_t grab_attempts() const;
  // Frames in which the field guard (locomotion.hpp guard_walk) changed the walk.
  std::uint64_t guarded_walks() const;
  // Glances at the own half's beacons (the goalie's and the ready phase's active localisation).
  std::uint64_t localisation_glances() const;
  std::uint64_t grabs() const;
  // Dodges started with the ball under the chin (Algorithm 4.5 PerformDodge's counter leaving 0),
  // for the dodge experiment of 4.4.2.
  std::uint64_t dodges() const;
  BehaviourKind behaviour() const { return behaviour_; }

 private:
  struct State;
  BehaviourKind behaviour_;
  std::unique_ptr<State> state_;
};

}  // namespace fourlegs::player
