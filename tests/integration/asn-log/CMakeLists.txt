# asn-log against real traces: the thesis' runs replayed through the real
# network and JSONL writer, and (when asnr is built) written by asnr --script;
# asn-log itself is always run as a separate process.
add_library(asn_log_replay STATIC replay.cpp)
target_link_libraries(asn_log_replay PUBLIC asn_logs asn_network nlohmann_json::nlohmann_json)
target_compile_definitions(asn_log_replay PRIVATE ASN_THESIS_LOGS="${ASN_THESIS_LOGS}")

add_executable(asn-log-replay replay_main.cpp)
target_link_libraries(asn-log-replay PRIVATE asn_log_replay)

asn_add_test(asn-log-tests asn_log_test.cpp tool.cpp LIBS asn_log_replay)
add_dependencies(asn-log-tests asn-log)
# The traces come from asnr --script when the registry is part of the build.
if(TARGET asnr)
  add_dependencies(asn-log-tests asnr)
  target_compile_definitions(asn-log-tests PRIVATE ASN_HAVE_ASNR=1)
endif()
