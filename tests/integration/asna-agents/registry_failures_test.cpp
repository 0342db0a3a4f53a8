// Registries that die (and come back through the daemon, or do not) and daemons that
// misbehave: agents registered again or clear Tcl errors, no crash, and the other agents
// carry on.
#include <catch2/catch.hpp>

#include <csignal>
#include <sstream>

#include "../scenarios/daemons.hpp"
#include "support/agent_client.hpp"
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
    // No agent has needed an interpreter yet; ASNA-interp makes one on demand.
    CHECK(s.eval("interp exists agent3") == "0");
    CHECK(s.eval("interp eval [ASNA-interp $v] self") == "agent3");
    CHECK(s.eval("interp exists agent3") == "1");
    CHECK(s.eval("ASNA-interp $v") == "agent3");
    // main takes a script, or words to join into one, as documented (not uplevel's arguments).
    CHECK(s.error("interp eval [ASNA-interp $v] main") == "wrong # args: should be \"main script ?arg ...?\"");
    CHECK(s.eval("interp eval [ASNA-interp $v] {main set ::w 5}") == "5");
    CHECK(s.eval("interp eval [ASNA-interp $v] {main {info level}}") == "0");
    CHECK(s.eval("interp eval [ASNA-interp $v] {catch {main {error boom}} m; set m}") == "boom");
    CHECK(s.error("ASNA-interp agent99") == "no agent named \"agent99\" (ASNA-agents lists them)");
    CHECK(s.error("ASNA-interp") == "wrong # args: should be \"ASNA-interp handle\"");
    CHECK(s.eval("interp exists agent4") == "0");
    // The skill is executable at once; its body runs in its own interpreter.
    s.eval("ASNA-send $u {ASNR-set theta 1}");
    CHECK(s.eval("ASNA-send $u {ASNR-spread-for 1}") == "1");
    s.wait_for("[info exists ::ran]");
    CHECK(s.eval("set ::ran") == "agent4 1");
    CHECK(s.eval("interp exists agent4") == "1");
    s.eval("ASNA-set-sensor $v T");
    // The answer is the skill's activation after the completion's reset.
    const std::string activation = s.eval("ASNA-skill-completed $k");
    CHECK(s.eval("string is double -strict {" + activation + "}") == "1");
    CHECK_THAT(s.eval("ASNA-send $u {ASNR-show-agent open-door}"), Catch::Contains("activation = " + activation + ","));
    // A registry error becomes a Tcl error with the registry's reason.
    CHECK_THAT(s.error("ASNA-send $u {ASNR-set gamma -1}"), Catch::StartsWith("registry dude: "));
    CHECK_THAT(s.error("ASNA-set-sensor $u T"),
               Catch::Contains("agent1 is an unregistered agent, not a sensor agent"));
    // The history has what was sent and answered.
    CHECK_THAT(s.eval("ASNA-history $v"), Catch::Contains("sent agent3 {ASNR-update-sensor-value {door-is-open T}}"));
    CHECK_THAT(s.eval("ASNA-history $k"), Catch::Contains("received agent4 {ASNA-execute 1}"));
    // One connection carries all four agents: the registry logged one connection's worth.
    const std::string jsonl = d.log("dude.jsonl");
    CHECK_THAT(jsonl, Catch::Contains("\"command\":\"ASNR-mark-skill-as-completed open-door\""));
    CHECK_THAT(jsonl, Catch::Contains("-max-invocations 2"));
}

TEST_CASE("An agent whose interpreter a script deleted gets a new one") {
  Daemons d;
  EnvVar daemon("ASN_DAEMON", d.address().c_str());
  TclSession s;
  s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " fresh]");
  s.eval(std::string("set k [ASNA-become-skill ") + kAt + " fresh work {} {{done T}} -body {main [list set ::ran [self]]}]");
  s.eval("interp eval [ASNA-interp $k] {set ::old 1}");
  s.eval("interp delete [ASNA-interp $k]");
  CHECK(s.eval("interp eval [ASNA-interp $k] {list [self] [info exists ::old]}") == "agent2 0");
  s.eval("interp delete [ASNA-interp $k]");
  // Its body runs in the new one.
  s.eval(std::string("ASNA-become-goal ") + kAt + " fresh done T");
  s.eval("ASNA-send $u {ASNR-set theta 1}");
  s.eval("ASNA-send $u {ASNR-spread-for 1}");
  s.wait_for("[info exists ::ran]");
  CHECK(s.eval("set ::ran") == "agent2");
}

TEST_CASE("A registry killed with SIGKILL: its agents are registered again, as they are now, and the run goes on") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    TclSession s;
    s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " first]");
    s.eval(std::string("set b [ASNA-become-unregistered-agent ") + kAt + " second]");
    s.eval(std::string("set v [ASNA-become-sensor ") + kAt + " first door-is-open T]");
    s.eval(std::string("set w [ASNA-become-sensor ") + kAt + " first window-is-open F]");
    s.eval(std::string("set g [ASNA-become-goal ") + kAt + " first door-is-open T]");
    s.eval(std::string("set k [ASNA-become-skill ") + kAt +
           " first open-door {{{door-is-open F}}} {{{door-is-open T}}} -max-invocations 2"
           " -body {main [list lappend ::ran $step]}]");
    // The values the registry has now differ from the registered ones.
    s.eval("ASNA-set-sensor $v F");
    // A script of several commands is noted command by command.
    s.eval("ASNA-send $u {ASNR-get step; ASNR-update-sensor-value {window-is-open T}}");
    // The skill runs, and has not reported completion when its registry dies.
    s.eval("ASNA-send $u {ASNR-set theta 1}");
    // Settings made through ASNA-send: the last of each is what a new registry is given.
    s.eval("ASNA-send $u {ASNR-set gamma 30}");
    s.eval("ASNA-send $u {ASNR-set-weight skill open-door 2}");
    s.eval("ASNA-send $u {ASNR-set gamma 25\n# the last word\n}");
    s.eval("ASNA-send $u {ASNR-disable open-door}");
    s.eval("ASNA-send $u {ASNR-enable open-door}");
    REQUIRE(s.eval("ASNA-send $u {ASNR-spread-for 1}") == "1");
    s.wait_for("[info exists ::ran]");
    const std::string old_address = s.eval("ASNA-send $u ASNR-info");
    const int pid = pid_of(d, "first");
    const int other = pid_of(d, "second");
    REQUIRE(pid > 0);
    kill(pid, SIGKILL);

    // A command on a reconnecting agent waits for the registry to be back, then goes through.
    s.eval("ASNA-set-sensor $w F");
    s.wait_for("![catch {ASNA-send $u ASNR-info} ::a] && $::a ne {" + old_address + "}");
    CHECK(pid_of(d, "first") != pid);
    CHECK(pid_of(d, "second") == other);
    CHECK(s.eval("ASNA-agents") == "agent1 agent2 agent3 agent4 agent5 agent6");
    // The new registry starts afresh (step 0), with every agent asna holds and the settings
    // asna made, the last of each, once the agents are back.
    CHECK(s.eval("ASNA-send $u {ASNR-get step}") == "0");
    CHECK(s.eval("ASNA-send $u {ASNR-get theta}") == "1");
    CHECK(s.eval("ASNA-send $u {ASNR-get gamma}") == "25");
    CHECK(s.eval("llength [ASNA-send $u ASNR-list-agents]") == "5");
    const std::string jsonl = d.log("first.jsonl");
    CHECK_THAT(jsonl, Catch::Contains("\"command\":\"ASNR-register-sensor door-is-open F\""));
    CHECK_THAT(jsonl, Catch::Contains("\"command\":\"ASNR-register-goal door-is-open T\""));
    CHECK_THAT(jsonl, Catch::Contains("{door-is-open F}} {{door-is-open T}} {} -max-invocations 2"));
    // ASNA-send's sensor update was kept too, and the set after the kill came after it.
    CHECK_THAT(jsonl, Catch::Contains("\"command\":\"ASNR-register-sensor window-is-open T\""));
    CHECK_THAT(jsonl, Catch::Contains("ASNR-update-sensor-value {window-is-open F}"));
    const auto weight = jsonl.find("\"command\":\"ASNR-set-weight skill open-door 2\"");
    CHECK(weight != std::string::npos);
    CHECK(weight > jsonl.find("ASNR-register-skill open-door"));
    CHECK_THAT(jsonl, !Catch::Contains("ASNR-set gamma 30"));
    CHECK_THAT(jsonl, !Catch::Contains("ASNR-disable"));
    const std::string net = s.eval("ASNA-send $u ASNR-show-network");
    CHECK_THAT(net, Catch::Contains("proposition = window-is-open value = F"));
    CHECK_THAT(net, Catch::Contains("max-invocations = 2"));
    // The old execution's completion is not the new registry's business: no error.
    s.eval("ASNA-skill-completed $k");
    // The dude selects and runs the skill again; its completion now goes to the registry.
    s.eval("ASNA-send $u {ASNR-set theta 1}");
    CHECK(s.eval("ASNA-send $u {ASNR-spread-for 1}") == "1");
    s.wait_for("[llength $::ran] == 2");
    CHECK(s.eval("set ::ran") == "1 1");
    s.eval("ASNA-skill-completed $k");
    CHECK_THAT(s.error("ASNA-skill-completed $k"), Catch::Contains("is not executing"));
    CHECK(s.eval("ASNA-send $b {ASNR-get step}") == "0");
    // A dude that was spreading on its own spreads on in the next registry.
    s.eval("ASNA-send $u {ASNR-start-spreading 100}");
    const std::string second_address = s.eval("ASNA-send $u ASNR-info");
    kill(pid_of(d, "first"), SIGKILL);
    s.wait_for("![catch {ASNA-send $u ASNR-info} ::a] && $::a ne {" + second_address + "}");
    s.wait_for("[ASNA-send $u {ASNR-get step}] > 0");
    CHECK_THAT(d.log("first.jsonl"), Catch::Contains("\"command\":\"ASNR-start-spreading 100\""));
}

TEST_CASE("A skill executing when its registry is killed, started again before it completes: each completion goes to its own execution") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    TclSession s;
    s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " again]");
    s.eval(std::string("ASNA-become-sensor ") + kAt + " again door-is-open F");
    s.eval(std::string("ASNA-become-goal ") + kAt + " again door-is-open T");
    s.eval(std::string("set k [ASNA-become-skill ") + kAt +
           " again open-door {{door-is-open F}} {{door-is-open T}} -body {main [list lappend ::ran $step]}]");
    s.eval("ASNA-send $u {ASNR-set theta 1}");
    REQUIRE(s.eval("ASNA-send $u {ASNR-spread-for 1}") == "1");
    s.wait_for("[info exists ::ran]");
    const std::string old_address = s.eval("ASNA-send $u ASNR-info");
    const int pid = pid_of(d, "again");
    REQUIRE(pid > 0);
    kill(pid, SIGKILL);
    s.wait_for("![catch {ASNA-send $u ASNR-info} ::a] && $::a ne {" + old_address + "}");
    // The new registry starts the skill before the old execution's body reports completion
    // (a body that completes from a timer, slower than the restart).
    REQUIRE(s.eval("ASNA-send $u {ASNR-spread-for 1}") == "1");
    s.wait_for("[llength $::ran] == 2");
    // The old execution's completion is noted and kept from the new registry; the new
    // execution's is reported to it, and accepted.
    s.eval("ASNA-skill-completed $k");
    CHECK_THAT(d.log("again.jsonl"), !Catch::Contains("\"type\":\"completed\""));
    s.eval("ASNA-skill-completed $k");
    CHECK_THAT(d.log("again.jsonl"), Catch::Contains("\"type\":\"completed\""));
    CHECK_THAT(s.error("ASNA-skill-completed $k"), Catch::Contains("is not executing"));
}

TEST_CASE("A registry that cannot come back: its agents are retired with a clear error, the others carry on") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    TclSession s;
    s.eval("set ::asna::reconnect_seconds 2");
    s.eval(std::string("set a [ASNA-become-unregistered-agent ") + kAt + " first]");
    s.eval(std::string("set b [ASNA-become-unregistered-agent ") + kAt + " second]");
    s.eval(std::string("set v [ASNA-become-sensor ") + kAt + " first door-is-open F]");
    REQUIRE(s.eval("ASNA-send $a {ASNR-get step}") == "0");
    const int pid = pid_of(d, "first");
    REQUIRE(pid > 0);
    // A stopped asnd holds its port and answers nothing: asna can neither ask it nor start
    // another.
    const int daemon_pid = std::stoi(d.log("asnd.pid"));
    kill(daemon_pid, SIGSTOP);
    struct Resume {
        int pid;
        ~Resume() { kill(pid, SIGCONT); }  // even if a check throws: the daemon must be stoppable
    } resume{daemon_pid};
    kill(pid, SIGKILL);
    // The attempts wait inside nothing: a timer fires while the agents are still reconnecting.
    s.eval("after 300 {set ::seen [ASNA-agents]}");
    s.wait_for("[llength [ASNA-agents]] <= 1");
    CHECK(s.eval("set ::seen") == "agent1 agent2 agent3");
    CHECK(s.eval("ASNA-agents") == "agent2");
    const std::string e = s.error("ASNA-send $a {ASNR-get step}");
    CHECK_THAT(e, Catch::StartsWith("agent agent1 is gone: connection to registry first lost: "));
    CHECK_THAT(e, Catch::Contains("no registry came back within 2 s (last attempt: the daemon at " + d.address() +
                                  " did not locate registry first: no answer in time)"));
    CHECK_THAT(s.error("ASNA-set-sensor $v T"), Catch::StartsWith("agent agent3 is gone: "));
    kill(daemon_pid, SIGCONT);
    CHECK(s.eval("ASNA-send $b {ASNR-get step}") == "0");
    // With reconnecting turned off, a lost connection retires its agents at once, as before.
    s.eval("set ::asna::reconnect_seconds 0");
    s.eval(std::string("set c [ASNA-become-unregistered-agent ") + kAt + " first]");
    kill(pid_of(d, "first"), SIGKILL);
    s.wait_for("[llength [ASNA-agents]] <= 1");
    CHECK_THAT(s.error("ASNA-send $c {ASNR-get step}"),
               Catch::Matches("agent agent4 is gone: connection to registry first lost: closed by [0-9.:]+"));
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

TEST_CASE("ASNA-kill of one of several agents on a connection: the registry amputates it at once") {
  Daemons d;
  EnvVar daemon("ASN_DAEMON", d.address().c_str());
  TclSession s;
  s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " crowd]");
  s.eval(std::string("set v [ASNA-become-sensor ") + kAt + " crowd door-is-open T]");
  s.eval(std::string("set k [ASNA-become-skill ") + kAt + " crowd open-door {{door-is-open F}} {{door-is-open T}}]");
  CHECK(s.eval("llength [ASNA-send $u ASNR-list-agents]") == "3");
  s.eval("ASNA-kill $k");
  s.eval("ASNA-kill $v");
  // A killed agent's history stays.
  CHECK_THAT(s.eval("ASNA-history $k"), Catch::Contains("sent agent3 {ASNR-register-skill open-door"));
  // Its unregistration is in it too, under its handle (it was recorded as from "tag3").
  CHECK_THAT(s.eval("ASNA-history $k"), Catch::Contains("sent agent3 ASNR-unregister}"));
  CHECK_THAT(s.eval("ASNA-history $v"), Catch::Contains("sent agent2 ASNR-unregister}"));
  CHECK_THAT(s.eval("ASNA-history"), !Catch::Contains(" sent tag"));
  // No check needed to find them gone (a control agent's commands may be handled first).
  s.wait_for("[llength [ASNA-send $u ASNR-list-agents]] == 1");
  CHECK(s.eval("ASNA-send $u ASNR-list-agents") == "{control {} 1 0}");
  const std::string log = d.log("crowd.log");
  CHECK_THAT(log, Catch::Contains("amputating agent <open-door>: unregistered by its agent"));
  CHECK_THAT(log, Catch::Contains("amputating agent <door-is-open>: unregistered by its agent"));
  // The sensor's proposition is unmeasured again: a new sensor may take it.
  CHECK_THAT(s.eval(std::string("ASNA-become-sensor ") + kAt + " crowd door-is-open F"), Catch::StartsWith("agent"));
}

TEST_CASE("An agent that sends ASNR-unregister through ASNA-send is gone, as after ASNA-kill") {
  Daemons d;
  EnvVar daemon("ASN_DAEMON", d.address().c_str());
  TclSession s;
  s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " leaving]");
  s.eval(std::string("set k [ASNA-become-skill ") + kAt + " leaving open-door {{door-is-open F}} {{door-is-open T}}]");
  CHECK(s.eval("ASNA-send $k ASNR-unregister") == "ok");
  // asna holds no agent the registry does not: it used to list the skill, enabled, and refer
  // its later commands to the registry, which refused them as a newcomer's.
  CHECK(s.eval("ASNA-agents") == "agent1");
  CHECK(s.eval("ASNA-send $u ASNR-list-agents") == "{control {} 1 0}");
  CHECK(s.error("ASNA-skill-completed $k") == "agent agent2 is gone: unregistered by ASNR-unregister");
  // Sent once: asna does not unregister the tag a second time.
  const std::string history = s.eval("ASNA-history $k");
  CHECK(history.find("ASNR-unregister") == history.rfind("ASNR-unregister"));
  // The connection's last agent: it closes, and the next agent opens another.
  CHECK(s.eval("ASNA-send $u ASNR-unregister") == "ok");
  CHECK(s.eval("ASNA-agents") == "");
  CHECK_THAT(s.error("ASNA-send $u {ASNR-get step}"), Catch::Contains("is gone: unregistered by ASNR-unregister"));
  s.eval(std::string("set w [ASNA-become-unregistered-agent ") + kAt + " leaving]");
  CHECK(s.eval("llength [ASNA-send $w ASNR-list-agents]") == "1");
}

TEST_CASE("A message the registry sent an agent before it read the agent's ASNR-unregister runs nothing and is not refused") {
  Daemons d;
  EnvVar daemon("ASN_DAEMON", d.address().c_str());
  TclSession s;
  s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " leave]");
  s.eval(std::string("set v [ASNA-become-sensor ") + kAt + " leave door-is-open F]");
  s.eval(std::string("set g [ASNA-become-goal ") + kAt + " leave door-is-open T]");
  const std::string skill = std::string("ASNA-become-skill ") + kAt +
                            " leave open-door {{door-is-open F}} {{door-is-open T}}"
                            " -body {main {incr ::ran}; ASNA-skill-completed [self]}";
  s.eval("set k [" + skill + "]");
  s.eval("set ::ran 0; ASNA-send $u {ASNR-set theta 1}");
  // Steps come from another client, so asna reads nothing meanwhile: the registry's
  // ASNA-execute for open-door waits in asna's socket until the next command waits.
  std::istringstream where(s.eval("ASNA-send $u ASNR-info"));
  std::string host;
  int port = 0;
  where >> host >> port;
  asn::test::AgentClient c(host, static_cast<std::uint16_t>(port));
  REQUIRE(c.request(9, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(9, "ASNR-spread-for 1").text == "1");
  // The skill leaves through ASNA-send, whose wait reads the ASNA-execute: its body used to run
  // then, and report a completion from a tag the registry had let go ("body failed").
  CHECK(s.eval("ASNA-send $k ASNR-unregister") == "ok");
  CHECK(s.eval("set ::ran") == "0");
  // Killed with ASNA-kill (which unregisters it, as the connection has other agents), a skill's
  // execute is read by the next command's wait: asna used to refuse it and unregister the tag a
  // second time, which the registry refused, as from a newcomer, and logged as an error.
  s.eval("set k [" + skill + "]");
  REQUIRE(c.request(9, "ASNR-spread-for 1").text == "2");
  s.eval("ASNA-kill $k");
  s.eval("ASNA-set-sensor $v F");
  CHECK(s.eval("ASNA-send $u ASNR-list-agents") == "{control {} 1 0} {sensor door-is-open 2 0} {goal door-is-open 3 0} {control {} 9 0}");
  CHECK(s.eval("set ::ran") == "0");
  CHECK_THAT(s.eval("ASNA-history"), !Catch::Contains(" sent tag") && !Catch::Contains("ASNR-mark-skill-as-completed"));
  const std::string log = d.log("leave.log");
  CHECK_THAT(log, Catch::Contains("amputating agent <open-door>: unregistered by its agent"));
  CHECK_THAT(log, !Catch::Contains("error:"));
  CHECK_THAT(d.log("leave.jsonl"), !Catch::Contains("\"type\":\"error\""));
}

TEST_CASE("A failing -init unregisters its agent, so the mended command can be run again") {
  Daemons d;
  EnvVar daemon("ASN_DAEMON", d.address().c_str());
  TclSession s;
  s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " mend]");
  const std::string skill = std::string("ASNA-become-skill ") + kAt + " mend open-door {{door-is-open F}} {{door-is-open T}}";
  // The message goes on with the script's errorInfo.
  CHECK_THAT(s.error(skill + " -init {error {no such door}}"),
             Catch::StartsWith("agent2's -init script failed, so it was unregistered: no such door\n"));
  CHECK(s.eval("lindex $errorCode 1") == "INIT");
  CHECK(s.eval("ASNA-agents") == "agent1");
  // Gone from the registry at once (it shares the connection, so it unregistered).
  s.wait_for("[llength [ASNA-send $u ASNR-list-agents]] == 1");
  CHECK_THAT(s.eval("ASNA-history agent2"), Catch::Contains("sent agent2 ASNR-unregister}"));
  // The same command, mended, registers the skill (it used to be "already registered").
  CHECK(s.eval(skill + " -init {set ::door front}") == "agent3");
  CHECK(s.eval("interp eval agent3 {set ::door}") == "front");
  CHECK(s.eval("llength [ASNA-send $u ASNR-list-agents]") == "2");
  // The last agent of a connection: the connection closes, and the registry amputates it.
  TclSession alone;
  CHECK_THAT(alone.error(std::string("ASNA-become-sensor ") + kAt + " mend2 door-is-open F -init {error x}"),
             Catch::Contains("-init script failed, so it was unregistered: x\n"));
  CHECK(alone.eval("ASNA-agents") == "");
  CHECK_THAT(alone.eval(std::string("ASNA-become-sensor ") + kAt + " mend2 door-is-open F"), Catch::StartsWith("agent"));
}

TEST_CASE("A skill whose body kills its own agent: the body ends there, and nothing failed") {
  Daemons d;
  EnvVar daemon("ASN_DAEMON", d.address().c_str());
  TclSession s;
  s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " oneshot]");
  s.eval(std::string("set v [ASNA-become-sensor ") + kAt + " oneshot door-is-open F]");
  s.eval(std::string("set g [ASNA-become-goal ") + kAt + " oneshot door-is-open T]");
  // The caught error left errorInfo set: it was reported as the body's failure.
  s.eval(std::string("set k [ASNA-become-skill ") + kAt +
         " oneshot open-door {{door-is-open F}} {{door-is-open T}} -body {"
         " catch {ASNA-send [self] {ASNR-get step}}; main [list set ::before $step];"
         " ASNA-kill [self]; main {set ::after 1}}]");
  s.eval("ASNA-send $u {ASNR-set theta 1}");
  s.eval("ASNA-send $u {ASNR-spread-for 1}");
  s.wait_for("[info exists ::before]");
  CHECK(s.eval("info exists ::after") == "0");
  CHECK(s.error("ASNA-send $k {ASNR-get step}") == "agent agent4 is gone: killed by ASNA-kill");
  CHECK_THAT(s.eval("ASNA-history"), !Catch::Contains("failed"));
  s.wait_for("[llength [ASNA-send $u ASNR-list-agents]] == 3");
  CHECK(s.eval("ASNA-send $u {ASNR-spread-for 2}") == "3");
  CHECK_THAT(d.log("oneshot.log"), Catch::Contains("amputating agent <open-door>: unregistered by its agent"));
}

TEST_CASE("An agent that sends ASNR-unregister itself is answered ok, and is gone") {
  Daemons d;
  EnvVar daemon("ASN_DAEMON", d.address().c_str());
  TclSession s;
  s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " leaving]");
  s.eval(std::string("set u2 [ASNA-become-unregistered-agent ") + kAt + " leaving]");
  CHECK(s.eval("ASNA-send $u ASNR-unregister") == "ok");
  s.wait_for("[llength [ASNA-send $u2 ASNR-list-agents]] == 1");
  CHECK(s.eval("ASNA-send $u2 ASNR-list-agents") == "{control {} 2 0}");
  CHECK_THAT(d.log("leaving.log"), Catch::Contains("amputating agent <control-1>: unregistered by its agent"));
}

TEST_CASE("ASNA-kill of an agent whose ASNA-send waits: the wait ends, the agent gone") {
  Daemons d;
  EnvVar daemon("ASN_DAEMON", d.address().c_str());
  TclSession s;
  s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " waiting]");
  s.eval(std::string("set u2 [ASNA-become-unregistered-agent ") + kAt + " waiting]");
  // Two steps a second: the spread cannot end by itself while the test runs.
  s.eval("ASNA-send $u {ASNR-set rate 2}");
  // Were the wait to go on, the last agent on the connection closes it in a minute.
  s.eval("after 0 {ASNA-kill $u}; set guard [after 60000 {ASNA-kill $u2}]");
  CHECK(s.error("ASNA-send $u {ASNR-spread-for 1000000}") == "agent agent1 is gone: killed by ASNA-kill");
  s.eval("after cancel $guard");
  CHECK(s.eval("ASNA-agents") == "agent2");
  CHECK(s.eval("ASNA-send $u2 {ASNR-get rate}") == "2");
}

TEST_CASE("A loop of ASNA-send calls the registry answers at once still lets timers run") {
  Daemons d;
  EnvVar daemon("ASN_DAEMON", d.address().c_str());
  TclSession s;
  s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " loop]");
  // Most answers come within asna's direct wait on the socket; a timer due at once must still
  // run before 32 of them are done, every time (an answer that came later would let it run too,
  // so one try could pass by luck).
  s.eval("set late 0\n"
         "for {set t 0} {$t < 20} {incr t} {\n"
         "  set fired 0; set id [after 0 {set fired 1}]\n"
         "  for {set i 0} {$i < 32} {incr i} {ASNA-send $u {ASNR-get theta}}\n"
         "  if {!$fired} {incr late; after cancel $id}\n"
         "}");
  CHECK(s.eval("set late") == "0");
}

TEST_CASE("ASNA-set-sensor calls made while another waits: asna keeps the value the registry holds") {
  Daemons d;
  EnvVar daemon("ASN_DAEMON", d.address().c_str());
  TclSession s;
  s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " nested]");
  s.eval(std::string("set v [ASNA-become-sensor ") + kAt + " nested lamp off]");
  s.eval("ASNA-send $u {ASNR-set eval-time-limit 0.2}");
  // Another control agent keeps the registry busy, so c's answer waits, and the timers' values
  // are sent while it does: they are answered in the order sent, and return before c.
  std::istringstream where(s.eval("ASNA-send $u ASNR-info"));
  std::string host;
  int port = 0;
  where >> host >> port;
  asn::test::AgentClient busy(host, static_cast<std::uint16_t>(port));
  REQUIRE(busy.request(7, "ASNR-register-unregistered-agent").ok);
  busy.send_request(7, "while 1 {}");
  s.eval("after 0 {ASNA-set-sensor $v a}; after 0 {ASNA-set-sensor $v b}; ASNA-set-sensor $v c");
  s.wait_for("[llength [after info]] == 0");
  const std::string trace = d.log("nested.jsonl");
  const std::size_t last = trace.rfind("\"type\":\"sensor\"");
  REQUIRE(last != std::string::npos);
  const std::string held = trace.substr(last, trace.find('\n', last) - last);
  // What a restarted registry would be given again, and what ASNA-agents -long shows.
  const std::string kept = s.eval("lindex [ASNA-agents -long] 1 3 1");
  CHECK_THAT(held, Catch::Contains("\"value\":\"" + kept + "\""));
  CHECK(kept == "b");
}

TEST_CASE("An ASNA-set-sensor whose answer timed out: asna keeps the value the registry takes later") {
  Daemons d;
  EnvVar daemon("ASN_DAEMON", d.address().c_str());
  TclSession s;
  s.eval(std::string("set u [ASNA-become-unregistered-agent ") + kAt + " slow]");
  s.eval(std::string("set v [ASNA-become-sensor ") + kAt + " slow door-is-open T]");
  const int pid = pid_of(d, "slow");
  REQUIRE(pid > 0);
  // A registry stopped (swapping, SIGSTOP) answers nothing, and reads the value once it goes on.
  kill(pid, SIGSTOP);
  CHECK_THAT(s.error("ASNA-set-sensor $v F"), Catch::Contains("timed out after 15000 ms waiting for registry slow"));
  kill(pid, SIGCONT);
  s.wait_for("[string match {*proposition = door-is-open value = F*} [ASNA-send $u ASNR-show-network]]");
  CHECK(s.eval("lindex [ASNA-agents -long] 1") == "agent2 sensor slow {door-is-open F} enabled 0");
  // So a restarted registry is given the value the old one held.
  const std::string old_address = s.eval("ASNA-send $u ASNR-info");
  kill(pid, SIGKILL);
  s.wait_for("![catch {ASNA-send $u ASNR-info} ::a] && $::a ne {" + old_address + "}");
  CHECK_THAT(d.log("slow.jsonl"), Catch::Contains("\"command\":\"ASNR-register-sensor door-is-open F\""));
}

TEST_CASE("A daemon asked for a bad registry name: the daemon's reason in the error") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    TclSession s;
    const std::string e = s.error(std::string("ASNA-become-unregistered-agent ") + kAt + " {a b}");
    CHECK_THAT(e, Catch::Contains("cannot provide registry a b: asnd: bad registry name"));
    CHECK(s.eval("ASNA-agents") == "");
}
