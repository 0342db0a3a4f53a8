# bench-asna: figures measured inside a real asna (not a ctest test).
add_executable(bench-asna bench_asna.cpp)
target_link_libraries(bench-asna PRIVATE asn_bench_daemons asn_version)
target_compile_definitions(bench-asna PRIVATE ASN_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                           ASN_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/bench_asna.tcl")
add_dependencies(bench-asna asna asnr asnd)
