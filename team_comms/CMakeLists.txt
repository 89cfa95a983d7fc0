add_library(fourlegs_comms STATIC
  src/topics.cpp
  src/qos.cpp
  src/validation.cpp
  src/participant.cpp
  src/endpoint.cpp
  src/fault_layer.cpp
  src/fault_transport.cpp)
target_include_directories(fourlegs_comms PUBLIC include)
target_link_libraries(fourlegs_comms PUBLIC fourlegs_idl fastrtps spdlog::spdlog PRIVATE fourlegs_league)
target_compile_options(fourlegs_comms PRIVATE ${FOURLEGS_WARNINGS})
