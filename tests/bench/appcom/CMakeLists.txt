# Not a ctest test: run it by hand and read the figures it prints.
add_executable(bench-appcom bench_appcom.cpp)
target_link_libraries(bench-appcom PRIVATE appcom asn_version)
