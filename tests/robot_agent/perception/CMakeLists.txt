# Vision on images the simulator's camera renders.
fourlegs_add_test(perception_test PREFIX perception LABEL unit SOURCES perception_test.cpp
  LINK fourlegs_perception fourlegs_world_sim)
