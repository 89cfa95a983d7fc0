# Attacker action selection (thesis chapter 5): pure decision logic over small input structs,
# so it depends on the league's geometry and the ERS-7's grab reach only.
add_library(fourlegs_action_selection STATIC ${CMAKE_CURRENT_LIST_DIR}/src/action_selection.cpp
                                             ${CMAKE_CURRENT_LIST_DIR}/src/action_selection_field.cpp)
target_include_directories(fourlegs_action_selection PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(fourlegs_action_selection PUBLIC fourlegs_league fourlegs_ers7)
target_compile_options(fourlegs_action_selection PRIVATE ${FOURLEGS_WARNINGS})
