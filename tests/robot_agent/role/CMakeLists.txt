fourlegs_add_test(role_test PREFIX role LABEL unit SOURCES role_test.cpp LINK fourlegs_role)
