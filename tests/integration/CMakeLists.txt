# The launcher and the processes together over real DDS; the separate-hosts tests (match.hosts:
# netns) need root and skip with the reason otherwise.
fourlegs_add_test(integration_test PREFIX integration LABEL multiprocess TIMEOUT 300 PROCESSES
  SOURCES match_test.cpp netns_test.cpp match_log_test.cpp live_monitor_match_test.cpp sweep_test.cpp forgery_test.cpp
  LINK fourlegs_comms fourlegs_mcap nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs opencv_videoio
       PkgConfig::HTTPLIB)
# The checks in node (the match log's independent reader, the monitor in headless Chromium), with
# the npm packages and the browser deploy/setup.sh installs.
find_program(FOURLEGS_NODE_PROGRAM node REQUIRED)
find_program(FOURLEGS_CHROMIUM_PROGRAM chromium REQUIRED)
target_compile_definitions(integration_test PRIVATE FOURLEGS_NODE="${FOURLEGS_NODE_PROGRAM}"
                                                    FOURLEGS_JS_DIR="${PROJECT_SOURCE_DIR}/tests/js"
                                                    FOURLEGS_CHROMIUM="${FOURLEGS_CHROMIUM_PROGRAM}"
                                                    FOURLEGS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                                                    FOURLEGS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Match.EveryBadCommandLineExits2 runs the calibration tool too: build it with the tests, also in
# the sanitizer folders, which build only the processes and the tests.
add_dependencies(integration_test colour_calibrate)
