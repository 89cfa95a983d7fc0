# The cost of one world-model frame (docs/localisation.md).
add_executable(localisation_bench ${CMAKE_CURRENT_LIST_DIR}/localisation_bench.cpp)
target_link_libraries(localisation_bench PRIVATE fourlegs_localisation benchmark::benchmark)
target_compile_options(localisation_bench PRIVATE ${FOURLEGS_WARNINGS})
