# The robot's top level: locomotion (walk to a target, dodgy dog), the role behaviours of
# chapter 6 built from the skills, the game phases, and the Player that runs one frame.
add_library(fourlegs_player STATIC
  ${CMAKE_CURRENT_LIST_DIR}/src/behaviour_inputs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/locomotion.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/player.cpp
)
target_include_directories(fourlegs_player PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(fourlegs_player PUBLIC fourlegs_actuation fourlegs_league fourlegs_stack_types
                                      fourlegs_skills fourlegs_action_selection fourlegs_formation fourlegs_role
                                      fourlegs_localisation)
target_compile_options(fourlegs_player PRIVATE ${FOURLEGS_WARNINGS})
