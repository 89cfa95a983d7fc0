// Chapter 7 against the thesis: time to reach ball term by term, the role criteria of
// Algorithms 7.1-7.3 branch by branch, the role decision's agreement across robots, wireless
// down (7.5) and distributed ball finding (7.6).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fourlegs/formation/ball_finding.hpp"
#include "fourlegs/formation/formation.hpp"
#include "fourlegs/formation/positions.hpp"
#include "fourlegs/formation/role_criteria.hpp"
#include "fourlegs/formation/role_decision.hpp"
#include "fourlegs/formation/time_to_reach.hpp"
#include "fourlegs/formation/wireless_down.hpp"
#include "fourlegs/league/field.hpp"
#include "fourlegs/role/defender.hpp"
#include "fourlegs/role/striker.hpp"

namespace fourlegs::formation {
namespace {

using league::FIELD_LENGTH;
using league::FIELD_WIDTH;
using league::Point;
using league::Pose;
using role::Role;

constexpr double kTol = 1e-6;

TEST(Formation, IdsNamesAndSecondRoles) {
  EXPECT_EQ(static_cast<int>(Formation::SupporterDefender), 0);
  EXPECT_EQ(static_cast<int>(Formation::StrikerDefender), 1);
  EXPECT_EQ(formation_name(Formation::StrikerDefender), "striker_defender");
  EXPECT_EQ(formation_from_name("supporter_defender"), Formation::SupporterDefender);
  EXPECT_EQ(formation_from_name("winger"), std::nullopt);
  EXPECT_EQ(formation_from_signal(1), Formation::StrikerDefender);
  EXPECT_EQ(formation_from_signal(2), std::nullopt);
  EXPECT_EQ(second_role(Formation::SupporterDefender), Role::Supporter);
  EXPECT_EQ(second_role(Formation::StrikerDefender), Role::Striker);
}

TimeToReachBallInput facing_ball_70_cm_ahead() {
  TimeToReachBallInput input;
  input.self = {100.0, 100.0, 90.0};
  input.ball = {100.0, 170.0};
  input.dad_deg = 90.0;
  return input;
}

TEST(TimeToReachBall, WalkTermIsDistanceOver0035) {
  const TimeToReachBall t = time_to_reach_ball(facing_ball_70_cm_ahead());
  EXPECT_TRUE(t.valid);
  EXPECT_NEAR(t.time_to_walk_to_ball_ms, 2000.0, kTol);
  EXPECT_NEAR(t.time_to_turn_towards_ball_ms, 0.0, kTol);
  EXPECT_NEAR(t.time_to_turn_to_dad_ms, 0.0, kTol);
  EXPECT_NEAR(t.total_ms, 2000.0, kTol);
}

TEST(TimeToReachBall, TurnTowardsBallIsRelativeHeadingOver012) {
  TimeToReachBallInput input = facing_ball_70_cm_ahead();
  input.self.heading_deg = 0.0;  // ball 90 degrees to the left
  const TimeToReachBall t = time_to_reach_ball(input);
  EXPECT_NEAR(t.time_to_turn_towards_ball_ms, 750.0, kTol);
  EXPECT_NEAR(t.time_to_turn_to_dad_ms, 0.0, kTol) << "it arrives facing the ball, along the DAD";
  EXPECT_NEAR(t.total_ms, 2750.0, kTol);
}

TEST(TimeToReachBall, TurnToDadIs13TimesTheAngleOver012) {
  TimeToReachBallInput input = facing_ball_70_cm_ahead();
  input.dad_deg = 0.0;
  EXPECT_NEAR(time_to_reach_ball(input).time_to_turn_to_dad_ms, 1.3 * 90.0 / 0.12, kTol);
  input.dad_deg = 270.0;
  EXPECT_NEAR(time_to_reach_ball(input).time_to_turn_to_dad_ms, 1.3 * 180.0 / 0.12, kTol);
  input.dad_deg = 450.0;  // the same direction as 90
  EXPECT_NEAR(time_to_reach_ball(input).time_to_turn_to_dad_ms, 0.0, kTol);
}

TEST(TimeToReachBall, ObstacleDelayFrom5PointsAndTheOverflowRule) {
  EXPECT_NEAR(obstacle_delay_ms(4), 0.0, kTol);
  EXPECT_NEAR(obstacle_delay_ms(5), 50.0, kTol);
  EXPECT_NEAR(obstacle_delay_ms(100), 1000.0, kTol);
  EXPECT_NEAR(obstacle_delay_ms(101), 500.0, kTol);
  TimeToReachBallInput input = facing_ball_70_cm_ahead();
  input.obstacle_points_to_ball = 12;
  const TimeToReachBall t = time_to_reach_ball(input);
  EXPECT_NEAR(t.obstacle_delay_ms, 120.0, kTol);
  EXPECT_NEAR(t.total_ms, 2120.0, kTol);
}

TEST(TimeToReachBall, AttackerAndGrabbingBonuses) {
  TimeToReachBallInput input = facing_ball_70_cm_ahead();
  input.was_attacker_last_frame = true;
  TimeToReachBall t = time_to_reach_ball(input);
  EXPECT_NEAR(t.attacker_bonus_ms, -800.0, kTol);
  EXPECT_NEAR(t.total_ms, 1200.0, kTol);
  input.has_grabbed_ball = true;
  t = time_to_reach_ball(input);
  EXPECT_NEAR(t.grabbing_bonus_ms, -10000.0, kTol);
  EXPECT_NEAR(t.total_ms, 2000.0 - 800.0 - 10000.0, kTol);
}

TEST(TimeToReachBall, LostBallDelayAfter15Frames) {
  TimeToReachBallInput input = facing_ball_70_cm_ahead();
  input.lost_ball_frames = 15;
  EXPECT_NEAR(time_to_reach_ball(input).lost_ball_delay_ms, 0.0, kTol);
  input.lost_ball_frames = 16;
  EXPECT_NEAR(time_to_reach_ball(input).lost_ball_delay_ms, 2.0, kTol);
  input.lost_ball_frames = 25;
  EXPECT_NEAR(time_to_reach_ball(input).lost_ball_delay_ms, 200.0, kTol);
  EXPECT_NEAR(time_to_reach_ball(input).total_ms, 2200.0, kTol);
}

TEST(TimeToReachBall, ClippedTo32767) {
  TimeToReachBallInput input = facing_ball_70_cm_ahead();
  input.lost_ball_frames = 200;  // 2 * 185^2 = 68450
  EXPECT_NEAR(time_to_reach_ball(input).lost_ball_delay_ms, 68450.0, kTol);
  EXPECT_NEAR(time_to_reach_ball(input).total_ms, 32767.0, kTol);
}

TEST(TimeToReachBall, BadInputIsTheSlowestTimeWithAnError) {
  TimeToReachBallInput input = facing_ball_70_cm_ahead();
  input.ball.x_cm = std::nan("");
  TimeToReachBall t = time_to_reach_ball(input);
  EXPECT_FALSE(t.valid);
  EXPECT_NEAR(t.total_ms, kTimeToReachClipMs, kTol);
  EXPECT_NE(t.error.find("not finite"), std::string::npos);
  input = facing_ball_70_cm_ahead();
  input.lost_ball_frames = -1;
  EXPECT_FALSE(time_to_reach_ball(input).valid);
}

TEST(TimeToReachPosition, SameWalkAndTurnRates) {
  EXPECT_NEAR(time_to_reach_position_ms({100.0, 100.0, 0.0}, {100.0, 170.0}), 2000.0 + 750.0, kTol);
  EXPECT_NEAR(time_to_reach_position_ms({100.0, 100.0, 90.0}, {100.0, 170.0}), 2000.0, kTol);
  EXPECT_NEAR(time_to_reach_position_ms({0.0, 0.0, 90.0}, {0.0, 5000.0}), 32767.0, kTol);
  EXPECT_NEAR(time_to_reach_position_ms({std::nan(""), 0.0, 90.0}, {0.0, 50.0}), 32767.0, kTol);
}

RoleCandidate candidate(int player, double y_cm, double ball_ms, double second_ms = 0.0, double defender_ms = 0.0) {
  RoleCandidate c;
  c.player = player;
  c.pose = {181.5, y_cm, 90.0};
  c.time_to_reach_ball_ms = ball_ms;
  c.time_to_reach_second_position_ms = second_ms;
  c.time_to_reach_defender_position_ms = defender_ms;
  return c;
}

// Algorithm 7.1, one test per return.
TEST(AttackerRoleCriteria, Line1NoOtherAttacker) {
  const std::vector<RoleCandidate> players{candidate(2, 200, 5000), candidate(3, 200, 2000)};
  const std::vector<Role> roles{Role::None, Role::Supporter};
  EXPECT_TRUE(attacker_role_criteria(players, roles, 0)) << "even with the larger time";
}

TEST(AttackerRoleCriteria, Line4GrabbingTheBall) {
  std::vector<RoleCandidate> players{candidate(2, 200, 5000), candidate(3, 200, 2000)};
  players[0].has_grabbed_ball = true;
  const std::vector<Role> roles{Role::None, Role::Attacker};
  EXPECT_TRUE(attacker_role_criteria(players, roles, 0));
}

TEST(AttackerRoleCriteria, Line7SmallestTimeOrUnder1500) {
  const std::vector<Role> roles{Role::None, Role::Attacker, Role::None};
  EXPECT_TRUE(attacker_role_criteria(
      std::vector<RoleCandidate>{candidate(2, 200, 1900), candidate(3, 200, 2000), candidate(4, 200, 3000)}, roles, 0))
      << "smallest";
  EXPECT_TRUE(attacker_role_criteria(
      std::vector<RoleCandidate>{candidate(2, 200, 1499), candidate(3, 200, 1000), candidate(4, 200, 3000)}, roles, 0))
      << "under 1500 ms";
  EXPECT_TRUE(attacker_role_criteria(
      std::vector<RoleCandidate>{candidate(2, 200, 2000), candidate(3, 200, 2000), candidate(4, 200, 3000)}, roles, 0))
      << "a tie goes to the smaller player number";
}

TEST(AttackerRoleCriteria, Line10Otherwise) {
  const std::vector<Role> roles{Role::None, Role::Attacker, Role::None};
  EXPECT_FALSE(attacker_role_criteria(
      std::vector<RoleCandidate>{candidate(2, 200, 1500), candidate(3, 200, 1000), candidate(4, 200, 3000)}, roles, 0));
  EXPECT_FALSE(attacker_role_criteria(
      std::vector<RoleCandidate>{candidate(3, 200, 2000), candidate(2, 200, 2000), candidate(4, 200, 3000)}, roles, 0))
      << "a tie lost on the player number";
}

// Algorithm 7.2, one test per return.
TEST(SupporterRoleCriteria, Line1AtMostTwoFieldPlayers) {
  const std::vector<RoleCandidate> players{candidate(2, 200, 3000), candidate(3, 200, 1000)};
  EXPECT_FALSE(supporter_role_criteria(players, std::vector<Role>{Role::None, Role::Attacker}, 0));
}

TEST(SupporterRoleCriteria, Line4AttackerAndNoSupporter) {
  const std::vector<RoleCandidate> players{candidate(2, 100, 3000), candidate(3, 300, 1000), candidate(4, 300, 3000)};
  EXPECT_TRUE(supporter_role_criteria(players, std::vector<Role>{Role::None, Role::Attacker, Role::Defender}, 0))
      << "before the furthest-back test";
}

TEST(SupporterRoleCriteria, Line7NoAttackerAndASupporter) {
  const std::vector<RoleCandidate> players{candidate(2, 100, 3000), candidate(3, 300, 1000), candidate(4, 300, 3000)};
  EXPECT_TRUE(supporter_role_criteria(players, std::vector<Role>{Role::None, Role::Supporter, Role::None}, 0));
}

TEST(SupporterRoleCriteria, Line10FurthestBackByFar) {
  // Attacker and supporter both present, so lines 4 and 7 do not fire.
  std::vector<RoleCandidate> players{candidate(2, 170, 3000, 100, 9000), candidate(3, 200, 1000),
                                     candidate(4, 200, 3000, 100, 100)};
  const std::vector<Role> roles{Role::None, Role::Attacker, Role::Supporter};
  EXPECT_TRUE(furthest_back_by_far(players, 0)) << "exactly 30 cm behind";
  EXPECT_FALSE(supporter_role_criteria(players, roles, 0));
  players[0].pose.y_cm = 171.0;
  EXPECT_FALSE(furthest_back_by_far(players, 0)) << "29 cm is not by far";
  EXPECT_TRUE(supporter_role_criteria(players, roles, 0)) << "then line 13 decides: largest time, and it wins line 15";
}

TEST(SupporterRoleCriteria, Line13LargestTimeToDefenderPosition) {
  // No attacker and no supporter: line 13 alone.
  const std::vector<RoleCandidate> players{candidate(2, 200, 3000, 500, 4000), candidate(3, 200, 3000, 500, 3000),
                                           candidate(4, 200, 3000, 500, 2000)};
  const std::vector<Role> roles(3, Role::None);
  EXPECT_TRUE(supporter_role_criteria(players, roles, 0)) << "largest: line 19";
  EXPECT_FALSE(supporter_role_criteria(players, roles, 1)) << "not the largest: line 21";
}

TEST(SupporterRoleCriteria, Line13IgnoresTheAttackersTime) {
  const std::vector<RoleCandidate> players{candidate(2, 200, 3000, 500, 4000), candidate(3, 200, 1000, 500, 9000),
                                           candidate(4, 200, 3000, 600, 2000)};
  EXPECT_TRUE(supporter_role_criteria(players, std::vector<Role>{Role::None, Role::Attacker, Role::Supporter}, 0))
      << "largest among the non-attackers, and nearer the supporter position than the other supporter";
}

TEST(SupporterRoleCriteria, Line15SymmetryBreaking) {
  std::vector<RoleCandidate> players{candidate(2, 200, 3000, 600, 4000), candidate(3, 200, 1000, 0, 9000),
                                     candidate(4, 200, 3000, 500, 4000)};
  const std::vector<Role> roles{Role::None, Role::Attacker, Role::Supporter};
  EXPECT_FALSE(supporter_role_criteria(players, roles, 0)) << "larger time to the supporter position: line 16";
  players[0].time_to_reach_second_position_ms = 400.0;
  EXPECT_TRUE(supporter_role_criteria(players, roles, 0)) << "smaller time: line 19";
  players[0].time_to_reach_second_position_ms = 500.0;
  EXPECT_TRUE(supporter_role_criteria(players, roles, 0)) << "tie: the smaller player number keeps it";
  players[0].player = 5;
  EXPECT_FALSE(supporter_role_criteria(players, roles, 0)) << "tie: the larger player number yields";
}

// Algorithm 7.3 is 7.2 with "supporter" replaced by "striker".
TEST(StrikerRoleCriteria, SameBranchesWithStrikers) {
  const std::vector<RoleCandidate> three{candidate(2, 100, 3000), candidate(3, 300, 1000), candidate(4, 300, 3000)};
  EXPECT_FALSE(striker_role_criteria(std::vector<RoleCandidate>{three[0], three[1]},
                                     std::vector<Role>{Role::None, Role::Attacker}, 0))
      << "line 1";
  EXPECT_TRUE(striker_role_criteria(three, std::vector<Role>{Role::None, Role::Attacker, Role::Supporter}, 0))
      << "line 4: a supporter is not a striker";
  EXPECT_TRUE(striker_role_criteria(three, std::vector<Role>{Role::None, Role::Striker, Role::None}, 0)) << "line 7";
  EXPECT_FALSE(striker_role_criteria(three, std::vector<Role>{Role::None, Role::Attacker, Role::Striker}, 0))
      << "line 10: 200 cm behind";
  std::vector<RoleCandidate> level{candidate(2, 300, 3000, 600, 4000), candidate(3, 300, 1000, 0, 9000),
                                   candidate(4, 300, 3000, 500, 4000)};
  const std::vector<Role> with_striker{Role::None, Role::Attacker, Role::Striker};
  EXPECT_FALSE(striker_role_criteria(level, with_striker, 0)) << "line 16";
  level[0].time_to_reach_second_position_ms = 400.0;
  EXPECT_TRUE(striker_role_criteria(level, with_striker, 0)) << "line 19";
  level[0].time_to_reach_defender_position_ms = 3000.0;
  EXPECT_FALSE(striker_role_criteria(level, with_striker, 0)) << "line 21";
}

TEST(AssignRoles, PriorityOrderAttackerSupporterDefender) {
  const std::vector<RoleCandidate> players{candidate(2, 300, 2500, 900, 1000), candidate(3, 250, 2000, 500, 2500),
                                           candidate(4, 320, 4000, 700, 3000)};
  EXPECT_EQ(assign_roles(players, Formation::SupporterDefender),
            (std::vector<Role>{Role::Defender, Role::Attacker, Role::Supporter}));
  EXPECT_EQ(assign_roles(players, Formation::StrikerDefender),
            (std::vector<Role>{Role::Defender, Role::Attacker, Role::Striker}));
}

TEST(AssignRoles, TwoFieldPlayersHaveNoSupporter) {
  const std::vector<RoleCandidate> players{candidate(2, 300, 2500, 900, 1000), candidate(3, 250, 2000, 500, 2500)};
  EXPECT_EQ(assign_roles(players, Formation::SupporterDefender), (std::vector<Role>{Role::Defender, Role::Attacker}));
  EXPECT_EQ(assign_roles(std::vector<RoleCandidate>{players[0]}, Formation::StrikerDefender),
            (std::vector<Role>{Role::Attacker}));
}

TEST(AssignRoles, FurthestBackByFarIsNotTheSupporter) {
  // Player 2 is 100 cm behind the others but slow to its defender point (facing away).
  const std::vector<RoleCandidate> players{candidate(2, 150, 5000, 900, 5000), candidate(3, 250, 2000, 500, 2500),
                                           candidate(4, 260, 4000, 700, 3000)};
  EXPECT_EQ(assign_roles(players, Formation::SupporterDefender),
            (std::vector<Role>{Role::Defender, Role::Attacker, Role::Supporter}));
}

TEST(AssignRoles, SymmetryOnEqualTimesByPlayerNumber) {
  const std::vector<RoleCandidate> players{candidate(4, 300, 2000, 500, 2000), candidate(3, 300, 2000, 500, 2000),
                                           candidate(2, 300, 2000, 500, 2000)};
  EXPECT_EQ(assign_roles(players, Formation::SupporterDefender),
            (std::vector<Role>{Role::Defender, Role::Supporter, Role::Attacker}));
}

// Algorithm 7.1 line 7 lets a second player under 1500 ms attack, and line 4 a grabbing one:
// the thesis's own exceptions to "one attacker".
TEST(AssignRoles, ThesisAllowsASecondAttackerVeryCloseToTheBallOrGrabbing) {
  std::vector<RoleCandidate> players{candidate(2, 300, 1200, 500, 2000), candidate(3, 300, 1400, 500, 2000),
                                     candidate(4, 300, 4000, 500, 2000)};
  EXPECT_EQ(assign_roles(players, Formation::SupporterDefender),
            (std::vector<Role>{Role::Attacker, Role::Attacker, Role::Supporter}))
      << "7.2 line 1 counts field players, not non-attackers";
  players[1].time_to_reach_ball_ms = 3000.0;
  players[2].has_grabbed_ball = true;
  EXPECT_EQ(assign_roles(players, Formation::SupporterDefender),
            (std::vector<Role>{Role::Attacker, Role::Supporter, Role::Attacker}));
}

TeammateReport report(int player, Pose pose, double ball_ms) {
  TeammateReport r;
  r.player = player;
  r.pose = pose;
  r.time_to_reach_ball_ms = ball_ms;
  r.role = Role::None;
  r.valid = true;
  return r;
}

struct TeamState {
  std::vector<TeammateReport> robots;  // each robot's own data, as it would send it
  Point ball;
};

RoleDecisionInput input_for(const TeamState& team, std::size_t self, Formation formation) {
  RoleDecisionInput input;
  input.formation = formation;
  input.self_player = team.robots[self].player;
  input.self_pose = team.robots[self].pose;
  input.self_time_to_reach_ball_ms = team.robots[self].time_to_reach_ball_ms;
  input.self_has_grabbed_ball = team.robots[self].has_grabbed_ball;
  input.ball = team.ball;
  for (std::size_t i = 0; i < team.robots.size(); ++i) {
    if (i != self) input.teammates.push_back(team.robots[i]);
  }
  return input;
}

TEST(DecideRole, GoalieIsAlwaysGoalie) {
  TeamState team{{report(1, {181.5, 30, 90}, 500), report(2, {181.5, 300, 90}, 3000)}, {181.5, 50}};
  EXPECT_EQ(decide_role(input_for(team, 0, Formation::SupporterDefender)).role, Role::Goalie);
  EXPECT_EQ(decide_role(input_for(team, 1, Formation::SupporterDefender)).role, Role::Attacker)
      << "the goalie's small time does not make it the attacker";
}

// The lead's check: robots deciding from consistent data agree on every role, with exactly one
// attacker (no time under 1500 ms and no grab: the thesis's two exceptions).
TEST(DecideRole, RobotsWithConsistentDataAgreeOnExactlyOneAttacker) {
  std::mt19937 random(20050713);
  std::uniform_real_distribution<double> x(0.0, FIELD_WIDTH);
  std::uniform_real_distribution<double> y(0.0, FIELD_LENGTH);
  std::uniform_real_distribution<double> heading(0.0, 360.0);
  std::uniform_int_distribution<int> coarse(0, 3);  // coarse values make ties
  for (int trial = 0; trial < 2000; ++trial) {
    TeamState team;
    team.ball = {x(random), y(random)};
    team.robots.push_back(report(1, {181.5, 30.0, 90.0}, 1000.0));
    for (int player = 2; player <= 4; ++player) {
      const Pose pose = trial % 2 == 0 ? Pose{x(random), y(random), heading(random)}
                                       : Pose{100.0 + 50.0 * coarse(random), 200.0 + 50.0 * coarse(random), 90.0};
      TimeToReachBallInput t;
      t.self = pose;
      t.ball = team.ball;
      const double ball_ms = std::max(time_to_reach_ball(t).total_ms, kCloseToBallAttackerTimeMs);
      team.robots.push_back(report(player, pose, trial % 2 == 0 ? ball_ms : 2000.0 + 500.0 * coarse(random)));
    }
    for (Formation formation : {Formation::SupporterDefender, Formation::StrikerDefender}) {
      std::vector<RoleDecision> decisions;
      for (std::size_t self = 1; self < team.robots.size(); ++self) {
        decisions.push_back(decide_role(input_for(team, self, formation)));
      }
      int attackers = 0;
      int seconds = 0;
      int defenders = 0;
      for (std::size_t i = 0; i < decisions.size(); ++i) {
        EXPECT_EQ(decisions[i].team, decisions[0].team) << "trial " << trial;
        attackers += decisions[i].role == Role::Attacker;
        seconds += decisions[i].role == second_role(formation);
        defenders += decisions[i].role == Role::Defender;
      }
      ASSERT_EQ(attackers, 1) << "trial " << trial;
      EXPECT_EQ(seconds, 1) << "trial " << trial;
      EXPECT_EQ(defenders, 1) << "trial " << trial;
    }
  }
}

TEST(DecideRole, SmallestTimeAttacksAndTheSupporterBacksItUp) {
  TeamState team{{report(2, {150, 330, 90}, 1800), report(3, {250, 200, 90}, 5000), report(4, {181.5, 120, 90}, 7000)},
                 {170, 360}};
  const RoleDecision decision = decide_role(input_for(team, 1, Formation::SupporterDefender));
  EXPECT_EQ(decision.role, Role::Supporter);
  EXPECT_EQ(decision.team, (std::vector<PlayerRole>{{2, Role::Attacker}, {3, Role::Supporter}, {4, Role::Defender}}));
  EXPECT_EQ(decide_role(input_for(team, 2, Formation::SupporterDefender)).role, Role::Defender);
}

TEST(DecideRole, ANewAttackerWhenTheAttackerIsPenalisedOrSilent) {
  TeamState team{{report(2, {150, 330, 90}, 1800), report(3, {250, 200, 90}, 5000), report(4, {181.5, 120, 90}, 7000)},
                 {170, 360}};
  team.robots[0].penalised = true;
  EXPECT_EQ(decide_role(input_for(team, 1, Formation::SupporterDefender)).role, Role::Attacker);
  team.robots[0].penalised = false;
  team.robots[0].valid = false;
  const RoleDecision decision = decide_role(input_for(team, 1, Formation::SupporterDefender));
  EXPECT_EQ(decision.role, Role::Attacker);
  EXPECT_EQ(decision.team, (std::vector<PlayerRole>{{3, Role::Attacker}, {4, Role::Defender}}))
      << "two field players: no supporter";
}

TEST(DecideRole, BadReportsAreCountedAndSkipped) {
  RoleDecisionInput input;
  input.self_player = 2;
  input.self_pose = {181.5, 300, 90};
  input.self_time_to_reach_ball_ms = 3000;
  input.ball = {181.5, 350};
  input.teammates = {report(7, {100, 100, 90}, 100), report(2, {100, 100, 90}, 100), report(3, {100, 100, 90}, 100),
                     report(3, {200, 100, 90}, 100), report(4, {std::nan(""), 100, 90}, 100)};
  const RoleDecision decision = decide_role(input);
  EXPECT_EQ(decision.rejected_reports, 4u);
  EXPECT_NE(decision.last_rejected_report.find("player 4"), std::string::npos);
  EXPECT_EQ(decision.team, (std::vector<PlayerRole>{{2, Role::Defender}, {3, Role::Attacker}}));
  input.teammates = {report(3, {100, 100, 90}, 5000)};
  input.self_time_to_reach_ball_ms = std::nan("");
  const RoleDecision nan_self = decide_role(input);
  EXPECT_EQ(nan_self.rejected_reports, 1u);
  EXPECT_EQ(nan_self.role, Role::Defender) << "a NaN time counts as the slowest";
}

// 7.5: "no wireless messages ... in the last 45 vision frames ... and no game controller data
// received in the last 2 seconds".
TEST(WirelessDown, DetectionEdges) {
  EXPECT_FALSE(is_wireless_down({44, 2000.0}));
  EXPECT_TRUE(is_wireless_down({45, 2000.0}));
  EXPECT_FALSE(is_wireless_down({45, 1999.0}));
  EXPECT_FALSE(is_wireless_down({0, std::nullopt})) << "teammates heard, controller never";
  EXPECT_FALSE(is_wireless_down({std::nullopt, 0.0})) << "controller heard, teammates never";
  EXPECT_TRUE(is_wireless_down({std::nullopt, std::nullopt}));
}

TEST(WirelessDown, FixedRolesByPlayerNumber) {
  EXPECT_EQ(wireless_down_role(1), Role::Goalie);
  EXPECT_EQ(wireless_down_role(2), Role::Attacker);
  EXPECT_EQ(wireless_down_role(3), Role::Attacker);
  EXPECT_EQ(wireless_down_role(4), Role::Defender);
  EXPECT_EQ(wireless_down_role(5), std::nullopt);
}

TEST(WirelessDown, MonitorGoesDownAndComesBack) {
  WirelessDownMonitor monitor;
  EXPECT_TRUE(monitor.wireless_down()) << "nothing heard yet";
  monitor.on_frame(true, true);
  EXPECT_FALSE(monitor.wireless_down());
  for (int frame = 1; frame <= 59; ++frame) monitor.on_frame(false, false);
  EXPECT_EQ(monitor.input().frames_since_teammate_message, 59);
  EXPECT_FALSE(monitor.wireless_down()) << "59 frames = 1967 ms of controller silence";
  monitor.on_frame(false, false);
  EXPECT_NEAR(*monitor.input().ms_since_game_controller_data, 2000.0, 1e-9);
  EXPECT_TRUE(monitor.wireless_down());
  monitor.on_frame(true, false);
  EXPECT_FALSE(monitor.wireless_down()) << "back to dynamic roles the frame a message arrives";
}

TEST(WirelessDown, RolesFixedThenDynamicAgain) {
  TeamState team{{report(2, {150, 330, 90}, 1800), report(3, {250, 200, 90}, 5000), report(4, {181.5, 120, 90}, 7000)},
                 {170, 360}};
  RoleDecisionInput input = input_for(team, 1, Formation::SupporterDefender);
  input.wireless_down = true;
  RoleDecision decision = decide_role(input);
  EXPECT_TRUE(decision.wireless_down);
  EXPECT_EQ(decision.role, Role::Attacker);
  input = input_for(team, 2, Formation::SupporterDefender);
  input.wireless_down = true;
  EXPECT_EQ(decide_role(input).role, Role::Defender);
  input.wireless_down = false;
  decision = decide_role(input);
  EXPECT_FALSE(decision.wireless_down);
  EXPECT_EQ(decision.role, Role::Defender);
  EXPECT_EQ(decide_role(input_for(team, 1, Formation::SupporterDefender)).role, Role::Supporter);
}

TEST(BallFinding, LostBallFlagAfter66Frames) {
  EXPECT_FALSE(has_lost_ball(66));
  EXPECT_TRUE(has_lost_ball(67));
}

TEST(BallFinding, TriggerWhenEveryValidTeammateHasLostTheBall) {
  std::vector<TeammateReport> mates{report(1, {181.5, 30, 90}, 0), report(3, {100, 300, 90}, 0),
                                    report(4, {250, 200, 90}, 0)};
  for (auto& m : mates) m.has_lost_ball = true;
  EXPECT_TRUE(should_start_distributed_ball_finding(true, mates));
  EXPECT_FALSE(should_start_distributed_ball_finding(false, mates)) << "I still see it";
  mates[0].has_lost_ball = false;
  EXPECT_FALSE(should_start_distributed_ball_finding(true, mates)) << "the goalie sees it";
  mates[0].valid = false;
  EXPECT_TRUE(should_start_distributed_ball_finding(true, mates)) << "an invalid report does not count";
  mates[1].has_lost_ball = false;
  mates[1].penalised = true;
  EXPECT_TRUE(should_start_distributed_ball_finding(true, mates)) << "nor does a penalised robot";
  EXPECT_FALSE(should_start_distributed_ball_finding(true, std::vector<TeammateReport>{})) << "nobody to spread";
}

TEST(BallFinding, RearmostToPosition1LeftmostOtherTo2LastTo3) {
  const std::vector<BallFindingPlayer> players{{2, {300, 100}}, {3, {50, 300}}, {4, {250, 400}}};
  const std::vector<BallFindingAssignment> expected{{2, 1, {FIELD_WIDTH / 2, 0.3 * FIELD_LENGTH}},
                                                    {3, 2, {80.0, 0.7 * FIELD_LENGTH}},
                                                    {4, 3, {FIELD_WIDTH - 80.0, 0.7 * FIELD_LENGTH}}};
  EXPECT_EQ(assign_ball_finding_positions(players), expected);
  const std::vector<BallFindingPlayer> tied{{4, {100, 200}}, {3, {100, 200}}, {2, {100, 200}}};
  const std::vector<BallFindingAssignment> by_number = assign_ball_finding_positions(tied);
  ASSERT_EQ(by_number.size(), 3u);
  EXPECT_EQ(by_number[0].player, 2);
  EXPECT_EQ(by_number[1].player, 3);
  EXPECT_EQ(by_number[2].player, 4);
  const std::vector<BallFindingPlayer> two{{3, {300, 300}}, {4, {50, 350}}};
  const std::vector<BallFindingAssignment> two_positions = assign_ball_finding_positions(two);
  ASSERT_EQ(two_positions.size(), 2u);
  EXPECT_EQ(two_positions[0].position_number, 1);
  EXPECT_EQ(two_positions[1].position_number, 2);
}

TEST(BallFinding, EachRobotFindsItsOwnPositionAndTheGoalieStays) {
  std::vector<TeammateReport> mates{report(1, {181.5, 10, 90}, 0), report(3, {50, 300, 90}, 0),
                                    report(4, {250, 400, 90}, 0)};
  const std::optional<Point> mine = ball_finding_position(2, {300, 100}, mates);
  ASSERT_TRUE(mine.has_value());
  EXPECT_EQ(*mine, kBallFindingPosition1) << "the goalie is further back but is not a field player";
  EXPECT_EQ(ball_finding_position(
                4, {250, 400}, std::vector<TeammateReport>{report(2, {300, 100, 90}, 0), report(3, {50, 300, 90}, 0)}),
            kBallFindingPosition3);
  EXPECT_EQ(ball_finding_position(1, {181.5, 10}, mates), std::nullopt);
}

TEST(BallFinding, FewerThanThreeFindersMoveOnThroughThePositions) {
  // Alone with the goalie: position 1, then 2, 3 and 1 again as it looks around in vain.
  const std::vector<TeammateReport> goalie_only{report(1, {181.5, 10, 90}, 0)};
  EXPECT_EQ(ball_finders(2, goalie_only), 1);
  EXPECT_EQ(ball_finding_position(2, {300, 100}, goalie_only, 0), kBallFindingPosition1);
  EXPECT_EQ(ball_finding_position(2, {300, 100}, goalie_only, 1), kBallFindingPosition2);
  EXPECT_EQ(ball_finding_position(2, {300, 100}, goalie_only, 2), kBallFindingPosition3);
  EXPECT_EQ(ball_finding_position(2, {300, 100}, goalie_only, 3), kBallFindingPosition1);
  // Three finders keep Figure 7.5's positions whatever the rotation.
  const std::vector<TeammateReport> full{report(1, {181.5, 10, 90}, 0), report(3, {50, 300, 90}, 0),
                                         report(4, {250, 400, 90}, 0)};
  EXPECT_EQ(ball_finders(2, full), 3);
  EXPECT_EQ(ball_finding_position(2, {300, 100}, full, 2), kBallFindingPosition1);
}

// 7.2.3: the supporter goes no further back than the line while the ball is in the defensive third.
TEST(MinimumSupporterBackLine, HoldsTheSupporterAtTheLine) {
  role::SupporterPositionInput input;
  input.ball = {100.0, 100.0};
  input.can_see_ball = false;  // Algorithm 6.2 alone would drop it 20 cm behind the line
  EXPECT_NEAR(role::adjusted_supporter_position(input).y_cm, kMinimumSupporterBackLineYCm - 20.0, kTol);
  EXPECT_NEAR(formation_supporter_position(input).y_cm, kMinimumSupporterBackLineYCm, kTol);
  input.ball = {100.0, 190.0};  // Zone 4, but outside the defensive third
  EXPECT_NEAR(formation_supporter_position(input).y_cm, kMinimumSupporterBackLineYCm - 20.0, kTol);
  for (double x = 0.0; x <= FIELD_WIDTH; x += 11.0) {
    for (double y = 0.0; y < kDefensiveThirdMaxBallYCm; y += 5.0) {
      input.ball = {x, y};
      EXPECT_GE(formation_supporter_position(input).y_cm, kMinimumSupporterBackLineYCm);
    }
  }
}

}  // namespace
}  // namespace fourlegs::formation
