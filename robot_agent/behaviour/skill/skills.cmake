# The skills of thesis chapters 2-4 (ball tracking and finding, grabbing, grab dribbling): they
# read the world model and command the actuation module; chapter 5 selects among them.
add_library(fourlegs_skills STATIC ${CMAKE_CURRENT_LIST_DIR}/src/ball_tracking.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/src/grab.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/src/grab_dribble.cpp)
target_include_directories(fourlegs_skills PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(fourlegs_skills PUBLIC fourlegs_stack_types fourlegs_actuation fourlegs_league)
target_compile_options(fourlegs_skills PRIVATE ${FOURLEGS_WARNINGS})
