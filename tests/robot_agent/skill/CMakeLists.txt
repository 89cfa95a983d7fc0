fourlegs_add_test(skill_test PREFIX skill LABEL unit
  SOURCES ball_tracking_test.cpp grab_test.cpp grab_dribble_test.cpp
  LINK fourlegs_skills)
