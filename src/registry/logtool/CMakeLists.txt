# asn-log: the trace inspection tool (summary, steps, flows, plot, graph,
# diff). It reads JSONL with nlohmann/json and writes the thesis-style text
# with the logs library's own TextLog.
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json 3 CONFIG QUIET)
  if(NOT nlohmann_json_FOUND)
    message(FATAL_ERROR "nlohmann/json 3 not found: install the Debian package "
                        "'nlohmann-json3-dev', or run scripts/setup")
  endif()
endif()

add_executable(asn-log
  main.cpp
  cli.cpp
  run_reader.cpp
  json_builder.cpp
  mirror.cpp
  flow_kinds.cpp
  output.cpp
  spawn.cpp
  summary.cpp
  steps.cpp
  flows.cpp
  plot.cpp
  graph.cpp
  diff.cpp
)
target_link_libraries(asn-log PRIVATE asn_logs asn_network asn_version nlohmann_json::nlohmann_json)
