# The whole onboard stack as one library: what robot_agent runs, and what the in-process
# scenarios and benchmarks drive with the simulator's sensors.
fourlegs_add_module(fourlegs_stack
  SOURCES src/robot_stack.cpp
  PUBLIC fourlegs_perception fourlegs_localisation fourlegs_player fourlegs_actuation)
