add_executable(physics_bench physics_bench.cpp)
target_link_libraries(physics_bench PRIVATE fourlegs_world_sim benchmark::benchmark)
target_compile_options(physics_bench PRIVATE ${FOURLEGS_WARNINGS})
