add_executable(robot_agent src/main.cpp)
target_link_libraries(robot_agent PRIVATE fourlegs_comms fourlegs_league fourlegs_runtime)
target_compile_options(robot_agent PRIVATE ${FOURLEGS_WARNINGS})
