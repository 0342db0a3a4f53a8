# asnr --script under libFuzzer, built only with -DASN_FUZZ=ON (clang): a
# whole script file read, split into commands and evaluated, its logs
# written. The dispatcher's sources but the ones that own sockets or the
# command line are compiled in so they carry the coverage hooks.
if(ASN_FUZZ)
  set(disp ${ASN_SOURCE_DIR}/src/registry/dispatcher)
  file(GLOB disp_src ${disp}/*.cpp)
  list(REMOVE_ITEM disp_src ${disp}/options.cpp ${disp}/server.cpp)
  add_executable(fuzz-asnr-script script_fuzz.cpp ${disp_src})
  target_include_directories(fuzz-asnr-script PRIVATE ${disp}/include ${disp})
  target_link_libraries(fuzz-asnr-script PRIVATE asn_network asn_logs appcom asn::tcl)
  target_compile_options(fuzz-asnr-script PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(fuzz-asnr-script PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
