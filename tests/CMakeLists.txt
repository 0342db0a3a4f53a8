# One compiled Catch2 main shared by every unit test binary (Catch2 v2 is
# header-only; compiling its main once keeps the build fast). It is Catch2's
# own runner, not code of ours to debug or to check, so it is built at -O1
# without debug information and without the sanitizers: a third of the time
# it took with them, a half of -O2 -g.
add_library(asn_catch_main STATIC catch_main.cpp)
target_link_libraries(asn_catch_main PUBLIC Catch2::Catch2)
target_compile_options(asn_catch_main PRIVATE -O1 -g0)
if(ASN_SANITIZE)
  target_compile_options(asn_catch_main PRIVATE -fno-sanitize=all)
endif()
target_compile_definitions(asn_catch_main PUBLIC
  ASN_THESIS_LOGS="${ASN_THESIS_LOGS}"
  ASN_SOURCE_DIR="${ASN_SOURCE_DIR}"
  ASN_BIN_DIR="${CMAKE_BINARY_DIR}/bin")

# asn_add_test(NAME src... LIBS lib...): a Catch2 binary whose test cases
# ctest discovers one by one. The test code itself is built with line tables
# only (-g1, enough for every backtrace) at -O1, or at -O0 under the
# sanitizers: Catch2's assertion macros made -O2 -g test files, and
# instrumented -O1 ones, the slowest part of the build. The code under test
# keeps the build's flags; benchmarks are plain executables and keep them too.
function(asn_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  if(ASN_SANITIZE)
    target_compile_options(${name} PRIVATE -O0 -g1)
  else()
    target_compile_options(${name} PRIVATE -O1 -g1)
  endif()
  target_link_libraries(${name} PRIVATE asn_catch_main ${T_LIBS})
  # A case ctest cannot name (a ';' splits its name in two) matches nothing: --warn NoTests
  # makes that a failure, not a pass. (A name beginning with "--" is taken for an option: none does.)
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(support)
add_subdirectory(reference)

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

# The benchmarks' own command lines (what they measure is not a test): --version and --help
# exit 0, a word they do not take exits 2 with a clear message.
if(ASN_BUILD_BENCH)
  foreach(b step logs loop agents memory asnd asna appcom)
    add_test(NAME "bench-cli: bench-${b} --version" COMMAND bench-${b} --version)
    set_tests_properties("bench-cli: bench-${b} --version" PROPERTIES PASS_REGULAR_EXPRESSION "^bench-${b} [0-9]")
    add_test(NAME "bench-cli: bench-${b} --help" COMMAND bench-${b} --help)
    set_tests_properties("bench-cli: bench-${b} --help" PROPERTIES PASS_REGULAR_EXPRESSION "^usage: bench-${b}")
    add_test(NAME "bench-cli: bench-${b} refuses a word it does not take"
             COMMAND sh -c "\"$0\" --no-such-option; test $? -eq 2" $<TARGET_FILE:bench-${b}>)
  endforeach()
endif()
