# Reliability and security, with real daemons: bad input on every port and
# every registry command, faults injected into running agents and daemons,
# the shared-secret handshake. rel-agent is a real agent process to kill.
add_executable(rel-agent rel_agent.cpp)
target_link_libraries(rel-agent PRIVATE asn_test_support)

asn_add_test(reliability-ports ports_test.cpp LIBS asn_test_support)
add_dependencies(reliability-ports asnr asnd)
asn_add_test(reliability-commands commands_test.cpp LIBS asn_test_support)
add_dependencies(reliability-commands asnr)
asn_add_test(reliability-faults faults_test.cpp LIBS asn_test_support nlohmann_json::nlohmann_json)
add_dependencies(reliability-faults asnr asnd rel-agent asn-log)
asn_add_test(reliability-security security_test.cpp LIBS asn_test_support)
add_dependencies(reliability-security asnr asnd)
# asna's agents when their registry dies, and asna's side of the handshake (the asna binary).
asn_add_test(reliability-asna asna_test.cpp LIBS asn_test_support)
add_dependencies(reliability-asna asna asnr asnd)
