add_executable(monitor_test monitor_test.cpp)
target_link_libraries(monitor_test PRIVATE fourlegs_monitor GTest::gtest_main)
target_compile_options(monitor_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(monitor_test TEST_PREFIX "monitor." PROPERTIES LABELS unit)
