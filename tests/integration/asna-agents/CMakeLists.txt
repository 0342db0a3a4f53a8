# asna's agent commands against real daemons, in-process (a Tcl interpreter with the commands)
# and through the real asna binary.
asn_add_test(asna-agents
  agent_commands_test.cpp
  registry_failures_test.cpp
  churn_test.cpp
  busy_registry_test.cpp
  names_test.cpp
  scripts_test.cpp
  ../scenarios/daemons.cpp
  LIBS asna_agents asn_test_support)
# The console, in a pseudo-terminal, with the console tests' pty driver.
asn_add_test(asna-agents-console
  completion_test.cpp
  ../asna-console/pty_session.cpp
  ../scenarios/daemons.cpp
  LIBS appcom asn::tcl util)
foreach(program asna asnd asnr)
  if(TARGET ${program})
    add_dependencies(asna-agents ${program})
    add_dependencies(asna-agents-console ${program})
  endif()
endforeach()
