# libFuzzer targets for appcom, built only with -DASN_FUZZ=ON (clang).
# Each fuzz-* binary lands in bin/, where scripts/fuzz finds and runs it.
if(ASN_FUZZ)
  set(appcom_src ${ASN_SOURCE_DIR}/src/appcom)
  # The parser's sources are compiled in directly so they carry the fuzzer's coverage hooks.
  add_executable(fuzz-frame frame_fuzz.cpp
    ${appcom_src}/parser.cpp ${appcom_src}/frame.cpp ${appcom_src}/errors.cpp)
  target_include_directories(fuzz-frame PRIVATE ${appcom_src}/include)
  target_compile_options(fuzz-frame PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(fuzz-frame PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
