# What the in-process scenarios and the accuracy benchmark share: a team of full robot stacks on
# the simulator (sim_team), the referee through the processes' own conversions (sim_referee) and
# vision and localisation measured against ground truth (accuracy_harness). The header-only
# helpers (temp_dir.hpp, launch.hpp) need no library.
fourlegs_add_module(fourlegs_sim_support
  SOURCES sim_team.cpp sim_referee.cpp accuracy_harness.cpp
  PUBLIC fourlegs_stack fourlegs_world_sim fourlegs_perception fourlegs_localisation fourlegs_game_controller
  PRIVATE fourlegs_controller_idl fourlegs_robot_idl fourlegs_sim_idl)
