fourlegs_add_test(actuation_test PREFIX actuation LABEL unit SOURCES actuation_test.cpp
  LINK fourlegs_actuation fourlegs_actuation_idl)
