# The thesis' scenarios, each run by itself through real asnd, asnr and asna processes.
asn_add_test(scenarios
  scenarios_test.cpp
  daemons.cpp
  LIBS appcom asn::tcl nlohmann_json::nlohmann_json)
foreach(program asna asnd asnr)
  if(TARGET ${program})
    add_dependencies(scenarios ${program})
  endif()
endforeach()
