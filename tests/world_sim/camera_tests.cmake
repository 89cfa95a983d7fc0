add_executable(camera_test ${CMAKE_CURRENT_LIST_DIR}/camera_test.cpp)
target_link_libraries(camera_test PRIVATE fourlegs_world_sim GTest::gtest_main)
target_compile_options(camera_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(camera_test TEST_PREFIX "world_sim." PROPERTIES LABELS unit)
