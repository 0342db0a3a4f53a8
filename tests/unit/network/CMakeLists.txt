asn_add_test(test-network
  thesis_replay_test.cpp
  effects_test.cpp
  properties_test.cpp
  events_test.cpp
  LIBS asn_network nlohmann_json::nlohmann_json)
target_include_directories(test-network PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
