fourlegs_add_test(league_test PREFIX league LABEL unit
  SOURCES angles_test.cpp field_test.cpp frame_clock_test.cpp frames_test.cpp game_phase_test.cpp penalties_test.cpp
          robot_id_test.cpp throw_in_test.cpp hash_test.cpp
  LINK fourlegs_league)
