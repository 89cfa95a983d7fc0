add_subdirectory(monitor)

add_executable(fourlegs launcher/main.cpp launcher/match.cpp launcher/process.cpp launcher/netns.cpp)
target_link_libraries(fourlegs PRIVATE fourlegs_comms fourlegs_runtime fourlegs_monitor fourlegs_game_controller
                                       fourlegs_controller_idl)
target_compile_options(fourlegs PRIVATE ${FOURLEGS_WARNINGS})
# The launcher starts its siblings from its own folder: build them with it.
add_dependencies(fourlegs world_sim game_controller robot_agent)
