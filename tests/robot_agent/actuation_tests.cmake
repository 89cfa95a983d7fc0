add_executable(actuation_test ${CMAKE_CURRENT_LIST_DIR}/actuation_test.cpp)
target_link_libraries(actuation_test PRIVATE fourlegs_actuation fourlegs_actuation_idl GTest::gtest_main)
target_compile_options(actuation_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(actuation_test TEST_PREFIX "actuation." PROPERTIES LABELS unit)
