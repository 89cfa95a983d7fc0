# The scenarios of deploy/scenarios, each a whole real-time match checked by its script.
fourlegs_add_test(scenarios_test PREFIX scenario LABEL scenario TIMEOUT 360 PROCESSES
  SOURCES scenarios_test.cpp
  LINK nlohmann_json::nlohmann_json
  DEFINITIONS FOURLEGS_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/deploy/scenarios")
