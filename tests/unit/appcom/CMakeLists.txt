asn_add_test(appcom-unit
  frame_test.cpp
  endpoint_test.cpp
  errors_test.cpp
  connection_test.cpp
  event_loop_test.cpp
  log_test.cpp
  throttle_test.cpp
  listen_order_test.cpp
  LIBS appcom)
# The socket helpers are internal to appcom; their pure parts are tested here.
target_include_directories(appcom-unit PRIVATE ${PROJECT_SOURCE_DIR}/src/appcom)
