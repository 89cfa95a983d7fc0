# The pictures of a match, and the live monitor's model and web server over real HTTP on loopback.
fourlegs_add_test(monitor_test PREFIX monitor LABEL unit TIMEOUT 60 SOURCES monitor_test.cpp live_monitor_test.cpp
  LINK fourlegs_monitor fourlegs_live_monitor PkgConfig::HTTPLIB)
