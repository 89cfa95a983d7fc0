# Localisation and the world model, fed by the test's own fake vision.
add_executable(localisation_test ${CMAKE_CURRENT_LIST_DIR}/localisation_test.cpp)
target_link_libraries(localisation_test PRIVATE fourlegs_localisation GTest::gtest_main)
target_compile_options(localisation_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(localisation_test TEST_PREFIX "localisation." PROPERTIES LABELS unit)
