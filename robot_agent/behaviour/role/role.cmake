# Role behaviours (thesis chapter 6): the positions and the decision rules of the attacker,
# supporter, striker, defender and goalie, as pure functions of small input structs.
add_library(fourlegs_role STATIC ${CMAKE_CURRENT_LIST_DIR}/src/attacker.cpp
                                 ${CMAKE_CURRENT_LIST_DIR}/src/supporter.cpp
                                 ${CMAKE_CURRENT_LIST_DIR}/src/back_off.cpp
                                 ${CMAKE_CURRENT_LIST_DIR}/src/bird_of_prey.cpp
                                 ${CMAKE_CURRENT_LIST_DIR}/src/striker.cpp
                                 ${CMAKE_CURRENT_LIST_DIR}/src/defender.cpp
                                 ${CMAKE_CURRENT_LIST_DIR}/src/goalie.cpp)
target_include_directories(fourlegs_role PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(fourlegs_role PUBLIC fourlegs_league fourlegs_ers7)
target_compile_options(fourlegs_role PRIVATE ${FOURLEGS_WARNINGS})
