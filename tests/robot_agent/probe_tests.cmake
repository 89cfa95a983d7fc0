# The behaviour probe (DESIGN.md, "Behaviour probe"): each query on thesis situations, bad
# requests, and the recorded situations of data/probe_cases.jsonl through run_probe.
add_executable(probe_test ${CMAKE_CURRENT_LIST_DIR}/probe_test.cpp)
target_link_libraries(probe_test PRIVATE fourlegs_probe GTest::gtest_main)
target_compile_options(probe_test PRIVATE ${FOURLEGS_WARNINGS})
target_compile_definitions(probe_test PRIVATE FOURLEGS_PROBE_CASES="${CMAKE_CURRENT_LIST_DIR}/data/probe_cases.jsonl")
gtest_discover_tests(probe_test TEST_PREFIX "probe." PROPERTIES LABELS unit)
