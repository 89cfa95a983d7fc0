# The behaviour probe (DESIGN.md, "Behaviour probe"): JSON lines in, the answers of chapters
# 5-7's behaviour functions and the head kinematics out, for `robot_agent probe`, tests and
# recorded situations. Its inputs come from the Player's (player/behaviour_inputs.hpp).
add_library(fourlegs_probe STATIC ${CMAKE_CURRENT_LIST_DIR}/src/probe.cpp ${CMAKE_CURRENT_LIST_DIR}/src/probe_world.cpp)
target_include_directories(fourlegs_probe PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(fourlegs_probe PUBLIC fourlegs_player fourlegs_action_selection fourlegs_role fourlegs_formation fourlegs_ers7
                                            fourlegs_league nlohmann_json::nlohmann_json)
target_compile_options(fourlegs_probe PRIVATE ${FOURLEGS_WARNINGS})
