# asnd: the daemon that locates registries by name and spawns them. The
# daemon is a library, so the tests link the same code the binary runs.
add_library(asnd_core STATIC
  config.cpp
  daemon.cpp
  detach.cpp
  names.cpp
  options.cpp
  pidfile.cpp
  request.cpp
  spawn.cpp)
target_include_directories(asnd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(asnd_core PUBLIC appcom asn::tcl)

add_executable(asnd main.cpp)
target_link_libraries(asnd PRIVATE asnd_core asn_version)
