# Benchmarks print figures; they are run by hand (see README), not by ctest.
add_executable(match_bench match_bench.cpp)
target_link_libraries(match_bench PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(match_bench PRIVATE ${FOURLEGS_WARNINGS})
add_dependencies(match_bench fourlegs)

include(camera_bench.cmake OPTIONAL)
include(physics_bench.cmake OPTIONAL)

add_executable(simulation_bench simulation_bench.cpp)
target_link_libraries(simulation_bench PRIVATE fourlegs_world_sim benchmark::benchmark)
target_compile_options(simulation_bench PRIVATE ${FOURLEGS_WARNINGS})

include(perception_bench.cmake OPTIONAL)
include(localisation_bench.cmake OPTIONAL)

# Vision and localisation against ground truth over simulated play (issue 5).
if(TARGET fourlegs_accuracy_harness)
  add_executable(perception_accuracy_bench perception_accuracy_bench.cpp)
  target_link_libraries(perception_accuracy_bench PRIVATE fourlegs_accuracy_harness CLI11::CLI11)
  target_compile_options(perception_accuracy_bench PRIVATE ${FOURLEGS_WARNINGS})
endif()

# Issue 7's evaluation: seeded full matches through the launcher.
add_executable(evaluation_bench evaluation_bench.cpp)
target_link_libraries(evaluation_bench PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(evaluation_bench PRIVATE ${FOURLEGS_WARNINGS})
add_dependencies(evaluation_bench fourlegs)
