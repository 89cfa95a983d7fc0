add_executable(perception_bench ${CMAKE_CURRENT_LIST_DIR}/perception_bench.cpp)
target_link_libraries(perception_bench PRIVATE fourlegs_perception fourlegs_world_sim benchmark::benchmark)
target_compile_options(perception_bench PRIVATE ${FOURLEGS_WARNINGS})
