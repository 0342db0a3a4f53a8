asn_add_test(test-logs
  text_log_test.cpp
  jsonl_log_test.cpp
  flow_limit_test.cpp
  LIBS asn_logs nlohmann_json::nlohmann_json)
# The thesis' logged runs are loaded by the same helper as the network tests.
target_include_directories(test-logs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../network)
