# What the accuracy scenarios and the accuracy benchmark share: vision and localisation measured
# against ground truth on the experiments' simulated team (accuracy_harness). The header-only
# helpers (temp_dir.hpp, launch.hpp) need no library.
fourlegs_add_module(fourlegs_sim_support
  SOURCES accuracy_harness.cpp
  PUBLIC fourlegs_experiments)
