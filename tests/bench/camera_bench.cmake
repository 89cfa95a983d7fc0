add_executable(camera_bench ${CMAKE_CURRENT_LIST_DIR}/camera_bench.cpp)
target_link_libraries(camera_bench PRIVATE fourlegs_world_sim benchmark::benchmark)
target_compile_options(camera_bench PRIVATE ${FOURLEGS_WARNINGS})
