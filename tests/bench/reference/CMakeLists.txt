# The naive reference step and the networks the benchmarks step (not a
# ctest test): bench-step compares the library with it.
add_library(asn_bench_reference STATIC reference_network.cpp sample_networks.cpp)
target_include_directories(asn_bench_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asn_bench_reference PUBLIC asn_network)
