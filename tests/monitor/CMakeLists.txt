fourlegs_add_test(monitor_test PREFIX monitor LABEL unit SOURCES monitor_test.cpp LINK fourlegs_monitor)
