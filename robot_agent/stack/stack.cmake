# The whole onboard stack as one library: what robot_agent runs, and what the in-process
# scenarios and benchmarks drive with the simulator's sensors.
add_library(fourlegs_stack STATIC ${CMAKE_CURRENT_LIST_DIR}/src/robot_stack.cpp)
target_include_directories(fourlegs_stack PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(fourlegs_stack PUBLIC fourlegs_perception fourlegs_localisation fourlegs_player fourlegs_actuation)
target_compile_options(fourlegs_stack PRIVATE ${FOURLEGS_WARNINGS})

# The conversions between the IDL samples and the stack's structs, for the robot's shell.
add_library(fourlegs_robot_idl STATIC ${CMAKE_CURRENT_LIST_DIR}/src/robot_idl.cpp)
target_link_libraries(fourlegs_robot_idl PUBLIC fourlegs_stack fourlegs_actuation_idl fourlegs_idl)
target_compile_options(fourlegs_robot_idl PRIVATE ${FOURLEGS_WARNINGS})
