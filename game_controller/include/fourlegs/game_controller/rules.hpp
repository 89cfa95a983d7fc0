#pragma once
// The referee's rules as pure logic (DESIGN.md "The game controller"; reference-facts):
// the 2005 game state machine, goals, the ball-out rule and the penalties of reference-facts
// ("Game controller", "Ball out and throw-in points"), decided from the simulator's ground
// truth. No DDS, no threads, no wall clock: the output depends only on the sequence of
// update() calls and manual commands, so the shell, the journal's replay and the tests see
// the same game.
//
// Interpretations of the rules (the thesis and reference-facts leave them open):
// - Clocks run on simulator time. secs_remaining, the game time and the penalty countdowns
//   run only in PLAYING (our reading: a penalty's 30 s count while the game is played);
//   drop_in_time counts simulator seconds in every phase once a ball has gone out.
// - revision counts decisions: it rises by one with every Decision, never on a clock tick.
// - Half time: the team that did not kick off the first half kicks off the next one (halves
//   alternate); the game goes straight to READY with the ball placed at the centre. After the
//   last half: FINISHED. Penalties carry over and keep counting in the next half's PLAYING.
// - READY (league/kickoff.hpp): the robots walk to their kick-off positions themselves. With
//   auto_advance the referee calls SET once every active robot on the field has been in its
//   position (league::in_kick_off_position) for kReadySettleMs. At the READY limit
//   (ready_limit_s, 0 = none; with and without auto_advance) it places by hand only the robots
//   not in place (a RobotPlaced decision and a PlaceRobot request each; at its kick-off position,
//   or beside it when another robot stands there, kPlacementClearanceCm), then SET. Either way the
//   ball goes back to the centre. Penalised robots are off the field and not judged. A manual
//   READY -> SET places nobody. kick_off_positions() counts the robots judged and placed.
// - A goal or a ball out is decided only in PLAYING, once per event: it is latched until the
//   ball is seen back in play (out of the goal / inside the ball-out limits).
// - Ball out: the exit point is the last ball position whose centre was on or inside the
//   field lines; without one, the current position clamped onto the field. The kicker is the
//   team of last_touch_slot; if nobody has touched the ball, the team in whose half (world
//   y < L/2: blue's) it left, so it restarts 100 cm from that team's goal line on that side.
// - Illegal defender: a field player (2-4, not the goalie) whose body centre, in its team
//   frame, is inside its own goal box, borders included (league::is_in_own_goal_box).
// - Leaving the field: the body centre beyond a field line by more than kLeavingMarginCm.
// - Ball holding: holding_ms > ball_holding_limit_ms (exactly the limit is legal), or the ball
//   kept under the robot's chin (league::is_ball_at_chin) that long without a break while the
//   robot hardly moves (its smoothed speed under kKeepingMaxSpeedCmS: a robot standing or
//   turning over the ball keeps it; one walking it forward pushes it), whether the simulator
//   counts it grabbed or not (league::ball_held_by).
// - Goalie pushing: a field player touching (league::robots_touch) the other team's goalie
//   while the goalie's centre is in its own goal box, without a break for longer than
//   goalie_pushing_limit_ms (an attacker and a goalie locked together beside the
//   goal froze a match for 20 s). The field player is penalised.
// - Only active, unpenalised robots with finite poses are judged; one penalty per robot at a
//   time, checked in the order ball holding, goalie pushing, illegal defender, leaving.
// - A penalised robot returns at (W/2 + 60, L/2 - 30) in its team frame facing the target goal
//   (world: blue (241.5, 241), red (121.5, 301)), in its own half by the halfway line; when a
//   robot stands there (or another returns in the same frame), beside it, kPlacementClearanceCm
//   along the halfway line's direction.
// - Reason strings name the touch lines in the world (blue's) frame: left = x 0, right = x W;
//   goal lines by their goal's colour (blue at y 0, yellow at y L).
// - The ball's height is not judged (the 2005 lines are judged on the ground); it is only
//   checked to be finite.
// - Inputs that are not finite (NaN, inf) or slots out of range are ignored and counted.

#include <fourlegs/game_controller/phase.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/kickoff.hpp>
#include <fourlegs/league/penalties.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::game_controller {

inline constexpr int kRobotSlots = league::kRobotSlots;  // league::slot_of
inline constexpr uint8_t kNoDropInTeam = 255;
// Leaving the field: beyond a field line by more than about a robot's half length.
inline constexpr double kLeavingMarginCm = league::kLeavingMarginCm;
// Where a penalised robot comes back, in its team frame (the league's table).
inline constexpr league::Pose kReturnPoseTeamFrame = league::kPenaltyReturnPoseTeamFrame;

inline constexpr double kKeepingMaxSpeedCmS = 10.0;
inline constexpr double kSpeedSmoothingS = 0.5;      // time constant of the smoothed robot speed
inline constexpr double kPlacementSpeedCmS = 200.0;  // a pose moving faster was placed, not walked
inline constexpr uint64_t kReadySettleMs = 500;      // every robot in place this long ends READY
// A robot placed by the referee keeps this far (centre to centre) from every other robot: a
// robot's length and a margin.
inline constexpr double kPlacementClearanceCm = league::kRobotFootprintLengthCm + 10.0;

struct RulesConfig {
  int half_duration_s = league::kHalfDurationS;
  int halves = 2;
  int initial_s = 1;                         // INITIAL before READY, with auto_advance
  int ready_limit_s = league::kReadyLimitS;  // READY time limit; 0 = no limit
  int set_s = 5;                             // SET before PLAYING, with auto_advance
  bool auto_advance = true;                  // false: the shell drives INITIAL -> READY and SET -> PLAYING
  int penalty_duration_s = league::kPenaltyDurationS;
  uint32_t ball_holding_limit_ms = league::kBallHoldingLimitMs;
  uint32_t goalie_pushing_limit_ms = league::kGoaliePushingLimitMs;
  league::Team first_kick_off_team = league::Team::Blue;
};

struct RobotView {
  bool active = false;  // on the field and taking part
  league::Pose pose;    // world frame
};

// One frame of ground truth (sim/world), world frame, cm.
struct WorldView {
  uint64_t sim_time_ms = 0;
  league::Point ball_cm;
  double ball_z_cm = 0.0;
  std::array<RobotView, kRobotSlots> robots{};
  std::optional<int> last_touch_slot;
  std::optional<int> holder_slot;
  uint32_t holding_ms = 0;
};

struct PlayerStatus {
  league::Penalty penalty = league::Penalty::None;
  uint16_t secs_till_unpenalised = 0;
  friend bool operator==(const PlayerStatus&, const PlayerStatus&) = default;
};

// The 2005 header (reference-facts, "Game controller") plus the formation signal (thesis 7.1).
struct GameStatus {
  Phase phase = Phase::Initial;
  bool first_half = true;
  uint8_t kick_off_team = 0;  // 0 blue, 1 red
  uint32_t secs_remaining = 0;
  uint8_t drop_in_team = kNoDropInTeam;
  uint32_t drop_in_time = 0;  // seconds since the ball went out
  std::array<uint16_t, 2> score{};
  std::array<std::array<PlayerStatus, league::kPlayersPerTeam>, 2> players{};
  std::array<uint8_t, 2> formation{};
  uint64_t game_time_ms = 0;  // playing time so far
  uint32_t revision = 0;
  int half = 0;  // 0-based index of the current half
  friend bool operator==(const GameStatus&, const GameStatus&) = default;
};

struct Decision {
  // The first six follow the IDL's GameEventKind.
  enum Kind { StateChange, Goal, BallOut, Penalty, Unpenalise, Formation, KickOff, BallPlaced, RobotPlaced };
  Kind kind = StateChange;
  uint32_t revision = 0;
  uint64_t game_time_ms = 0;
  int team = -1;   // colour, -1 when the decision concerns no team
  int player = 0;  // 1..4, 0 when it concerns no single player
  uint16_t penalty = 0;
  league::Pose place;  // world frame: throw-in point, placement, return pose
  std::string reason;
};

// What the simulator must do (sim/control); the order follows the IDL's SimCommandKind.
struct SimRequest {
  enum Kind { PlaceBall, PlaceRobot, RemoveRobot, ReturnRobot, Pause, Resume, ResetKickoff, RobotLeaves, RobotJoins };
  Kind kind = PlaceBall;
  int team = -1;  // ResetKickoff: the kicking-off team
  int player = 0;
  league::Pose place;  // world frame
};

using CommandError = std::optional<std::string>;  // nothing = done

// The ends of READY this referee judged, per team (0 blue, 1 red): the robots on the field and
// the ones it placed by hand because they were not in their kick-off positions. The first
// READY of a game is left out: its robots stand where their handlers put them.
struct KickOffTally {
  std::array<uint32_t, 2> robots{};
  std::array<uint32_t, 2> placed{};
};

// Everything the referee's future depends on, so a restarted controller (the journal,
// journal.hpp) goes on with the same score, half, time and penalties.
struct RefereeSnapshot {
  GameStatus status;
  league::Team first_kick_off_team = league::Team::Blue;
  std::optional<uint64_t> last_sim_time_ms;  // none: the next update() only sets the baseline
  uint64_t phase_elapsed_ms = 0;
  uint64_t half_elapsed_ms = 0;
  uint64_t drop_in_elapsed_ms = 0;
  std::array<uint64_t, kRobotSlots> penalty_remaining_ms{};
  std::optional<league::Point> last_ball_inside_world;
  std::optional<league::Point> last_ball_world;
  bool goal_latched = false;
  bool out_latched = false;
  friend bool operator==(const RefereeSnapshot&, const RefereeSnapshot&) = default;
};

class Referee {
 public:
  // Throws std::invalid_argument for a config that cannot run a game.
  explicit Referee(RulesConfig config);

  // Advances the clocks to view.sim_time_ms (the first call only sets the baseline; time going
  // back advances nothing) and decides from the frame. Returns every decision since the last
  // call, manual ones included, in the order they were made.
  std::vector<Decision> update(const WorldView& view);
  // Manual decisions made since the last update()/take_decisions(), without an update.
  std::vector<Decision> take_decisions();
  std::vector<SimRequest> take_sim_requests();
  const GameStatus& status() const { return status_; }
  const RulesConfig& config() const { return config_; }
  uint64_t ignored_inputs() const { return ignored_inputs_; }
  // Counted by this referee since it was made (a restored one starts afresh, like the
  // controller's other statistics).
  const KickOffTally& kick_off_positions() const { return kick_off_tally_; }

  RefereeSnapshot snapshot() const;
  // Pending decisions and sim requests are dropped: they were handed out before the snapshot.
  void restore(const RefereeSnapshot& snapshot);

  // Manual commands (script, console). Team 0 blue / 1 red, player 1..4.
  CommandError set_phase(Phase phase);
  CommandError set_kick_off(int team);
  CommandError goal(int team);
  CommandError ball_out(int team_that_kicked_out, std::optional<league::Point> exit_point_world = std::nullopt);
  CommandError place_ball(league::Point point_world);
  CommandError penalise(int team, int player, league::Penalty penalty);
  CommandError unpenalise(int team, int player);
  CommandError set_formation(int team, uint8_t formation);

 private:
  struct PenaltyClock {
    uint64_t remaining_ms = 0;
  };

  Decision& decide(Decision::Kind kind, std::string reason);
  void enter_phase(Phase phase, const std::string& reason);
  void advance_clocks(uint64_t dt_ms);
  void end_half();
  void score_goal(league::Team scorer, const std::string& how);
  void call_ball_out(league::Team kicker, league::Point exit_world, const std::string& how);
  void apply_penalty(int slot, league::Penalty penalty, const std::string& reason);
  void release(int slot, const std::string& reason);
  void judge_ball(const WorldView& view, bool ball_valid);
  void judge_robots(const WorldView& view);
  void watch_chins(const WorldView& view, bool ball_valid, uint64_t dt_ms);
  void watch_goalie_pushing(const WorldView& view, uint64_t dt_ms);
  void judge_ready(const WorldView& view, uint64_t dt_ms);
  bool on_field(int slot) const;
  uint64_t half_ms() const;
  void refresh_secs();

  RulesConfig config_;
  GameStatus status_;
  std::vector<Decision> decisions_;
  std::vector<SimRequest> sim_requests_;
  std::optional<uint64_t> last_sim_time_ms_;
  uint64_t phase_elapsed_ms_ = 0;
  uint64_t half_elapsed_ms_ = 0;
  uint64_t drop_in_elapsed_ms_ = 0;
  std::array<PenaltyClock, kRobotSlots> penalty_clocks_{};
  std::optional<league::Point> last_ball_inside_world_;
  std::optional<league::Point> last_ball_world_;
  bool goal_latched_ = false;
  bool out_latched_ = false;
  uint64_t ignored_inputs_ = 0;
  uint64_t all_in_place_ms_ = 0;  // READY: how long every robot has been in place, without a break
  bool count_ready_ = false;      // this READY goes into kick_off_tally_ (not the first one)
  KickOffTally kick_off_tally_;
  // PLAYING time each robot has kept the ball under its chin while hardly moving, without a
  // break (league::is_ball_at_chin, kKeepingMaxSpeedCmS); each robot's speed over the ground,
  // smoothed, from its last pose. Not journaled: a restart forgets at most one 3 s count.
  std::array<uint64_t, kRobotSlots> at_chin_ms_{};
  std::array<uint64_t, kRobotSlots> pushing_goalie_ms_{};  // per field player: touching the goalie in its box
  std::array<std::optional<league::Pose>, kRobotSlots> last_pose_{};
  std::array<double, kRobotSlots> speed_cm_s_{};
};

const char* decision_kind_name(Decision::Kind kind);       // "state_change", "goal", ...
const char* sim_request_kind_name(SimRequest::Kind kind);  // "place_ball", ...
// "blue" / "red" for a colour code, "team ?" otherwise.
std::string team_label(int team);
// World-frame return pose of a penalised robot of `team` (kReturnPoseTeamFrame turned).
league::Pose return_pose_world(league::Team team);

}  // namespace fourlegs::game_controller
