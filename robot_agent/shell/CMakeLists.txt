# The robot_agent process: the RobotStack wired to its topics, and `robot_agent probe`.
fourlegs_add_executable(robot_agent PROCESS
  SOURCES main.cpp
  LINK fourlegs_comms fourlegs_league fourlegs_runtime fourlegs_stack fourlegs_robot_idl fourlegs_probe
       spdlog::spdlog)
