# The experiment runner's output (docs/experiments.md): tables, CSV, plots, progress and checks,
# on results made by hand. The experiments themselves run in scenario/.
fourlegs_add_test(experiments_test PREFIX experiments LABEL unit
  SOURCES experiment_output_test.cpp
  LINK fourlegs_experiments opencv_imgcodecs)

add_subdirectory(scenario)
