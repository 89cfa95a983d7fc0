# Writes data/colour_table.yaml from rendered, labelled images (docs/perception.md).
fourlegs_add_executable(colour_calibrate
  SOURCES colour_calibrate.cpp
  LINK fourlegs_perception fourlegs_world_sim fourlegs_runtime CLI11::CLI11)
