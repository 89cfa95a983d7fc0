# The thesis's experiments (docs/experiments.md): the robots' real onboard stacks on the
# simulator in one process, in lock-step and without DDS (sim_team, sim_referee), and one file
# per experiment of the thesis, run by `fourlegs experiment`.
fourlegs_add_module(fourlegs_experiments
  SOURCES src/sim_team.cpp src/sim_referee.cpp src/experiment.cpp src/registry.cpp src/spin_tracking.cpp src/attacker.cpp src/line_up.cpp src/dodge.cpp
  PUBLIC fourlegs_stack fourlegs_world_sim fourlegs_perception fourlegs_localisation fourlegs_game_controller
  PRIVATE fourlegs_controller_idl fourlegs_robot_idl fourlegs_sim_idl opencv_imgproc opencv_imgcodecs)
