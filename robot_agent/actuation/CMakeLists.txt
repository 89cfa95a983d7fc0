# Actuation (DESIGN.md, "The onboard stack"): the walk command interface of thesis 3.2.3, head
# control through the ERS-7 inverse kinematics, the mouth, and kicks. Plain values out
# (ActuatorOutput); the IDL conversion for the robot's shell is in idl/.
fourlegs_add_module(fourlegs_actuation
  SOURCES src/walk_command.cpp src/kick.cpp src/actuator.cpp
  PUBLIC fourlegs_ers7 fourlegs_league)

add_subdirectory(idl)
