# Pictures of a match from ground truth: the top-down rendering and the match video.
add_library(fourlegs_monitor STATIC src/top_down.cpp src/match_video.cpp)
target_include_directories(fourlegs_monitor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fourlegs_monitor PUBLIC fourlegs_league fourlegs_idl opencv_core opencv_imgproc opencv_imgcodecs
                                              opencv_videoio)
target_compile_options(fourlegs_monitor PRIVATE ${FOURLEGS_WARNINGS})
