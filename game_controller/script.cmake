target_sources(fourlegs_game_controller PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/script.cpp)
