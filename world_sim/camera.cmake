# The camera renderer (DESIGN.md, "The simulator": camera).
target_sources(fourlegs_world_sim PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/camera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/camera_renderer.cpp
)
target_link_libraries(fourlegs_world_sim PUBLIC opencv_core opencv_imgproc)
