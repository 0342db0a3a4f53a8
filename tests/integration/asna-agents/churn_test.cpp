// Agents made and killed over and over, as characters join and leave a game for hours: asna
// keeps a bounded number of the gone ones, and what it says of them stays right.
#include <catch2/catch.hpp>

#include <string>

#include "../scenarios/daemons.hpp"
#include "asna/agents.hpp"
#include "tcl_session.hpp"

TEST_CASE("asna frees the agents gone before the last 256, however many are made and killed") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    TclSession s;
    s.eval("set u [ASNA-become-unregistered-agent $::asna::daemon_host $::asna::daemon_port churn]");
    // 300 cycles of a sensor and a skill joining, the sensor flipping, and both killed.
    s.eval("for {set i 0} {$i < 300} {incr i} {"
           "  set v [ASNA-become-sensor $::asna::daemon_host $::asna::daemon_port churn p$i T];"
           "  set k [ASNA-become-skill $::asna::daemon_host $::asna::daemon_port churn s$i"
           "         [list [list p$i T]] [list [list g$i T]] -body {}];"
           "  ASNA-set-sensor $v F; ASNA-kill $v; ASNA-kill $k }");
    CHECK(s.eval("ASNA-agents") == "agent1");
    // 601 agents made: held are the control agent, 256 gone ones and the two killed since the
    // last agent was made (every one of the 601 was).
    CHECK(asna::agents_held(s.interp) == 259);
    // The last gone ones keep their reason; an older one is still known to have been made.
    CHECK(s.error("ASNA-kill agent601") == "agent agent601 is gone: killed by ASNA-kill");
    CHECK(s.error("ASNA-kill agent2") ==
          "agent agent2 is gone: it went before the last 256 agents gone, and asna keeps no more of it");
    CHECK(s.eval("lrange $::errorCode 0 1") == "ASNA GONE");
    CHECK(s.error("ASNA-kill agent602") == "no agent named \"agent602\" (ASNA-agents lists them)");
    // Its messages are in the history still, under its handle.
    CHECK(s.eval("lindex [ASNA-history agent2] 0 2") == "agent2");
    CHECK(s.eval("lindex [ASNA-history agent2] 0 3") == "ASNR-register-sensor p0 T");
}

TEST_CASE("an agent killed during its own -init script is kept until the script ends, however many agents it makes") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    TclSession s;
    s.eval("set u [ASNA-become-unregistered-agent $::asna::daemon_host $::asna::daemon_port churn]");
    // The -init script kills its own agent, then makes and kills 300 more: the become command
    // that runs it still holds its agent when the script ends, and answers its handle.
    CHECK(s.eval("ASNA-become-sensor $::asna::daemon_host $::asna::daemon_port churn first T -init {"
                 "  main {ASNA-kill agent2; for {set i 0} {$i < 300} {incr i} {"
                 "    ASNA-kill [ASNA-become-sensor $::asna::daemon_host $::asna::daemon_port churn p$i T] }}}") ==
          "agent2");
    // The control agent, and 257 gone ones: agent2, which its script held, among them.
    CHECK(asna::agents_held(s.interp) == 258);
    CHECK(s.error("ASNA-kill agent2") == "agent agent2 is gone: killed by ASNA-kill");
    // Its script over, it is the oldest gone one: the next agent made frees it.
    s.eval("ASNA-kill [ASNA-become-sensor $::asna::daemon_host $::asna::daemon_port churn last T]");
    CHECK(asna::agents_held(s.interp) == 258);
    CHECK(s.error("ASNA-kill agent2") ==
          "agent agent2 is gone: it went before the last 256 agents gone, and asna keeps no more of it");
    CHECK(s.eval("ASNA-agents") == "agent1");
}
