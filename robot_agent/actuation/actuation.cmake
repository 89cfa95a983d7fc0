# Actuation (DESIGN.md, "The onboard stack"): the walk command interface of thesis 3.2.3, head
# control through the ERS-7 inverse kinematics, the mouth, and kicks. Plain values out
# (ActuatorOutput); the process's shell turns them into the IDL ActuatorCommand.
add_library(fourlegs_actuation STATIC ${CMAKE_CURRENT_LIST_DIR}/src/walk_command.cpp
                                      ${CMAKE_CURRENT_LIST_DIR}/src/kick.cpp
                                      ${CMAKE_CURRENT_LIST_DIR}/src/actuator.cpp)
target_include_directories(fourlegs_actuation PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(fourlegs_actuation PUBLIC fourlegs_ers7 fourlegs_league)
target_compile_options(fourlegs_actuation PRIVATE ${FOURLEGS_WARNINGS})

# The conversion to the IDL ActuatorCommand, for the robot's shell.
add_library(fourlegs_actuation_idl STATIC ${CMAKE_CURRENT_LIST_DIR}/src/actuator_command_idl.cpp)
target_link_libraries(fourlegs_actuation_idl PUBLIC fourlegs_actuation fourlegs_idl)
target_compile_options(fourlegs_actuation_idl PRIVATE ${FOURLEGS_WARNINGS})
