# The thesis's experiments at a small N (docs/experiments.md): the counts come out and the
# directions the thesis found hold; and `fourlegs experiment` writes its table, CSV and plot.
fourlegs_add_test(thesis_experiments_test PREFIX experiment LABEL scenario TIMEOUT 600 PROCESSES
  SOURCES thesis_experiments_test.cpp
  LINK fourlegs_experiments)
