fourlegs_add_test(localisation_test PREFIX localisation LABEL unit SOURCES localisation_test.cpp
  LINK fourlegs_localisation)
