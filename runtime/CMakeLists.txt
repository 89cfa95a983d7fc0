# What every process shell shares: signals, logging, config, status files.
add_library(fourlegs_runtime STATIC
  src/shutdown.cpp
  src/logging.cpp
  src/config.cpp
  src/shell.cpp
  src/input_reader.cpp)
target_include_directories(fourlegs_runtime PUBLIC include)
target_link_libraries(fourlegs_runtime PUBLIC fourlegs_comms fourlegs_league yaml-cpp spdlog::spdlog CLI11::CLI11
                                              nlohmann_json::nlohmann_json)
target_compile_options(fourlegs_runtime PRIVATE ${FOURLEGS_WARNINGS})
