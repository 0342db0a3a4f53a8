# The naive reference network (a direct transcription of algorithm.md) and
# the networks the benchmarks step: the network tests check the library
# against the reference, and bench-step times the two side by side.
add_library(asn_reference STATIC reference_network.cpp sample_networks.cpp)
target_include_directories(asn_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asn_reference PUBLIC asn_network)
