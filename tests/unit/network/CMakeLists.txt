asn_add_test(test-network
  thesis_replay_test.cpp
  effects_test.cpp
  properties_test.cpp
  events_test.cpp
  replay_test.cpp
  segments_test.cpp
  debts_test.cpp
  reference_test.cpp
  LIBS asn_network asn_reference nlohmann_json::nlohmann_json)
# segments_test.cpp and debts_test.cpp test private headers of the network library.
target_include_directories(test-network PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/src/registry/network)
