# Validation, QoS and typed endpoints, and the fault layer beneath DDS: pure rule tests plus
# in-process participants over loopback.
fourlegs_add_test(team_comms_test PREFIX team_comms LABEL unit TIMEOUT 60
  SOURCES validation_test.cpp comms_test.cpp fault_layer_test.cpp frame_delivery_test.cpp identity_test.cpp
          shared_memory_test.cpp
  LINK fourlegs_comms)
