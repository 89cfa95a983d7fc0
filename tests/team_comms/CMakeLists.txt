add_executable(team_comms_test validation_test.cpp comms_test.cpp)
target_link_libraries(team_comms_test PRIVATE fourlegs_comms GTest::gtest_main)
target_compile_options(team_comms_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(team_comms_test TEST_PREFIX "team_comms." PROPERTIES LABELS unit TIMEOUT 60)

# The fault layer beneath DDS: pure rule tests plus in-process participants over loopback.
add_executable(fault_layer_test fault_layer_test.cpp)
target_link_libraries(fault_layer_test PRIVATE fourlegs_comms GTest::gtest_main)
target_compile_options(fault_layer_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(fault_layer_test TEST_PREFIX "team_comms." PROPERTIES LABELS unit TIMEOUT 60)
