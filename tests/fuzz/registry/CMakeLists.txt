# The registry's command path under libFuzzer, built only with -DASN_FUZZ=ON
# (clang): frames from appcom's parser evaluated by the dispatcher's role
# interpreters against a fresh small network. The dispatcher's and the
# parser's sources are compiled in so they carry the coverage hooks.
if(ASN_FUZZ)
  set(disp ${ASN_SOURCE_DIR}/src/registry/dispatcher)
  set(appcom_src ${ASN_SOURCE_DIR}/src/appcom)
  # Every dispatcher source but the ones that own sockets, files or the
  # command line, so a new part of the command path is fuzzed without
  # being listed here.
  file(GLOB disp_src ${disp}/*.cpp)
  list(REMOVE_ITEM disp_src ${disp}/log_watch.cpp ${disp}/options.cpp ${disp}/script.cpp ${disp}/server.cpp)
  add_executable(fuzz-registry-command registry_command_fuzz.cpp ${disp_src}
    ${appcom_src}/parser.cpp ${appcom_src}/frame.cpp ${appcom_src}/errors.cpp)
  target_include_directories(fuzz-registry-command PRIVATE ${disp}/include ${disp} ${appcom_src}/include)
  target_link_libraries(fuzz-registry-command PRIVATE asn_network asn_logs appcom asn::tcl)
  target_compile_options(fuzz-registry-command PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(fuzz-registry-command PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
