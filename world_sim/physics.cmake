# The simulator's physics core (ODE) with its pure walk-engine and head models.
target_sources(fourlegs_world_sim PRIVATE src/physics/walk_model.cpp src/physics/head_model.cpp
                                          src/physics/physics.cpp)
target_link_libraries(fourlegs_world_sim PUBLIC PkgConfig::ODE)
