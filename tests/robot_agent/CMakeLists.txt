# Tests of the onboard stack, one file of tests per module.
include(perception_tests.cmake OPTIONAL)
include(localisation_tests.cmake OPTIONAL)
include(actuation_tests.cmake OPTIONAL)
include(action_selection_tests.cmake OPTIONAL)
include(skills_tests.cmake OPTIONAL)
include(team_play_tests.cmake OPTIONAL)
include(stack_tests.cmake OPTIONAL)
include(robot_idl_tests.cmake OPTIONAL)
include(player_tests.cmake OPTIONAL)
include(probe_tests.cmake OPTIONAL)

# The full stack on the simulator in one process (tests/support/sim_team.hpp): the skill
# scenarios of issue 6. Label "scenario": seconds to minutes, run by CI, skipped by `-L unit`.
add_library(fourlegs_sim_team STATIC ../support/sim_team.cpp)
target_link_libraries(fourlegs_sim_team PUBLIC fourlegs_stack fourlegs_world_sim)
target_compile_options(fourlegs_sim_team PRIVATE ${FOURLEGS_WARNINGS})
add_executable(skill_scenarios_test skill_scenarios_test.cpp)
target_link_libraries(skill_scenarios_test PRIVATE fourlegs_sim_team GTest::gtest_main)
target_compile_options(skill_scenarios_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(skill_scenarios_test TEST_PREFIX "scenario." PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 30)
# Issue 14: the frozen games' situation (the ball at a touch line, an attacker and an opponent
# on it), measured with the controller's stall watch.
# The real referee judges them (tests/support/sim_referee.hpp): throw-ins, penalties.
add_library(fourlegs_sim_referee STATIC ../support/sim_referee.cpp)
target_link_libraries(fourlegs_sim_referee PUBLIC fourlegs_sim_team fourlegs_game_controller fourlegs_controller_idl
                                                  fourlegs_robot_idl fourlegs_sim_idl)
target_compile_options(fourlegs_sim_referee PRIVATE ${FOURLEGS_WARNINGS})
add_executable(stall_scenarios_test stall_scenarios_test.cpp)
target_link_libraries(stall_scenarios_test PRIVATE fourlegs_sim_referee GTest::gtest_main)
target_compile_options(stall_scenarios_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(stall_scenarios_test TEST_PREFIX "scenario." PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 30)

# Vision and world model against ground truth over simulated play (issue 5): the harness is
# shared by this test, which asserts the targets on a short game, and perception_accuracy_bench.
add_library(fourlegs_accuracy_harness STATIC ../support/accuracy_harness.cpp)
target_link_libraries(fourlegs_accuracy_harness PUBLIC fourlegs_perception fourlegs_localisation fourlegs_world_sim
                                                       fourlegs_sim_team)
target_compile_options(fourlegs_accuracy_harness PRIVATE ${FOURLEGS_WARNINGS})
add_executable(perception_accuracy_test perception_accuracy_test.cpp)
target_link_libraries(perception_accuracy_test PRIVATE fourlegs_accuracy_harness GTest::gtest_main)
target_compile_options(perception_accuracy_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(perception_accuracy_test TEST_PREFIX "stack." PROPERTIES LABELS scenario)

# Thesis 2.4.1: tracking while spinning, with and without the heading clip (Tables 2.2, 2.3).
add_executable(spin_tracking_test spin_tracking_test.cpp)
target_link_libraries(spin_tracking_test PRIVATE fourlegs_sim_team GTest::gtest_main)
target_compile_options(spin_tracking_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(spin_tracking_test TEST_PREFIX "scenario." PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 30)
