fourlegs_add_test(runtime_test PREFIX runtime LABEL unit
  SOURCES config_test.cpp input_reader_test.cpp status_file_test.cpp match_security_test.cpp
  LINK fourlegs_runtime)
