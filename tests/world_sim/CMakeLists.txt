fourlegs_add_test(world_sim_test PREFIX world_sim LABEL unit
  SOURCES frame_barrier_test.cpp simulation_test.cpp physics_test.cpp walk_model_test.cpp head_model_test.cpp
          ball_handling_test.cpp camera_test.cpp sim_idl_test.cpp fingerprint_test.cpp
  LINK fourlegs_world_sim fourlegs_fingerprint fourlegs_sim_idl)
