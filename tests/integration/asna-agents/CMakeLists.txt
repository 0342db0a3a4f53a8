# asna's agent commands against real daemons, in-process (a Tcl interpreter with the commands)
# and through the real asna binary.
if(NOT TARGET asna_agents)
  add_subdirectory(${CMAKE_SOURCE_DIR}/src/asna/agents ${CMAKE_BINARY_DIR}/asna-agents-lib)
endif()
asn_add_test(asna-agents
  agent_commands_test.cpp
  registry_failures_test.cpp
  ../scenarios/daemons.cpp
  LIBS asna_agents)
foreach(program asnd asnr)
  if(TARGET ${program})
    add_dependencies(asna-agents ${program})
  endif()
endforeach()
