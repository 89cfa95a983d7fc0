// The Player's top level (robot_agent/behaviour/player): game phases, the role decision from
// teammates' messages and the controller's word, wireless down (7.5) and the team message it
// shares. The world models are hand-made; the decisions are the real ones.

#include <fourlegs/actuation/actuator.hpp>
#include <fourlegs/formation/wireless_down.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/kickoff.hpp>
#include <fourlegs/player/locomotion.hpp>
#include <fourlegs/player/player.hpp>
#include <fourlegs/skill/action_selection.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using namespace fourlegs;
using league::Role;
using localisation::TeammateReport;
using localisation::WorldModel;
using player::BehaviourKind;
using player::Player;

constexpr int kInitial = 0;
constexpr int kReady = 1;
constexpr int kSet = 2;
constexpr int kPlaying = 3;
constexpr int kFinished = 4;

// A robot at `self` in game state `state`, seeing the ball at `ball`; the controller was heard
// this frame.
WorldModel model_at(std::uint64_t frame, int player, league::Pose self, league::Point ball, int state = kPlaying) {
  WorldModel model;
  model.frame = frame;
  model.player = player;
  model.self.pose = self;
  model.self.position_variance_cm2 = 100.0;
  model.ball.visible = true;
  model.ball.ever_seen = true;
  model.ball.gps_valid = true;
  model.ball.global = ball;
  const league::Point local = league::global_to_local(self, ball);
  model.ball.local = local;
  model.ball.distance_cm = std::hypot(local.x_cm, local.y_cm);
  model.ball.heading_deg = std::atan2(-local.x_cm, local.y_cm) * 180.0 / M_PI;
  model.game.heard = true;
  model.game.last_heard_frame = frame;
  model.game.state = state;
  model.green_feature_count = 200;
  model.green_feature_average = 200.0;
  return model;
}

TeammateReport teammate(int player, std::uint64_t frame, league::Pose pose, double time_to_reach_ball_ms, Role role) {
  TeammateReport report;
  report.player = player;
  report.received_frame = frame;
  report.pose = pose;
  report.time_to_reach_ball_ms = time_to_reach_ball_ms;
  report.has_lost_ball = false;
  report.has_seen_ball = true;
  report.role = static_cast<int>(role);
  return report;
}

void put(WorldModel& model, const TeammateReport& report) {
  model.teammates[static_cast<std::size_t>(report.player - 1)] = report;
}

// Steps the player once and returns what it commanded.
actuation::ActuatorOutput step(Player& player, const WorldModel& model) {
  actuation::Actuator actuator;
  player.step(model, actuator);
  return actuator.end_frame();
}

// A model whose ball is also the percept (the grab approach and the charge read the view).
WorldModel seen(std::uint64_t frame, int number, league::Pose self, league::Point ball) {
  WorldModel model = model_at(frame, number, self, ball);
  model.ball.last_visual.seen = true;
  model.ball.last_visual.local = model.ball.local;
  model.ball.last_visual.distance_cm = model.ball.distance_cm;
  model.ball.last_visual.heading_deg = model.ball.heading_deg;
  model.ball.last_visual_local = model.ball.local;
  model.ball.weighted_valid = true;
  model.ball.weighted_local = model.ball.local;
  model.ball.weighted_distance_cm = model.ball.distance_cm;
  model.ball.weighted_heading_deg = model.ball.heading_deg;
  return model;
}

const league::Pose kNearBall{180, 250, 90};
const league::Point kBall{180, 300};
const league::Pose kFarFromBall{60, 60, 90};

TEST(PlayerRoles, PlayerOneIsAlwaysTheGoalie) {
  for (BehaviourKind kind : {BehaviourKind::Thesis, BehaviourKind::Baseline, BehaviourKind::Strong}) {
    Player goalie(league::Team::Blue, 1, kind);
    step(goalie, model_at(1, 1, kNearBall, kBall));
    EXPECT_EQ(goalie.role(), Role::Goalie);
  }
}

TEST(PlayerRoles, TheBaselineHasFixedRoles) {
  Player two(league::Team::Red, 2, BehaviourKind::Baseline);
  Player four(league::Team::Red, 4, BehaviourKind::Baseline);
  // Even far from the ball and with a teammate right at it, the baseline does not switch.
  WorldModel model = model_at(1, 4, kFarFromBall, kBall);
  put(model, teammate(2, 1, kNearBall, 200, Role::Attacker));
  step(four, model);
  step(two, model_at(1, 2, kFarFromBall, kBall));
  EXPECT_EQ(two.role(), Role::Attacker);
  EXPECT_EQ(four.role(), Role::Defender);
}

TEST(PlayerRoles, TheStrongOpponentKeepsAGoalieTwoAttackersAndADefender) {
  // The wireless-down roles of 7.5, whoever is nearest the ball.
  for (int number = 1; number <= 4; ++number) {
    Player player(league::Team::Red, number, BehaviourKind::Strong);
    WorldModel model = model_at(1, number, number == 4 ? kNearBall : kFarFromBall, kBall);
    put(model, teammate(number == 2 ? 3 : 2, 1, kNearBall, 100, Role::Attacker));
    step(player, model);
    EXPECT_EQ(player.role(), formation::wireless_down_role(number).value()) << "player " << number;
  }
}

TEST(PlayerRoles, AloneNearTheBallItAttacks) {
  Player player(league::Team::Blue, 3, BehaviourKind::Thesis);
  WorldModel model = model_at(1, 3, kNearBall, kBall);
  put(model, teammate(2, 1, kFarFromBall, 9000, Role::Supporter));
  step(player, model);
  EXPECT_EQ(player.role(), Role::Attacker);
  const auto share = player.share(model);
  EXPECT_EQ(share.role, Role::Attacker);
  EXPECT_LT(share.time_to_reach_ball_ms, 9000.0);
}

TEST(PlayerRoles, ATeammateMuchCloserToTheBallTakesTheAttack) {
  Player player(league::Team::Blue, 3, BehaviourKind::Thesis);
  WorldModel model = model_at(1, 3, kFarFromBall, kBall);
  put(model, teammate(2, 1, kNearBall, 100, Role::Attacker));
  step(player, model);
  EXPECT_NE(player.role(), Role::Attacker);
  EXPECT_NE(player.role(), Role::None);
}

// Issue 7: "a new attacker within 1 s when the attacker is penalised". A penalised robot stops
// sending, so its last message (attacker, closest to the ball) stays valid for 45 frames; the
// controller's gc/state takes it out of the decision the frame it arrives.
TEST(PlayerRoles, ATeammatePenalisedByTheControllerIsOutOfTheDecisionAtOnce) {
  Player player(league::Team::Blue, 3, BehaviourKind::Thesis);
  WorldModel model = model_at(1, 3, kFarFromBall, kBall);
  put(model, teammate(2, 1, kNearBall, 100, Role::Attacker));
  step(player, model);
  ASSERT_NE(player.role(), Role::Attacker);

  model = model_at(2, 3, kFarFromBall, kBall);
  put(model, teammate(2, 1, kNearBall, 100, Role::Attacker));  // the same, now one frame old
  model.game.player_penalised[1] = true;
  step(player, model);
  EXPECT_EQ(player.role(), Role::Attacker);
}

// The field guard on what the roles choose: the thesis's attacker just in front of its own
// goal box, the ball just outside the box's front line below it, chases without walking into
// the box; the baseline, a plain pre-2005 chaser, has no guard.
TEST(PlayerFieldGuard, TheThesisAttackerDoesNotWalkIntoItsOwnGoalBox) {
  constexpr double kAboveMarginCm = 2.0;
  const league::Pose self{181.5, league::GOALBOX_DEPTH + player::kGuardBoxMarginCm + kAboveMarginCm, 270.0};
  const league::Point ball{181.5, league::GOALBOX_DEPTH + 1.0};  // ahead, 11 cm down, outside the box
  Player thesis(league::Team::Blue, 2, BehaviourKind::Thesis);
  const auto out = step(thesis, model_at(1, 2, self, ball));
  ASSERT_EQ(thesis.role(), Role::Attacker);
  // Facing -y, forward is toward the box: no further than its margin in the look-ahead.
  // Its own way keeps out of the box (out_of_own_goal_box), or the guard changes the walk.
  EXPECT_LE(out.walk.forward_cm_s(), kAboveMarginCm / player::kGuardLookAheadS + 1e-6);
  EXPECT_LE(thesis.guarded_walks(), 1u);

  Player baseline(league::Team::Red, 2, BehaviourKind::Baseline);
  step(baseline, model_at(1, 2, self, ball));
  EXPECT_EQ(baseline.guarded_walks(), 0u);
}

TEST(PlayerPhases, ReadyWalksToTheKickOffPosition) {
  Player player(league::Team::Blue, 4, BehaviourKind::Thesis);
  const league::Pose kickoff = league::kickoff_position(4, true);
  // Far behind and to the side of its kick-off position, facing it.
  const league::Pose start{kickoff.x_cm, kickoff.y_cm - 150.0, 90.0};
  WorldModel model = model_at(1, 4, start, kBall, kReady);
  model.game.own_kick_off = true;
  const auto out = step(player, model);
  EXPECT_GT(out.walk.forward_cm_s(), 0.0) << "it walks on toward the kick-off position";
  EXPECT_EQ(player.role(), Role::None) << "roles are decided in PLAYING only";
}

TEST(PlayerPhases, InitialSetFinishedAndPenalisedStand) {
  for (int state : {kInitial, kSet, kFinished}) {
    Player player(league::Team::Red, 2, BehaviourKind::Thesis);
    const auto out = step(player, model_at(1, 2, kNearBall, kBall, state));
    EXPECT_EQ(out.walk.forward_cm_s(), 0.0) << "state " << state;
    EXPECT_EQ(out.walk.left_cm_s(), 0.0) << "state " << state;
    EXPECT_EQ(out.walk.turn_ccw_deg_s(), 0.0) << "state " << state;
  }
  Player penalised(league::Team::Red, 2, BehaviourKind::Thesis);
  WorldModel model = model_at(1, 2, kNearBall, kBall, kPlaying);
  model.game.penalised = true;
  const auto out = step(penalised, model);
  EXPECT_EQ(out.walk.forward_cm_s(), 0.0);
  EXPECT_TRUE(penalised.share(model).penalised);
}

TEST(PlayerPhases, PlayingNearTheBallItMovesToIt) {
  Player player(league::Team::Blue, 2, BehaviourKind::Thesis);
  const league::Pose self{180, 150, 90};  // the ball 150 cm straight ahead
  const auto out = step(player, model_at(1, 2, self, kBall));
  EXPECT_EQ(player.role(), Role::Attacker);
  EXPECT_GT(out.walk.forward_cm_s(), 0.0);
}

// Thesis 7.5: no teammate message for 45 frames and no controller data for 2 s: the fixed
// role by player number; the first message back returns it to dynamic roles.
TEST(PlayerWirelessDown, SilenceFromTeamAndControllerGivesTheFixedRoleUntilAMessageComes) {
  Player player(league::Team::Blue, 4, BehaviourKind::Thesis);
  std::uint64_t frame = 1;
  {
    WorldModel model = model_at(frame, 4, kNearBall, kBall);
    put(model, teammate(2, frame, kFarFromBall, 9000, Role::Supporter));
    step(player, model);
  }
  EXPECT_EQ(player.role(), Role::Attacker);
  int frames_to_down = 0;
  WorldModel silent;
  for (int i = 1; i <= 90; ++i) {
    ++frame;
    silent = model_at(frame, 4, kNearBall, kBall);
    silent.game.last_heard_frame = 1;  // the controller's last word was frame 1
    step(player, silent);
    if (player.share(silent).wireless_down) {
      frames_to_down = i;
      break;
    }
  }
  EXPECT_EQ(frames_to_down, 60) << "the 2 s of controller silence is the later condition";
  EXPECT_EQ(player.role(), Role::Defender) << "player 4's wireless-down role";
  EXPECT_TRUE(player.share(silent).missing_teammates[1]) << "teammate 2 is missing";

  ++frame;
  WorldModel back = model_at(frame, 4, kNearBall, kBall);
  put(back, teammate(2, frame, kFarFromBall, 9000, Role::Supporter));
  step(player, back);
  EXPECT_FALSE(player.share(back).wireless_down);
  EXPECT_EQ(player.role(), Role::Attacker) << "dynamic roles again: it is the nearest to the ball";
  EXPECT_FALSE(player.share(back).missing_teammates[1]);
}

// A penalised teammate sends nothing while off the field; gc/state says it is penalised, so it
// is not counted missing (missing is for a radio gone quiet, 7.5), and counted again once the
// referee lets it back and it stays silent.
TEST(PlayerWirelessDown, ATeammateThePenaltySilencesIsNotMissing) {
  Player player(league::Team::Blue, 3, BehaviourKind::Thesis);
  WorldModel model = model_at(1, 3, kFarFromBall, kBall);
  put(model, teammate(2, 1, kNearBall, 100, Role::Attacker));
  put(model, teammate(4, 1, kFarFromBall, 9000, Role::Defender));
  model.game.player_penalised[0] = true;  // the goalie, silent and penalised
  step(player, model);
  EXPECT_FALSE(player.share(model).missing_teammates[0]) << "penalised, not missing";
  EXPECT_FALSE(player.share(model).missing_teammates[1]);
  EXPECT_FALSE(player.share(model).missing_teammates[2]) << "itself";
  EXPECT_FALSE(player.share(model).missing_teammates[3]);

  model.game.player_penalised[0] = false;  // back on the field, still unheard
  step(player, model);
  EXPECT_TRUE(player.share(model).missing_teammates[0]);
}

TEST(PlayerWirelessDown, TeammatesSilentButTheControllerHeardIsNotWirelessDown) {
  Player player(league::Team::Blue, 3, BehaviourKind::Thesis);
  WorldModel model;
  for (std::uint64_t frame = 1; frame <= 120; ++frame) {
    model = model_at(frame, 3, kFarFromBall, kBall);
    step(player, model);
  }
  EXPECT_FALSE(player.share(model).wireless_down);
  EXPECT_EQ(player.role(), Role::Attacker) << "the only field player it knows of attacks";
}

// ---- issue 14: the freeze guards -------------------------------------------------------------

TEST(PlayerFreezeGuards, APinnedRobotWalksOutTowardTheOpenField) {
  // Blue 3 with its back on the right touch line, something pressing both its paws, its
  // position unchanged: after 2 s it walks out toward the open field.
  Player player(league::Team::Blue, 3, BehaviourKind::Thesis);
  const league::Pose pinned{360.0, 400.0, 180.0};  // facing into the field (-x)
  bool escaped = false;
  for (std::uint64_t frame = 1; frame <= 90 && !escaped; ++frame) {
    WorldModel model = model_at(frame, 3, pinned, {300.0, 200.0});
    model.body.paw_left = true;
    model.body.paw_right = true;
    const auto out = step(player, model);
    if (player.activity().rfind("escape a pin", 0) == 0) {
      escaped = true;
      EXPECT_GE(frame, 60u) << "not before 2 s pinned";
      // Toward the field centre, turned 45 degrees: into the field (forward, -x).
      EXPECT_GT(out.walk.forward_cm_s() + std::abs(out.walk.turn_ccw_deg_s()), 0.0);
    }
  }
  EXPECT_TRUE(escaped);
  EXPECT_EQ(player.escapes(), 1u);
}

TEST(PlayerFreezeGuards, ARobotThatMovesOrFeelsNothingIsNotPinned) {
  Player free_player(league::Team::Blue, 3, BehaviourKind::Thesis);
  Player walking(league::Team::Blue, 3, BehaviourKind::Thesis);
  for (std::uint64_t frame = 1; frame <= 120; ++frame) {
    step(free_player, model_at(frame, 3, {200.0, 300.0, 90.0}, {200.0, 360.0}));
    WorldModel moving = model_at(frame, 3, {100.0 + frame, 300.0, 0.0}, {300.0, 300.0});
    moving.body.paw_left = true;
    moving.body.paw_right = true;
    step(walking, moving);
  }
  EXPECT_EQ(free_player.escapes(), 0u);
  EXPECT_EQ(walking.escapes(), 0u) << "pressed, but making its way";
}

TEST(PlayerFreezeGuards, AnAttackerWithoutProgressWithTheBallDoesSomethingElse) {
  // The thesis's attacker 25 cm from a ball that never moves (it cannot grab it: no grab ever
  // succeeds on a hand-made world model): after 3 s it gives up its action for another.
  Player player(league::Team::Blue, 3, BehaviourKind::Thesis);
  const league::Pose self{180.0, 275.0, 90.0};
  std::string first_activity;
  for (std::uint64_t frame = 1; frame <= 100; ++frame) {
    step(player, model_at(frame, 3, self, kBall));
    if (frame == 5) first_activity = player.activity();
  }
  EXPECT_EQ(player.no_progress_reselections(), 1u);
  EXPECT_NE(player.activity().find("6.2.4 no progress"), std::string::npos) << player.activity();
  EXPECT_NE(player.activity(), first_activity);
}

TEST(PlayerFreezeGuards, TheNoProgressFallbackEndsAndTheSelectionChoosesAfresh) {
  // The fallback lasts 2 s; then the attacker's own selection (6.2.4) has 3 s again before the
  // next fallback (a dribble kept as the action near the ball never ended: it pushed the ball
  // out of the field).
  Player player(league::Team::Blue, 3, BehaviourKind::Thesis);
  const league::Pose self{180.0, 275.0, 90.0};
  std::uint64_t fallback_frame = 0;
  std::uint64_t fresh_frame = 0;
  for (std::uint64_t frame = 1; frame <= 400; ++frame) {
    step(player, model_at(frame, 3, self, kBall));
    const bool in_fallback = player.activity().find("6.2.4 no progress") != std::string::npos;
    if (in_fallback && fallback_frame == 0) fallback_frame = frame;
    if (!in_fallback && fallback_frame != 0 && fresh_frame == 0) fresh_frame = frame;
  }
  ASSERT_GT(fallback_frame, 0u);
  ASSERT_GT(fresh_frame, 0u) << "the fallback never ended";
  EXPECT_NEAR(static_cast<double>(fresh_frame - fallback_frame), skill::kNoProgressFallbackFrames, 2.0);
  // Frames 1..400: a fallback after each 3 s of the own choice, each lasting 2 s: at about 91,
  // 241 and 391.
  EXPECT_EQ(player.no_progress_reselections(), 3u);
}

TEST(PlayerFreezeGuards, TheGrabApproachDodgesARobotBetweenItAndTheBall) {
  // 6.2.5 dodgy dog on the far phase of the grab approach: a robot 50 cm ahead, in the way to
  // the ball 100 cm ahead, turns the walk aside; without it the walk goes straight.
  const league::Pose self{100.0, 340.0, 90.0};
  const league::Point ball{100.0, 440.0};
  Player clear(league::Team::Blue, 3, BehaviourKind::Thesis);
  Player blocked(league::Team::Blue, 3, BehaviourKind::Thesis);
  actuation::ActuatorOutput straight;
  actuation::ActuatorOutput dodging;
  for (std::uint64_t frame = 1; frame <= 5; ++frame) {
    straight = step(clear, seen(frame, 3, self, ball));
    WorldModel model = seen(frame, 3, self, ball);
    for (double x : {-6.0, -2.0, 2.0, 6.0}) model.visual_obstacles.push_back({{x, 50.0}, false, true});
    dodging = step(blocked, model);
  }
  ASSERT_NE(blocked.activity().find("GRAB_DRIBBLE"), std::string::npos) << blocked.activity();
  EXPECT_GT(straight.walk.forward_cm_s(), 20.0);
  EXPECT_NEAR(straight.walk.turn_ccw_deg_s(), 0.0, 1.0);
  EXPECT_GT(dodging.walk.forward_cm_s(), 20.0);
  EXPECT_GT(std::abs(dodging.walk.turn_ccw_deg_s()), 5.0) << "turned aside";
}

TEST(PlayerFreezeGuards, TheActivityAndTheStillnessAreTimed) {
  Player player(league::Team::Blue, 3, BehaviourKind::Thesis);
  for (std::uint64_t frame = 1; frame <= 31; ++frame) step(player, model_at(frame, 3, kFarFromBall, kBall, kSet));
  EXPECT_EQ(player.activity_unchanged_frames(), 30u);
  EXPECT_EQ(player.still_frames(), 30u);
  step(player, model_at(32, 3, {kFarFromBall.x_cm + 30.0, kFarFromBall.y_cm, 90.0}, kBall, kSet));
  EXPECT_EQ(player.still_frames(), 0u) << "moved 30 cm";
  EXPECT_EQ(player.activity_unchanged_frames(), 31u);
  step(player, model_at(33, 3, kFarFromBall, kBall, kPlaying));
  EXPECT_EQ(player.activity_unchanged_frames(), 0u) << "a new activity";
}

TEST(PlayerFreezeGuards, TheFieldGuardTrustsANearBallInSightOverThePose) {
  // Mislocalised 5 cm past the target goal line (the guard's limit), the ball seen 35 cm ahead:
  // the ball is on the field, so the robot is too, and it walks to the ball.
  Player player(league::Team::Blue, 3, BehaviourKind::Thesis);
  const league::Pose believed{200.0, league::kFieldLengthCm + 5.0, 90.0};
  const league::Point seen_ball{200.0, believed.y_cm + 35.0};
  const auto out = step(player, model_at(1, 3, believed, seen_ball));
  EXPECT_GT(out.walk.forward_cm_s(), 5.0);
  EXPECT_EQ(player.guarded_walks(), 0u);
  // Without the ball in sight the guard holds it at the line.
  Player blind(league::Team::Blue, 3, BehaviourKind::Thesis);
  WorldModel model = model_at(1, 3, believed, seen_ball);
  model.ball.visible = false;
  const auto held = step(blind, model);
  EXPECT_LE(held.walk.forward_cm_s(), 0.5);
}

// The strong opponent (strong.cpp): one action from the thesis's skills, a charge at an
// opponent's ball, a defender that clears.
// Obstacle points in a red or blue uniform just beyond the ball: a robot at it.
void robot_at_ball(WorldModel& model, bool opponent) {
  const league::Point ball = model.ball.local;
  for (double x : {-6.0, -2.0, 2.0, 6.0})
    model.visual_obstacles.push_back({{ball.x_cm + x, ball.y_cm + 12.0}, !opponent, opponent});
}

TEST(PlayerStrong, TheAttackerGrabsAndTurnsToTheTargetGoal) {
  // Ahead of it the ball; its only action is the grab dribble along the attack direction to the
  // target goal, whatever 5.3 would choose for the thesis's attacker.
  Player player(league::Team::Red, 2, BehaviourKind::Strong);
  step(player, seen(1, 2, {100.0, 200.0, 0.0}, {160.0, 200.0}));
  EXPECT_NE(player.activity().find("GRAB_DRIBBLE_DAD (strong: grab, turn to the target goal"), std::string::npos)
      << player.activity();
}

TEST(PlayerStrong, AnOpponentAtTheBallIsChargedWithAPawKick) {
  const league::Pose self{180.0, 250.0, 90.0};
  const league::Point ball{180.0, 268.0};  // 18 cm ahead, inside the paw kick's reach
  Player charging(league::Team::Red, 3, BehaviourKind::Strong);
  WorldModel model = seen(1, 3, self, ball);
  robot_at_ball(model, true);
  const auto out = step(charging, model);
  EXPECT_NE(charging.activity().find("charge the opponent's ball"), std::string::npos) << charging.activity();
  EXPECT_EQ(out.kick, actuation::Kick::PawKick);
  EXPECT_GT(out.walk.forward_cm_s(), 0.0) << "it walks into the holder";

  // A teammate's uniform there, or no robot at all: the grab approach, no kick.
  for (bool teammate_there : {true, false}) {
    Player grabbing(league::Team::Red, 3, BehaviourKind::Strong);
    WorldModel calm = seen(1, 3, self, ball);
    if (teammate_there) robot_at_ball(calm, false);
    const auto calm_out = step(grabbing, calm);
    EXPECT_EQ(grabbing.activity().find("charge"), std::string::npos) << grabbing.activity();
    EXPECT_EQ(calm_out.kick, actuation::Kick::None);
  }
  // A teammate that holds the ball is not charged, whatever the view shows.
  Player patient(league::Team::Red, 3, BehaviourKind::Strong);
  WorldModel held = seen(1, 3, self, ball);
  robot_at_ball(held, true);
  TeammateReport holder = teammate(2, 1, {180.0, 290.0, 270.0}, 0, Role::Attacker);
  holder.has_grabbed_ball = true;
  put(held, holder);
  step(patient, held);
  EXPECT_EQ(patient.activity().find("charge"), std::string::npos) << patient.activity();
}

TEST(PlayerStrong, TheDefenderClearsABallInItsOwnHalfAndNotBeyond) {
  const league::Pose self{180.0, 150.0, 90.0};
  Player clearing(league::Team::Red, 4, BehaviourKind::Strong);
  step(clearing, seen(1, 4, self, {180.0, 230.0}));
  EXPECT_EQ(clearing.role(), Role::Defender);
  EXPECT_EQ(clearing.activity().rfind("strong defender: clear", 0), 0u) << clearing.activity();

  // Past the half-way line it stays the defender of 6.5; so does the thesis's, near or far.
  Player staying(league::Team::Red, 4, BehaviourKind::Strong);
  step(staying, seen(1, 4, {180.0, 250.0, 90.0}, {180.0, league::FIELD_LENGTH / 2.0 + 40.0}));
  EXPECT_EQ(staying.activity().find("clear"), std::string::npos) << staying.activity();
  Player thesis(league::Team::Red, 4, BehaviourKind::Thesis);
  WorldModel model = seen(1, 4, self, {180.0, 230.0});
  put(model, teammate(3, 1, {180.0, 220.0, 90.0}, 100, Role::Attacker));
  step(thesis, model);
  EXPECT_EQ(thesis.activity().find("clear"), std::string::npos) << thesis.activity();
}

}  // namespace

namespace {

// The freeze of a match with the reality gap on (docs/experiments.md, "Not yet the default"):
// the goalie stood 5 cm and 5 degrees from the stand it had computed to clear a ball on its goal
// line by the post, which walk_to_target counts as arrived, while the ball in view lay 9.6 cm to
// its side, beyond the 8 cm of "lined up": it stood for 89.6 s. At its stand it faces the ball.
TEST(GoalieClear, AtItsStandButNotLinedUpItTurnsToTheBallInsteadOfStanding) {
  Player goalie(league::Team::Blue, 1, BehaviourKind::Thesis);
  const league::Pose self{158.4, 14.1, 204.9};
  const league::Point ball{142.6, -3.8};
  actuation::ActuatorOutput out;
  for (std::uint64_t frame = 1; frame <= 10; ++frame) out = step(goalie, seen(frame, 1, self, ball));
  EXPECT_EQ(goalie.activity(), "goalie: clear: line up");
  EXPECT_GT(out.walk.turn_ccw, 0.0) << "the ball is 24 degrees to the left";
  // Facing the ball from there, it is lined up and clears it.
  const double facing = self.heading_deg + league::local_heading_deg(league::global_to_local(self, ball));
  const league::Pose turned{self.x_cm, self.y_cm, facing};
  for (std::uint64_t frame = 11; frame <= 12; ++frame) step(goalie, seen(frame, 1, turned, ball));
  EXPECT_EQ(goalie.activity(), "goalie: clear: side swipe");
}

}  // namespace
