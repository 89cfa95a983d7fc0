# The robot's vision (DESIGN.md, "perception"; docs/perception.md). The library knows nothing
# of the simulator; only the calibration tool and the tests link fourlegs_world_sim.
add_library(fourlegs_perception STATIC
  ${CMAKE_CURRENT_LIST_DIR}/src/ball_detector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/colour_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/field_features.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/landmark_detector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/segmentation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/vision_pipeline.cpp
)
target_include_directories(fourlegs_perception PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(fourlegs_perception
  PUBLIC fourlegs_stack_types opencv_core Eigen3::Eigen
  PRIVATE opencv_imgproc yaml-cpp)
# The committed calibration, found from a clean checkout without an install step.
target_compile_definitions(fourlegs_perception
  PRIVATE FOURLEGS_COLOUR_TABLE_PATH="${CMAKE_CURRENT_LIST_DIR}/data/colour_table.yaml")
target_compile_options(fourlegs_perception PRIVATE ${FOURLEGS_WARNINGS})

# Writes data/colour_table.yaml from rendered, labelled images (docs/perception.md).
add_executable(colour_calibrate ${CMAKE_CURRENT_LIST_DIR}/tools/colour_calibrate.cpp)
target_link_libraries(colour_calibrate PRIVATE fourlegs_perception fourlegs_world_sim CLI11::CLI11)
target_compile_options(colour_calibrate PRIVATE ${FOURLEGS_WARNINGS})
