# The controller as a library (controller.hpp): the referee's rules (rules.hpp, pure and
# deterministic), the script language (lexer, parser, printer) and its runner, the network plan
# of net/faults, stall watch, team statistics, the journal (replay after a restart) and the
# 2005 RoboCupGameControlData broadcast. No DDS: its IDL types appear as plain values.
fourlegs_add_module(fourlegs_game_controller
  SOURCES src/phase.cpp src/bridge.cpp src/controller.cpp src/rules.cpp src/script.cpp src/script_lexer.cpp
          src/script_parser.cpp src/script_printer.cpp src/script_runner.cpp src/script_result.cpp
          src/net_plan.cpp src/team_statistics.cpp src/stall_watch.cpp src/journal.cpp src/crc32.cpp
          src/gc_packet.cpp
  PUBLIC fourlegs_league fourlegs_idl nlohmann_json::nlohmann_json
  PRIVATE spdlog::spdlog)

add_subdirectory(idl)
add_subdirectory(shell)
