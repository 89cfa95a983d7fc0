# The robot's top level: locomotion (walk to a target, dodgy dog), the inputs the behaviours
# read from the world model, the Player that runs one frame (player.cpp), and each role's
# behaviour of chapter 6 built from the skills in a file of its own.
add_library(fourlegs_player STATIC
  ${CMAKE_CURRENT_LIST_DIR}/src/behaviour_inputs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/locomotion.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/player.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/attacker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/supporter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/striker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/defender.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/goalie.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/ball_finding.cpp
)
target_include_directories(fourlegs_player PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(fourlegs_player PUBLIC fourlegs_actuation fourlegs_league fourlegs_stack_types
                                      fourlegs_skills fourlegs_action_selection fourlegs_formation fourlegs_role
                                      fourlegs_localisation)
target_compile_options(fourlegs_player PRIVATE ${FOURLEGS_WARNINGS})
