# The command lines of the scripts in scripts/, each run from a copy whose
# neighbours (scripts/build, scripts/setup) exit at once, so nothing is
# built or installed by a test.
asn_add_test(scripts-command-line command_line_test.cpp LIBS asn_test_support)
# The scenario scripts' command lines run through the real asna.
if(TARGET asna)
  add_dependencies(scripts-command-line asna)
endif()
