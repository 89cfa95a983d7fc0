fourlegs_add_test(robot_idl_test PREFIX robot_idl LABEL unit SOURCES robot_idl_test.cpp LINK fourlegs_robot_idl)
