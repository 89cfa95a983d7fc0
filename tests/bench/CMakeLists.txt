# Benchmarks print figures; they are run by hand (README, "Benchmarks"), not by ctest.
fourlegs_add_bench(camera_bench SOURCES camera_bench.cpp LINK fourlegs_world_sim benchmark::benchmark)
fourlegs_add_bench(physics_bench SOURCES physics_bench.cpp LINK fourlegs_world_sim benchmark::benchmark)
fourlegs_add_bench(simulation_bench SOURCES simulation_bench.cpp LINK fourlegs_world_sim benchmark::benchmark)
fourlegs_add_bench(perception_bench SOURCES perception_bench.cpp
  LINK fourlegs_perception fourlegs_world_sim benchmark::benchmark)
fourlegs_add_bench(localisation_bench SOURCES localisation_bench.cpp
  LINK fourlegs_localisation benchmark::benchmark)
# Vision and localisation against ground truth over simulated play.
fourlegs_add_bench(perception_accuracy_bench SOURCES perception_accuracy_bench.cpp
  LINK fourlegs_sim_support CLI11::CLI11)
# The team in lock-step play under the referee: blue's localisation over many seeds, fast.
fourlegs_add_bench(play_bench SOURCES play_bench.cpp LINK fourlegs_sim_support CLI11::CLI11)
# Whole matches through the launcher: the match speed and the seeded evaluation (docs/evaluation.md).
fourlegs_add_bench(comms_latency_bench SOURCES comms_latency_bench.cpp LINK fourlegs_comms fourlegs_sim_support)
fourlegs_add_bench(match_bench PROCESSES SOURCES match_bench.cpp LINK fourlegs_sim_support nlohmann_json::nlohmann_json)
fourlegs_add_bench(evaluation_bench PROCESSES SOURCES evaluation_bench.cpp LINK nlohmann_json::nlohmann_json)
