# DDS participants, QoS profiles, typed endpoints, validation at the boundary and the fault
# layer beneath DDS (docs/faults.md).
fourlegs_add_module(fourlegs_comms
  SOURCES src/topics.cpp src/qos.cpp src/validation.cpp src/participant.cpp src/shared_memory.cpp src/endpoint.cpp src/fault_layer.cpp src/frame_delivery.cpp
          src/security.cpp
          src/fault_transport.cpp src/identity.cpp
  PUBLIC fourlegs_idl fastrtps spdlog::spdlog
  PRIVATE fourlegs_league nlohmann_json::nlohmann_json OpenSSL::Crypto)
