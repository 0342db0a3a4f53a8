# asn_network: the skill network. Pure mathematics: no I/O, no Tcl, no
# sockets, nothing else of the project.
add_library(asn_network STATIC
  crew.cpp
  describe.cpp
  network.cpp
  observer.cpp
  params.cpp
  queries.cpp
  replay.cpp
  skills.cpp
  spread_effects.cpp
  spread_thesis.cpp
  step.cpp
)
target_include_directories(asn_network PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(asn_network PRIVATE Threads::Threads)
