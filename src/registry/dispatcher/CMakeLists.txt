# asn_dispatcher: the registry/dispatcher (the Appendix A inner loop, the
# role interpreters, the ASNR- commands), shared by asnr and its tests.
add_library(asn_dispatcher STATIC
  agent.cpp
  cmd_agents.cpp
  cmd_daemon.cpp
  cmd_params.cpp
  cmd_register.cpp
  cmd_spread.cpp
  cmd_state.cpp
  commands.cpp
  log_watch.cpp
  options.cpp
  pv_list.cpp
  registry.cpp
  registry_loop.cpp
  registry_runs.cpp
  safe_interp.cpp
  script.cpp
  server.cpp
  tunables.cpp
)
target_include_directories(asn_dispatcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(asn_dispatcher PUBLIC asn_network asn_logs appcom asn::tcl)
