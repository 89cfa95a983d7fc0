# Localisation and the world model (DESIGN.md, "The onboard stack"): self localisation, the
# ball filter, the GPS obstacles and the WorldModel behaviour reads. Eigen only: no DDS, no
# OpenCV, no simulator.
add_library(fourlegs_localisation STATIC
  ${CMAKE_CURRENT_LIST_DIR}/src/ball_filter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/gps_obstacles.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/self_localisation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/world_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/world_model_builder.cpp
)
target_link_libraries(fourlegs_localisation PUBLIC fourlegs_stack_types Eigen3::Eigen)
target_compile_options(fourlegs_localisation PRIVATE ${FOURLEGS_WARNINGS})
