# cmake --install into a fresh prefix, then the installed programs and scenario scripts run from
# there: asnd spawning the asnr beside it, asna running a scenario, asn-log reading its logs.
asn_add_test(install-tree install_test.cpp LIBS asnd_test_harness)
target_compile_definitions(install-tree PRIVATE ASN_CMAKE="${CMAKE_COMMAND}" ASN_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(install-tree asnd asnr asna asn-log)
