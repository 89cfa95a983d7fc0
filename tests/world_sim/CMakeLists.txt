add_executable(world_sim_test frame_barrier_test.cpp)
target_link_libraries(world_sim_test PRIVATE fourlegs_world_sim GTest::gtest_main)
target_compile_options(world_sim_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(world_sim_test TEST_PREFIX "world_sim." PROPERTIES LABELS unit)

# Each simulator module's tests live in their own file.
include(camera_tests.cmake OPTIONAL)
include(physics_tests.cmake OPTIONAL)
include(ball_handling_tests.cmake OPTIONAL)
include(sim_idl_tests.cmake OPTIONAL)

add_executable(simulation_test simulation_test.cpp)
target_link_libraries(simulation_test PRIVATE fourlegs_world_sim GTest::gtest_main)
target_compile_options(simulation_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(simulation_test TEST_PREFIX "world_sim." PROPERTIES LABELS unit)
