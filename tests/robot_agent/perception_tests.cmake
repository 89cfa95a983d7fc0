add_executable(perception_test ${CMAKE_CURRENT_LIST_DIR}/perception_test.cpp)
target_link_libraries(perception_test PRIVATE fourlegs_perception fourlegs_world_sim GTest::gtest_main)
target_compile_options(perception_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(perception_test TEST_PREFIX "perception." PROPERTIES LABELS unit)
