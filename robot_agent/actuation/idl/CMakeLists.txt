# The conversion of ActuatorOutput to the IDL ActuatorCommand, for the robot's shell.
fourlegs_add_module(fourlegs_actuation_idl
  SOURCES src/actuator_command_idl.cpp
  PUBLIC fourlegs_actuation fourlegs_idl)
