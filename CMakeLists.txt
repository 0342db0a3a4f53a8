cmake_minimum_required(VERSION 3.20)
project(build-a-dude VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Action selection networks for computational autonomous agents")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ASN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ASN_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(ASN_BUILD_TESTS "Build the test suite" ON)
option(ASN_BUILD_BENCH "Build the benchmark programs (with the tests)" ON)

add_compile_options(-Wall -Wextra -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 at -O3 (the Release build) warns falsely that libstdc++'s own string
  # concatenation overlaps (GCC bug 105329, fixed in later releases).
  add_compile_options(-Wno-restrict)
endif()
if(ASN_SANITIZE)
  # -O1 as the sanitizers recommend, and line tables only (-g1): all a report needs, and the
  # sanitizer build (every test included) compiles in half the time of -O2 -g.
  add_compile_options(-O1 -g1)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AsnDependencies)

# Every binary lands in one folder, so tests and scripts find them beside each other.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(ASN_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# The thesis' logged runs the tests check against: part of the checkout, so a fresh clone
# anywhere runs the whole suite.
set(ASN_THESIS_LOGS ${CMAKE_CURRENT_SOURCE_DIR}/tests/reference/thesis-logs.json)

add_subdirectory(src)

# cmake --install: the four programs into bin/ (asna finds asnd, and asnd finds asnr, beside
# itself), the thesis' scenario scripts with their simulated world into
# share/build-a-dude/scripts/, and the README and docs/ into share/doc/build-a-dude/.
include(GNUInstallDirs)
install(TARGETS asnd asnr asna asn-log RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES scripts/world.tcl scripts/dude-take1.tcl scripts/dude-take2.tcl scripts/dude-take3.tcl
              scripts/cat-step.tcl scripts/dtrt.tcl
        DESTINATION ${CMAKE_INSTALL_DATADIR}/build-a-dude/scripts)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR})
if(ASN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
