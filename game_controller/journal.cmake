# The controller's journal (replay after a restart) and the 2005 RoboCupGameControlData
# broadcast: pure pieces, wired into the process by the controller.
target_sources(fourlegs_game_controller PRIVATE src/journal.cpp src/crc32.cpp src/gc_packet.cpp)
target_link_libraries(fourlegs_game_controller PUBLIC nlohmann_json::nlohmann_json)
