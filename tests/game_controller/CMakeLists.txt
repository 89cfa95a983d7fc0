add_executable(bridge_test bridge_test.cpp)
target_link_libraries(bridge_test PRIVATE fourlegs_game_controller GTest::gtest_main)
target_compile_options(bridge_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(bridge_test TEST_PREFIX "game_controller." PROPERTIES LABELS unit)

# Each controller module's tests live in their own file.
include(rules_tests.cmake OPTIONAL)
include(script_tests.cmake OPTIONAL)
include(journal_tests.cmake OPTIONAL)

add_executable(script_runner_test script_runner_test.cpp)
target_link_libraries(script_runner_test PRIVATE fourlegs_game_controller GTest::gtest_main)
target_compile_options(script_runner_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(script_runner_test TEST_PREFIX "game_controller." PROPERTIES LABELS unit)

add_executable(net_plan_test net_plan_test.cpp)
target_link_libraries(net_plan_test PRIVATE fourlegs_game_controller GTest::gtest_main)
target_compile_options(net_plan_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(net_plan_test TEST_PREFIX "game_controller." PROPERTIES LABELS unit)

add_executable(team_statistics_test team_statistics_test.cpp)
target_link_libraries(team_statistics_test PRIVATE fourlegs_game_controller GTest::gtest_main)
target_compile_options(team_statistics_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(team_statistics_test TEST_PREFIX "game_controller." PROPERTIES LABELS unit)

add_executable(stall_watch_test stall_watch_test.cpp)
target_link_libraries(stall_watch_test PRIVATE fourlegs_game_controller GTest::gtest_main)
target_compile_options(stall_watch_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(stall_watch_test TEST_PREFIX "game_controller." PROPERTIES LABELS unit)

# The controller's orchestration without DDS, and its IDL conversions.
add_executable(controller_test controller_test.cpp controller_idl_test.cpp)
target_link_libraries(controller_test PRIVATE fourlegs_controller_idl GTest::gtest_main)
target_compile_options(controller_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(controller_test TEST_PREFIX "game_controller." PROPERTIES LABELS unit)
