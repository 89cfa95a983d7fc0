# The ERS-7 platform (reference-facts, "Head"): camera model and head kinematics. Shared by the
# simulator, which renders from the camera pose of the actual joints, and by the robot, which
# projects what it sees through the same model and aims its head with the inverse kinematics.
add_library(fourlegs_ers7 STATIC src/camera_model.cpp src/head_kinematics.cpp)
target_include_directories(fourlegs_ers7 PUBLIC include)
target_link_libraries(fourlegs_ers7 PUBLIC fourlegs_league Eigen3::Eigen)
target_compile_options(fourlegs_ers7 PRIVATE ${FOURLEGS_WARNINGS})
