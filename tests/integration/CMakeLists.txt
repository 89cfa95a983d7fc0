# The launcher and the processes together over real DDS; the separate-hosts tests (match.hosts:
# netns) need root and skip with the reason otherwise.
fourlegs_add_test(integration_test PREFIX integration LABEL multiprocess TIMEOUT 300 PROCESSES
  SOURCES match_test.cpp netns_test.cpp
  LINK fourlegs_comms nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs opencv_videoio)
# Match.EveryBadCommandLineExits2 runs the calibration tool too: build it with the tests, also in
# the sanitizer folders, which build only the processes and the tests.
add_dependencies(integration_test colour_calibrate)
