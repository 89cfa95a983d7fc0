fourlegs_add_test(ers7_test PREFIX ers7 LABEL unit SOURCES ers7_facts_test.cpp LINK fourlegs_ers7)
