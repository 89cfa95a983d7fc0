# The skills of thesis chapters 2-4: a test per algorithm and per branch of its decision tree,
# with hand-made world models.
foreach(skill_test ball_tracking_test grab_test grab_dribble_test)
  add_executable(${skill_test} ${CMAKE_CURRENT_LIST_DIR}/${skill_test}.cpp)
  target_link_libraries(${skill_test} PRIVATE fourlegs_skills GTest::gtest_main)
  target_compile_options(${skill_test} PRIVATE ${FOURLEGS_WARNINGS})
  gtest_discover_tests(${skill_test} TEST_PREFIX "skill." PROPERTIES LABELS unit)
endforeach()
