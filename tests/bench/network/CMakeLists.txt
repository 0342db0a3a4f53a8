# bench-step: steps/s and ns per link-visit of the skill network, beside the
# naive reference step (not a ctest test).
add_executable(bench-step bench_step.cpp)
target_link_libraries(bench-step PRIVATE asn_network asn_logs asn_reference asn_version)
target_include_directories(bench-step PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
