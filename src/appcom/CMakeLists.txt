# appcom: the wire every binary shares.
add_library(appcom STATIC
  errors.cpp
  frame.cpp
  parser.cpp
  endpoint.cpp
  connection.cpp
  listener.cpp
  event_loop.cpp
  socket.cpp
  log.cpp
  limits.cpp)
target_include_directories(appcom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(appcom PUBLIC Threads::Threads)
