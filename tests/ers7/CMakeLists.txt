# The ERS-7 platform facts (ers7/): each table pinned to the reference numbers.
add_executable(ers7_test ers7_facts_test.cpp)
target_link_libraries(ers7_test PRIVATE fourlegs_ers7 GTest::gtest_main)
target_compile_options(ers7_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(ers7_test TEST_PREFIX "ers7." PROPERTIES LABELS unit)
