add_executable(league_test
  angles_test.cpp
  field_test.cpp
  frame_clock_test.cpp
  frames_test.cpp
  game_phase_test.cpp
  penalties_test.cpp
  robot_id_test.cpp
  throw_in_test.cpp
)
target_link_libraries(league_test PRIVATE fourlegs_league GTest::gtest_main)
target_compile_options(league_test PRIVATE ${FOURLEGS_WARNINGS})
# The prefix lets `ctest -R league` select this component.
gtest_discover_tests(league_test TEST_PREFIX "league." PROPERTIES LABELS unit)
