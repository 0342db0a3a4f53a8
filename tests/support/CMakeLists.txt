# asn_test_support: a client that speaks the registry's protocol, and real
# child processes, for integration tests.
add_library(asn_test_support STATIC agent_client.cpp process.cpp)
target_include_directories(asn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(asn_test_support PUBLIC appcom)
