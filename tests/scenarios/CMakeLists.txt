# The scenarios of deploy/scenarios, each a whole real-time match checked by its script.
fourlegs_add_test(scenarios_test PREFIX scenario LABEL scenario TIMEOUT 360 PROCESSES
  SOURCES scenarios_test.cpp
  LINK nlohmann_json::nlohmann_json
  DEFINITIONS FOURLEGS_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/deploy/scenarios")

# Reproducible lock-step matches (docs/determinism.md): whole 4 v 4 matches played twice and
# compared, in the optimised build beside the scenarios.
fourlegs_add_test(determinism_test PREFIX determinism LABEL scenario TIMEOUT 600 PROCESSES
  SOURCES determinism_test.cpp
  LINK nlohmann_json::nlohmann_json)
