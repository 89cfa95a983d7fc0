// match_bench: plays N short 4 v 4 matches through the launcher and prints the foundation's
// figures: time from launch until every process has discovered the others (target < 2 s for
// 10 processes), resident memory per agent, and lock-step frame rate.
//
//   build/bin/match_bench [matches=5] [half_secs=5] [--recording | --security]
//
// --recording plays each seed twice, with the match log and without it (--no-record), in turns,
// and prints what recording costs in frame rate (the target is at most 5 %) and the log's size
// per minute of game time.
// --security plays each seed twice, plain and with match.security on (DDS Security, in turns),
// and prints discovery and frame rate of both, what security costs, and the time the launcher
// takes to make the match's certificates (docs/security.md).
//
// Every run also measures the compute limit (issue 19, docs/performance.md): the same work in one
// process and one thread (experiments::SimTeam: a simulator frame with its eight camera images
// and the eight robots' full stacks, under the real referee, no DDS), the ideal rate of that work
// spread over every core of the machine, and the ratio of the multi-process rate to it.

#include "support/accuracy_harness.hpp"

#include <fourlegs/experiments/sim_referee.hpp>
#include <fourlegs/experiments/sim_team.hpp>
#include <fourlegs/world_sim/physics.hpp>

#include <nlohmann/json.hpp>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace {

using fourlegs::testing::percentile;
namespace fs = std::filesystem;

void print_row(const std::string& name, const std::vector<double>& values, const std::string& unit) {
  std::printf("%-34s median %9.3f  p90 %9.3f  max %9.3f %s  (n=%zu)\n", name.c_str(), percentile(values, 0.5),
              percentile(values, 0.9), percentile(values, 1.0), unit.c_str(), values.size());
}

// Frames per second of one match's whole work in this process and thread: seed 1, the default
// teams (the thesis's blue against the baseline red), from kick-off, `frames` frames timed after
// a warm-up (the first frames build every robot's colour table and world model).
double in_process_fps(int frames) {
  using namespace fourlegs;
  constexpr int kWarmUpFrames = 60;
  constexpr int kBlueSlots = 4;
  experiments::SimTeam team(1, {0, 1, 2, 3, 4, 5, 6, 7});
  game_controller::RulesConfig rules = experiments::scenario_rules();
  rules.auto_advance = true;
  experiments::SimReferee referee(team, rules);
  for (int slot = 0; slot < world_sim::kRobotSlots; ++slot) {
    const league::Team side = slot < kBlueSlots ? league::Team::Blue : league::Team::Red;
    team.place_robot(slot, world_sim::kickoff_pose(side, slot % kBlueSlots + 1, side == league::Team::Blue));
  }
  team.place_ball(league::kFieldCentre);
  auto step = [&] {
    team.step();
    referee.judge();
  };
  for (int frame = 0; frame < kWarmUpFrames; ++frame) step();
  const auto start = std::chrono::steady_clock::now();
  for (int frame = 0; frame < frames; ++frame) step();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  return frames / elapsed.count();
}

}  // namespace

int main(int argc, char** argv) {
  const int matches = argc > 1 ? std::atoi(argv[1]) : 5;
  const int half_secs = argc > 2 ? std::atoi(argv[2]) : 5;
  const bool compare_recording = argc > 3 && std::string(argv[3]) == "--recording";
  const bool compare_security = argc > 3 && std::string(argv[3]) == "--security";
  if (matches < 1 || half_secs < 1 || (argc > 3 && !compare_recording && !compare_security) || argc > 4) {
    std::cerr << "usage: match_bench [matches >= 1] [half_secs >= 1] [--recording | --security]\n";
    return 2;
  }
  const bool paired = compare_recording || compare_security;
  constexpr int kComputeLimitFrames = 900;  // 30 s of game
  const double one_thread_fps = in_process_fps(kComputeLimitFrames);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const fs::path bin = fs::read_symlink("/proc/self/exe").parent_path();
  const fs::path work = fs::temp_directory_path() / ("fourlegs-bench-" + std::to_string(getpid()));
  fs::create_directories(work);
  const fs::path secure_config = work / "secure.yaml";
  std::ofstream(secure_config) << "match: {security: on}\n";

  std::vector<double> discovery_s, wall_s, fps, agent_rss_mb, agent_peak_mb, sim_peak_mb;
  std::vector<double> unrecorded_fps, recording_cost_percent, log_mb_per_game_minute;
  std::vector<double> secure_discovery_s, secure_fps, security_cost_percent, security_setup_s;
  for (int run_index = 0; run_index < (paired ? 2 * matches : matches); ++run_index) {
    // With --recording: seed i with the log, then without it; with --security: plain, then
    // secure. So drift in the machine's speed falls on both alike.
    const bool second = paired && run_index % 2 == 1;
    const bool unrecorded = compare_recording && second;
    const bool secure = compare_security && second;
    const int i = paired ? run_index / 2 : run_index;
    const fs::path run = work / ("run" + std::to_string(run_index));
    const std::string command = (bin / "fourlegs").string() + " match " + (secure ? secure_config.string() : "") +
                                " --half-secs " + std::to_string(half_secs) + " --halves 1 --seed " +
                                std::to_string(i + 1) + " --run-dir " + run.string() +
                                (unrecorded ? " --no-record" : "") + " > " + (work / "out.txt").string() + " 2>&1";
    if (std::system(command.c_str()) != 0) {
      std::cerr << "match " << i << " failed; see " << run << "\n";
      return 1;
    }
    std::ifstream in(run / "results.json");
    const auto results = nlohmann::json::parse(in);
    const auto& sim = results["processes"]["world_sim"]["status"];
    const double run_fps = sim["frame"].get<double>() / results["wall_s"].get<double>();
    if (unrecorded) {
      unrecorded_fps.push_back(run_fps);
      recording_cost_percent.push_back(100.0 * (1.0 - fps.back() / run_fps));
      continue;
    }
    if (secure) {
      secure_fps.push_back(run_fps);
      secure_discovery_s.push_back(results["discovery_s"].get<double>());
      security_cost_percent.push_back(100.0 * (1.0 - run_fps / fps.back()));
      security_setup_s.push_back(results["security"]["setup_s"].get<double>());
      continue;
    }
    if (compare_recording) {
      const double game_minutes = sim["sim_time_ms"].get<double>() / 60000.0;
      log_mb_per_game_minute.push_back(results["recording"]["file_bytes"].get<double>() / 1e6 / game_minutes);
    }
    discovery_s.push_back(results["discovery_s"].get<double>());
    wall_s.push_back(results["wall_s"].get<double>());
    for (const auto& [name, process] : results["processes"].items()) {
      const auto& memory = process["status"]["memory"];
      if (name.rfind("robot_agent/", 0) == 0) {
        agent_rss_mb.push_back(memory["rss_kb"].get<double>() / 1024.0);
        agent_peak_mb.push_back(memory["peak_rss_kb"].get<double>() / 1024.0);
      } else if (name == "world_sim") {
        sim_peak_mb.push_back(memory["peak_rss_kb"].get<double>() / 1024.0);
        const double frames = process["status"]["frame"].get<double>();
        fps.push_back(frames / results["wall_s"].get<double>());
      }
    }
  }
  fs::remove_all(work);

  std::printf("fourlegs match_bench: %d matches of 4 v 4, one half of %d s, lock-step\n", matches, half_secs);
  print_row("discovery, 10 processes", discovery_s, "s");
  print_row("match wall time", wall_s, "s");
  print_row("lock-step frames per wall second", fps, "fps");
  // The simulator runs 30 frames per game second.
  const double ideal_fps = one_thread_fps * cores;
  const double multi_process_fps = percentile(fps, 0.5);
  std::printf("%-34s %9.1f fps  (%.1f x real time; one thread, no DDS)\n", "compute limit, in one process",
              one_thread_fps, one_thread_fps / 30.0);
  std::printf("%-34s %9.1f fps  (%.1f x real time; %u cores, perfectly parallel)\n", "compute limit, ideal", ideal_fps,
              ideal_fps / 30.0, cores);
  std::printf("%-34s %9.1f fps  (%.1f x real time)\n", "multi-process (median)", multi_process_fps,
              multi_process_fps / 30.0);
  std::printf("%-34s %9.2f      (target at least 0.7)\n", "multi-process / ideal", multi_process_fps / ideal_fps);
  print_row("agent resident memory at exit", agent_rss_mb, "MiB");
  print_row("agent peak resident memory", agent_peak_mb, "MiB");
  print_row("world_sim peak resident memory", sim_peak_mb, "MiB");
  if (compare_recording) {
    print_row("frames per wall second, no log", unrecorded_fps, "fps");
    print_row("recording cost (same seed)", recording_cost_percent, "%");
    print_row("match log per game minute", log_mb_per_game_minute, "MB");
  }
  if (compare_security) {
    print_row("discovery, secure", secure_discovery_s, "s");
    print_row("frames per wall second, secure", secure_fps, "fps");
    print_row("security cost (same seed)", security_cost_percent, "%");
    print_row("making the certificates", security_setup_s, "s");
  }
  return 0;
}
