# asn_logs: the two observers that write a network's run (text and JSONL)
# to a stream the caller opened.
add_library(asn_logs STATIC
  sink.cpp
  json.cpp
  jsonl_log.cpp
  text_log.cpp
  skill_keys.cpp
)
target_include_directories(asn_logs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(asn_logs PUBLIC asn_network)
