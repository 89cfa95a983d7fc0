# The referee's rules (issue 4): state machine, goals, ball out, penalties, manual commands.
add_executable(rules_test ${CMAKE_CURRENT_LIST_DIR}/rules_test.cpp)
target_link_libraries(rules_test PRIVATE fourlegs_game_controller GTest::gtest_main)
target_compile_options(rules_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(rules_test TEST_PREFIX "game_controller." PROPERTIES LABELS unit)
