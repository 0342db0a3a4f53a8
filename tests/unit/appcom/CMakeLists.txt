asn_add_test(appcom-unit
  frame_test.cpp
  endpoint_test.cpp
  errors_test.cpp
  connection_test.cpp
  event_loop_test.cpp
  log_test.cpp
  throttle_test.cpp
  LIBS appcom)
