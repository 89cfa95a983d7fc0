include(GoogleTest)
# Labels: "unit" runs in seconds within one process; "multiprocess" starts real processes
# over real DDS. `ctest -L unit` is the fast loop; CI runs everything.
add_subdirectory(league)
add_subdirectory(team_comms)
add_subdirectory(runtime)
add_subdirectory(world_sim)
add_subdirectory(game_controller)
add_subdirectory(robot_agent)
add_subdirectory(integration)
add_subdirectory(monitor)
add_subdirectory(interop)
add_subdirectory(bench)
add_subdirectory(tools)
