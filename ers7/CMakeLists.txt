# The ERS-7 platform (DESIGN.md, "House style": robot platform facts have one home): camera model
# and head kinematics (reference-facts, "Head"), the walk types and their limits, the kick
# catalogue, and the body with the grab's reach. Shared by the simulator, which renders from the
# camera pose of the actual joints and moves, grabs and kicks by these facts, and by the robot,
# which projects what it sees through the same model, aims its head with the inverse kinematics
# and plans its walks, grabs and kicks by the same facts.
fourlegs_add_module(fourlegs_ers7
  SOURCES src/camera_model.cpp src/head_kinematics.cpp src/walk.cpp
  PUBLIC fourlegs_league Eigen3::Eigen)
