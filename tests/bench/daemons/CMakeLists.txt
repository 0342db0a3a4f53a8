# Benchmarks through real daemons over loopback (not ctest tests: each
# prints its figures; scripts/bench runs them all).
add_library(asn_bench_daemons STATIC daemons.cpp)
target_include_directories(asn_bench_daemons PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asn_bench_daemons PUBLIC asn_test_support appcom asn_version)
target_compile_definitions(asn_bench_daemons PRIVATE ASN_BIN_DIR="${CMAKE_BINARY_DIR}/bin")

foreach(b loop agents memory asnd)
  add_executable(bench-${b} bench_${b}.cpp)
  target_link_libraries(bench-${b} PRIVATE asn_bench_daemons)
  add_dependencies(bench-${b} asnr asnd)
endforeach()
