# Team play (thesis chapters 6 and 7): role positioning and decisions, formations and role
# switching. Pure functions, so plain unit tests.
add_executable(role_test role_test.cpp)
target_link_libraries(role_test PRIVATE fourlegs_role GTest::gtest_main)
target_compile_options(role_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(role_test TEST_PREFIX "role." PROPERTIES LABELS unit)

add_executable(formation_test formation_test.cpp)
target_link_libraries(formation_test PRIVATE fourlegs_formation GTest::gtest_main)
target_compile_options(formation_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(formation_test TEST_PREFIX "formation." PROPERTIES LABELS unit)
