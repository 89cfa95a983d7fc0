# The skills of thesis chapters 2-5: ball tracking and finding, grabbing, grab dribbling (they
# read the world model and command the actuation module) and the attacker's action selection of
# chapter 5, pure decision logic over small input structs that chooses among them.
fourlegs_add_module(fourlegs_skills
  SOURCES src/ball_tracking.cpp src/grab.cpp src/grab_dribble.cpp src/action_selection.cpp
          src/action_selection_field.cpp
  PUBLIC fourlegs_stack_types fourlegs_actuation fourlegs_league fourlegs_ers7)
