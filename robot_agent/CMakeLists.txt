# The onboard stack (DESIGN.md, "The onboard stack"): each module is a library declared in its
# own .cmake file; the process (src/main.cpp) is a thin shell around them.
# The plain structs between the modules: what perception sees and the world model behaviour
# reads. Header-only, so each module builds against them alone.
add_library(fourlegs_stack_types INTERFACE)
target_include_directories(fourlegs_stack_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/perception/include
                                                          ${CMAKE_CURRENT_SOURCE_DIR}/localisation/include)
target_link_libraries(fourlegs_stack_types INTERFACE fourlegs_league fourlegs_ers7)

include(perception/perception.cmake OPTIONAL)
include(localisation/localisation.cmake OPTIONAL)
include(actuation/actuation.cmake OPTIONAL)
include(behaviour/behaviour.cmake OPTIONAL)
include(probe/probe.cmake OPTIONAL)
include(stack/stack.cmake OPTIONAL)

add_executable(robot_agent src/main.cpp)
target_link_libraries(robot_agent PRIVATE fourlegs_comms fourlegs_league fourlegs_runtime fourlegs_stack
                                          fourlegs_robot_idl fourlegs_probe)
target_compile_options(robot_agent PRIVATE ${FOURLEGS_WARNINGS})
