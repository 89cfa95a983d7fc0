add_executable(script_test ${CMAKE_CURRENT_LIST_DIR}/script_test.cpp)
target_link_libraries(script_test PRIVATE fourlegs_game_controller GTest::gtest_main)
target_compile_options(script_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(script_test TEST_PREFIX "game_controller." PROPERTIES LABELS unit)
