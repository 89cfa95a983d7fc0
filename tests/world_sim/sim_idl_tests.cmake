# The simulator's IDL adapter, with the real generated types.
add_executable(sim_idl_test ${CMAKE_CURRENT_LIST_DIR}/sim_idl_test.cpp)
target_link_libraries(sim_idl_test PRIVATE fourlegs_sim_idl GTest::gtest_main)
target_compile_options(sim_idl_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(sim_idl_test TEST_PREFIX "world_sim." PROPERTIES LABELS unit)
