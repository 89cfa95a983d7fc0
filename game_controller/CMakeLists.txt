add_library(fourlegs_game_controller STATIC src/phase.cpp src/bridge.cpp)
target_include_directories(fourlegs_game_controller PUBLIC include)
target_link_libraries(fourlegs_game_controller PUBLIC fourlegs_runtime fourlegs_league)
target_compile_options(fourlegs_game_controller PRIVATE ${FOURLEGS_WARNINGS})

# Each module of the controller declares its sources in its own file.
include(rules.cmake OPTIONAL)
include(script.cmake OPTIONAL)
include(journal.cmake OPTIONAL)
include(runner.cmake OPTIONAL)

add_executable(game_controller src/main.cpp)
target_link_libraries(game_controller PRIVATE fourlegs_game_controller fourlegs_comms fourlegs_runtime)
target_compile_options(game_controller PRIVATE ${FOURLEGS_WARNINGS})
