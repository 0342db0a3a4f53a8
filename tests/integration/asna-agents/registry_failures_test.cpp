// Registries that are gone and daemons that misbehave: clear Tcl errors, no crash, and the
// other agents carry on.
#include <catch2/catch.hpp>

#include <csignal>

#include "../scenarios/daemons.hpp"
#include "tcl_session.hpp"

namespace {

constexpr const char* kAt = "$::asna::daemon_host $::asna::daemon_port";

int pid_of(const Daemons& d, const std::string& name) {
    for (const auto& [n, pid] : d.registries()) {
        if (n == name) return pid;
    }
    return 0;
}

}  // namespace

TEST_CASE("Agents register through the daemon and share one connection per registry") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    TclSession s;
    s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " dude]");
    s.eval(std::string("set g [ASNA-become-goal ") + kAt + " dude door-is-open T]");
    s.eval(std::string("set v [ASNA-become-sensor ") + kAt + " dude door-is-open F]");
    s.eval(std::string("set k [ASNA-become-skill ") + kAt +
           " dude open-door {{{door-is-open F}}} {{{door-is-open T}}} -max-invocations 2"
           " -body {main [list set ::ran [list [self] $step]]}]");
    CHECK(s.eval("ASNA-agents") == "agent1 agent2 agent3 agent4");
    CHECK(s.eval("lindex [ASNA-agents -long] 3") == "agent4 skill dude open-door enabled 0");
    // The skill is executable at once; its body runs in its own interpreter.
    s.eval("ASNA-send $u {ASNR-set theta 1}");
    CHECK(s.eval("ASNA-send $u {ASNR-spread-for 1}") == "1");
    s.wait_for("[info exists ::ran]");
    CHECK(s.eval("set ::ran") == "agent4 1");
    s.eval("ASNA-set-sensor $v T");
    s.eval("ASNA-skill-completed $k");
    // A registry error becomes a Tcl error with the registry's reason.
    CHECK_THAT(s.error("ASNA-send $u {ASNR-set gamma -1}"), Catch::StartsWith("registry dude: "));
    CHECK_THAT(s.error("ASNA-set-sensor $u T"),
               Catch::Contains("agent1 is a unregistered agent, not a sensor agent"));
    // The history has what was sent and answered.
    CHECK_THAT(s.eval("ASNA-history $v"), Catch::Contains("sent agent3 {ASNR-update-sensor-value {door-is-open T}}"));
    CHECK_THAT(s.eval("ASNA-history $k"), Catch::Contains("received agent4 {ASNA-execute 1}"));
    // One connection carries all four agents: the registry logged one connection's worth.
    const std::string jsonl = d.log("dude.jsonl");
    CHECK_THAT(jsonl, Catch::Contains("\"command\":\"ASNR-mark-skill-as-completed open-door\""));
    CHECK_THAT(jsonl, Catch::Contains("-max-invocations 2"));
}

TEST_CASE("A registry that is gone gives clear errors, and agents of other registries carry on") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    TclSession s;
    s.eval(std::string("set a [ASNA-become-unregistered-agent ") + kAt + " first]");
    s.eval(std::string("set b [ASNA-become-unregistered-agent ") + kAt + " second]");
    s.eval(std::string("set v [ASNA-become-sensor ") + kAt + " first door-is-open F]");
    REQUIRE(s.eval("ASNA-send $a {ASNR-get step}") == "0");
    const int pid = pid_of(d, "first");
    REQUIRE(pid > 0);
    kill(pid, SIGKILL);
    // asna notices the broken connection while it serves events.
    s.wait_for("[llength [ASNA-agents]] <= 1");
    CHECK(s.eval("ASNA-agents") == "agent2");
    CHECK_THAT(s.error("ASNA-send $a {ASNR-get step}"),
               Catch::StartsWith("agent agent1 is gone: connection to registry first lost: "));
    CHECK_THAT(s.error("ASNA-set-sensor $v T"), Catch::StartsWith("agent agent3 is gone: "));
    CHECK(s.eval("ASNA-send $b {ASNR-get step}") == "0");
    // A new agent for the dead registry gets a new one from the daemon.
    s.eval(std::string("set c [ASNA-become-unregistered-agent ") + kAt + " first]");
    CHECK(s.eval("ASNA-send $c {ASNR-get step}") == "0");
}

TEST_CASE("ASNA-kill and ASNA-disable: the registry sees a dead or silent agent") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    TclSession s;
    s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " drill]");
    s.eval(std::string("set k [ASNA-become-skill ") + kAt + " drill idle {} {{done T}}]");
    s.eval("ASNA-send $u {ASNR-set ping-interval 0.05}");
    s.eval("ASNA-send $u {ASNR-set ping-timeout 0.2}");
    s.eval("ASNA-send $u {ASNR-set ping-misses 2}");
    s.eval("ASNA-disable $k");
    // Ignored pings, then the registry amputates it and says so.
    s.wait_for("[llength [ASNA-agents]] <= 1");
    CHECK_THAT(s.error("ASNA-send $k {ASNR-get step}"),
               Catch::StartsWith("agent agent2 is gone: amputated by registry drill: "));
    CHECK(s.eval("ASNA-agents") == "agent1");
    CHECK(s.eval("ASNA-send $u {ASNR-get step}") == "0");
    s.eval("ASNA-kill $u");
    CHECK(s.eval("ASNA-agents") == "");
    CHECK_THAT(s.error("ASNA-send $u {ASNR-get step}"), Catch::Contains("killed by ASNA-kill"));
}

TEST_CASE("A daemon asked for a bad registry name: the daemon's reason in the error") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    TclSession s;
    const std::string e = s.error(std::string("ASNA-become-unregistered-agent ") + kAt + " {a b}");
    CHECK_THAT(e, Catch::Contains("cannot provide registry a b: asnd: bad registry name"));
    CHECK(s.eval("ASNA-agents") == "");
}
