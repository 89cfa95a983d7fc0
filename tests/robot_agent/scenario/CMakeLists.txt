# Full robot stacks playing on the simulator in one process: the skill scenarios of chapters 2
# to 4, stalls against the referee's rules, and vision and
# localisation accuracy in play.
fourlegs_add_test(robot_scenarios_test PREFIX scenario LABEL scenario
  SOURCES skill_scenarios_test.cpp stall_scenarios_test.cpp perception_accuracy_test.cpp ready_scenarios_test.cpp kidnap_scenarios_test.cpp
          strong_scenarios_test.cpp
  LINK fourlegs_sim_support)
