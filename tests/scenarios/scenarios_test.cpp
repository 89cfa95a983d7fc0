// The scenarios of deploy/scenarios (docs/scenarios.md): whole matches, every process separate,
// on the real-time clock, checked by the game controller's own expects. Each test plays one
// scenario exactly as a user would (`fourlegs match X.yaml --script X.gcs`), prints the
// script's results (the figures of docs/scenarios.md) and asserts that every expect passed,
// plus what only the processes' status can show.

#include "support/launch.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using json = nlohmann::json;
using namespace fourlegs::testing;

const fs::path kScenarios = FOURLEGS_SCENARIO_DIR;

const char* kBlueRobots[] = {"robot_agent/blue/1", "robot_agent/blue/2", "robot_agent/blue/3", "robot_agent/blue/4"};

// Plays deploy/scenarios/<name>.{yaml,gcs}; returns results.json after checking that the
// launcher succeeded, the script passed and nothing was left running.
json play(const std::string& name, std::size_t results_expected) {
  TempDir temp;
  const fs::path run = temp.path() / "run";
  const PlayedMatch match = play_match(kBin, kScenarios / (name + ".yaml"), run,
                                       {"--script", (kScenarios / (name + ".gcs")).string(), "--no-video"}, 300s);
  const json& results = match.results;
  std::cout << "scenario " << name << ":\n";
  if (results.is_object()) {
    for (const auto& result : results["script"]["results"]) {
      std::cout << "  " << result.value("text", std::string("(no text)")) << "\n";
    }
  }
  EXPECT_EQ(match.exit_code, 0) << match.output;
  EXPECT_TRUE(processes_mentioning(temp.path().string()).empty());
  if (!results.is_object()) {
    ADD_FAILURE() << "no results.json: " << match.output;
    return json::object();
  }
  EXPECT_EQ(results["script"]["failed"], false) << results["script"].dump(1);
  EXPECT_EQ(results["script"]["results"].size(), results_expected) << results["script"].dump(1);
  EXPECT_TRUE(results["failures"].empty()) << results["failures"].dump();
  EXPECT_EQ(results["final_state"]["state"], "FINISHED");
  return results;
}

const json& status_of(const json& results, const std::string& process) {
  return results["processes"][process]["status"];
}

// Issue 7 (chapters 6 and 7 over DDS) and issue 8 b (a robot cut off from its team).
TEST(Scenario, TeamPlay) {
  const json results = play("team_play", 9);
  if (results.empty()) return;
  const json& cut_off = status_of(results, "robot_agent/blue/2")["faults"];
  EXPECT_GT(cut_off["dropped_partition"].get<int>(), 0) << "the partition acted beneath DDS: " << cut_off.dump();
  EXPECT_EQ(results["processes"]["game_controller"]["status"]["team_statistics"]["blue"]["penalties"]["player_pushing"],
            1);
}

// Issue 8 a: team-message loss of 0, 10, 30 and 50 %; the match goes on.
TEST(Scenario, TeamMessageLoss) {
  const json results = play("loss", 6);
  if (results.empty()) return;
  for (const char* robot : kBlueRobots) {
    const json& faults = status_of(results, robot)["faults"];
    EXPECT_GT(faults["dropped_loss"].get<int>(), 0) << robot << ": " << faults.dump();
  }
  EXPECT_EQ(status_of(results, "robot_agent/red/2")["faults"]["dropped_loss"], 0) << "only blue's own links";
}

// Issue 8 c: kill -9 of a robot, noticed by its teammates, then its restart.
TEST(Scenario, KilledRobot) {
  const json results = play("kill_agent", 5);
  if (results.empty()) return;
  const json& robot = results["processes"]["robot_agent/blue/2"];
  EXPECT_EQ(robot["scripted_kills"], 1);
  EXPECT_EQ(robot["restarts"], 1);
  EXPECT_GE(status_of(results, "robot_agent/blue/3")["teammates_lost"].get<int>(), 1)
      << "blue 3 noticed by the lease, not by 45 silent frames";
}

// Issue 8 d: kill -9 of the controller; its restart resumes the game from the journal.
TEST(Scenario, KilledController) {
  const json results = play("kill_controller", 7);
  if (results.empty()) return;
  EXPECT_EQ(results["processes"]["game_controller"]["restarts"], 1);
  EXPECT_EQ(status_of(results, "game_controller")["resumed_from_journal"], true);
  EXPECT_EQ(results["final_state"]["score"]["blue"], 1);
  EXPECT_EQ(results["final_state"]["score"]["red"], 1);
}

// Issue 8 e: the simulator stalls for 1 s; every agent keeps running and plays on.
TEST(Scenario, StalledSimulator) {
  const json results = play("sim_stall", 3);
  if (results.empty()) return;
  const int sim_frames = status_of(results, "world_sim")["frame"].get<int>();
  for (const auto& [name, process] : results["processes"].items()) {
    if (name.rfind("robot_agent/", 0) != 0) continue;
    EXPECT_EQ(process["restarts"], 0) << name;
    EXPECT_EQ(process["exit_code"], 0) << name;
    // It answered the frames after the stall too: its last frame is near the simulator's.
    EXPECT_GE(process["status"]["last_frame"].get<int>(), sim_frames - 30) << name;
  }
}

// The lock-step clock under two whole teams: the simulator never went on without a robot's
// answer (DESIGN.md, "Clock modes"), and every robot answered every frame it was sent. Timed, so
// it runs here in the optimised build; integration.Match checks the rest of such a match under
// the sanitizers too.
TEST(Scenario, LockStepWaitsForEveryRobot) {
  const json results = play("lockstep", 1);
  if (results.empty()) return;
  const json& sim = status_of(results, "world_sim");
  EXPECT_GT(sim["frame"].get<int>(), 300) << "two halves of 4 s at 30 frames a second";
  EXPECT_EQ(sim["frozen_events"], 0) << sim.dump();
  for (const auto& [name, process] : results["processes"].items()) {
    if (name.rfind("robot_agent/", 0) != 0) continue;
    EXPECT_EQ(process["status"]["commands_sent"], process["status"]["frames"]) << name;
  }
}

}  // namespace
