#pragma once
// The Player's state and its parts, shared by the files of the Player: player.cpp (the frame:
// game phases, role decision, the freeze guards, the team message), attacker.cpp (6.2),
// supporter.cpp (6.3), striker.cpp (6.4), defender.cpp (6.5), goalie.cpp and ball_finding.cpp
// (7.6). Private to the library.

#include <fourlegs/actuation/actuator.hpp>
#include <fourlegs/formation/role_decision.hpp>
#include <fourlegs/formation/time_to_reach.hpp>
#include <fourlegs/formation/wireless_down.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/roles.hpp>
#include <fourlegs/localisation/world_model.hpp>
#include <fourlegs/player/locomotion.hpp>
#include <fourlegs/player/player.hpp>
#include <fourlegs/role/back_off.hpp>
#include <fourlegs/skill/action_selection.hpp>
#include <fourlegs/skill/ball_tracking.hpp>
#include <fourlegs/skill/grab.hpp>
#include <fourlegs/skill/grab_dribble.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::player {

// "Stuck" for the back-off mechanisms (6.2.1, 6.3.2): the rear legs push against something
// (the simulator's effort is 0..1) or a paw is pressed, for this many frames in a row.
inline constexpr double kStuckRearLegEffort = 0.8;
inline constexpr int kStuckFrames = 10;

// The walk of a back-off move (6.2.1, 6.3.2, and the ready phase's paw back-off).
actuation::WalkCommand back_off_walk(role::BackOffMove move);

// The obstacle points dodgy dog steers around (6.2.5), in the robot frame: what the camera sees
// now and the shared obstacle map's cells of some confidence.
std::vector<league::Point> obstacles_local(const localisation::WorldModel& model);

struct Player::State {
  league::Team team;
  int player;
  BehaviourKind behaviour;

  skill::BallTracker tracker;
  skill::Grabber grabber;
  skill::GrabDribbler dribbler;
  formation::WirelessDownMonitor wireless;

  league::Role role = league::Role::None;
  int role_counter = 0;  // frames in the current role
  std::string activity;
  std::uint64_t guarded_walks = 0;  // frames the field guard changed the walk
  std::uint64_t grab_attempts = 0;
  std::uint64_t grabs = 0;
  std::uint64_t dodges = 0;
  int last_dodge_counter = 0;
  int last_grabbing_counter = 0;
  bool last_grabbed = false;
  std::string last_activity;
  std::uint64_t activity_since_frame = 0;
  // The freeze guards (docs/traceability_chapters6_7.md): a pinned robot escapes; an attacker without progress with the
  // ball does something else (6.2.4).
  double contact_level = 0.0;
  int escape_frames_left = 0;
  league::Point escape_target;
  bool escape_left_next = true;
  std::uint64_t escapes = 0;
  std::optional<league::Point> progress_ball_spot;
  std::uint64_t progress_since_frame = 0;
  std::optional<skill::AttackerAction> fallback_action;
  std::uint64_t fallback_until_frame = 0;
  std::uint64_t no_progress_reselections = 0;
  std::optional<league::Point> still_spot;
  std::uint64_t still_since_frame = 0;
  std::uint64_t last_step_frame = 0;
  bool wireless_down = false;
  std::array<bool, 4> missing{};
  formation::TimeToReachBall time_to_reach_ball;

  std::optional<skill::AttackerAction> action;
  std::optional<std::uint64_t> last_grab_attempt_frame;
  std::optional<std::uint64_t> last_active_localisation_frame;
  int active_localisation_frames_left = 0;
  std::optional<league::Point> active_localisation_beacon;
  // The glances at the own half's beacons of the goalie, and of every robot in READY (goalie.cpp).
  std::optional<std::uint64_t> last_localisation_glance_frame;
  int localisation_glance_frames_left = 0;
  std::vector<league::Point> localisation_glance_beacons;
  std::uint64_t localisation_glances = 0;
  int ball_seen_in_row = 0;
  int stuck_frames = 0;
  int ball_finding_rotation = 0;  // 7.6 with fewer than three finders: positions tried in vain
  int looking_around_frames = 0;  // at the current 7.6 position
  role::PawBackOff paw_back_off;
  role::NoGreenBackOff no_green_back_off;
  // The role decision's input (7.4), kept so its teammate list is refilled in place each frame;
  // its teammates are this frame's (fill_teammate_reports in step), ball finding reads them too.
  formation::RoleDecisionInput role_input;

  State(league::Team team_, int player_, BehaviourKind behaviour_, const BehaviourOptions& options)
      : team(team_), player(player_), behaviour(behaviour_), dribbler(options.dribble) {}

  void step(const localisation::WorldModel& model, actuation::Actuator& actuator);

  void observe(const localisation::WorldModel& model);
  void decide_role(const localisation::WorldModel& model);
  void compute_time_to_reach_ball(const localisation::WorldModel& model);

  void stand_looking(const localisation::WorldModel& model, actuation::Actuator& actuator, bool track_ball);
  bool escape_pin(const localisation::WorldModel& model, actuation::Actuator& actuator);
  void watch_progress(const localisation::WorldModel& model, league::Point ball);
  void ready(const localisation::WorldModel& model, actuation::Actuator& actuator);
  // The goalie's active localisation, and every robot's in READY: true while it glances at a beacon (it has
  // the head).
  bool localisation_glance(const localisation::WorldModel& model, actuation::Actuator& actuator);
  actuation::WalkCommand ready_walk(const localisation::WorldModel& model, const WalkTarget& target) const;
  void play(const localisation::WorldModel& model, actuation::Actuator& actuator);
  // 7.6 distributed ball finding; true when it decided the frame.
  bool distributed_ball_finding(const localisation::WorldModel& model, actuation::Actuator& actuator);

  void attacker(const localisation::WorldModel& model, actuation::Actuator& actuator);
  // The strong opponent (strong.cpp): its attacker, the one action it selects, and its
  // defender's clearing; the last is true when it decided the frame.
  void strong_attacker(const localisation::WorldModel& model, actuation::Actuator& actuator);
  static skill::AttackerAction strong_action(league::Point ball);
  bool strong_defender_clears(const localisation::WorldModel& model, actuation::Actuator& actuator);
  bool attacker_sub_behaviours(const localisation::WorldModel& model, actuation::Actuator& actuator);
  void perform_action(const localisation::WorldModel& model, actuation::Actuator& actuator);
  void chase(const localisation::WorldModel& model, actuation::Actuator& actuator, bool kick_when_close);
  void chase_walk(const localisation::WorldModel& model, actuation::Actuator& actuator, bool kick_when_close);
  // Dodgy dog (6.2.5) while the attacker chases the ball: its five criteria for this walk, then
  // the skill's obstacle check toward the ball. The diversion (deg, positive left) to add to
  // the heading walked toward; 0 when it does not trigger or finds no clear way.
  double attacker_dodgy_dog_deg(const localisation::WorldModel& model, double forward_cm_s, double left_cm_s,
                                double ball_distance_cm) const;
  // The far phase of the grab approach (3.3) is a chase after the ball too (6.2.5: "we usually
  // specify the ball position for the destination point when the attacker is chasing after the
  // ball"): its walk gets dodgy dog's diversion (an attacker walked into an opponent
  // between it and the ball for seconds).
  void dodge_on_the_grab_approach(const localisation::WorldModel& model, actuation::Actuator& actuator);
  void position_at(const localisation::WorldModel& model, actuation::Actuator& actuator, league::Point target);
  void supporter(const localisation::WorldModel& model, actuation::Actuator& actuator);
  void striker(const localisation::WorldModel& model, actuation::Actuator& actuator);
  void goalie(const localisation::WorldModel& model, actuation::Actuator& actuator);
  void goalie_clear(const localisation::WorldModel& model, actuation::Actuator& actuator);
  // A side swipe once the ball is in reach under the neck, else the approach (3.2); true when
  // the kick started.
  bool swipe(const localisation::WorldModel& model, actuation::Actuator& actuator, actuation::Kick kick,
             double activate_distance_cm);
  void defender(const localisation::WorldModel& model, actuation::Actuator& actuator);
  bool non_attacker_back_off(const localisation::WorldModel& model, actuation::Actuator& actuator);
  void track_head(const localisation::WorldModel& model, actuation::Actuator& actuator, bool attacker_role);
};

}  // namespace fourlegs::player
