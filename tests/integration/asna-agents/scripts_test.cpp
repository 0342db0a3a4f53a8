// Scenario scripts run by the asna binary, `asna FILE`, against a private asnd: what their
// agents' own scripts (-body, -on-tick, -init) do when they fail.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>

#include "../scenarios/daemons.hpp"

namespace {

// Writes text to NAME in the daemons' folder and runs `asna NAME` there.
Run run_script(const Daemons& d, const std::string& name, const std::string& text) {
    std::ofstream(d.log_dir() + "/" + name) << text;
    return d.asna({d.log_dir() + "/" + name});
}

}  // namespace

TEST_CASE("A failing -body, -on-tick or -init script's trace names the line of the script that failed") {
    // The scripts are words of a command, so Tcl's own trace named the command that failed
    // and nothing else: a body of twenty lines gave no clue which of them it was.
    Daemons d;
    const Run r = run_script(d, "lines.tcl", R"(set at [list $::asna::daemon_host $::asna::daemon_port]
set u [ASNA-become-unregistered-agent {*}$at lines -on-tick {
    set seen $step
    if {$step == 2} {
        error "tick trouble"
    }
}]
ASNA-send $u {ASNR-set theta 5; ASNR-set lockstep on}
set s [ASNA-become-sensor {*}$at lines power on]
set g [ASNA-become-goal {*}$at lines lamp-is-lit T]
set k [ASNA-become-skill {*}$at lines light {{power on}} {{lamp-is-lit T}} -body {
    set a 1

    no-such-command $a
}]
catch {ASNA-become-sensor {*}$at lines spare T -init {
    set b 2
    string repeat
}} e
puts "init: $e"
ASNA-send $u {ASNR-spread-for 3}
)");
    INFO(r.out);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("init: agent5's -init script failed, so it was unregistered: wrong # args: "
                                      "should be \"string repeat string count\"\n    while executing\n\"string repeat\"\n"
                                      "    (\"-init\" script of agent5 line 3)\n"));
    CHECK_THAT(r.out, Catch::Contains("asna: agent4 (skill light of registry lines): body failed at step 1: invalid "
                                      "command name \"no-such-command\"\n    while executing\n\"no-such-command $a\"\n"
                                      "    (\"-body\" script of agent4 line 4)\n"));
    CHECK_THAT(r.out, Catch::Contains("asna: agent1 (unregistered of registry lines): tick script failed at step 2: "
                                      "tick trouble\n    while executing\n\"error \"tick trouble\"\"\n"
                                      "    (\"-on-tick\" script of agent1 line 4)\n"));
    // The registry logs the answer with the same trace.
    CHECK_THAT(d.log("lines.log"), Catch::Contains("(\"-body\" script of agent4 line 4)"));
}

TEST_CASE("ASNA-kill of the last agent of a connection whose ASNA-send waits: the wait ends, the agent gone") {
    // Its connection closes with it, and the wait used to end with the connection's message,
    // "connection to ... lost while waiting ...: its last agent is gone", errorCode ASNA
    // CONNECTION, as if the registry had gone.
    Daemons d;
    const Run r = run_script(d, "last.tcl", R"tcl(set at [list $::asna::daemon_host $::asna::daemon_port]
set u [ASNA-become-unregistered-agent {*}$at last]
ASNA-send $u {ASNR-set rate 2}
after 60000 {puts "still waiting"; exit 3}
after 0 {ASNA-kill $u}
puts "[catch {ASNA-send $u {ASNR-spread-for 1000000}} e opts]: $e ([dict get $opts -errorcode])"
puts "agents: [ASNA-agents]"
)tcl");
    INFO(r.out);
    CHECK(r.status == 0);
    CHECK(r.out == "1: agent agent1 is gone: killed by ASNA-kill (ASNA GONE agent1)\nagents: \n");
}

TEST_CASE("An error in a timer an agent's script set names the agent") {
    // Tcl's own handler printed the trace alone: with a poll timer in every sensor's -init,
    // nothing said whose had failed.
    Daemons d;
    const Run r = run_script(d, "timer.tcl", R"tcl(set at [list $::asna::daemon_host $::asna::daemon_port]
set s [ASNA-become-sensor {*}$at timers temperature low -init {
    after 10 {error "no thermometer"}
}]
after 500 {set ::waited 1}
vwait ::waited
puts "sensor still: [ASNA-agents]"
)tcl");
    INFO(r.out);
    CHECK(r.status == 0);
    CHECK(r.out == "asna: agent1 (sensor temperature of registry timers): background error: no thermometer\n"
                   "    while executing\n\"error \"no thermometer\"\"\n    (\"after\" script)\n"
                   "sensor still: agent1\n");
}
