# Formation and strategy behaviours (thesis chapter 7): the two formations, time to reach
# ball and position, the role criteria and the role decision, wireless down and distributed
# ball finding. Pure functions of small input structs; chapter 6's positions come from
# fourlegs_role.
add_library(fourlegs_formation STATIC ${CMAKE_CURRENT_LIST_DIR}/src/formation.cpp
                                      ${CMAKE_CURRENT_LIST_DIR}/src/time_to_reach.cpp
                                      ${CMAKE_CURRENT_LIST_DIR}/src/positions.cpp
                                      ${CMAKE_CURRENT_LIST_DIR}/src/role_criteria.cpp
                                      ${CMAKE_CURRENT_LIST_DIR}/src/role_decision.cpp
                                      ${CMAKE_CURRENT_LIST_DIR}/src/wireless_down.cpp
                                      ${CMAKE_CURRENT_LIST_DIR}/src/ball_finding.cpp)
target_include_directories(fourlegs_formation PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(fourlegs_formation PUBLIC fourlegs_role fourlegs_league)
target_compile_options(fourlegs_formation PRIVATE ${FOURLEGS_WARNINGS})
