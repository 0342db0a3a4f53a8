# The version every binary prints with --version.
configure_file(version.hpp.in ${CMAKE_BINARY_DIR}/generated/asn/version.hpp @ONLY)
add_library(asn_version INTERFACE)
target_include_directories(asn_version INTERFACE ${CMAKE_BINARY_DIR}/generated)

foreach(part appcom registry asnd asna)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
