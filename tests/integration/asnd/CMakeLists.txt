# asnd through its real binary: spawning stand-in registry processes, relaying,
# respawning, templates, bad input, the command line. The stand-in registry
# speaks the registry's side of the protocol, so every asnd path is reached
# with real processes whatever state the real registry is in.
add_executable(asnd-stand-in-registry stand_in_registry.cpp)
target_link_libraries(asnd-stand-in-registry PRIVATE appcom)
add_executable(asnd-ask ask.cpp)
target_link_libraries(asnd-ask PRIVATE appcom)

add_library(asnd_test_harness STATIC harness.cpp)
target_include_directories(asnd_test_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asnd_test_harness PUBLIC asn_catch_main asnd_core appcom)

asn_add_test(asnd-config config_test.cpp LIBS asnd_core)
asn_add_test(asnd-daemon spawn_test.cpp remote_test.cpp command_line_test.cpp LIBS asnd_test_harness)
add_dependencies(asnd-daemon asnd asnd-stand-in-registry asnd-ask)
