add_executable(physics_test physics_test.cpp walk_model_test.cpp head_model_test.cpp)
target_link_libraries(physics_test PRIVATE fourlegs_world_sim GTest::gtest_main)
target_compile_options(physics_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(physics_test TEST_PREFIX "world_sim." PROPERTIES LABELS unit)
