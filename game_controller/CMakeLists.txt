add_library(fourlegs_game_controller STATIC src/phase.cpp src/bridge.cpp src/controller.cpp)
target_include_directories(fourlegs_game_controller PUBLIC include)
target_link_libraries(fourlegs_game_controller PUBLIC fourlegs_runtime fourlegs_league)
target_compile_options(fourlegs_game_controller PRIVATE ${FOURLEGS_WARNINGS})

# Each module of the controller declares its sources in its own file.
include(rules.cmake OPTIONAL)
include(script.cmake OPTIONAL)
include(journal.cmake OPTIONAL)
include(runner.cmake OPTIONAL)

# The controller's conversions to and from the IDL messages (controller_idl.hpp).
add_library(fourlegs_controller_idl STATIC src/controller_idl.cpp)
target_link_libraries(fourlegs_controller_idl PUBLIC fourlegs_game_controller fourlegs_idl)
target_compile_options(fourlegs_controller_idl PRIVATE ${FOURLEGS_WARNINGS})

add_executable(game_controller src/main.cpp)
target_link_libraries(game_controller PRIVATE fourlegs_game_controller fourlegs_controller_idl fourlegs_comms
                                              fourlegs_runtime)
target_compile_options(game_controller PRIVATE ${FOURLEGS_WARNINGS})
