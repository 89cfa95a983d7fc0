# The robot's top level: locomotion (walk to a target, dodgy dog), the inputs the behaviours
# read from the world model, the Player that runs one frame (player.cpp), and each role's
# behaviour of chapter 6 built from the skills in a file of its own.
fourlegs_add_module(fourlegs_player
  SOURCES src/behaviour_inputs.cpp src/locomotion.cpp src/player.cpp src/attacker.cpp src/supporter.cpp
          src/striker.cpp src/defender.cpp src/goalie.cpp src/ball_finding.cpp src/strong.cpp
  PUBLIC fourlegs_actuation fourlegs_league fourlegs_stack_types fourlegs_skills fourlegs_formation
         fourlegs_role fourlegs_localisation)
