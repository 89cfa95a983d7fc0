# The launcher (`fourlegs`) and the monitor's pictures of a match.
add_subdirectory(monitor)
add_subdirectory(launcher)
