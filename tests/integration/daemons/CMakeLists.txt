# End to end through both daemons: agents find their registry through asnd,
# which spawns the real asnr, then drive the thesis' runs over the network.
asn_add_test(daemons daemons_test.cpp
  LIBS asnd_test_harness asn_test_support nlohmann_json::nlohmann_json)
# The thesis' runs as registry commands, shared with the registry's own tests.
target_include_directories(daemons PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../asnr)
add_dependencies(daemons asnd asnr)
