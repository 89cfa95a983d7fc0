// The referee's rules (issue 4, items 1-5): the 2005 state machine, goals, the ball-out rule
// and penalties of reference-facts, decided from hand-made ground truth.

#include "referee_fixtures.hpp"

#include <fourlegs/game_controller/rules.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fourlegs::game_controller {
namespace {

using league::kFieldLengthCm;
using league::kFieldWidthCm;
using league::Penalty;
using league::Point;
using league::Pose;
using league::Team;

constexpr double kW = kFieldWidthCm;
constexpr double kL = kFieldLengthCm;

using fixtures::calm_world;
using fixtures::kFrameMs;
using fixtures::short_game;

int slot(int team, int player) { return league::slot_of(team, player); }

std::vector<Decision> of_kind(const std::vector<Decision>& decisions, Decision::Kind kind) {
  std::vector<Decision> result;
  for (const auto& d : decisions) {
    if (d.kind == kind) result.push_back(d);
  }
  return result;
}

bool has_request(const std::vector<SimRequest>& requests, SimRequest::Kind kind) {
  for (const auto& r : requests) {
    if (r.kind == kind) return true;
  }
  return false;
}

class RulesTest : public ::testing::Test {
 protected:
  explicit RulesTest(RulesConfig config = short_game()) : referee_(config) {}

  // Feeds `world` at the current time plus `dt_ms`; collects decisions.
  std::vector<Decision> step(uint64_t dt_ms = kFrameMs) {
    world_.sim_time_ms += dt_ms;
    auto decisions = referee_.update(world_);
    all_.insert(all_.end(), decisions.begin(), decisions.end());
    return decisions;
  }
  // Steps frame by frame for `duration_ms`.
  std::vector<Decision> run_for(uint64_t duration_ms) {
    std::vector<Decision> decisions;
    for (uint64_t t = 0; t < duration_ms; t += kFrameMs) {
      auto d = step(std::min(kFrameMs, duration_ms - t));
      decisions.insert(decisions.end(), d.begin(), d.end());
    }
    return decisions;
  }
  void start_playing() {
    step(0);
    ASSERT_FALSE(referee_.set_phase(Phase::Playing));
    referee_.take_sim_requests();
    step(0);
    ASSERT_EQ(referee_.status().phase, Phase::Playing);
  }

  Referee referee_;
  WorldView world_ = calm_world();
  std::vector<Decision> all_;
};

// ---- states ---------------------------------------------------------------------------------

TEST_F(RulesTest, StartsInInitialWithTheFullHalf) {
  const GameStatus& s = referee_.status();
  EXPECT_EQ(s.phase, Phase::Initial);
  EXPECT_TRUE(s.first_half);
  EXPECT_EQ(s.kick_off_team, 0);
  EXPECT_EQ(s.secs_remaining, 10u);
  EXPECT_EQ(s.drop_in_team, kNoDropInTeam);
  EXPECT_EQ(s.revision, 0u);
}

TEST_F(RulesTest, AutoAdvancesInitialReadySetPlaying) {
  step(0);
  run_for(990);
  EXPECT_EQ(referee_.status().phase, Phase::Initial);
  run_for(20);
  EXPECT_EQ(referee_.status().phase, Phase::Ready);
  run_for(2980);
  EXPECT_EQ(referee_.status().phase, Phase::Ready);
  referee_.take_sim_requests();
  run_for(30);
  EXPECT_EQ(referee_.status().phase, Phase::Set);
  // READY limit: the calm world's robots stand away from their kick-off positions, so the
  // referee places each of them there, and puts the ball back at the centre.
  const auto requests = referee_.take_sim_requests();
  ASSERT_EQ(requests.size(), 9u);
  for (int i = 0; i < 8; ++i) {
    const SimRequest& request = requests[static_cast<size_t>(i)];
    EXPECT_EQ(request.kind, SimRequest::PlaceRobot);
    const auto team = static_cast<Team>(request.team);
    const Pose expected = league::team_to_world(league::kickoff_position(request.player, team == Team::Blue), team);
    EXPECT_DOUBLE_EQ(request.place.x_cm, expected.x_cm);
    EXPECT_DOUBLE_EQ(request.place.y_cm, expected.y_cm);
  }
  EXPECT_EQ(requests[8].kind, SimRequest::PlaceBall);
  EXPECT_EQ(of_kind(all_, Decision::RobotPlaced).size(), 8u);
  run_for(1000);
  EXPECT_EQ(referee_.status().phase, Phase::Playing);
  EXPECT_EQ(of_kind(all_, Decision::StateChange).size(), 3u);
}

// Every robot at its kick-off position for `kicking_off`'s kick-off, at `sim_time_ms`.
WorldView kick_off_world(Team kicking_off, uint64_t sim_time_ms) {
  WorldView view = calm_world();
  view.sim_time_ms = sim_time_ms;
  for (int team = 0; team < 2; ++team) {
    for (int player = 1; player <= 4; ++player) {
      const auto colour = static_cast<Team>(team);
      view.robots[slot(team, player)].pose =
          league::team_to_world(league::kickoff_position(player, colour == kicking_off), colour);
    }
  }
  return view;
}

TEST_F(RulesTest, ReadyEndsOnceEveryRobotIsInItsKickOffPosition) {
  step(0);
  run_for(1020);
  ASSERT_EQ(referee_.status().phase, Phase::Ready);
  // Blue 3 is still walking: READY goes on.
  world_ = kick_off_world(Team::Blue, world_.sim_time_ms);
  world_.robots[slot(0, 3)].pose.y_cm -= 40.0;
  run_for(1000);
  EXPECT_EQ(referee_.status().phase, Phase::Ready);
  // It arrives within the tolerance; after kReadySettleMs the referee calls SET and places nobody.
  world_.robots[slot(0, 3)].pose.y_cm += 20.0;
  run_for(kReadySettleMs - 2 * kFrameMs);
  EXPECT_EQ(referee_.status().phase, Phase::Ready);
  referee_.take_sim_requests();
  run_for(3 * kFrameMs);
  EXPECT_EQ(referee_.status().phase, Phase::Set);
  const auto requests = referee_.take_sim_requests();
  EXPECT_FALSE(has_request(requests, SimRequest::PlaceRobot));
  EXPECT_TRUE(has_request(requests, SimRequest::PlaceBall));
  EXPECT_TRUE(of_kind(all_, Decision::RobotPlaced).empty());
  EXPECT_NE(of_kind(all_, Decision::StateChange).back().reason.find("every robot is in its kick-off position"),
            std::string::npos);
}

TEST_F(RulesTest, AtTheReadyLimitOnlyTheRobotsOutOfPlaceArePlacedAndCounted) {
  start_playing();
  ASSERT_FALSE(referee_.goal(0));  // red kicks off next
  step();
  ASSERT_EQ(referee_.status().phase, Phase::Ready);
  world_ = kick_off_world(Team::Red, world_.sim_time_ms);
  world_.robots[slot(0, 2)].pose = {100.0, 400.0, 0.0};  // blue 2 is stuck in red's half
  world_.robots[slot(1, 4)].active = false;              // red 4 is off the field: not judged
  referee_.take_sim_requests();
  run_for(3000);
  ASSERT_EQ(referee_.status().phase, Phase::Set);
  const auto placed = of_kind(all_, Decision::RobotPlaced);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_EQ(placed[0].team, 0);
  EXPECT_EQ(placed[0].player, 2);
  EXPECT_NE(placed[0].reason.find("blue 2 was not in its kick-off position"), std::string::npos);
  const auto requests = referee_.take_sim_requests();
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_EQ(requests[0].kind, SimRequest::PlaceRobot);
  EXPECT_EQ(requests[0].team, 0);
  EXPECT_EQ(requests[0].player, 2);
  EXPECT_EQ(requests[1].kind, SimRequest::PlaceBall);
  const KickOffTally& tally = referee_.kick_off_positions();
  EXPECT_EQ(tally.robots[0], 4u);
  EXPECT_EQ(tally.placed[0], 1u);
  EXPECT_EQ(tally.robots[1], 3u);
  EXPECT_EQ(tally.placed[1], 0u);
}

TEST_F(RulesTest, ARobotIsNeverPlacedOntoAnother) {
  step(0);
  run_for(1020);
  ASSERT_EQ(referee_.status().phase, Phase::Ready);
  // Red 3 wandered onto blue 2's kick-off spot, and blue 2 is far away. Both are placed, and
  // neither onto the other nor onto a robot that stays.
  world_ = kick_off_world(Team::Blue, world_.sim_time_ms);
  const Pose blue_2_spot = league::team_to_world(league::kickoff_position(2, true), Team::Blue);
  world_.robots[slot(1, 3)].pose = blue_2_spot;
  world_.robots[slot(0, 2)].pose = {60.0, 400.0, 0.0};
  referee_.take_sim_requests();
  run_for(3000);
  ASSERT_EQ(referee_.status().phase, Phase::Set);
  std::vector<Point> places;
  for (int s = 0; s < league::kRobotSlots; ++s) {
    if (s != slot(0, 2) && s != slot(1, 3)) places.push_back({world_.robots[s].pose.x_cm, world_.robots[s].pose.y_cm});
  }
  int placed = 0;
  for (const SimRequest& request : referee_.take_sim_requests()) {
    if (request.kind != SimRequest::PlaceRobot) continue;
    ++placed;
    for (const Point& other : places) {
      EXPECT_GE(std::hypot(other.x_cm - request.place.x_cm, other.y_cm - request.place.y_cm), kPlacementClearanceCm)
          << team_label(request.team) << " " << request.player << " placed onto a robot";
    }
    places.push_back({request.place.x_cm, request.place.y_cm});
  }
  EXPECT_EQ(placed, 2);
}

TEST(RulesReturn, TwoRobotsBackFromPenaltiesInTheSameFrameAreNotPutOntoEachOther) {
  RulesConfig config = short_game();
  config.penalty_duration_s = 2;
  Referee referee(config);
  WorldView view = calm_world();
  referee.update(view);
  ASSERT_FALSE(referee.set_phase(Phase::Playing));
  ASSERT_FALSE(referee.penalise(1, 2, Penalty::BallHolding));
  ASSERT_FALSE(referee.penalise(1, 4, Penalty::IllegalDefender));
  view.robots[slot(1, 2)].active = false;  // the simulator took them off
  view.robots[slot(1, 4)].active = false;
  referee.take_sim_requests();
  std::vector<SimRequest> returns;
  for (int i = 0; i < 100 && returns.size() < 2; ++i) {
    view.sim_time_ms += kFrameMs;
    referee.update(view);
    for (const SimRequest& request : referee.take_sim_requests()) {
      if (request.kind == SimRequest::ReturnRobot) returns.push_back(request);
    }
  }
  ASSERT_EQ(returns.size(), 2u);
  const Pose usual = return_pose_world(Team::Red);
  EXPECT_DOUBLE_EQ(returns[0].place.x_cm, usual.x_cm) << "the first goes to the usual spot";
  const double apart =
      std::hypot(returns[0].place.x_cm - returns[1].place.x_cm, returns[0].place.y_cm - returns[1].place.y_cm);
  EXPECT_GE(apart, kPlacementClearanceCm);
  EXPECT_DOUBLE_EQ(returns[1].place.y_cm, usual.y_cm) << "beside it, along the halfway line";
}

TEST_F(RulesTest, TheFirstReadyIsNotCounted) {
  step(0);
  run_for(5000);
  ASSERT_NE(referee_.status().phase, Phase::Ready);
  EXPECT_EQ(of_kind(all_, Decision::RobotPlaced).size(), 8u);
  EXPECT_EQ(referee_.kick_off_positions().robots[0], 0u);
  EXPECT_EQ(referee_.kick_off_positions().placed[0], 0u);
}

TEST(KickOffPosition, WithinTheTolerance) {
  const Pose position = league::kickoff_position(2, true);
  EXPECT_TRUE(league::in_kick_off_position(position, 2, true));
  EXPECT_TRUE(league::in_kick_off_position({position.x_cm + 29.0, position.y_cm, 0.0}, 2, true));
  EXPECT_FALSE(league::in_kick_off_position({position.x_cm + 31.0, position.y_cm, 0.0}, 2, true));
  EXPECT_FALSE(league::in_kick_off_position(position, 2, false));  // the receiving side's position is elsewhere
  EXPECT_FALSE(league::in_kick_off_position(position, 5, true));
  EXPECT_FALSE(league::in_kick_off_position({std::nan(""), 0.0, 0.0}, 1, true));
}

TEST_F(RulesTest, ClockRunsOnlyWhilePlaying) {
  step(0);
  run_for(5000);  // through INITIAL, READY and into SET
  EXPECT_EQ(referee_.status().game_time_ms, 0u);
  EXPECT_EQ(referee_.status().secs_remaining, 10u);
  ASSERT_FALSE(referee_.set_phase(Phase::Playing));
  step(1500);
  EXPECT_EQ(referee_.status().game_time_ms, 1500u);
  EXPECT_EQ(referee_.status().secs_remaining, 9u);  // 8.5 s left, rounded up
  ASSERT_FALSE(referee_.set_phase(Phase::Set));
  step(4000);
  EXPECT_EQ(referee_.status().game_time_ms, 1500u);
  EXPECT_EQ(referee_.status().secs_remaining, 9u);
}

TEST(RulesManual, WithoutAutoAdvanceTheShellDrivesThePhases) {
  RulesConfig config = short_game();
  config.auto_advance = false;
  config.ready_limit_s = 0;
  Referee referee(config);
  WorldView view = calm_world();
  for (int i = 0; i < 100; ++i) {
    view.sim_time_ms += 1000;
    referee.update(view);
  }
  EXPECT_EQ(referee.status().phase, Phase::Initial);
  ASSERT_FALSE(referee.set_phase(Phase::Ready));
  view.sim_time_ms += 100000;
  referee.update(view);
  EXPECT_EQ(referee.status().phase, Phase::Ready);  // no READY limit configured
  ASSERT_FALSE(referee.set_phase(Phase::Set));
  view.sim_time_ms += 100000;
  referee.update(view);
  EXPECT_EQ(referee.status().phase, Phase::Set);
  EXPECT_TRUE(referee.take_sim_requests().empty());  // a manual SET resets no robot
}

TEST(RulesManual, ReadyLimitAppliesWithoutAutoAdvance) {
  RulesConfig config = short_game();
  config.auto_advance = false;
  Referee referee(config);
  WorldView view = calm_world();
  referee.update(view);
  ASSERT_FALSE(referee.set_phase(Phase::Ready));
  view.sim_time_ms += 3000;
  referee.update(view);
  EXPECT_EQ(referee.status().phase, Phase::Set);
  EXPECT_TRUE(has_request(referee.take_sim_requests(), SimRequest::PlaceRobot));
  view.sim_time_ms += 60000;
  referee.update(view);
  EXPECT_EQ(referee.status().phase, Phase::Set);
}

TEST_F(RulesTest, HalfTimeSwapsKickOffAndGoesToReady) {
  start_playing();
  run_for(9990);
  EXPECT_EQ(referee_.status().phase, Phase::Playing);
  EXPECT_EQ(referee_.status().secs_remaining, 1u);
  const auto decisions = run_for(20);
  EXPECT_EQ(referee_.status().phase, Phase::Ready);
  EXPECT_FALSE(referee_.status().first_half);
  EXPECT_EQ(referee_.status().kick_off_team, 1);
  EXPECT_EQ(referee_.status().secs_remaining, 10u);
  EXPECT_EQ(referee_.status().game_time_ms, 10000u);  // capped at the half's length
  ASSERT_EQ(of_kind(decisions, Decision::StateChange).size(), 1u);
  EXPECT_NE(of_kind(decisions, Decision::StateChange)[0].reason.find("half time"), std::string::npos);
  const auto requests = referee_.take_sim_requests();
  ASSERT_FALSE(requests.empty());
  EXPECT_EQ(requests[0].kind, SimRequest::PlaceBall);
  EXPECT_EQ(requests[0].place.x_cm, kW / 2);
  EXPECT_EQ(requests[0].place.y_cm, kL / 2);
}

TEST_F(RulesTest, KickOffOfTheFirstHalfBySetKickOffDecidesTheSecond) {
  step(0);
  ASSERT_FALSE(referee_.set_kick_off(1));
  EXPECT_EQ(referee_.status().kick_off_team, 1);
  start_playing();
  run_for(10000);
  EXPECT_FALSE(referee_.status().first_half);
  EXPECT_EQ(referee_.status().kick_off_team, 0);
}

TEST_F(RulesTest, AfterTheLastHalfFinished) {
  start_playing();
  run_for(10000);
  ASSERT_FALSE(referee_.set_phase(Phase::Playing));
  run_for(10000);
  EXPECT_EQ(referee_.status().phase, Phase::Finished);
  EXPECT_EQ(referee_.status().secs_remaining, 0u);
  EXPECT_EQ(referee_.status().game_time_ms, 20000u);
  EXPECT_TRUE(referee_.set_phase(Phase::Playing).has_value());
  run_for(5000);
  EXPECT_EQ(referee_.status().phase, Phase::Finished);
  EXPECT_EQ(referee_.status().game_time_ms, 20000u);
}

TEST_F(RulesTest, ManualSetPhaseToEveryStateAndBack) {
  step(0);
  for (Phase phase : {Phase::Ready, Phase::Set, Phase::Playing, Phase::Ready, Phase::Initial, Phase::Finished}) {
    ASSERT_FALSE(referee_.set_phase(phase)) << phase_name(phase);
    EXPECT_EQ(referee_.status().phase, phase);
  }
  const auto changes = of_kind(referee_.take_decisions(), Decision::StateChange);
  EXPECT_EQ(changes.size(), 6u);
  EXPECT_EQ(changes.back().reason, "INITIAL -> FINISHED: by command");
  EXPECT_TRUE(referee_.set_phase(static_cast<Phase>(7)).has_value());
}

TEST_F(RulesTest, SettingTheSamePhaseChangesNothing) {
  step(0);
  const uint32_t revision = referee_.status().revision;
  EXPECT_FALSE(referee_.set_phase(Phase::Initial));
  EXPECT_EQ(referee_.status().revision, revision);
}

// ---- goals ----------------------------------------------------------------------------------

TEST_F(RulesTest, BallInTheYellowGoalScoresForBlueOnceAndRedKicksOff) {
  start_playing();
  world_.ball_cm = {kW / 2, kL + 15.0};
  const auto first = step();
  ASSERT_EQ(of_kind(first, Decision::Goal).size(), 1u);
  EXPECT_EQ(of_kind(first, Decision::Goal)[0].team, 0);
  EXPECT_EQ(referee_.status().score[0], 1);
  EXPECT_EQ(referee_.status().score[1], 0);
  EXPECT_EQ(referee_.status().phase, Phase::Ready);
  EXPECT_EQ(referee_.status().kick_off_team, 1);
  const auto requests = referee_.take_sim_requests();
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].kind, SimRequest::PlaceBall);
  EXPECT_EQ(requests[0].place.x_cm, kW / 2);
  EXPECT_EQ(requests[0].place.y_cm, kL / 2);
  // The ball stays in the goal; even back in PLAYING it is not counted again.
  run_for(500);
  ASSERT_FALSE(referee_.set_phase(Phase::Playing));
  run_for(500);
  EXPECT_EQ(referee_.status().score[0], 1);
  EXPECT_EQ(of_kind(all_, Decision::Goal).size(), 1u);
}

TEST_F(RulesTest, BallInTheBlueGoalScoresForRedAndBlueKicksOff) {
  step(0);
  ASSERT_FALSE(referee_.set_kick_off(1));
  start_playing();
  world_.ball_cm = {kW / 2 - 30.0, -10.0};
  step();
  EXPECT_EQ(referee_.status().score[1], 1);
  EXPECT_EQ(referee_.status().kick_off_team, 0);
  EXPECT_EQ(referee_.status().phase, Phase::Ready);
}

TEST_F(RulesTest, BallOnTheGoalLineIsNoGoalAndBallBesideTheGoalIsOut) {
  start_playing();
  world_.ball_cm = {kW / 2, kL + 2.0};  // not wholly over the line
  step();
  EXPECT_EQ(referee_.status().score[0], 0);
  EXPECT_EQ(referee_.status().phase, Phase::Playing);
  world_.ball_cm = {kW / 2 + 60.0, kL + 10.0};  // beside the post
  const auto decisions = step();
  EXPECT_EQ(referee_.status().score[0], 0);
  EXPECT_EQ(of_kind(decisions, Decision::BallOut).size(), 1u);
}

TEST_F(RulesTest, NoGoalOutsidePlaying) {
  step(0);
  ASSERT_FALSE(referee_.set_phase(Phase::Ready));
  world_.ball_cm = {kW / 2, kL + 15.0};
  step();
  EXPECT_EQ(referee_.status().score[0], 0);
}

TEST_F(RulesTest, SecondGoalAfterTheBallLeftTheGoalCounts) {
  start_playing();
  world_.ball_cm = {kW / 2, kL + 15.0};
  step();
  world_.ball_cm = league::kFieldCentre;
  step();
  ASSERT_FALSE(referee_.set_phase(Phase::Playing));
  world_.ball_cm = {kW / 2, -15.0};
  step();
  EXPECT_EQ(referee_.status().score[0], 1);
  EXPECT_EQ(referee_.status().score[1], 1);
  EXPECT_EQ(referee_.status().kick_off_team, 0);
}

TEST_F(RulesTest, GoalAtTheFinalWhistleCountsAndHalfTimeDecidesKickOff) {
  start_playing();
  run_for(9967);
  world_.ball_cm = {kW / 2, kL + 15.0};
  step(100);
  EXPECT_EQ(referee_.status().score[0], 1);
  EXPECT_FALSE(referee_.status().first_half);
  EXPECT_EQ(referee_.status().kick_off_team, 1);  // the second half's kicker
  EXPECT_EQ(referee_.status().phase, Phase::Ready);
}

TEST_F(RulesTest, ManualGoal) {
  start_playing();
  ASSERT_FALSE(referee_.goal(1));
  EXPECT_EQ(referee_.status().score[1], 1);
  EXPECT_EQ(referee_.status().kick_off_team, 0);
  EXPECT_EQ(referee_.status().phase, Phase::Ready);
  EXPECT_TRUE(referee_.goal(2).has_value());
  EXPECT_TRUE(referee_.goal(-1).has_value());
  EXPECT_EQ(referee_.status().score[1], 1);
}

// ---- ball out and throw-in (reference-facts, "Ball out and throw-in points") ------------------

struct ThrowInCase {
  const char* name;
  int kicker_slot;
  Point last_inside;  // world
  Point out;          // world, wholly outside
  Point expected;     // world throw-in point
  const char* line;
};

class ThrowInTest : public RulesTest, public ::testing::WithParamInterface<ThrowInCase> {};

TEST_P(ThrowInTest, PlacesTheBallByTheRule) {
  const ThrowInCase& c = GetParam();
  start_playing();
  world_.last_touch_slot = c.kicker_slot;
  world_.ball_cm = c.last_inside;
  step();
  world_.ball_cm = c.out;
  const auto decisions = of_kind(step(), Decision::BallOut);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].team, c.kicker_slot / 4);
  EXPECT_DOUBLE_EQ(decisions[0].place.x_cm, c.expected.x_cm);
  EXPECT_DOUBLE_EQ(decisions[0].place.y_cm, c.expected.y_cm);
  EXPECT_NE(decisions[0].reason.find(c.line), std::string::npos) << decisions[0].reason;
  EXPECT_EQ(referee_.status().drop_in_team, c.kicker_slot / 4);
  EXPECT_EQ(referee_.status().phase, Phase::Playing);
  const auto requests = referee_.take_sim_requests();
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].kind, SimRequest::PlaceBall);
  EXPECT_DOUBLE_EQ(requests[0].place.x_cm, c.expected.x_cm);
  EXPECT_DOUBLE_EQ(requests[0].place.y_cm, c.expected.y_cm);
}

// World = blue's frame. Blue attacks y = L; red's frame is the half turn.
INSTANTIATE_TEST_SUITE_P(
    BothTeamsBothSidesBothHalves, ThrowInTest,
    ::testing::Values(
        // blue kicked out: in its attacking half -> halfway point; defending half -> 100 cm from y = 0
        ThrowInCase{"BlueLeftAttacking", 2, {2.0, 400.0}, {-8.0, 402.0}, {40.0, kL / 2}, "left touch line"},
        ThrowInCase{"BlueRightAttacking", 2, {361.0, 400.0}, {371.0, 402.0}, {kW - 40.0, kL / 2}, "right touch line"},
        ThrowInCase{"BlueLeftDefending", 3, {2.0, 100.0}, {-8.0, 100.0}, {40.0, 100.0}, "left touch line"},
        ThrowInCase{"BlueRightDefending", 3, {361.0, 100.0}, {371.0, 100.0}, {kW - 40.0, 100.0}, "right touch line"},
        ThrowInCase{
            "BlueOverYellowGoalLineLeft", 1, {50.0, kL - 1.0}, {50.0, kL + 8.0}, {40.0, kL / 2}, "yellow goal line"},
        ThrowInCase{"BlueOverOwnGoalLineRight", 1, {300.0, 1.0}, {300.0, -8.0}, {kW - 40.0, 100.0}, "blue goal line"},
        // red kicked out: red attacks y = 0 (world), its left is world x = W
        ThrowInCase{"RedLeftAttacking", 5, {361.0, 100.0}, {371.0, 100.0}, {kW - 40.0, kL / 2}, "right touch line"},
        ThrowInCase{"RedRightAttacking", 5, {2.0, 100.0}, {-8.0, 100.0}, {40.0, kL / 2}, "left touch line"},
        ThrowInCase{"RedLeftDefending", 6, {361.0, 450.0}, {371.0, 450.0}, {kW - 40.0, kL - 100.0}, "right touch line"},
        ThrowInCase{"RedRightDefending", 6, {2.0, 450.0}, {-8.0, 450.0}, {40.0, kL - 100.0}, "left touch line"},
        ThrowInCase{"RedOverBlueGoalLine", 7, {300.0, 1.0}, {300.0, -8.0}, {kW - 40.0, kL / 2}, "blue goal line"},
        ThrowInCase{
            "RedOverOwnGoalLine", 7, {50.0, kL - 1.0}, {50.0, kL + 8.0}, {40.0, kL - 100.0}, "yellow goal line"}),
    [](const ::testing::TestParamInfo<ThrowInCase>& case_info) { return std::string(case_info.param.name); });

TEST_F(RulesTest, BallOutReasonNamesTheLastToucher) {
  start_playing();
  world_.last_touch_slot = slot(1, 2);
  world_.ball_cm = {1.0, 300.0};
  step();
  world_.ball_cm = {-10.0, 300.0};
  const auto decisions = of_kind(step(), Decision::BallOut);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].reason.rfind("ball out over the left touch line, last touched by red 2", 0), 0u)
      << decisions[0].reason;
}

TEST_F(RulesTest, BallOutIsCalledOnceUntilTheBallIsBackIn) {
  start_playing();
  world_.last_touch_slot = slot(0, 2);
  world_.ball_cm = {-10.0, 300.0};
  step();
  run_for(1000);
  EXPECT_EQ(of_kind(all_, Decision::BallOut).size(), 1u);
  world_.ball_cm = {40.0, kL / 2};
  step();
  world_.ball_cm = {-10.0, 300.0};
  step();
  EXPECT_EQ(of_kind(all_, Decision::BallOut).size(), 2u);
}

TEST_F(RulesTest, BallOnTheLineIsNotOut) {
  start_playing();
  world_.ball_cm = {-5.0, 300.0};  // centre 5 cm out: not wholly over the line (4.2 + 1.25)
  step();
  EXPECT_TRUE(of_kind(all_, Decision::BallOut).empty());
  world_.ball_cm = {-5.5, 300.0};
  step();
  EXPECT_EQ(of_kind(all_, Decision::BallOut).size(), 1u);
}

TEST_F(RulesTest, BallOutWithoutToucherGoesToTheTeamWhoseHalfItLeft) {
  start_playing();
  world_.ball_cm = {2.0, 400.0};  // red's half
  step();
  world_.ball_cm = {-10.0, 400.0};
  auto decisions = of_kind(step(), Decision::BallOut);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].team, 1);
  EXPECT_DOUBLE_EQ(decisions[0].place.x_cm, 40.0);
  EXPECT_DOUBLE_EQ(decisions[0].place.y_cm, kL - 100.0);
}

TEST(RulesBallOut, BallOutWithoutInsidePositionUsesTheClampedBall) {
  Referee fresh(short_game());
  WorldView view = calm_world();
  view.ball_cm = {-30.0, 120.0};
  view.last_touch_slot = slot(0, 4);
  fresh.update(view);
  ASSERT_FALSE(fresh.set_phase(Phase::Playing));
  view.sim_time_ms += 33;
  const auto decisions = of_kind(fresh.update(view), Decision::BallOut);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_DOUBLE_EQ(decisions[0].place.x_cm, 40.0);  // clamped to (0, 120): blue's left, defending half
  EXPECT_DOUBLE_EQ(decisions[0].place.y_cm, 100.0);
}

TEST_F(RulesTest, DropInTimeCountsSecondsSinceTheBallWentOut) {
  start_playing();
  world_.last_touch_slot = slot(1, 3);
  world_.ball_cm = {-10.0, 300.0};
  step();
  EXPECT_EQ(referee_.status().drop_in_team, 1);
  EXPECT_EQ(referee_.status().drop_in_time, 0u);
  world_.ball_cm = {40.0, kL / 2};
  step(2500);
  EXPECT_EQ(referee_.status().drop_in_time, 2u);
  const uint32_t revision = referee_.status().revision;
  step(1000);
  EXPECT_EQ(referee_.status().drop_in_time, 3u);
  EXPECT_EQ(referee_.status().revision, revision);  // a ticking clock is no decision
}

TEST_F(RulesTest, NoBallOutOutsidePlaying) {
  step(0);
  world_.ball_cm = {-10.0, 300.0};
  step();
  EXPECT_TRUE(of_kind(all_, Decision::BallOut).empty());
  EXPECT_EQ(referee_.status().drop_in_team, kNoDropInTeam);
}

TEST_F(RulesTest, ManualBallOut) {
  start_playing();
  ASSERT_FALSE(referee_.ball_out(0, Point{-5.0, 450.0}));
  EXPECT_EQ(referee_.status().drop_in_team, 0);
  auto decisions = of_kind(referee_.take_decisions(), Decision::BallOut);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_DOUBLE_EQ(decisions[0].place.x_cm, 40.0);
  EXPECT_DOUBLE_EQ(decisions[0].place.y_cm, kL / 2);
  // Without an exit point: the last ball position seen inside (the centre -> right, halfway).
  ASSERT_FALSE(referee_.ball_out(1));
  decisions = of_kind(referee_.take_decisions(), Decision::BallOut);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(referee_.status().drop_in_team, 1);
  EXPECT_TRUE(referee_.ball_out(3).has_value());
  EXPECT_TRUE(referee_.ball_out(0, Point{std::nan(""), 1.0}).has_value());
}

TEST_F(RulesTest, ManualPlaceBall) {
  step(0);
  ASSERT_FALSE(referee_.place_ball({100.0, 200.0}));
  const auto requests = referee_.take_sim_requests();
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].kind, SimRequest::PlaceBall);
  EXPECT_EQ(requests[0].place.x_cm, 100.0);
  EXPECT_EQ(of_kind(referee_.take_decisions(), Decision::BallPlaced).size(), 1u);
  EXPECT_TRUE(referee_.place_ball({-100.0, 200.0}).has_value());
  EXPECT_TRUE(referee_.place_ball({std::numeric_limits<double>::infinity(), 200.0}).has_value());
  EXPECT_TRUE(referee_.take_sim_requests().empty());
}

// ---- penalties (reference-facts, "Game controller"; thesis 4.1) --------------------------------

TEST_F(RulesTest, HoldingExactlyThreeSecondsIsLegal) {
  start_playing();
  world_.holder_slot = slot(0, 3);
  world_.holding_ms = 3000;
  run_for(500);
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
  world_.holding_ms = 3001;
  const auto decisions = of_kind(step(), Decision::Penalty);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].team, 0);
  EXPECT_EQ(decisions[0].player, 3);
  EXPECT_EQ(decisions[0].penalty, static_cast<uint16_t>(Penalty::BallHolding));
  EXPECT_EQ(decisions[0].reason, "blue 3 held the ball 3.0 s");
  EXPECT_EQ(referee_.status().players[0][2].penalty, Penalty::BallHolding);
  EXPECT_EQ(referee_.status().players[0][2].secs_till_unpenalised, 30);
  const auto requests = referee_.take_sim_requests();
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].kind, SimRequest::RemoveRobot);
  EXPECT_EQ(requests[0].team, 0);
  EXPECT_EQ(requests[0].player, 3);
}

TEST_F(RulesTest, BallHoldingReasonGivesTheTime) {
  start_playing();
  world_.holder_slot = slot(0, 3);
  world_.holding_ms = 3200;
  const auto decisions = of_kind(step(), Decision::Penalty);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].reason, "blue 3 held the ball 3.2 s");
}

// Issue 14: the referee sees a ball kept under or before the chin as held, whatever the
// simulator's grab flag says (here it says nobody holds the ball).
TEST_F(RulesTest, ABallKeptBeforeTheChinOverThreeSecondsIsBallHoldingWithoutAGrab) {
  start_playing();
  world_.robots[slot(0, 4)].pose = {300.0, 400.0, 0.0};  // facing +x
  world_.ball_cm = {300.0 + 20.0, 403.0};                // 20 cm ahead, 3 cm to its left
  world_.ball_z_cm = league::kBallRadiusCm;
  run_for(3000);
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty()) << "exactly 3 s is legal";
  const auto decisions = of_kind(run_for(100), Decision::Penalty);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].team, 0);
  EXPECT_EQ(decisions[0].player, 4);
  EXPECT_EQ(decisions[0].penalty, static_cast<uint16_t>(Penalty::BallHolding));
  EXPECT_NE(decisions[0].reason.find("blue 4 kept the ball before its chin 3.0 s, at (320.0, 403.0)"),
            std::string::npos)
      << decisions[0].reason;
}

TEST_F(RulesTest, TheChinCountStartsAgainWhenTheBallLeavesTheChin) {
  start_playing();
  world_.robots[slot(1, 2)].pose = {200.0, 300.0, 270.0};  // facing -y
  world_.ball_z_cm = league::kBallRadiusCm;
  for (int i = 0; i < 4; ++i) {
    world_.ball_cm = {200.0, 300.0 - 19.0};  // against its chest
    run_for(2500);
    world_.ball_cm = {200.0, 300.0 - 40.0};  // pushed 20 cm away for a moment
    run_for(200);
  }
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
}

TEST_F(RulesTest, ARobotWalkingTheBallOnPushesItAndDoesNotKeepIt) {
  start_playing();
  world_.ball_z_cm = league::kBallRadiusCm;
  // Blue 4 walks up the field at 30 cm/s with the ball against its chest for 6 s.
  for (int i = 0; i < 180; ++i) {
    const double y = 200.0 + i;
    world_.robots[slot(0, 4)].pose = {300.0, y, 90.0};
    world_.ball_cm = {300.0, y + 19.2};
    step();
  }
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
  // Then it stops and stands over it: 3 s later it holds it.
  run_for(3000 + kFrameMs * 20);
  const auto penalties = of_kind(all_, Decision::Penalty);
  ASSERT_EQ(penalties.size(), 1u);
  EXPECT_EQ(penalties[0].player, 4);
}

TEST_F(RulesTest, ABallBesideOrBehindTheRobotOrInTheAirIsNotAtItsChin) {
  const league::Pose robot{100.0, 100.0, 90.0};  // facing +y: +x is its right
  EXPECT_TRUE(league::is_ball_at_chin(robot, {100.0, 119.2}, league::kBallRadiusCm));
  EXPECT_TRUE(league::is_ball_at_chin(robot, {105.0, 121.0}, league::kBallRadiusCm));
  EXPECT_FALSE(league::is_ball_at_chin(robot, {108.0, 119.0}, league::kBallRadiusCm)) << "at the paw";
  EXPECT_FALSE(league::is_ball_at_chin(robot, {100.0, 124.0}, league::kBallRadiusCm)) << "bounced off the chest";
  EXPECT_FALSE(league::is_ball_at_chin(robot, {100.0, 80.0}, league::kBallRadiusCm)) << "behind";
  EXPECT_FALSE(league::is_ball_at_chin(robot, {100.0, 119.2}, 15.0)) << "in the air";
  EXPECT_FALSE(league::is_ball_at_chin(robot, {100.0, 119.2}, std::nan(""))) << "no height";
}

// Issue 14: an attacker and a goalie locked together beside the goal froze a match for 20 s;
// the 2005 rules call it goalie pushing.
TEST_F(RulesTest, TouchingTheGoalieInItsGoalBoxOverThreeSecondsIsGoaliePushing) {
  start_playing();
  world_.robots[slot(0, 1)].pose = {181.5, 30.0, 90.0};   // blue's goalie in its goal box
  world_.robots[slot(1, 2)].pose = {181.5, 62.0, 270.0};  // red 2 nose to nose, 2 cm apart
  run_for(3000);
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty()) << "exactly 3 s is legal";
  const auto decisions = of_kind(run_for(100), Decision::Penalty);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].team, 1);
  EXPECT_EQ(decisions[0].player, 2);
  EXPECT_EQ(decisions[0].penalty, static_cast<uint16_t>(Penalty::GoaliePushing));
  EXPECT_NE(decisions[0].reason.find("red 2 pushed blue's goalie in its goal box 3.0 s"), std::string::npos)
      << decisions[0].reason;
}

TEST_F(RulesTest, GoaliePushingNeedsUnbrokenContactWithTheGoalieInItsBoxByAnOpponent) {
  start_playing();
  world_.robots[slot(0, 1)].pose = {181.5, 30.0, 90.0};
  // Contact broken every 2.5 s for a moment: the count starts again.
  for (int i = 0; i < 4; ++i) {
    world_.robots[slot(1, 2)].pose = {181.5, 62.0, 270.0};
    run_for(2500);
    world_.robots[slot(1, 2)].pose = {181.5, 75.0, 270.0};  // 15 cm apart
    run_for(200);
  }
  // A teammate touching its own goalie (from outside the box: inside it would be an illegal
  // defender) is no pushing of the goalie.
  world_.robots[slot(1, 2)].pose = {300.0, 300.0, 90.0};
  world_.robots[slot(0, 1)].pose = {240.0, 30.0, 90.0};
  world_.robots[slot(0, 3)].pose = {260.0, 30.0, 90.0};
  run_for(4000);
  // The goalie out of its box (y 90: the box is 65 deep) is a field player there.
  world_.robots[slot(0, 3)].pose = {300.0, 200.0, 90.0};
  world_.robots[slot(0, 1)].pose = {181.5, 90.0, 90.0};
  world_.robots[slot(1, 2)].pose = {181.5, 122.0, 270.0};
  run_for(4000);
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
}

TEST_F(RulesTest, RobotsTouchWhenTheirFootprintsComeWithinThreeCentimetres) {
  const Pose a{100.0, 100.0, 90.0};  // 30 cm along y, 18 cm along x
  EXPECT_TRUE(league::robots_touch(a, {100.0, 132.0, 270.0})) << "nose to nose, 2 cm";
  EXPECT_FALSE(league::robots_touch(a, {100.0, 134.0, 270.0})) << "4 cm";
  EXPECT_TRUE(league::robots_touch(a, {120.0, 100.0, 90.0})) << "side by side, 2 cm";
  EXPECT_FALSE(league::robots_touch(a, {122.0, 100.0, 90.0})) << "side by side, 4 cm";
  EXPECT_TRUE(league::robots_touch(a, {124.0, 100.0, 0.0})) << "its nose against the side";
  EXPECT_FALSE(league::robots_touch(a, {130.0, 130.0, 45.0})) << "diagonal, clear";
  EXPECT_TRUE(league::robots_touch(a, a));
}

TEST_F(RulesTest, AChinCountOnlyRunsInPlaying) {
  step(0);
  world_.robots[slot(0, 2)].pose = {200.0, 300.0, 90.0};
  world_.ball_cm = {200.0, 319.0};
  world_.ball_z_cm = league::kBallRadiusCm;
  run_for(5000);  // INITIAL, then READY
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
}

TEST_F(RulesTest, AlreadyPenalisedRobotIsNotPenalisedAgain) {
  start_playing();
  world_.holder_slot = slot(1, 4);
  world_.holding_ms = 5000;
  run_for(2000);  // the simulator has not removed it yet
  EXPECT_EQ(of_kind(all_, Decision::Penalty).size(), 1u);
  EXPECT_EQ(referee_.status().players[1][3].penalty, Penalty::BallHolding);
  EXPECT_TRUE(referee_.penalise(1, 4, Penalty::Damage).has_value());
}

TEST_F(RulesTest, NoAutomaticPenaltyOutsidePlaying) {
  step(0);
  world_.holder_slot = slot(0, 2);
  world_.holding_ms = 9000;
  world_.robots[slot(0, 3)].pose = {kW / 2, 20.0, 90.0};
  world_.robots[slot(0, 4)].pose = {-40.0, 200.0, 90.0};
  run_for(1000);
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
}

TEST_F(RulesTest, InactiveRobotIsNotJudged) {
  start_playing();
  world_.robots[slot(0, 4)] = {false, {-100.0, 200.0, 0.0}};
  world_.holder_slot = slot(0, 4);
  world_.holding_ms = 9000;
  run_for(500);
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
}

TEST_F(RulesTest, FieldPlayerWithItsCentreInItsOwnGoalBoxIsAnIllegalDefender) {
  start_playing();
  // Blue's box: x in [117.5, 245.5], y in [0, 65]. Centre just outside the front: no penalty,
  // even though half the body is inside.
  world_.robots[slot(0, 2)].pose = {kW / 2, 65.5, 90.0};
  step();
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
  world_.robots[slot(0, 2)].pose = {kW / 2, 65.0, 90.0};  // on the box line: inside
  const auto decisions = of_kind(step(), Decision::Penalty);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].player, 2);
  EXPECT_EQ(decisions[0].penalty, static_cast<uint16_t>(Penalty::IllegalDefender));
}

TEST_F(RulesTest, IllegalDefenderAtTheSideOfTheBox) {
  start_playing();
  world_.robots[slot(0, 3)].pose = {117.0, 30.0, 0.0};  // centre just left of the box
  step();
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
  world_.robots[slot(0, 3)].pose = {118.0, 30.0, 0.0};
  step();
  EXPECT_EQ(of_kind(all_, Decision::Penalty).size(), 1u);
}

TEST_F(RulesTest, RedIllegalDefenderIsJudgedInRedsFrame) {
  start_playing();
  world_.robots[slot(1, 4)].pose = {kW / 2, 20.0, 270.0};  // in blue's box: no offence for red
  step();
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
  world_.robots[slot(1, 4)].pose = {kW / 2, kL - 66.0, 270.0};  // just outside red's box
  step();
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
  world_.robots[slot(1, 4)].pose = {kW / 2, kL - 64.0, 270.0};
  const auto decisions = of_kind(step(), Decision::Penalty);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].team, 1);
  EXPECT_EQ(decisions[0].player, 4);
  EXPECT_EQ(decisions[0].penalty, static_cast<uint16_t>(Penalty::IllegalDefender));
}

TEST_F(RulesTest, GoalieInItsOwnBoxIsLegal) {
  start_playing();
  world_.robots[slot(0, 1)].pose = {kW / 2, 10.0, 90.0};
  world_.robots[slot(1, 1)].pose = {kW / 2, kL - 10.0, 270.0};
  run_for(500);
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
}

TEST_F(RulesTest, LeavingTheFieldByMoreThanFifteenCentimetres) {
  start_playing();
  world_.robots[slot(1, 3)].pose = {-15.0, 300.0, 180.0};  // exactly 15 cm out: still in
  world_.robots[slot(0, 2)].pose = {200.0, kL + 15.0, 90.0};
  step();
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
  world_.robots[slot(1, 3)].pose = {-15.1, 300.0, 180.0};
  world_.robots[slot(0, 2)].pose = {200.0, kL + 15.1, 90.0};
  const auto decisions = of_kind(step(), Decision::Penalty);
  ASSERT_EQ(decisions.size(), 2u);
  EXPECT_EQ(decisions[0].team, 0);
  EXPECT_EQ(decisions[0].player, 2);
  EXPECT_EQ(decisions[1].team, 1);
  EXPECT_EQ(decisions[1].player, 3);
  for (const auto& d : decisions) EXPECT_EQ(d.penalty, static_cast<uint16_t>(Penalty::Leaving));
}

TEST_F(RulesTest, LeavingOverTheRightTouchLineAndTheBlueGoalLine) {
  start_playing();
  world_.robots[slot(0, 4)].pose = {kW + 16.0, 200.0, 0.0};
  world_.robots[slot(1, 1)].pose = {100.0, -16.0, 270.0};
  step();
  EXPECT_EQ(of_kind(all_, Decision::Penalty).size(), 2u);
}

TEST_F(RulesTest, PenaltyCountsDownWhilePlayingAndTheRobotReturns) {
  start_playing();
  ASSERT_FALSE(referee_.penalise(0, 2, Penalty::PlayerPushing));
  referee_.take_sim_requests();
  run_for(10000);  // the whole first half
  EXPECT_EQ(referee_.status().phase, Phase::Ready);
  EXPECT_EQ(referee_.status().players[0][1].secs_till_unpenalised, 20);
  run_for(2000);  // READY of the second half: no countdown
  EXPECT_EQ(referee_.status().players[0][1].secs_till_unpenalised, 20);
  ASSERT_FALSE(referee_.set_phase(Phase::Playing));
  run_for(9000);
  EXPECT_EQ(referee_.status().players[0][1].secs_till_unpenalised, 11);
  EXPECT_TRUE(of_kind(all_, Decision::Unpenalise).empty());
}

TEST(RulesPenalty, RobotReturnsAfterThePenaltyAtTheHalfwayLineOfItsOwnHalf) {
  RulesConfig config = short_game();
  config.half_duration_s = 600;
  Referee referee(config);
  WorldView view = calm_world();
  referee.update(view);
  ASSERT_FALSE(referee.set_phase(Phase::Playing));
  ASSERT_FALSE(referee.penalise(0, 2, Penalty::Obstruction));
  ASSERT_FALSE(referee.penalise(1, 3, Penalty::GoaliePushing));
  referee.take_sim_requests();
  std::vector<Decision> unpenalised;
  for (uint64_t t = 0; t < 30000; t += 100) {
    view.sim_time_ms += 100;
    for (const auto& d : referee.update(view)) {
      if (d.kind == Decision::Unpenalise) unpenalised.push_back(d);
    }
    if (t == 29800) {
      EXPECT_TRUE(unpenalised.empty());
      EXPECT_EQ(referee.status().players[0][1].secs_till_unpenalised, 1);
    }
  }
  ASSERT_EQ(unpenalised.size(), 2u);
  EXPECT_EQ(referee.status().players[0][1].penalty, Penalty::None);
  EXPECT_EQ(referee.status().players[0][1].secs_till_unpenalised, 0);
  EXPECT_EQ(unpenalised[0].game_time_ms, 30000u);
  const auto requests = referee.take_sim_requests();
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_EQ(requests[0].kind, SimRequest::ReturnRobot);
  EXPECT_EQ(requests[0].team, 0);
  EXPECT_EQ(requests[0].player, 2);
  EXPECT_DOUBLE_EQ(requests[0].place.x_cm, kW / 2 + 60.0);
  EXPECT_DOUBLE_EQ(requests[0].place.y_cm, kL / 2 - 30.0);
  EXPECT_DOUBLE_EQ(requests[0].place.heading_deg, 90.0);
  EXPECT_EQ(requests[1].team, 1);
  EXPECT_DOUBLE_EQ(requests[1].place.x_cm, kW / 2 - 60.0);
  EXPECT_DOUBLE_EQ(requests[1].place.y_cm, kL / 2 + 30.0);
  EXPECT_DOUBLE_EQ(requests[1].place.heading_deg, 270.0);
}

TEST_F(RulesTest, EveryPenaltyCodeCanBeCalledAndLifted) {
  step(0);
  int player = 1;
  int team = 0;
  for (Penalty penalty : league::kAllPenalties) {
    if (penalty == Penalty::None) continue;
    ASSERT_FALSE(referee_.penalise(team, player, penalty)) << league::penalty_name(penalty);
    EXPECT_EQ(referee_.status().players[team][player - 1].penalty, penalty);
    EXPECT_EQ(referee_.status().players[team][player - 1].secs_till_unpenalised, 30);
    ASSERT_FALSE(referee_.unpenalise(team, player));
    EXPECT_EQ(referee_.status().players[team][player - 1].penalty, Penalty::None);
    if (++player > 4) {
      player = 1;
      team = 1 - team;
    }
  }
  const auto decisions = referee_.take_decisions();
  EXPECT_EQ(of_kind(decisions, Decision::Penalty).size(), 9u);
  EXPECT_EQ(of_kind(decisions, Decision::Unpenalise).size(), 9u);
  const auto requests = referee_.take_sim_requests();
  ASSERT_EQ(requests.size(), 18u);
  EXPECT_EQ(requests[0].kind, SimRequest::RemoveRobot);
  EXPECT_EQ(requests[1].kind, SimRequest::ReturnRobot);
}

TEST_F(RulesTest, ManualPenaltyCommandsRejectBadInput) {
  step(0);
  EXPECT_TRUE(referee_.penalise(2, 1, Penalty::Damage).has_value());
  EXPECT_TRUE(referee_.penalise(0, 0, Penalty::Damage).has_value());
  EXPECT_TRUE(referee_.penalise(0, 5, Penalty::Damage).has_value());
  EXPECT_TRUE(referee_.penalise(0, 1, Penalty::None).has_value());
  EXPECT_TRUE(referee_.penalise(0, 1, static_cast<Penalty>(42)).has_value());
  EXPECT_TRUE(referee_.unpenalise(0, 1).has_value());  // not penalised
  EXPECT_TRUE(referee_.unpenalise(-1, 1).has_value());
  EXPECT_EQ(referee_.status().revision, 0u);
  EXPECT_TRUE(referee_.take_sim_requests().empty());
}

TEST(RulesPenalty, ConfiguredDurationIsUsed) {
  RulesConfig config = short_game();
  config.half_duration_s = 600;
  config.penalty_duration_s = 5;
  Referee referee(config);
  WorldView view = calm_world();
  referee.update(view);
  ASSERT_FALSE(referee.set_phase(Phase::Playing));
  ASSERT_FALSE(referee.penalise(1, 1, Penalty::ReqForPickup));
  EXPECT_EQ(referee.status().players[1][0].secs_till_unpenalised, 5);
  view.sim_time_ms += 5000;
  EXPECT_EQ(of_kind(referee.update(view), Decision::Unpenalise).size(), 1u);
}

// ---- formation, kick-off, revision ------------------------------------------------------------

TEST_F(RulesTest, FormationPerTeam) {
  step(0);
  ASSERT_FALSE(referee_.set_formation(1, 3));
  EXPECT_EQ(referee_.status().formation[1], 3);
  EXPECT_EQ(referee_.status().formation[0], 0);
  const auto decisions = referee_.take_decisions();
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].kind, Decision::Formation);
  EXPECT_EQ(decisions[0].team, 1);
  EXPECT_TRUE(referee_.set_formation(2, 1).has_value());
}

TEST_F(RulesTest, SetKickOffRejectsBadTeams) {
  EXPECT_TRUE(referee_.set_kick_off(5).has_value());
  EXPECT_FALSE(referee_.set_kick_off(1));
  EXPECT_EQ(referee_.status().kick_off_team, 1);
  EXPECT_EQ(of_kind(referee_.take_decisions(), Decision::KickOff).size(), 1u);
}

TEST_F(RulesTest, EveryDecisionBumpsTheRevisionByOne) {
  start_playing();
  referee_.set_formation(0, 2);
  referee_.penalise(1, 2, Penalty::Damage);
  referee_.place_ball({100.0, 100.0});
  referee_.goal(0);
  world_.holder_slot = slot(0, 3);
  world_.holding_ms = 4000;
  ASSERT_FALSE(referee_.set_phase(Phase::Playing));
  step();
  const auto& decisions = all_;
  ASSERT_GE(decisions.size(), 8u);
  for (size_t i = 0; i < decisions.size(); ++i) EXPECT_EQ(decisions[i].revision, i + 1);
  EXPECT_EQ(referee_.status().revision, decisions.size());
}

TEST_F(RulesTest, ManualDecisionsCarryTheGameTime) {
  start_playing();
  run_for(2000);
  ASSERT_FALSE(referee_.set_formation(0, 1));
  const auto decisions = referee_.take_decisions();
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].game_time_ms, 2000u);
}

// ---- bad input --------------------------------------------------------------------------------

TEST_F(RulesTest, NanInputIsIgnoredAndCounted) {
  start_playing();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  world_.ball_cm = {nan, 100.0};
  world_.ball_z_cm = nan;
  world_.robots[slot(0, 2)].pose = {nan, 20.0, 90.0};
  world_.robots[slot(1, 2)].pose = {kW / 2, std::numeric_limits<double>::infinity(), 90.0};
  world_.last_touch_slot = 17;
  world_.holder_slot = -3;
  world_.holding_ms = 100000;
  run_for(330);
  EXPECT_EQ(referee_.status().phase, Phase::Playing);
  EXPECT_TRUE(of_kind(all_, Decision::Penalty).empty());
  EXPECT_TRUE(of_kind(all_, Decision::BallOut).empty());
  EXPECT_GE(referee_.ignored_inputs(), 10u);
  EXPECT_EQ(referee_.status().game_time_ms, 330u);
}

TEST_F(RulesTest, OutOfRangeToucherCountsAsNobody) {
  start_playing();
  world_.last_touch_slot = 99;
  world_.ball_cm = {2.0, 100.0};
  step();
  world_.ball_cm = {-10.0, 100.0};  // left blue's half, nobody touched
  const auto decisions = of_kind(step(), Decision::BallOut);
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0].team, 0);
}

TEST_F(RulesTest, SimTimeGoingBackwardsAdvancesNothing) {
  start_playing();
  run_for(1000);
  world_.sim_time_ms -= 500;
  referee_.update(world_);
  EXPECT_EQ(referee_.status().game_time_ms, 1000u);
  world_.sim_time_ms += 600;  // 100 ms past the latest time seen
  referee_.update(world_);
  EXPECT_EQ(referee_.status().game_time_ms, 1100u);
}

TEST(RulesSnapshot, RestoredRefereeGoesOnWithTheSameGame) {
  Referee original(short_game());
  WorldView view = calm_world();
  original.update(view);
  ASSERT_FALSE(original.set_phase(Phase::Playing));
  ASSERT_FALSE(original.goal(1));
  ASSERT_FALSE(original.set_phase(Phase::Playing));
  ASSERT_FALSE(original.penalise(0, 3, Penalty::Damage));
  ASSERT_FALSE(original.set_formation(0, 2));
  view.sim_time_ms += 4321;
  original.update(view);
  Referee restarted(short_game());
  restarted.restore(original.snapshot());
  EXPECT_EQ(restarted.snapshot(), original.snapshot());
  EXPECT_TRUE(restarted.take_decisions().empty());
  for (int i = 0; i < 400; ++i) {
    view.sim_time_ms += 33;
    view.holder_slot = i > 200 ? std::optional<int>(slot(1, 2)) : std::nullopt;
    view.holding_ms = i > 200 ? 4000 : 0;
    const auto a = original.update(view);
    const auto b = restarted.update(view);
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].reason, b[k].reason);
  }
  EXPECT_EQ(restarted.snapshot(), original.snapshot());
  EXPECT_EQ(restarted.status().score[1], 1);
  EXPECT_EQ(restarted.status().players[1][1].penalty, Penalty::BallHolding);
}

TEST(RulesNames, KindsHaveNames) {
  EXPECT_STREQ(decision_kind_name(Decision::BallOut), "ball_out");
  EXPECT_STREQ(sim_request_kind_name(SimRequest::ResetKickoff), "reset_kickoff");
}

TEST(RulesConfigCheck, RejectsConfigsThatCannotRunAGame) {
  RulesConfig config;
  config.half_duration_s = 0;
  EXPECT_THROW(Referee{config}, std::invalid_argument);
  config = RulesConfig{};
  config.halves = 0;
  EXPECT_THROW(Referee{config}, std::invalid_argument);
}

TEST(RulesDeterminism, SameInputsSameOutputs) {
  auto play = [] {
    Referee referee(short_game());
    WorldView view = calm_world();
    std::vector<std::string> log;
    for (int i = 0; i < 600; ++i) {
      view.sim_time_ms += 33;
      view.ball_cm = {kW / 2 + 200.0 * std::sin(i * 0.05), kL / 2 + 300.0 * std::cos(i * 0.03)};
      view.last_touch_slot = i % 8;
      for (const auto& d : referee.update(view)) log.push_back(d.reason);
    }
    log.push_back(std::to_string(referee.status().revision));
    return log;
  };
  EXPECT_EQ(play(), play());
}

}  // namespace
}  // namespace fourlegs::game_controller
