asn_add_test(asnr_script script_test.cpp LIBS asn_test_support nlohmann_json::nlohmann_json)
asn_add_test(asnr_network network_test.cpp LIBS asn_test_support nlohmann_json::nlohmann_json)
add_dependencies(asnr_script asnr)
add_dependencies(asnr_network asnr)
