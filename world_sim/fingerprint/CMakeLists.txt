# The world's fingerprint (docs/determinism.md): the hash chain world_sim keeps over the state of
# every frame, its trace file, and the comparison of two traces behind `fourlegs compare`. Pure
# standard library: the launcher compares runs without the simulator's libraries.
fourlegs_add_module(fourlegs_fingerprint
  SOURCES src/fingerprint.cpp src/compare.cpp
  PUBLIC fourlegs_league)
