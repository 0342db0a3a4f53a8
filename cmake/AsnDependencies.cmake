# Finds the system libraries the project builds on and wraps each in an
# imported target. A missing one stops the configure step with the name of
# the Debian package that provides it.

function(asn_require what found package)
  if(NOT ${found})
    message(FATAL_ERROR "${what} not found: install the Debian package '${package}' "
                        "(sudo apt-get install -y ${package}), or run scripts/setup")
  endif()
endfunction()

# Tcl 8.6
find_path(ASN_TCL_INCLUDE_DIR tcl.h PATH_SUFFIXES tcl8.6 tcl)
find_library(ASN_TCL_LIBRARY NAMES tcl8.6 tcl86 tcl)
if(ASN_TCL_INCLUDE_DIR AND ASN_TCL_LIBRARY)
  file(STRINGS ${ASN_TCL_INCLUDE_DIR}/tcl.h _tcl_version REGEX "^#define TCL_VERSION")
  if(NOT _tcl_version MATCHES "\"8\\.6\"")
    message(FATAL_ERROR "Tcl 8.6 is required, found ${_tcl_version}: install the Debian package 'tcl-dev'")
  endif()
  set(ASN_TCL_FOUND TRUE)
endif()
asn_require("Tcl 8.6 (tcl.h, libtcl8.6)" ASN_TCL_FOUND tcl-dev)
add_library(asn::tcl INTERFACE IMPORTED)
target_include_directories(asn::tcl INTERFACE ${ASN_TCL_INCLUDE_DIR})
target_link_libraries(asn::tcl INTERFACE ${ASN_TCL_LIBRARY})

# GNU Readline
find_path(ASN_READLINE_INCLUDE_DIR readline/readline.h)
find_library(ASN_READLINE_LIBRARY NAMES readline)
if(ASN_READLINE_INCLUDE_DIR AND ASN_READLINE_LIBRARY)
  set(ASN_READLINE_FOUND TRUE)
endif()
asn_require("GNU Readline (readline/readline.h, libreadline)" ASN_READLINE_FOUND libreadline-dev)
add_library(asn::readline INTERFACE IMPORTED)
target_include_directories(asn::readline INTERFACE ${ASN_READLINE_INCLUDE_DIR})
target_link_libraries(asn::readline INTERFACE ${ASN_READLINE_LIBRARY})

# Catch2 v2 (tests only)
if(ASN_BUILD_TESTS)
  find_package(Catch2 2 CONFIG QUIET)
  asn_require("Catch2 v2 (CMake config)" Catch2_FOUND catch2)
  include(Catch)
  # JSON reading in tests (the thesis logs, the JSONL traces).
  find_package(nlohmann_json 3 CONFIG QUIET)
  asn_require("nlohmann/json 3 (CMake config)" nlohmann_json_FOUND nlohmann-json3-dev)
endif()

find_package(Threads REQUIRED)
