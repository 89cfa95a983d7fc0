include(GoogleTest)
# Labels: "unit" runs in seconds with no other process; "multiprocess" starts real
# processes over real DDS. `ctest -L unit` is the fast loop; CI runs everything.
add_subdirectory(league)
add_subdirectory(team_comms)
add_subdirectory(integration)
add_subdirectory(interop)
