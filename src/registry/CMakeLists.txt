# The registry: the skill network (pure mathematics) and its log writers.
add_subdirectory(network)
add_subdirectory(logs)
add_subdirectory(logtool)

# asnr: the registry/dispatcher.
add_subdirectory(dispatcher)
add_executable(asnr main.cpp)
target_link_libraries(asnr PRIVATE asn_dispatcher asn_version)
