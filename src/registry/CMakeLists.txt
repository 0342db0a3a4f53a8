# The registry: the skill network (pure mathematics) and its log writers.
add_subdirectory(network)
add_subdirectory(logs)
add_subdirectory(logtool)
