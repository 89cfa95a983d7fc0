# The match log: the MCAP writer and reader on files they make and damage, and the recorder over
# real Fast DDS in one process.
fourlegs_add_test(record_test PREFIX record LABEL unit TIMEOUT 120
  SOURCES mcap_test.cpp recorder_test.cpp
  LINK fourlegs_recorder)
