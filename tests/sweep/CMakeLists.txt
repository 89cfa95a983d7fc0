# Sweeps: the plan reader's errors, the statistics against closed forms and tables, and the
# summary of a sweep folder made by hand (finished, failed and missing matches).
fourlegs_add_test(sweep_test PREFIX sweep LABEL unit TIMEOUT 120
  SOURCES plan_test.cpp stats_test.cpp summary_test.cpp
  LINK fourlegs_sweep opencv_core opencv_imgcodecs
  DEFINITIONS FOURLEGS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
