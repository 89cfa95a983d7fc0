# The referee's rules: pure logic, no DDS (rules.hpp).
target_sources(fourlegs_game_controller PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/rules.cpp)
