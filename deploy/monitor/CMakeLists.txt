# Pictures of a match from ground truth (the top-down rendering, the match video and the
# summary plots), and the live monitor: its model of the match, its web server and its page
# (web/).
fourlegs_add_module(fourlegs_monitor
  SOURCES src/top_down.cpp src/match_video.cpp src/summary.cpp
  PUBLIC fourlegs_league fourlegs_idl opencv_core opencv_videoio
  PRIVATE opencv_imgproc opencv_imgcodecs)

find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
set(web_files ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/monitor.js
              ${CMAKE_CURRENT_SOURCE_DIR}/web/monitor.css)
set(web_source ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(
  OUTPUT ${web_source}
  COMMAND ${CMAKE_COMMAND} "-DFILES=${web_files}" -DOUT=${web_source} -P ${CMAKE_CURRENT_SOURCE_DIR}/web_assets.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/web_assets.cmake
  COMMENT "the monitor's page"
  VERBATIM)
fourlegs_add_module(fourlegs_live_monitor
  SOURCES src/live_state.cpp src/live_server.cpp ${web_source}
  PUBLIC fourlegs_monitor nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::HTTPLIB)
