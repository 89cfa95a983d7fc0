# Pictures of a match from ground truth: the top-down rendering and the match video.
fourlegs_add_module(fourlegs_monitor
  SOURCES src/top_down.cpp src/match_video.cpp
  PUBLIC fourlegs_league fourlegs_idl opencv_core opencv_videoio
  PRIVATE opencv_imgproc opencv_imgcodecs)
