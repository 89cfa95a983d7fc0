# The conversions between the IDL samples and the stack's structs, for the robot's shell.
fourlegs_add_module(fourlegs_robot_idl
  SOURCES src/robot_idl.cpp
  PUBLIC fourlegs_stack fourlegs_actuation_idl fourlegs_idl)
