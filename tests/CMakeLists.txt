# One compiled Catch2 main shared by every unit test binary (Catch2 v2 is
# header-only; compiling its main once keeps the build fast).
add_library(asn_catch_main STATIC catch_main.cpp)
target_link_libraries(asn_catch_main PUBLIC Catch2::Catch2)
# Catch2's own std::regex use trips g++ 12's false maybe-uninitialized warning
# under the sanitizers; the warning is about Catch2's code, not ours.
if(ASN_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(asn_catch_main PRIVATE -Wno-maybe-uninitialized)
endif()
target_compile_definitions(asn_catch_main PUBLIC
  ASN_SHARED_DIR="${ASN_SHARED_DIR}"
  ASN_SOURCE_DIR="${ASN_SOURCE_DIR}"
  ASN_BIN_DIR="${CMAKE_BINARY_DIR}/bin")

# asn_add_test(NAME src... LIBS lib...): a Catch2 binary whose test cases
# ctest discovers one by one.
function(asn_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE asn_catch_main ${T_LIBS})
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(support)

# Each component's tests live in their own folder with their own CMakeLists.txt.
set(kinds unit integration fuzz)
if(ASN_BUILD_BENCH)
  list(APPEND kinds bench)
endif()
foreach(kind ${kinds})
  file(GLOB parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${kind}
       ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
  list(SORT parts)
  foreach(part ${parts})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${part}/CMakeLists.txt)
      add_subdirectory(${kind}/${part})
    endif()
  endforeach()
endforeach()
