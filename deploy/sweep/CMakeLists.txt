# Sweeps: a plan of many matches (variants, seeds, repeats) and their summary with confidence
# intervals and tests (docs/sweeps.md). The engines that play the matches are the launcher's.
fourlegs_add_module(fourlegs_sweep
  SOURCES src/plan.cpp src/stats.cpp src/summary.cpp
  PUBLIC fourlegs_runtime nlohmann_json::nlohmann_json
  PRIVATE fourlegs_league yaml-cpp opencv_core opencv_imgproc opencv_imgcodecs)
