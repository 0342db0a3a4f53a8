# appcom: the wire every binary shares.
add_library(appcom STATIC
  errors.cpp
  frame.cpp
  parser.cpp
  endpoint.cpp
  connection.cpp
  listener.cpp
  event_loop.cpp
  poll_awake.cpp
  socket.cpp
  log.cpp
  throttle.cpp
  limits.cpp
  secret.cpp
  text_file.cpp
  registry_name.cpp)
target_include_directories(appcom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The shared-secret handshake's HMAC-SHA256 and random challenges.
find_package(OpenSSL COMPONENTS Crypto)
if(NOT OpenSSL_FOUND)
  message(FATAL_ERROR "appcom needs OpenSSL's libcrypto for the shared-secret handshake: "
                      "install the Debian package libssl-dev (scripts/setup does)")
endif()
target_link_libraries(appcom PUBLIC Threads::Threads PRIVATE OpenSSL::Crypto)
