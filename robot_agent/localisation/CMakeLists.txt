# Localisation and the world model (DESIGN.md, "The onboard stack"): self localisation, the
# ball filter, the GPS obstacles and the WorldModel behaviour reads. Eigen only: no DDS, no
# OpenCV, no simulator. Its headers are the stack's types (fourlegs_stack_types).
fourlegs_add_module(fourlegs_localisation
  SOURCES src/ball_filter.cpp src/gps_obstacles.cpp src/self_localisation.cpp src/world_model.cpp
          src/world_model_builder.cpp
  PUBLIC fourlegs_stack_types)
