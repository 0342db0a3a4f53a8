# asn-log's trace reader and the subcommands that replay a trace, under
# libFuzzer, built only with -DASN_FUZZ=ON (clang). asn-log's sources but
# its main are compiled in so they carry the coverage hooks.
if(ASN_FUZZ)
  set(lt ${ASN_SOURCE_DIR}/src/registry/logtool)
  file(GLOB lt_src ${lt}/*.cpp)
  list(REMOVE_ITEM lt_src ${lt}/main.cpp)
  add_executable(fuzz-asn-log-trace trace_fuzz.cpp ${lt_src})
  target_include_directories(fuzz-asn-log-trace PRIVATE ${lt})
  target_link_libraries(fuzz-asn-log-trace PRIVATE asn_logs asn_network asn_version nlohmann_json::nlohmann_json)
  target_compile_options(fuzz-asn-log-trace PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(fuzz-asn-log-trace PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
