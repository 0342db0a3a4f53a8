# A separate peer process, so the exchange crosses a real process boundary.
add_executable(appcom-echo-peer echo_peer.cpp)
target_link_libraries(appcom-echo-peer PRIVATE appcom)

asn_add_test(appcom-integration two_processes_test.cpp LIBS appcom)
add_dependencies(appcom-integration appcom-echo-peer)
