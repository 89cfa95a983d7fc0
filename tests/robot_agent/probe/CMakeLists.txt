# The probe's answers, and the recorded situations of data/probe_cases.jsonl.
fourlegs_add_test(probe_test PREFIX probe LABEL unit SOURCES probe_test.cpp
  LINK fourlegs_probe fourlegs_player
  DEFINITIONS FOURLEGS_PROBE_CASES="${CMAKE_CURRENT_SOURCE_DIR}/data/probe_cases.jsonl")
