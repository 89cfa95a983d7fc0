# What every process shell shares: signals, logging, config, status files, the console reader.
fourlegs_add_module(fourlegs_runtime
  SOURCES src/shutdown.cpp src/logging.cpp src/config.cpp src/yaml_mapping.cpp src/shell.cpp src/input_reader.cpp
          src/match_security.cpp
  PUBLIC fourlegs_comms fourlegs_league fourlegs_reality_gap CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp spdlog::spdlog)
