# bench-logs: what the two log writers add to a step (not a ctest test:
# it prints its figures; scripts/bench runs it).
add_executable(bench-logs bench_logs.cpp)
target_link_libraries(bench-logs PRIVATE asn_network asn_logs asn_reference asn_version)
target_include_directories(bench-logs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
