asn_add_test(dispatcher_unit safe_interp_test.cpp pv_list_test.cpp tunables_test.cpp LIBS asn_dispatcher)
