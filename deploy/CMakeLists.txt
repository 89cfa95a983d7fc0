# The launcher (`fourlegs`), the monitor's pictures of a match and the match log (MCAP).
add_subdirectory(monitor)
add_subdirectory(record)
add_subdirectory(sweep)
add_subdirectory(launcher)
