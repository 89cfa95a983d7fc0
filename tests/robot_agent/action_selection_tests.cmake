# Attacker action selection (thesis chapter 5): a test per branch of Algorithms 5.1-5.10, the
# contested ball criteria, field division and the DAD by region.
add_executable(action_selection_test ${CMAKE_CURRENT_LIST_DIR}/action_selection_test.cpp)
target_link_libraries(action_selection_test PRIVATE fourlegs_action_selection GTest::gtest_main)
target_compile_options(action_selection_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(action_selection_test TEST_PREFIX "action_selection." PROPERTIES LABELS unit)
