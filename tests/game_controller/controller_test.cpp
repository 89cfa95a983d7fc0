// The game controller's orchestration (controller.hpp) without DDS: ground truth and console
// lines in, typed events, simulator requests, net plans and launcher requests out; the journal
// on a real file.

#include <fourlegs/game_controller/controller.hpp>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <tuple>
#include <variant>

#include <signal.h>
#include <sys/resource.h>

namespace fourlegs::game_controller {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

LoadedScript script_of(const std::string& text) {
  auto parsed = script::parse_script(text, "test.gcs");
  if (auto* errors = std::get_if<std::vector<script::ParseError>>(&parsed)) {
    ADD_FAILURE() << errors->front().to_string();
    return {};
  }
  return LoadedScript{std::get<script::Script>(std::move(parsed)), "0badf00d"};
}

ControllerOptions manual_options() {
  ControllerOptions options;
  options.rules.auto_advance = false;
  options.rules.ready_limit_s = 0;
  options.seed = 7;
  return options;
}

// One loop turn with a world frame at `sim_ms` (raw simulator time) and the wall clock at
// `wall_ms` after a fixed origin.
ControllerInput frame(uint64_t sim_ms, uint64_t wall_ms = 0) {
  ControllerInput input;
  WorldView world;
  world.sim_time_ms = sim_ms;
  input.world = world;
  input.now = Clock::time_point{} + std::chrono::hours(1) + std::chrono::milliseconds(wall_ms);
  return input;
}

std::vector<const ControllerEvent*> events_of(const ControllerOutput& out, EventKind kind) {
  std::vector<const ControllerEvent*> found;
  for (const auto& event : out.events) {
    if (event.kind == kind) found.push_back(&event);
  }
  return found;
}

// A journal in a fresh folder of its own, removed when the test ends.
class TempJournal {
 public:
  std::string path() const { return (dir_.path() / "game.journal").string(); }

 private:
  testing::TempDir dir_{"fourlegs-controller"};
};

// Writes a script file into dir and returns its path.
std::string write_script(const testing::TempDir& dir, const std::string& text) {
  const fs::path path = dir.path() / "script.gcs";
  std::ofstream(path) << text;
  return path.string();
}

TEST(Controller, AScriptedGoalIsADecisionAndTheExpectIsATypedResult) {
  ControllerOptions options = manual_options();
  options.script = script_of("play\ngoal blue\nexpect \"one goal\" score is 1-0 within 1s\n");
  Controller controller(std::move(options));
  const ControllerOutput out = controller.step(frame(0));
  EXPECT_TRUE(out.state_changed);
  EXPECT_TRUE(out.status_changed);
  ASSERT_EQ(events_of(out, EventKind::Goal).size(), 1u);
  EXPECT_EQ(events_of(out, EventKind::Goal)[0]->team, league::Team::Blue);
  const auto results = events_of(out, EventKind::Script);
  ASSERT_GE(results.size(), 1u);
  ASSERT_TRUE(results[0]->result);
  EXPECT_EQ(results[0]->result->verdict, Verdict::Pass);
  EXPECT_EQ(results[0]->result->line, 3);
  EXPECT_EQ(results[0]->line, 3);
  EXPECT_EQ(results[0]->reason, "PASS line 3 'one goal' after 0 s");
  EXPECT_EQ(controller.status().score[0], 1);
  const auto status = controller.status_json();
  EXPECT_EQ(status["script"]["finished"], true);
  EXPECT_EQ(status["script"]["failed"], false);
  ASSERT_EQ(status["script"]["results"].size(), 1u);
  EXPECT_EQ(status["script"]["results"][0]["verdict"], "pass");
  EXPECT_EQ(status["script"]["results"][0]["line"], 3);
}

TEST(Controller, TheScriptWaitsForTheFirstWorldFrame) {
  ControllerOptions options = manual_options();
  options.script = script_of("play\n");
  Controller controller(std::move(options));
  ControllerInput no_world;
  EXPECT_TRUE(controller.step(no_world).events.empty());
  EXPECT_EQ(controller.status().phase, Phase::Initial);
  controller.step(frame(0));
  EXPECT_EQ(controller.status().phase, Phase::Playing);
}

TEST(Controller, KillRestartAndStallAreTypedRequestsForTheLauncher) {
  ControllerOptions options = manual_options();
  options.script = script_of("kill blue 2\nrestart blue 2\nstall sim 2s\nkill sim\nafter 3s restart sim\n");
  Controller controller(std::move(options));
  const ControllerOutput out = controller.step(frame(0));
  const auto kills = events_of(out, EventKind::RobotKill);
  const auto restarts = events_of(out, EventKind::RobotRestart);
  const auto stalls = events_of(out, EventKind::SimStall);
  ASSERT_EQ(kills.size(), 2u);
  ASSERT_EQ(restarts.size(), 1u) << "the simulator's restart goes with its kill";
  ASSERT_EQ(stalls.size(), 1u);
  ASSERT_TRUE(kills[0]->process);
  EXPECT_EQ(kills[0]->process->kind, ProcessRequest::Kind::Kill);
  EXPECT_EQ(kills[0]->process->target.kind, script::ProcessTarget::Kind::Robot);
  EXPECT_EQ(kills[0]->process->target.robot, (script::RobotId{league::Team::Blue, 2}));
  EXPECT_EQ(kills[0]->team, league::Team::Blue);
  EXPECT_EQ(kills[0]->player, 2);
  EXPECT_EQ(kills[0]->line, 1);
  EXPECT_EQ(kills[0]->reason, "kill blue 2");
  ASSERT_TRUE(stalls[0]->process);
  EXPECT_EQ(stalls[0]->process->kind, ProcessRequest::Kind::Stall);
  EXPECT_EQ(stalls[0]->process->delay_ms, 2000u);
  ASSERT_TRUE(kills[1]->process);
  EXPECT_EQ(kills[1]->process->kind, ProcessRequest::Kind::KillAndRestart);
  EXPECT_EQ(kills[1]->process->target.kind, script::ProcessTarget::Kind::Simulator);
  EXPECT_EQ(kills[1]->process->delay_ms, 3000u) << "the launcher counts `after` in wall time";
  EXPECT_EQ(kills[1]->reason, "kill sim, then after 3s restart sim");
  EXPECT_EQ(kills[1]->line, 4);
}

// Lock-step: a robot's kill takes it out of the frame exchange in the same answer, a restart
// takes the old process out and lets the new one join (docs/determinism.md).
TEST(Controller, ARobotsKillAndRestartAlsoTellTheSimulatorAtTheirFrame) {
  ControllerOptions options = manual_options();
  options.script = script_of("kill blue 2\nrestart red 3\n");
  Controller controller(std::move(options));
  const ControllerOutput out = controller.step(frame(0));
  std::vector<std::tuple<SimRequest::Kind, int, int>> requests;
  for (const auto& request : out.sim_requests) requests.emplace_back(request.kind, request.team, request.player);
  EXPECT_EQ(requests,
            (std::vector<std::tuple<SimRequest::Kind, int, int>>{
                {SimRequest::RobotLeaves, 0, 2}, {SimRequest::RobotLeaves, 1, 3}, {SimRequest::RobotJoins, 1, 3}}));
}

// A robot the simulator went on without, unasked, is journaled with its frame; one a scripted kill
// took out is not, until it answers again.
TEST(Controller, AFrozenRobotIsJournaledWithItsFrameAndAKilledOneIsNot) {
  TempJournal journal;
  ControllerOptions options = manual_options();
  options.journal_path = journal.path();
  options.script = script_of("kill blue 2\n");
  Controller controller(std::move(options));
  controller.step(frame(0));
  ControllerInput next = frame(33);
  next.dropouts = FrameDropouts{.frame = 41, .answered = 0b1001, .robots = {1, 2}, .controller = false};
  controller.step(next);
  ControllerInput late = frame(66);
  late.dropouts = FrameDropouts{.frame = 42, .answered = 0b1001, .robots = {}, .controller = true};
  controller.step(late);
  controller.finish();
  std::ifstream in(journal.path());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("blue 3 did not answer frame 41 within the frame timeout"), std::string::npos) << text;
  EXPECT_EQ(text.find("blue 2 did not answer"), std::string::npos) << "killed by the script, not frozen";
  EXPECT_NE(text.find("the controller's answer to frame 42 came after the frame timeout"), std::string::npos);
  EXPECT_EQ(controller.status_json()["freezes"], 2);
}

TEST(Controller, ANetCommandPublishesThePlanAndANetworkFaultEvent) {
  ControllerOptions options = manual_options();
  options.first_net_revision = 40;
  options.script = script_of("net loss 0.5 team blue\nnet heal\n");
  Controller controller(std::move(options));
  const ControllerOutput out = controller.step(frame(0));
  ASSERT_EQ(out.net_faults.size(), 2u) << "every plan goes out, each with its own revision";
  EXPECT_GT(out.net_faults[0].revision(), 40u);
  EXPECT_GT(out.net_faults[1].revision(), out.net_faults[0].revision());
  EXPECT_EQ(out.net_faults[0].seed(), 7u);
  EXPECT_FALSE(out.net_faults[0].links().empty());
  EXPECT_TRUE(out.net_faults[1].links().empty()) << "healed";
  const auto faults = events_of(out, EventKind::NetworkFault);
  ASSERT_EQ(faults.size(), 2u);
  EXPECT_EQ(faults[0]->reason.rfind("net: net loss 0.5", 0), 0u) << faults[0]->reason;
  EXPECT_EQ(faults[0]->line, 1);
  EXPECT_EQ(faults[1]->reason, "net: net heal");
  EXPECT_EQ(controller.status_json()["net_faults"]["links"], 0);
}

TEST(Controller, ConsoleLinesRunAtOnceAndABadLineIsReportedWithItsPlace) {
  ControllerOptions options = manual_options();
  options.console = true;
  Controller controller(std::move(options));
  ControllerInput input = frame(0);
  input.console_lines = {
      {"play"}, {"# a comment"}, {"goal purple"}, {"goal red"}, {"expect score is 0-1 within 1s"}, {"", 5000, 1234}};
  const ControllerOutput out = controller.step(input);
  EXPECT_EQ(controller.status().score[1], 1);
  ASSERT_EQ(out.console_errors.size(), 2u);
  EXPECT_EQ(out.console_errors[0].rfind("console:3:6:", 0), 0u) << out.console_errors[0];
  // A line the reader did not keep (too long for a command) is an error, and nothing of it runs.
  EXPECT_EQ(out.console_errors[1].rfind("console:6:1: the line has 5000 characters, more than a console line may have "
                                        "(1234): none of it runs",
                                        0),
            0u)
      << out.console_errors[1];
  ASSERT_EQ(out.console_answers.size(), 1u);
  EXPECT_EQ(out.console_answers[0].rfind("console: PASS line 5", 0), 0u) << out.console_answers[0];
  const auto console_events = events_of(out, EventKind::Console);
  ASSERT_EQ(console_events.size(), 3u);
  EXPECT_FALSE(console_events[0]->result) << "a parse error is no result";
  EXPECT_EQ(console_events[0]->line, 3);
  EXPECT_FALSE(console_events[1]->result);
  EXPECT_EQ(console_events[1]->line, 6);
  ASSERT_TRUE(console_events[2]->result);
  EXPECT_EQ(console_events[2]->result->verdict, Verdict::Pass);
  const auto status = controller.status_json();
  EXPECT_EQ(status["console"]["lines"], 6);
  EXPECT_EQ(status["console"]["commands"], 3);
  EXPECT_EQ(status["console"]["errors"], 2);
  EXPECT_EQ(status["console"]["end_of_input"], false);
  ControllerInput ended = frame(100);
  ended.console_ended = true;
  EXPECT_TRUE(controller.step(ended).status_changed);
  EXPECT_EQ(controller.status_json()["console"]["end_of_input"], true);
}

TEST(Controller, ARestartedSimulatorsClockGoesOnFromWhereItWas) {
  ControllerOptions options = manual_options();
  options.script = script_of("play\nafter 10s goal blue\n");
  Controller controller(std::move(options));
  controller.step(frame(0));
  controller.step(frame(6000));
  controller.step(frame(100));   // the simulator restarted: its clock is near 0 again
  controller.step(frame(3000));  // 6000 + 33 + 2900 ms after the start
  EXPECT_EQ(controller.status().score[0], 0);
  controller.step(frame(4100));  // 10033 ms after the start
  EXPECT_EQ(controller.status().score[0], 1) << "the script counted on across the restart";
}

TEST(Controller, TeamMessagesFeedTheScriptsConditionsWithTheirAge) {
  ControllerOptions options = manual_options();
  options.script = script_of("expect \"one attacker\" attackers of blue == 1 within 5s\n");
  Controller controller(std::move(options));
  ControllerInput input = frame(0);
  HeardTeamMessage message;
  message.slot = league::slot_of(league::Team::Blue, 3);
  message.view.role = league::Role::Attacker;
  input.team_messages.push_back(message);
  HeardTeamMessage bad = message;
  bad.slot = 99;  // names no robot: ignored
  input.team_messages.push_back(bad);
  const auto out = controller.step(input);
  const auto results = events_of(out, EventKind::Script);
  ASSERT_FALSE(results.empty());
  ASSERT_TRUE(results[0]->result);
  EXPECT_EQ(results[0]->result->verdict, Verdict::Pass);
}

TEST(Controller, AnOldTeamMessageIsNotFresh) {
  ControllerOptions options = manual_options();
  options.script = script_of("wait until alive of blue 3 within 10s\nexpect not alive of blue 3 within 5s\n");
  Controller controller(std::move(options));
  ControllerInput input = frame(0);
  HeardTeamMessage message;
  message.slot = league::slot_of(league::Team::Blue, 3);
  input.team_messages.push_back(message);
  controller.step(frame(0));
  controller.step(input);  // heard at simulator time 0
  EXPECT_FALSE(controller.status_json()["script"]["finished"]);
  controller.step(frame(2000));  // 2 s later it is no longer alive
  EXPECT_EQ(controller.status_json()["script"]["finished"], true);
  EXPECT_EQ(controller.status_json()["script"]["failed"], false) << controller.status_json().dump();
}

TEST(Controller, KillingItselfWaitsForTheLauncherBeforeGoingOn) {
  ControllerOptions options = manual_options();
  options.script = script_of("play\nkill controller\nrestart controller\ngoal blue\n");
  Controller controller(std::move(options));
  const auto out = controller.step(frame(0, 0));
  ASSERT_EQ(events_of(out, EventKind::RobotKill).size(), 1u);
  controller.step(frame(100, 1000));
  EXPECT_EQ(controller.status().score[0], 0) << "waiting for the kill -9";
  controller.step(frame(200, 6000));
  EXPECT_EQ(controller.status().score[0], 1) << "nobody killed it: the script goes on";
}

// A journal that stops taking writes (here a file size limit, as a full disk would) is counted,
// and the status names the journal and the last error, for the launcher to fail the match with.
// In a child process of its own: the limit would hold for every file of the test.
[[noreturn]] void play_with_a_journal_that_fills_up(const std::string& path) {
  ControllerOptions options = manual_options();
  options.journal_path = path;
  options.script = script_of("play\n");
  Controller controller(std::move(options));
  ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead
  const rlimit limit{std::filesystem::file_size(path), RLIM_INFINITY};
  ::setrlimit(RLIMIT_FSIZE, &limit);
  for (uint64_t t = 0; t < 5000; t += 100) controller.step(frame(t));
  const auto status = controller.status_json();
  const bool named = status["journal_failures"].get<int>() > 0 && status["journal_path"] == path &&
                     status["journal_last_error"].get<std::string>().find("cannot append") != std::string::npos;
  std::_Exit(named ? 0 : 1);
}

TEST(Controller, AJournalThatCannotBeWrittenIsNamedInTheStatus) {
  TempJournal journal;
  EXPECT_EXIT(play_with_a_journal_that_fills_up(journal.path()), ::testing::ExitedWithCode(0), "");
}

TEST(Controller, ARestartedControllerResumesTheGameAndTheScriptFromItsJournal) {
  TempJournal journal;
  const std::string text = "play\ngoal blue\nexpect \"one\" score is 1-0 within 1s\nafter 1s goal red\n";
  {
    ControllerOptions options = manual_options();
    options.journal_path = journal.path();
    options.script = script_of(text);
    Controller controller(std::move(options));
    const auto first = controller.step(frame(0));
    EXPECT_TRUE(events_of(first, EventKind::Journal).empty()) << "a new journal resumes nothing";
    controller.step(frame(100));
    controller.finish();
  }
  ControllerOptions options = manual_options();
  options.journal_path = journal.path();
  options.script = script_of(text);
  Controller restarted(std::move(options));
  EXPECT_EQ(restarted.status().score[0], 1);
  EXPECT_EQ(restarted.status().phase, Phase::Ready) << "after the goal, READY for the kick-off";
  const auto out = restarted.step(frame(5000));
  const auto journal_events = events_of(out, EventKind::Journal);
  ASSERT_EQ(journal_events.size(), 1u);
  EXPECT_EQ(journal_events[0]->reason, "resumed from the journal");
  EXPECT_TRUE(events_of(out, EventKind::Goal).empty()) << "the goal of line 2 is not scored again";
  const auto status = restarted.status_json();
  EXPECT_EQ(status["resumed_from_journal"], true);
  EXPECT_EQ(status["script"]["lines_resumed_from_journal"], 3);
  ASSERT_EQ(status["script"]["results"].size(), 1u) << "the resumed line's result counts";
  EXPECT_EQ(status["script"]["results"][0]["text"], "PASS line 3 'one' after 0 s");
  restarted.step(frame(6100));
  EXPECT_EQ(restarted.status().score[1], 1) << "line 4 runs after the restart";
}

// results.json's controller over a match whose controller was restarted: each instance measured
// only its own part, and the totals are the whole match.
TEST(Controller, TheStatusesOfEveryInstanceAddUp) {
  const auto first = nlohmann::json::parse(R"({
    "decisions": 7, "freezes": 1, "journal_failures": 0, "journal_damage": "",
    "team_statistics": {"playing_ms": 3000,
      "blue": {"attackers_ms": {"zero": 0, "one": 3000, "two_or_more": 0}, "penalties": {"pushing": 1},
               "kick_off_positions": {"robots": 8, "placed": 1, "in_place_fraction": 0.875}},
      "red": {"attackers_ms": {"zero": 3000, "one": 0, "two_or_more": 0}, "penalties": {}}},
    "stalls": {"longest_still_ball_s": 12.5, "stalls_over_10s": 1, "radius_cm": 20, "report_s": 10,
               "stalls": [{"start_s": 1.0}]},
    "console": {"lines": 2, "commands": 1, "errors": 1}})");
  const auto second = nlohmann::json::parse(R"({
    "decisions": 5, "freezes": 0, "journal_failures": 2, "journal_damage": "line 9: checksum mismatch",
    "team_statistics": {"playing_ms": 1000,
      "blue": {"attackers_ms": {"zero": 0, "one": 0, "two_or_more": 1000}, "penalties": {"pushing": 2, "goalie": 1},
               "kick_off_positions": {"robots": 4, "placed": 2, "in_place_fraction": 0.5}},
      "red": {"attackers_ms": {"zero": 0, "one": 1000, "two_or_more": 0}, "penalties": {}}},
    "stalls": {"longest_still_ball_s": 3.0, "stalls_over_10s": 0, "stalls": []}})");
  const auto merged = merge_controller_statuses({first, nlohmann::json(), second});
  EXPECT_EQ(merged["instances"], 2) << "a status that is not an object is skipped";
  EXPECT_EQ(merged["decisions"], 12);
  EXPECT_EQ(merged["freezes"], 1);
  EXPECT_EQ(merged["journal_failures"], 2);
  EXPECT_EQ(merged["journal_damage"], nlohmann::json::array({"line 9: checksum mismatch"}));
  const auto& statistics = merged["team_statistics"];
  EXPECT_EQ(statistics["playing_ms"], 4000);
  EXPECT_EQ(statistics["blue"]["attackers_ms"]["one"], 3000);
  EXPECT_EQ(statistics["blue"]["attackers_ms"]["two_or_more"], 1000);
  EXPECT_DOUBLE_EQ(statistics["blue"]["exactly_one_attacker_fraction"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(statistics["red"]["exactly_one_attacker_fraction"].get<double>(), 0.25);
  EXPECT_EQ(statistics["blue"]["penalties"]["pushing"], 3);
  EXPECT_EQ(statistics["blue"]["penalties"]["goalie"], 1);
  EXPECT_EQ(statistics["blue"]["kick_off_positions"]["robots"], 12);
  EXPECT_EQ(statistics["blue"]["kick_off_positions"]["placed"], 3);
  EXPECT_DOUBLE_EQ(statistics["blue"]["kick_off_positions"]["in_place_fraction"].get<double>(), 0.75);
  EXPECT_EQ(statistics["red"]["kick_off_positions"]["robots"], 0) << "an instance without the count adds nothing";
  EXPECT_DOUBLE_EQ(merged["stalls"]["longest_still_ball_s"].get<double>(), 12.5);
  EXPECT_EQ(merged["stalls"]["stalls_over_10s"], 1);
  EXPECT_EQ(merged["stalls"]["radius_cm"], 20);
  EXPECT_EQ(merged["console"]["lines"], 2);
  EXPECT_EQ(merged["console"]["errors"], 1);
}

// Real time: world frames every 33 ms from `from_ms` to `to_ms` (simulator time = wall time).
std::vector<ControllerOutput> frames_from(Controller& controller, uint64_t from_ms, uint64_t to_ms) {
  std::vector<ControllerOutput> outs;
  for (uint64_t t = from_ms; t <= to_ms; t += 33) outs.push_back(controller.step(frame(t, t)));
  return outs;
}

ControllerOptions realtime_options(const std::string& script) {
  ControllerOptions options = manual_options();
  options.realtime = true;
  options.script = script_of(script);
  return options;
}

// A referee that sees no world frames for 45 s (a lossy link, a stopped controller) counts none
// of that time: it holds the game clock, says so, and goes on.
TEST(Controller, InRealTimeABlindRefereeHoldsTheGameClock) {
  Controller controller(realtime_options("play\n"));
  frames_from(controller, 0, 2000);
  const uint64_t before = controller.status().game_time_ms;
  const auto out = controller.step(frame(47000, 47000));
  EXPECT_TRUE(out.status_changed);
  EXPECT_LE(controller.status().game_time_ms - before, 34u) << "one frame, not the 45 s it did not see";
  frames_from(controller, 47033, 48000);
  EXPECT_NEAR(static_cast<double>(controller.status().game_time_ms), 3000.0, 70.0);
  const auto status = controller.status_json();
  EXPECT_EQ(status["blind"]["periods"], 1);
  EXPECT_NEAR(status["blind"]["held_ms"].get<double>(), 47000.0 - 1980.0 - 33.0, 1.0);  // the last frame seen: 1980
  EXPECT_EQ(status["blind"]["now_ms"], 0);

  // In lock-step every frame comes, however late: time is counted frame by frame, never held.
  Controller lockstep([] {
    ControllerOptions options = manual_options();
    options.script = script_of("play\n");
    return options;
  }());
  lockstep.step(frame(0, 0));
  lockstep.step(frame(2000, 47000));
  EXPECT_EQ(lockstep.status().game_time_ms, 2000u);
  EXPECT_EQ(lockstep.status_json()["blind"]["periods"], 0);
}

// The heal of a scripted total loss runs on time although the loss cut the referee off from the
// simulator's clock: while blind, the script's clock is the wall clock.
TEST(Controller, InRealTimeAScriptedHealRunsWhileTheRefereeIsBlind) {
  Controller controller(realtime_options("play\nnet loss 1\nafter 3s net heal\n"));
  std::vector<NetFaults> plans;
  for (auto& out : frames_from(controller, 0, 500)) {
    for (auto& plan : out.net_faults) plans.push_back(plan);
  }
  ASSERT_EQ(plans.size(), 1u) << "the loss";
  // No world frames from here on; the controller still steps (the process loop) on its clock.
  for (uint64_t wall = 600; wall <= 4500; wall += 100) {
    ControllerInput blind;
    blind.now = Clock::time_point{} + std::chrono::hours(1) + std::chrono::milliseconds(wall);
    for (auto& plan : controller.step(blind).net_faults) plans.push_back(plan);
  }
  ASSERT_EQ(plans.size(), 2u) << "the heal ran without a world frame";
  EXPECT_TRUE(plans[1].links().empty()) << "net heal clears every fault";
  EXPECT_GT(controller.status_json()["blind"]["now_ms"].get<int>(), 3000);
}

// A measure over a stretch the referee did not see gives no figure, and with a minimum it fails.
TEST(Controller, AMeasureOverABlindStretchReportsNoFigure) {
  Controller controller(
      realtime_options("play\nmeasure \"calm\" score is 0-0 for 3s\nmeasure \"judged\" score is 0-0 for 3s min 0.5\n"
                       "measure \"seen\" score is 0-0 for 1s\n"));
  frames_from(controller, 0, 1000);
  controller.step(frame(2500, 2500));  // 1.5 s blind inside the first measure
  frames_from(controller, 2533, 4200);
  controller.step(frame(6000, 6000));  // blind inside the second
  frames_from(controller, 6033, 9000);
  const auto results = controller.status_json()["script"]["results"];
  ASSERT_EQ(results.size(), 3u) << results.dump();
  EXPECT_EQ(results[0]["verdict"], "measure");
  EXPECT_NE(results[0]["text"].get<std::string>().find("no figure, the referee was blind"), std::string::npos)
      << results[0]["text"];
  EXPECT_EQ(results[1]["verdict"], "fail") << "a minimum cannot be judged on what was not seen";
  EXPECT_EQ(results[2]["text"], "MEASURE line 4 'seen' held 1.000 of 1 s");
}

// After `kill sim` and its restart the script waits for the new simulator, which the controller
// asks to put the ball and the robots back where the old one's last frame had them; the next
// line runs on the world put back, not on the one from before the kill.
TEST(Controller, ARestartedSimulatorGetsItsWorldBackBeforeTheScriptGoesOn) {
  ControllerOptions options = manual_options();
  options.script = script_of("play\nkill sim\nafter 1s restart sim\ngoal blue\n");
  Controller controller(std::move(options));
  auto world_at = [](uint64_t sim_ms, uint64_t wall_ms, double ball_x) {
    ControllerInput input = frame(sim_ms, wall_ms);
    input.world->ball_cm = {ball_x, 50.0};
    input.world->robots[0] = {true, {10.0, 20.0, 30.0}};  // blue 1
    return input;
  };
  const auto first = controller.step(world_at(5000, 0, 100.0));
  ASSERT_EQ(events_of(first, EventKind::RobotKill).size(), 1u);
  controller.step(world_at(5033, 100, 100.0));
  EXPECT_EQ(controller.status().score[0], 0) << "the script waits for the new simulator";
  const auto fresh = controller.step(world_at(0, 2000, 0.0));  // the new simulator, at kick-off
  std::vector<std::tuple<SimRequest::Kind, int, int>> requests;
  for (const auto& request : fresh.sim_requests) requests.emplace_back(request.kind, request.team, request.player);
  EXPECT_EQ(requests, (std::vector<std::tuple<SimRequest::Kind, int, int>>{{SimRequest::PlaceBall, -1, 0},
                                                                           {SimRequest::PlaceRobot, 0, 1}}));
  ASSERT_EQ(fresh.sim_requests.size(), 2u);
  EXPECT_EQ(fresh.sim_requests[0].place.x_cm, 100.0) << "where the old world's ball was";
  EXPECT_EQ(fresh.sim_requests[1].place, (league::Pose{10.0, 20.0, 30.0}));
  EXPECT_EQ(controller.status().score[0], 0) << "the frame that shows the world put back is the next one";
  controller.step(world_at(33, 2033, 100.0));
  EXPECT_EQ(controller.status().score[0], 1) << "the script goes on with the new simulator's world";
}

TEST(Controller, LoadScriptNamesEveryErrorWithItsPlace) {
  const testing::TempDir dir("fourlegs-script");
  auto loaded = load_script(write_script(dir, "play\ngoal purple\nexpect score is within\n"));
  auto* errors = std::get_if<std::vector<std::string>>(&loaded);
  ASSERT_NE(errors, nullptr);
  ASSERT_EQ(errors->size(), 2u);
  EXPECT_NE((*errors)[0].find(":2:6:"), std::string::npos) << (*errors)[0];
  auto missing = load_script("/nonexistent/script.gcs");
  ASSERT_TRUE(std::holds_alternative<std::vector<std::string>>(missing));
  EXPECT_NE(std::get<std::vector<std::string>>(missing)[0].find("cannot read script"), std::string::npos);
}

TEST(Controller, TheSameScriptTextHasTheSameId) {
  const testing::TempDir dir("fourlegs-script");
  const std::string path = write_script(dir, "play\n");
  auto first = load_script(path);
  auto second = load_script(path);
  ASSERT_TRUE(std::holds_alternative<LoadedScript>(first));
  EXPECT_EQ(std::get<LoadedScript>(first).id, std::get<LoadedScript>(second).id);
  EXPECT_EQ(std::get<LoadedScript>(first).id.size(), 8u);
}

}  // namespace
}  // namespace fourlegs::game_controller
