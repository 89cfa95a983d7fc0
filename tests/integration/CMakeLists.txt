add_executable(match_test match_test.cpp)
target_link_libraries(match_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs opencv_videoio)
target_compile_options(match_test PRIVATE ${FOURLEGS_WARNINGS})
target_compile_definitions(match_test PRIVATE FOURLEGS_BIN_DIR="$<TARGET_FILE_DIR:fourlegs>")
add_dependencies(match_test fourlegs world_sim game_controller robot_agent)
gtest_discover_tests(match_test TEST_PREFIX "integration." PROPERTIES LABELS multiprocess TIMEOUT 180)

# Separate hosts (match.hosts: netns): needs root; skips with the reason otherwise.
add_executable(netns_test netns_test.cpp)
target_link_libraries(netns_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_options(netns_test PRIVATE ${FOURLEGS_WARNINGS})
target_compile_definitions(netns_test PRIVATE FOURLEGS_BIN_DIR="$<TARGET_FILE_DIR:fourlegs>")
add_dependencies(netns_test fourlegs world_sim game_controller robot_agent)
gtest_discover_tests(netns_test TEST_PREFIX "netns." PROPERTIES LABELS multiprocess TIMEOUT 300)

# The scenarios of deploy/scenarios, each a whole real-time match checked by its script.
add_executable(scenarios_test scenarios_test.cpp)
target_link_libraries(scenarios_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_options(scenarios_test PRIVATE ${FOURLEGS_WARNINGS})
target_compile_definitions(scenarios_test PRIVATE FOURLEGS_BIN_DIR="$<TARGET_FILE_DIR:fourlegs>"
                                                  FOURLEGS_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/deploy/scenarios")
add_dependencies(scenarios_test fourlegs world_sim game_controller robot_agent)
gtest_discover_tests(scenarios_test TEST_PREFIX "scenario." PROPERTIES LABELS multiprocess TIMEOUT 360)
