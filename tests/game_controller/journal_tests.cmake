add_executable(journal_test journal_test.cpp gc_packet_test.cpp)
target_link_libraries(journal_test PRIVATE fourlegs_game_controller GTest::gtest_main)
target_compile_options(journal_test PRIVATE ${FOURLEGS_WARNINGS})
gtest_discover_tests(journal_test TEST_PREFIX "game_controller." PROPERTIES LABELS unit)
