add_library(fourlegs_world_sim STATIC src/frame_barrier.cpp src/simulation.cpp)
target_include_directories(fourlegs_world_sim PUBLIC include)
target_link_libraries(fourlegs_world_sim PUBLIC fourlegs_league fourlegs_ers7 Eigen3::Eigen)
target_compile_options(fourlegs_world_sim PRIVATE ${FOURLEGS_WARNINGS})

# Each module of the simulator declares its sources in its own file.
include(camera.cmake OPTIONAL)
include(physics.cmake OPTIONAL)
include(ball_handling.cmake OPTIONAL)
include(sim_idl.cmake OPTIONAL)

add_executable(world_sim src/main.cpp)
target_link_libraries(world_sim PRIVATE fourlegs_world_sim fourlegs_sim_idl fourlegs_comms fourlegs_league fourlegs_runtime)
target_compile_options(world_sim PRIVATE ${FOURLEGS_WARNINGS})
