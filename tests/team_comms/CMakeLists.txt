add_executable(team_comms_test validation_test.cpp comms_test.cpp)
target_link_libraries(team_comms_test PRIVATE fourlegs_comms GTest::gtest_main)
target_compile_options(team_comms_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(team_comms_test TEST_PREFIX "team_comms." PROPERTIES LABELS unit TIMEOUT 60)
