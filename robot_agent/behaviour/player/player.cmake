# The robot's top level: locomotion (walk to a target, dodgy dog), the role behaviours of
# chapter 6 built from the skills, the game phases, and the Player that runs one frame.
add_library(fourlegs_player STATIC
  ${CMAKE_CURRENT_LIST_DIR}/src/locomotion.cpp
)
target_include_directories(fourlegs_player PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(fourlegs_player PUBLIC fourlegs_actuation fourlegs_league)
target_compile_options(fourlegs_player PRIVATE ${FOURLEGS_WARNINGS})
