# The simulator (DESIGN.md, "The simulator"): the lock-step frame barrier, the simulation that
# owns the ODE physics (with the pure walk-engine and head models), ball handling (grab, hold,
# slip, release and kicks, called once per robot per vision frame) and the camera renderer.
fourlegs_add_module(fourlegs_world_sim
  SOURCES src/frame_barrier.cpp src/simulation.cpp src/physics/walk_model.cpp src/physics/head_model.cpp
          src/physics/physics.cpp src/ball_handling.cpp src/camera.cpp src/camera_renderer.cpp
  PUBLIC fourlegs_league fourlegs_ers7 fourlegs_fingerprint fourlegs_reality_gap Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc PkgConfig::ODE)

add_subdirectory(fingerprint)
add_subdirectory(gap)
add_subdirectory(idl)
add_subdirectory(shell)
