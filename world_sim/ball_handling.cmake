# Ball handling (issue 3, items 5 and 6): grab, hold, slip, release and kicks; pure logic the
# physics calls once per robot per vision frame.
target_sources(fourlegs_world_sim PRIVATE src/ball_handling.cpp)
