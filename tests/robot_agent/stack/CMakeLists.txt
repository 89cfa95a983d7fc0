fourlegs_add_test(stack_test PREFIX stack LABEL unit SOURCES stack_test.cpp LINK fourlegs_stack)
