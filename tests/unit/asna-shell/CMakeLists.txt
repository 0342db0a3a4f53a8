# The shell's parts on their own: waiting and Ctrl-C, completion, history, options.
asn_add_test(asna-shell
  wait_test.cpp
  completion_test.cpp
  history_test.cpp
  options_test.cpp
  LIBS asna_shell)
target_include_directories(asna-shell PRIVATE ${ASN_SOURCE_DIR}/src/asna)
