#pragma once
// `fourlegs match`: starts the simulator, the controller and the agents of a match as separate
// processes, waits until all have discovered each other, runs the game, stops everything and
// writes the run folder (a log per process, the config used, results.json, the match video and
// a top-down picture of the end). It also carries out what the controller asks and cannot do
// itself (the process request of a gc/event: kill, restart, stall): kill -9 and restart of a
// robot, the controller or the simulator with the same arguments, and pausing the simulator on
// sim/control. A scripted kill is not a crash.

#include <fourlegs/runtime/config.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace fourlegs::launcher {

// `fourlegs match --monitor` without a port.
inline constexpr int kDefaultMonitorPort = 8765;

struct MatchOptions {
  runtime::MatchConfig config;
  std::filesystem::path run_dir;    // empty: runs/<time>-d<domain> under the working directory
  std::filesystem::path bin_dir;    // where world_sim, game_controller and robot_agent live
  bool video = true;                // match.avi; final.png is written either way
  bool record = true;               // match.mcap: every topic of the match (docs/match-log.md)
  int record_images_every = 0;      // and the camera images of every Nth frame; 0: none
  std::filesystem::path script;     // a controller script (docs/scripts.md); its expects decide the outcome
  bool console = false;             // forward our stdin to the controller's console
  std::optional<int> monitor_port;  // serve the live monitor on 127.0.0.1 (0: any free port)
};

enum class MatchOutcome { Finished = 0, Failed = 1, Interrupted = 130 };

// Runs the whole match; progress goes to stdout, the details to the run folder.
MatchOutcome run_match(MatchOptions options);

}  // namespace fourlegs::launcher
