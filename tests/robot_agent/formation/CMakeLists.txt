fourlegs_add_test(formation_test PREFIX formation LABEL unit SOURCES formation_test.cpp LINK fourlegs_formation)
