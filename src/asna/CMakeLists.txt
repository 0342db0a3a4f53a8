# asna: the agent manager. The shell (console, history, completion, Ctrl-C, waiting) is a
# library, so unit tests and the agent commands link the same code the binary runs.
add_library(asna_shell STATIC
  completion.cpp
  console.cpp
  console_output.cpp
  error_code.cpp
  evaluate.cpp
  history.cpp
  interrupt.cpp
  options.cpp
  shell_commands.cpp
  stdin_commands.cpp
  wait.cpp)
target_include_directories(asna_shell
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(asna_shell PUBLIC asn::tcl asn::readline Threads::Threads)

add_subdirectory(agents)

add_executable(asna main.cpp)
target_link_libraries(asna PRIVATE asna_shell asna_agents asn_version)
