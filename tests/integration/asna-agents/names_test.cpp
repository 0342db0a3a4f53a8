// Names at their edges through asna: what Tcl holds in its own form reaches the registry as
// UTF-8, and comes back as the same Tcl string.
#include <catch2/catch.hpp>

#include <string>

#include "../scenarios/daemons.hpp"
#include "tcl_session.hpp"

TEST_CASE("a name past U+FFFF reaches the registry as UTF-8, and comes back as the same string") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    TclSession s;
    // U+1F600 as a script file gives it: Tcl holds it as two surrogates, which it used to send as
    // they were, and the registry refused the message as not UTF-8 text ("byte 0xed").
    s.eval("set e [encoding convertfrom utf-8 [binary format H* f09f9880]]");
    s.eval("set u [ASNA-become-unregistered-agent $::asna::daemon_host $::asna::daemon_port names]");
    s.eval("set v [ASNA-become-sensor $::asna::daemon_host $::asna::daemon_port names $e T]");
    s.eval("set k [ASNA-become-skill $::asna::daemon_host $::asna::daemon_port names s$e [list [list $e T]]"
           " [list [list g$e T]] -body {set ::ran $::step}]");
    s.eval("ASNA-become-goal $::asna::daemon_host $::asna::daemon_port names g$e T");
    // The registry's answers name them as asna does.
    CHECK(s.eval("expr {[string first \"proposition = $e value = T\" [ASNA-send $u [list ASNR-show-agent $e]]] >= 0}") ==
          "1");
    CHECK(s.eval("expr {[lsearch -exact -index 1 [ASNA-send $u ASNR-list-agents] s$e] >= 0}") == "1");
    s.eval("ASNA-send $u {ASNR-set theta 10}");
    CHECK(s.eval("ASNA-send $u {ASNR-spread-for 2}") == "2");
    s.wait_for("[info exists ::ran]");
    CHECK(s.eval("string is double -strict [ASNA-skill-completed $k]") == "1");
    s.eval("ASNA-set-sensor $v F");
    // Both logs hold the name in UTF-8, four bytes.
    const std::string e = "\xf0\x9f\x98\x80";
    const std::string trace = d.log("names.jsonl");
    CHECK(trace.find("\"agent\":\"sensor\",\"proposition\":\"" + e + "\",\"value\":\"T\"") != std::string::npos);
    CHECK(trace.find("\"selected\":\"s" + e + "\"") != std::string::npos);
    CHECK(trace.find("\"type\":\"sensor\",\"step\":2,\"proposition\":\"" + e + "\",\"value\":\"F\"") != std::string::npos);
    CHECK(trace.find("\xed\xa0") == std::string::npos);
    CHECK(d.log("names.log").find("registered skill <s" + e + ">.") != std::string::npos);
}
