// The script executor (script_runner.hpp): timed commands on the referee, checks, outside
// actions.

#include <fourlegs/game_controller/script_runner.hpp>
#include <fourlegs/league/formations.hpp>

#include <gtest/gtest.h>

#include <string>
#include <variant>

namespace fourlegs::game_controller {
namespace {

script::Script parse(const std::string& text) {
  auto parsed = script::parse_script(text, "test.gcs");
  if (auto* errors = std::get_if<std::vector<script::ParseError>>(&parsed)) {
    std::string all;
    for (const auto& error : *errors) all += error.to_string() + "\n";
    ADD_FAILURE() << all;
    return {};
  }
  return std::get<script::Script>(std::move(parsed));
}

RulesConfig manual_config() {
  RulesConfig config;
  config.auto_advance = false;
  config.ready_limit_s = 0;
  return config;
}

// A referee, a runner and an observation that follows the referee.
struct Harness {
  explicit Harness(const std::string& text) : runner(parse(text)) { observation.status = &referee.status(); }

  void step(uint64_t game_ms, uint64_t sim_ms) {
    observation.status = &referee.status();
    runner.step(game_ms, sim_ms, referee, observation);
    referee.take_decisions();
  }

  void message(league::Team team, int player, league::Role role, bool lost_ball = false, uint64_t age_ms = 0,
               bool wireless_down = false, uint8_t missing_players = 0) {
    observation.team_messages[static_cast<size_t>(team) * 4 + static_cast<size_t>(player) - 1] =
        TeamMessageView{role, lost_ball, wireless_down, missing_players, age_ms};
  }

  Referee referee{manual_config()};
  ScriptRunner runner;
  ScriptObservation observation;
};

TEST(ScriptRunner, TimedCommandsRunAtTheirTime) {
  Harness h("at 0 ready\nafter 2s set\nat 0:10 play\n");
  h.step(0, 1000);
  EXPECT_EQ(h.referee.status().phase, Phase::Ready);
  h.step(0, 2999);
  EXPECT_EQ(h.referee.status().phase, Phase::Ready);
  h.step(0, 3000);
  EXPECT_EQ(h.referee.status().phase, Phase::Set);
  h.step(9999, 20000);
  EXPECT_EQ(h.referee.status().phase, Phase::Set);
  EXPECT_FALSE(h.runner.finished());
  h.step(10000, 20010);
  EXPECT_EQ(h.referee.status().phase, Phase::Playing);
  EXPECT_TRUE(h.runner.finished());
  EXPECT_FALSE(h.runner.failed());
  EXPECT_TRUE(h.runner.results().empty());
}

TEST(ScriptRunner, CommandsWithoutPrefixRunInOneStep) {
  Harness h("ready\nset\nplay\n");
  h.step(0, 0);
  EXPECT_EQ(h.referee.status().phase, Phase::Playing);
  EXPECT_TRUE(h.runner.finished());
}

TEST(ScriptRunner, GoalChangesTheScore) {
  Harness h("play\ngoal blue\nexpect score is 1-0 and score blue == 1 within 1s\n");
  h.step(0, 0);
  EXPECT_EQ(h.referee.status().score[0], 1);
  EXPECT_EQ(h.referee.status().score[1], 0);
  ASSERT_EQ(h.runner.results().size(), 1u);
  EXPECT_EQ(h.runner.results()[0].text, "PASS line 3 'score is 1-0 and score blue == 1' after 0 s");
  EXPECT_TRUE(h.runner.finished());
  EXPECT_FALSE(h.runner.failed());
}

TEST(ScriptRunner, PenaliseAndUnpenalise) {
  Harness h(
      "play\npenalise blue 3 ball_holding\nexpect penalty of blue 3 is ball_holding within 1s\n"
      "after 1s unpenalise blue 3\nexpect penalty of blue 3 is none within 1s\n");
  h.step(0, 0);
  EXPECT_EQ(h.referee.status().players[0][2].penalty, league::Penalty::BallHolding);
  h.step(1000, 1000);
  EXPECT_EQ(h.referee.status().players[0][2].penalty, league::Penalty::None);
  EXPECT_TRUE(h.runner.finished());
  EXPECT_FALSE(h.runner.failed());
  EXPECT_EQ(h.runner.results().size(), 2u);
}

TEST(ScriptRunner, ExpectPassesWhenTheConditionBecomesTrueInTime) {
  Harness h("expect \"one attacker\" attackers of blue == 1 within 5s\nready\n");
  h.message(league::Team::Blue, 2, league::Role::Attacker);
  h.message(league::Team::Blue, 3, league::Role::Attacker);
  h.step(0, 100);
  h.step(0, 1000);
  EXPECT_FALSE(h.runner.finished());
  EXPECT_EQ(h.referee.status().phase, Phase::Initial);  // blocked behind the expect
  h.message(league::Team::Blue, 3, league::Role::Supporter);
  h.step(0, 1300);
  EXPECT_TRUE(h.runner.finished());
  EXPECT_EQ(h.referee.status().phase, Phase::Ready);
  ASSERT_EQ(h.runner.results().size(), 1u);
  EXPECT_EQ(h.runner.results()[0].text, "PASS line 1 'one attacker' after 1.2 s");
  EXPECT_EQ(h.runner.results()[0].verdict, Verdict::Pass);
  EXPECT_FALSE(h.runner.failed());
}

TEST(ScriptRunner, ExpectFailsAtTheDeadlineWithTheValue) {
  Harness h("expect attackers of blue == 1 within 5s\nready\n");
  h.message(league::Team::Blue, 2, league::Role::Attacker);
  h.message(league::Team::Blue, 3, league::Role::Attacker);
  h.step(0, 0);
  h.step(0, 4999);
  EXPECT_FALSE(h.runner.finished());
  h.step(0, 5000);
  EXPECT_TRUE(h.runner.finished());
  EXPECT_TRUE(h.runner.failed());
  ASSERT_EQ(h.runner.results().size(), 1u);
  EXPECT_EQ(h.runner.results()[0].text, "FAIL line 1: attackers of blue == 1 not true within 5 s (was 2)");
  EXPECT_EQ(h.runner.results()[0].verdict, Verdict::Fail);
  EXPECT_EQ(h.runner.results()[0].line, 1);
  EXPECT_EQ(h.referee.status().phase, Phase::Ready);  // a failure does not stop the script
}

TEST(ScriptRunner, OldOrMissingMessagesAreUnknown) {
  Harness h(
      "expect role of blue 3 is attacker within 1s\nexpect not lost_ball of blue 4 within 1s\n"
      "expect role of blue 2 is not attacker within 1s\n");
  h.message(league::Team::Blue, 3, league::Role::Attacker, false, 1501);  // too old
  h.message(league::Team::Blue, 4, league::Role::Defender, true, 0);
  h.step(0, 0);
  h.step(0, 1000);
  h.step(0, 2000);
  h.step(0, 3000);
  ASSERT_EQ(h.runner.results().size(), 3u);
  EXPECT_EQ(h.runner.results()[0].text, "FAIL line 1: role of blue 3 is attacker not true within 1 s (was unknown)");
  EXPECT_EQ(h.runner.results()[1].text, "FAIL line 2: not lost_ball of blue 4 not true within 1 s (was true)");
  // blue 2 never sent a message: unknown, so even `is not` is false.
  EXPECT_EQ(h.runner.results()[2].text,
            "FAIL line 3: role of blue 2 is not attacker not true within 1 s (was unknown)");
}

// Issue 7's "a new attacker within 1 s when the attacker is penalised": the script penalises
// whoever attacks, and a penalised robot's last message no longer counts as play.
TEST(ScriptRunner, PenaliseTheAttackerPicksTheRobotAnnouncingIt) {
  Harness h(
      "play\npenalise blue attacker ball_holding\n"
      "expect \"a new attacker\" attackers of blue == 1 within 1s\n");
  h.message(league::Team::Blue, 2, league::Role::Supporter);
  h.message(league::Team::Blue, 3, league::Role::Attacker);
  h.step(0, 0);
  EXPECT_EQ(h.referee.status().players[0][2].penalty, league::Penalty::BallHolding);
  EXPECT_EQ(h.referee.status().players[0][1].penalty, league::Penalty::None);
  // Blue 3's last message still says attacker, but it is off the field: no attacker yet.
  EXPECT_FALSE(h.runner.finished());
  h.message(league::Team::Blue, 2, league::Role::Attacker);
  h.step(0, 500);
  EXPECT_TRUE(h.runner.finished());
  EXPECT_FALSE(h.runner.failed()) << h.runner.results().front().text;
}

TEST(ScriptRunner, PenaliseTheAttackerWithoutOneFailsAndPenalisesNobody) {
  Harness h("play\npenalise red attacker ball_holding\n");
  h.message(league::Team::Red, 2, league::Role::Defender);
  h.message(league::Team::Blue, 2, league::Role::Attacker);
  h.step(0, 0);
  EXPECT_TRUE(h.runner.failed());
  ASSERT_EQ(h.runner.results().size(), 1u);
  EXPECT_NE(h.runner.results()[0].text.find("no robot of red on the field announces the attacker role"),
            std::string::npos)
      << h.runner.results()[0].text;
  for (const auto& team : h.referee.status().players) {
    for (const auto& player : team) EXPECT_EQ(player.penalty, league::Penalty::None);
  }
}

TEST(ScriptRunner, APenalisedRobotHasNoRoleOnTheField) {
  Harness h("play\npenalise blue 4 ball_holding\nexpect role of blue 4 is defender within 1s\n");
  h.message(league::Team::Blue, 4, league::Role::Defender);
  h.step(0, 0);
  h.step(0, 1000);
  EXPECT_TRUE(h.runner.failed());
  EXPECT_EQ(robots_announcing(h.observation, 0, league::Role::Defender), 0);
  EXPECT_EQ(announced_attacker(h.observation, 0), 0);
}

TEST(ScriptRunner, RolesOfFreshMessages) {
  Harness h("expect role of blue 1 is goalie and defenders of red == 1 and lost_ball of red 2 within 1s\n");
  h.message(league::Team::Blue, 1, league::Role::Goalie, false, 1500);
  h.message(league::Team::Red, 2, league::Role::Defender, true);
  h.step(0, 0);
  EXPECT_TRUE(h.runner.finished());
  EXPECT_FALSE(h.runner.failed());
}

TEST(ScriptRunner, WaitUntilBlocks) {
  Harness h("play\nwait until seconds remaining <= 590\ngoal red\n");
  h.step(0, 0);
  EXPECT_EQ(h.referee.status().score[1], 0);
  WorldView view;
  for (uint64_t t = 0; t <= 11000; t += 500) {
    view.sim_time_ms = t;
    h.referee.update(view);
    h.step(h.referee.status().game_time_ms, t);
    if (h.referee.status().secs_remaining > 590) {
      EXPECT_EQ(h.referee.status().score[1], 0) << t;
    }
  }
  EXPECT_EQ(h.referee.status().score[1], 1);
  EXPECT_TRUE(h.runner.finished());
  EXPECT_FALSE(h.runner.failed());
  EXPECT_TRUE(h.runner.results().empty());
}

TEST(ScriptRunner, WaitUntilFailsAtItsDeadline) {
  Harness h("wait until state is playing within 2s\nready\n");
  h.step(0, 0);
  h.step(0, 1999);
  EXPECT_EQ(h.referee.status().phase, Phase::Initial);
  h.step(0, 2000);
  EXPECT_EQ(h.referee.status().phase, Phase::Ready);
  EXPECT_TRUE(h.runner.failed());
  ASSERT_EQ(h.runner.results().size(), 1u);
  EXPECT_EQ(h.runner.results()[0].text, "FAIL line 1: state is playing not true within 2 s (was initial)");
}

TEST(ScriptRunner, RefereeErrorBecomesAFail) {
  Harness h("# comment\nunpenalise blue 3\nready\n");
  h.step(0, 0);
  EXPECT_TRUE(h.runner.failed());
  EXPECT_TRUE(h.runner.finished());
  EXPECT_EQ(h.referee.status().phase, Phase::Ready);
  ASSERT_EQ(h.runner.results().size(), 1u);
  EXPECT_EQ(h.runner.results()[0].text, "FAIL line 2: unpenalise blue 3: blue 3 is not penalised");
}

TEST(ScriptRunner, FormationKickoffBallOutAndPlacement) {
  Harness h(
      "play\nformation red 2\nkickoff red\nball out by blue at 270 -95\nplace ball 0 0\n"
      "expect kickoff is red within 1s\nformation blue supporter_defender\n");
  h.step(0, 0);
  EXPECT_EQ(h.referee.status().formation[1], 2);
  EXPECT_EQ(h.referee.status().kick_off_team, 1);
  EXPECT_TRUE(h.runner.finished());
  EXPECT_FALSE(h.runner.failed());
  ASSERT_EQ(h.runner.results().size(), 1u);
  EXPECT_EQ(h.runner.results()[0].text, "PASS line 6 'kickoff is red' after 0 s");
  EXPECT_EQ(h.referee.status().formation[0], static_cast<uint8_t>(league::Formation::SupporterDefender));
}

// Thesis 7.2 and 7.3: the names of league/formations.hpp become its signal numbers.
TEST(ScriptRunner, FormationNamesAreTheLeagueTable) {
  for (const auto& entry : league::kFormationNames) {
    Harness h("play\nformation red 7\nformation red " + std::string(entry.name) + "\n");
    h.step(0, 0);
    EXPECT_FALSE(h.runner.failed()) << entry.name;
    EXPECT_EQ(h.referee.status().formation[1], static_cast<uint8_t>(entry.formation)) << entry.name;
  }
  EXPECT_EQ(league::formation_from_name("striker_defender"), league::Formation::StrikerDefender);
  EXPECT_EQ(league::formation_name(league::Formation::SupporterDefender), "supporter_defender");
  EXPECT_FALSE(league::formation_from_signal(9));
}

TEST(ScriptRunner, AliveIsATeamMessageWithinTheLastSecondAndAHalf) {
  Harness h("expect \"up\" alive of blue 2 within 5s\nexpect \"down\" not alive of blue 2 within 5s\n");
  h.step(0, 0);
  EXPECT_TRUE(h.runner.results().empty()) << "never heard is not alive";
  h.message(league::Team::Blue, 2, league::Role::None, false, 0);
  h.step(0, 100);
  ASSERT_EQ(h.runner.results().size(), 1u);
  EXPECT_EQ(h.runner.results()[0].text, "PASS line 1 'up' after 0.1 s");
  h.message(league::Team::Blue, 2, league::Role::None, false, kTeamMessageFreshMs);
  h.step(0, 200);
  EXPECT_EQ(h.runner.results().size(), 1u) << "a message 1.5 s old still counts";
  h.message(league::Team::Blue, 2, league::Role::None, false, kTeamMessageFreshMs + 1);
  h.step(0, 300);
  ASSERT_EQ(h.runner.results().size(), 2u);
  EXPECT_EQ(h.runner.results()[1].text, "PASS line 2 'down' after 0.2 s");
}

// The script runs in the controller on the simulator's clock: the restart of either must go
// out with the kill as one action, for the launcher to carry out: it can never act on the kill
// and miss the restart.
TEST(ScriptRunner, KillingTheControllerOrTheSimulatorTakesTheRestartWithIt) {
  Harness h("play\nkill controller\nafter 2s restart controller\ngoal blue\nkill sim\nrestart sim\n");
  h.step(0, 0);
  auto actions = h.runner.take_outside_actions();
  ASSERT_EQ(actions.size(), 1u);
  EXPECT_EQ(h.referee.status().score[0], 0) << "the step ends with the kill: nothing races with it";
  h.step(0, 10);
  for (auto& action : h.runner.take_outside_actions()) actions.push_back(std::move(action));
  ASSERT_EQ(actions.size(), 2u);
  EXPECT_EQ(actions[0].kind, OutsideAction::Kind::KillAndRestart);
  EXPECT_EQ(actions[0].text, "kill controller, then after 2s restart controller");
  EXPECT_EQ(actions[0].line, 2);
  ASSERT_TRUE(actions[0].target);
  EXPECT_EQ(actions[0].target->kind, script::ProcessTarget::Kind::Controller);
  EXPECT_EQ(actions[0].delay_ms, 2000u) << "the launcher counts the restart's `after` in wall time";
  EXPECT_EQ(actions[1].kind, OutsideAction::Kind::KillAndRestart);
  EXPECT_EQ(actions[1].text, "kill sim, then restart sim");
  EXPECT_EQ(actions[1].delay_ms, 0u);
  EXPECT_EQ(h.referee.status().score[0], 1);
  EXPECT_TRUE(h.runner.finished());
  EXPECT_FALSE(h.runner.failed());
  std::vector<int> lines;
  for (const auto& done : h.runner.take_done_lines()) lines.push_back(done.line);
  EXPECT_EQ(lines, (std::vector<int>{1, 2, 3, 4, 5, 6}));
}

TEST(ScriptRunner, AKillOfTheControllerWithoutItsRestartFailsAndKillsNothing) {
  Harness h("kill controller\ngoal blue\nkill sim\nat 0:05 restart sim\n");
  h.step(0, 0);
  EXPECT_TRUE(h.runner.failed());
  ASSERT_EQ(h.runner.results().size(), 2u);
  EXPECT_EQ(
      h.runner.results()[0].text.rfind("FAIL line 1: kill controller must be followed by 'restart controller'", 0), 0u)
      << h.runner.results()[0].text;
  EXPECT_EQ(h.runner.results()[1].text.rfind("FAIL line 3: kill sim must be followed by 'restart sim'", 0), 0u);
  EXPECT_TRUE(h.runner.take_outside_actions().empty());
}

// A controller killed mid-script and restarted: what ran is not run again, its results count.
TEST(ScriptRunner, ResumeSkipsTheLinesThatRanAndKeepsTheirResults) {
  const std::string text =
      "play\ngoal blue\nexpect \"one\" score blue == 1 within 1s\nexpect score red == 1 within 1s\n"
      "at 0:10 goal red\nexpect score is 1-1 within 1s\n";
  std::vector<DoneLine> done;
  {
    Harness first(text);
    first.step(0, 0);
    first.step(0, 1000);  // line 4 fails at its deadline
    done = first.runner.take_done_lines();
    EXPECT_TRUE(first.runner.take_done_lines().empty());
  }
  ASSERT_EQ(done.size(), 4u);
  EXPECT_EQ(done[1], (DoneLine{2, {}}));
  EXPECT_EQ(done[2], (DoneLine{3, {ScriptResult{Verdict::Pass, 3, "PASS line 3 'one' after 0 s"}}}));
  EXPECT_EQ(done[3].results.size(), 1u);

  Harness second(text);
  ASSERT_EQ(second.referee.set_phase(Phase::Playing), std::nullopt);
  ASSERT_EQ(second.referee.goal(0), std::nullopt);  // what the journal's snapshot holds
  second.runner.resume(done);
  EXPECT_TRUE(second.runner.failed()) << "the FAIL of line 4 is kept";
  EXPECT_TRUE(second.runner.take_new_results().empty()) << "announced before the restart";
  second.step(0, 5000);
  EXPECT_EQ(second.referee.status().score[0], 1) << "goal blue ran once";
  EXPECT_TRUE(second.runner.take_done_lines().empty());
  second.step(10000, 6000);
  EXPECT_EQ(second.referee.status().score[1], 1);
  EXPECT_TRUE(second.runner.finished());
  ASSERT_EQ(second.runner.results().size(), 3u);
  EXPECT_EQ(second.runner.results()[2].text, "PASS line 6 'score is 1-1' after 0 s");
}

// The console: one runner whose script grows a line at a time.
TEST(ScriptRunner, AppendedCommandsRunAtTheNextStep) {
  Harness h("");
  h.step(0, 0);
  EXPECT_TRUE(h.runner.finished());
  h.runner.append(std::get<script::TimedCommand>(script::parse_timed_command("play")));
  h.runner.append(std::get<script::TimedCommand>(script::parse_timed_command("goal red")));
  h.step(0, 100);
  EXPECT_EQ(h.referee.status().score[1], 1);
  EXPECT_TRUE(h.runner.finished());
  EXPECT_EQ(h.runner.take_done_lines().size(), 2u);
}

TEST(ScriptRunner, AtFollowsTheGameTimeNotTheSimulatorTime) {
  Harness h("at 0:30 goal blue\n");
  h.step(29999, 100000);
  EXPECT_EQ(h.referee.status().score[0], 0);
  h.step(30000, 100010);
  EXPECT_EQ(h.referee.status().score[0], 1);
}

TEST(ScriptRunner, OutsideActionsAreReported) {
  Harness h("net loss 0.3 team blue\nkill blue 2\nafter 1s restart blue 2\nstall sim 1s\nnet heal\n");
  h.step(0, 0);
  auto actions = h.runner.take_outside_actions();
  ASSERT_EQ(actions.size(), 2u);
  EXPECT_EQ(actions[0].kind, OutsideAction::Kind::Net);
  EXPECT_EQ(actions[0].line, 1);
  EXPECT_EQ(actions[0].text,
            script::to_string(
                std::get<script::Script>(script::parse_script("net loss 0.3 team blue", "")).commands[0].command));
  ASSERT_TRUE(actions[0].net);
  EXPECT_TRUE(std::holds_alternative<script::NetLoss>(*actions[0].net)) << "the net command itself, typed";
  EXPECT_EQ(actions[1].kind, OutsideAction::Kind::Kill);
  EXPECT_EQ(actions[1].text, "kill blue 2");
  ASSERT_TRUE(actions[1].target);
  EXPECT_EQ(actions[1].target->kind, script::ProcessTarget::Kind::Robot);
  EXPECT_EQ(actions[1].target->robot.team, league::Team::Blue);
  EXPECT_EQ(actions[1].target->robot.player, 2);
  EXPECT_TRUE(h.runner.take_outside_actions().empty());
  h.step(0, 1000);
  actions = h.runner.take_outside_actions();
  ASSERT_EQ(actions.size(), 3u);
  EXPECT_EQ(actions[0].kind, OutsideAction::Kind::Restart);
  EXPECT_EQ(actions[1].kind, OutsideAction::Kind::Stall);
  EXPECT_EQ(actions[1].delay_ms, 1000u) << "how long the simulator stops";
  EXPECT_EQ(actions[2].kind, OutsideAction::Kind::Net);
  EXPECT_EQ(actions[2].text, "net heal");
  EXPECT_STREQ(outside_action_kind_name(actions[1].kind), "stall");
  EXPECT_TRUE(h.runner.finished());
  EXPECT_FALSE(h.runner.failed());
}

TEST(ScriptRunner, MeasureComputesTheFraction) {
  Harness h(
      "measure \"one attacker\" attackers of blue == 1 for 10s min 0.5\n"
      "measure \"low\" attackers of blue == 1 for 10s min 0.9\n"
      "measure \"plain\" attackers of blue == 1 for 1s\n");
  // Held for 0-3 s and 6-10 s: 7 of 10 s.
  for (uint64_t t = 0; t <= 10000; t += 100) {
    const bool one = t < 3000 || t >= 6000;
    h.message(league::Team::Blue, 2, one ? league::Role::Attacker : league::Role::Supporter);
    h.step(0, t);
  }
  ASSERT_EQ(h.runner.results().size(), 1u);
  EXPECT_EQ(h.runner.results()[0].text, "PASS line 1 'one attacker' held 0.700 of 10 s (min 0.500)");
  // The second measure: held all the time but the first 2 s.
  for (uint64_t t = 10000; t <= 20000; t += 100) {
    h.message(league::Team::Blue, 2, t < 12000 ? league::Role::Supporter : league::Role::Attacker);
    h.step(0, t);
  }
  ASSERT_EQ(h.runner.results().size(), 2u);
  EXPECT_EQ(h.runner.results()[1].text, "FAIL line 2 'low' held 0.800 of 10 s (min 0.900)");
  EXPECT_TRUE(h.runner.failed());
  h.step(0, 20500);
  h.step(0, 21000);
  ASSERT_EQ(h.runner.results().size(), 3u);
  EXPECT_EQ(h.runner.results()[2].text, "MEASURE line 3 'plain' held 1.000 of 1 s");
  EXPECT_EQ(h.runner.results()[2].verdict, Verdict::Measure);
  EXPECT_TRUE(h.runner.finished());
}

// Issue 8c: "the restarted agent has the game state at once": each robot announces the phase
// it last heard from the controller.
TEST(ScriptRunner, TheStateOfARobotIsWhatItLastHeard) {
  Harness h("expect \"heard\" state of blue 2 is playing within 2s\nready\n");
  TeamMessageView view{league::Role::Attacker, false, false, 0, 0};
  h.observation.team_messages[1] = view;  // blue 2, never heard the controller
  h.step(0, 0);
  EXPECT_FALSE(h.runner.finished()) << "a robot that heard nothing has no state";
  view.game_state = Phase::Set;
  h.observation.team_messages[1] = view;
  h.step(0, 500);
  EXPECT_FALSE(h.runner.finished());
  view.game_state = Phase::Playing;
  h.observation.team_messages[1] = view;
  h.step(0, 1000);
  EXPECT_TRUE(h.runner.finished());
  EXPECT_FALSE(h.runner.failed());
  EXPECT_EQ(h.referee.status().phase, Phase::Ready);
  ASSERT_EQ(h.runner.results().size(), 1u);
  EXPECT_EQ(h.runner.results()[0].text, "PASS line 1 'heard' after 1 s");
}

TEST(ScriptRunner, WirelessDownAndMissingAreWhatTheRobotAnnounces) {
  Harness h(
      "expect \"down\" wireless_down of blue 2 within 2s\n"
      "expect \"misses 3\" missing of blue 2 is blue 3 within 2s\n"
      "expect \"back\" not wireless_down of blue 2 and missing of blue 2 is none within 2s\n");
  h.message(league::Team::Blue, 2, league::Role::Attacker, false, 0, false, 0);
  h.step(0, 0);
  EXPECT_TRUE(h.runner.results().empty());
  h.message(league::Team::Blue, 2, league::Role::Attacker, false, 0, true, 0b0100);  // player 3's bit
  h.step(100, 100);
  h.step(200, 200);
  ASSERT_GE(h.runner.results().size(), 2u);
  EXPECT_EQ(h.runner.results()[0].text.rfind("PASS", 0), 0u) << h.runner.results()[0].text;
  EXPECT_EQ(h.runner.results()[1].text.rfind("PASS", 0), 0u) << h.runner.results()[1].text;
  h.message(league::Team::Blue, 2, league::Role::Supporter, false, 0, false, 0);
  h.step(300, 300);
  ASSERT_EQ(h.runner.results().size(), 3u);
  EXPECT_EQ(h.runner.results()[2].text.rfind("PASS", 0), 0u) << h.runner.results()[2].text;
  EXPECT_FALSE(h.runner.failed());
}

TEST(ScriptRunner, TakeNewResultsHandsOutEachOnce) {
  Harness h("expect state is initial within 1s\nready\nexpect state is ready within 1s\n");
  h.step(0, 0);
  EXPECT_EQ(h.runner.take_new_results().size(), 2u);
  EXPECT_TRUE(h.runner.take_new_results().empty());
  EXPECT_EQ(h.runner.results().size(), 2u);
}

}  // namespace
}  // namespace fourlegs::game_controller
