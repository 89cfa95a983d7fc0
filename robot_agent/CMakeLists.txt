# The onboard stack (DESIGN.md, "The onboard stack"): each module is a library in its own folder;
# the process (shell/) is a thin shell around them.
# The plain structs between the modules: what perception sees and the world model behaviour
# reads. Header-only, so each module builds against them alone.
add_library(fourlegs_stack_types INTERFACE)
target_include_directories(fourlegs_stack_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/perception/include
                                                          ${CMAKE_CURRENT_SOURCE_DIR}/localisation/include)
target_link_libraries(fourlegs_stack_types INTERFACE fourlegs_league fourlegs_ers7 Eigen3::Eigen)

add_subdirectory(perception)
add_subdirectory(localisation)
add_subdirectory(actuation)
add_subdirectory(behaviour/skill)
add_subdirectory(behaviour/role)
add_subdirectory(behaviour/formation)
add_subdirectory(behaviour/player)
add_subdirectory(probe)
add_subdirectory(stack)
add_subdirectory(idl)
add_subdirectory(shell)
