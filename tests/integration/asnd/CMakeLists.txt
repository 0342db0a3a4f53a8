# asnd through its real binary: spawning the real asnr, relaying, respawning,
# templates, bad input, the command line. asnd-faulty-registry is a registry
# that fails in the ways the real one does not (exits, hangs, falls silent),
# so asnd's paths for those are reached with real processes too.
add_executable(asnd-faulty-registry faulty_registry.cpp)
target_link_libraries(asnd-faulty-registry PRIVATE appcom)
add_executable(asnd-ask ask.cpp)
target_link_libraries(asnd-ask PRIVATE appcom)

add_library(asnd_test_harness STATIC harness.cpp)
target_include_directories(asnd_test_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asnd_test_harness PUBLIC asn_catch_main asnd_core appcom asn_test_support)

asn_add_test(asnd-config config_test.cpp LIBS asnd_core)
asn_add_test(asnd-daemon spawn_test.cpp remote_test.cpp command_line_test.cpp LIBS asnd_test_harness)
add_dependencies(asnd-daemon asnd asnr asnd-faulty-registry asnd-ask)
