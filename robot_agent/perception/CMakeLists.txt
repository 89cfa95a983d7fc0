# The robot's vision (DESIGN.md, "perception"; docs/perception.md). The library knows nothing
# of the simulator; only the calibration tool (tools/) and the tests link fourlegs_world_sim.
fourlegs_add_module(fourlegs_perception
  SOURCES src/ball_detector.cpp src/colour_table.cpp src/field_features.cpp src/landmark_detector.cpp
          src/segmentation.cpp src/vision_pipeline.cpp
  PUBLIC fourlegs_stack_types opencv_core
  PRIVATE opencv_imgproc yaml-cpp
  # The committed calibration, found from a clean checkout without an install step.
  DEFINITIONS FOURLEGS_COLOUR_TABLE_PATH="${CMAKE_CURRENT_SOURCE_DIR}/data/colour_table.yaml")

add_subdirectory(tools)
