# The world_sim process: topics in and out around the Simulation (DESIGN.md, "Processes").
fourlegs_add_executable(world_sim PROCESS
  SOURCES main.cpp
  LINK fourlegs_world_sim fourlegs_fingerprint fourlegs_sim_idl fourlegs_comms fourlegs_league fourlegs_runtime
       spdlog::spdlog)
