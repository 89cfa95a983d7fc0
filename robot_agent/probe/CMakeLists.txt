# The behaviour probe (DESIGN.md, "Behaviour probe"): JSON lines in, the answers of chapters
# 5-7's behaviour functions and the head kinematics out, for `robot_agent probe`, tests and
# recorded situations. Its inputs come from the Player's (player/behaviour_inputs.hpp).
fourlegs_add_module(fourlegs_probe
  SOURCES src/probe.cpp src/probe_world.cpp
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE fourlegs_player fourlegs_skills fourlegs_role fourlegs_formation fourlegs_localisation fourlegs_ers7
          fourlegs_league)
