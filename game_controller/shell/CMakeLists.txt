# The game_controller process: the Controller wired to its topics, the console and the clock.
fourlegs_add_executable(game_controller PROCESS
  SOURCES main.cpp
  LINK fourlegs_game_controller fourlegs_controller_idl fourlegs_comms fourlegs_runtime spdlog::spdlog)
