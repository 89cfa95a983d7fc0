# The robot's IDL adapter, with the real generated types.
add_executable(robot_idl_test ${CMAKE_CURRENT_LIST_DIR}/robot_idl_test.cpp)
target_link_libraries(robot_idl_test PRIVATE fourlegs_robot_idl GTest::gtest_main)
target_compile_options(robot_idl_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(robot_idl_test TEST_PREFIX "stack." PROPERTIES LABELS unit)
