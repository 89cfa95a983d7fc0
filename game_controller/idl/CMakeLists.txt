# The controller's conversions to and from the IDL messages (controller_idl.hpp).
fourlegs_add_module(fourlegs_controller_idl
  SOURCES src/controller_idl.cpp
  PUBLIC fourlegs_game_controller fourlegs_idl
  PRIVATE fourlegs_league)
