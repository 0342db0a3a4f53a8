# asna's agents: the ASNA- commands, one interpreter per agent, registry connections on Tcl's
# event loop, reconnecting to a registry that restarted, the shared secret, asnd auto-start.
add_library(asna_agents STATIC
  agent.cpp
  agent_interp.cpp
  agent_messages.cpp
  agents_command.cpp
  become_commands.cpp
  client_secret.cpp
  command_support.cpp
  daemon_client.cpp
  daemon_start.cpp
  enable_commands.cpp
  history_command.cpp
  interp_command.cpp
  install.cpp
  kill_command.cpp
  link.cpp
  manager.cpp
  message_history.cpp
  note.cpp
  pv_lists.cpp
  reconnecting.cpp
  reconnection.cpp
  registration.cpp
  send_command.cpp
  sent_commands.cpp
  set_sensor_command.cpp
  skill_completed_command.cpp)
target_include_directories(asna_agents
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asna_agents PUBLIC asna_shell appcom asn::tcl)
