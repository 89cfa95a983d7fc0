add_executable(ball_handling_test ball_handling_test.cpp)
target_link_libraries(ball_handling_test PRIVATE fourlegs_world_sim GTest::gtest_main)
target_compile_options(ball_handling_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(ball_handling_test TEST_PREFIX "world_sim." PROPERTIES LABELS unit)
