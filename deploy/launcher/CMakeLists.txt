# The launcher: runs a match's processes, forwards the console, watches and restarts
# processes, and writes the run folder (docs/launcher.md).
fourlegs_add_executable(fourlegs PROCESS
  SOURCES main.cpp match.cpp process.cpp netns.cpp compare.cpp experiment.cpp replay.cpp progress.cpp sweep.cpp
  LINK fourlegs_experiments fourlegs_sweep fourlegs_fingerprint fourlegs_comms fourlegs_runtime fourlegs_monitor fourlegs_live_monitor fourlegs_recorder fourlegs_mcap fourlegs_game_controller fourlegs_controller_idl
       fourlegs_league spdlog::spdlog nlohmann_json::nlohmann_json opencv_core
       opencv_imgcodecs)
# The launcher starts its siblings from its own folder: build them with it.
add_dependencies(fourlegs world_sim game_controller robot_agent)
