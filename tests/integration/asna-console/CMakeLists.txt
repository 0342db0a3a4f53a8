# asna as users meet it: the console in a pseudo-terminal, scripts and pipes without one.
asn_add_test(asna-console
  console_test.cpp
  command_line_test.cpp
  pty_session.cpp
  child_process.cpp
  LIBS util asn_version)
add_dependencies(asna-console asna)
