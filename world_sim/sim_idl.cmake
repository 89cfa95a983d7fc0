# The conversions between the IDL samples and the simulation's structs, for the simulator's shell.
add_library(fourlegs_sim_idl STATIC ${CMAKE_CURRENT_LIST_DIR}/src/sim_idl.cpp)
target_link_libraries(fourlegs_sim_idl PUBLIC fourlegs_world_sim fourlegs_idl)
target_compile_options(fourlegs_sim_idl PRIVATE ${FOURLEGS_WARNINGS})
