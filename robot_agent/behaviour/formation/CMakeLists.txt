# Formation and strategy behaviours (thesis chapter 7): the two formations, time to reach
# ball and position, the role criteria and the role decision, wireless down and distributed
# ball finding. Pure functions of small input structs; chapter 6's positions come from
# fourlegs_role.
fourlegs_add_module(fourlegs_formation
  SOURCES src/formation.cpp src/time_to_reach.cpp src/positions.cpp src/role_criteria.cpp src/role_decision.cpp
          src/wireless_down.cpp src/ball_finding.cpp
  PUBLIC fourlegs_role fourlegs_league)
