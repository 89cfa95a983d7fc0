# The script executor: runs a parsed script on the referee (script_runner.hpp). Pure logic.
target_sources(fourlegs_game_controller PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/script_runner.cpp
                                                ${CMAKE_CURRENT_LIST_DIR}/src/script_result.cpp)
# The network faults in force, published on net/faults (docs/faults.md).
target_sources(fourlegs_game_controller PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/net_plan.cpp)
# What the controller measures of the teams' play (docs/evaluation.md).
target_sources(fourlegs_game_controller PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/team_statistics.cpp)
# Stalls: PLAYING time with the ball within 20 cm of one spot (stall_watch.hpp).
target_sources(fourlegs_game_controller PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/stall_watch.cpp)
