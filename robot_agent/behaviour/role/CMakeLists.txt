# Role behaviours (thesis chapter 6): the positions and the decision rules of the attacker,
# supporter, striker, defender and goalie, as pure functions of small input structs.
fourlegs_add_module(fourlegs_role
  SOURCES src/attacker.cpp src/supporter.cpp src/back_off.cpp src/bird_of_prey.cpp src/striker.cpp
          src/defender.cpp src/goalie.cpp
  PUBLIC fourlegs_league fourlegs_ers7)
