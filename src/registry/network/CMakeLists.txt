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
# The step is the hot path of every run. At -O3 (more inlining, vectorized
# passes over the activations) it runs 7 % fewer instructions and 12 % fewer
# loads at 10,000 skills, with the same numbers to the bit (no fast-math).
# Not in the sanitizer build, which stays at -O1.
if(CMAKE_BUILD_TYPE MATCHES "^(RelWithDebInfo|Release)$" AND NOT ASN_SANITIZE)
  target_compile_options(asn_network PRIVATE -O3)
endif()
