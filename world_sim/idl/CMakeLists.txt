# The conversions between the IDL samples and the simulation's structs, for the simulator's shell.
fourlegs_add_module(fourlegs_sim_idl
  SOURCES src/sim_idl.cpp
  PUBLIC fourlegs_world_sim fourlegs_idl
  PRIVATE fourlegs_league)
