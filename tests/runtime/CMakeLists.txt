add_executable(runtime_test config_test.cpp input_reader_test.cpp)
target_link_libraries(runtime_test PRIVATE fourlegs_runtime GTest::gtest_main)
target_compile_options(runtime_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(runtime_test TEST_PREFIX "runtime." PROPERTIES LABELS unit)
