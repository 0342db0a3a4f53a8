// Tab completion of agent handles and propositions in the real console, in a pseudo-terminal.
// The pty driver is the console tests' own (tests/integration/asna-console), compiled in here.
#include <catch2/catch.hpp>

#include <chrono>
#include <map>
#include <string>
#include <thread>

#include "../asna-console/pty_session.hpp"
#include "../asna-console/temp_dir.hpp"
#include "../scenarios/daemons.hpp"

namespace {

// asna's console in a pseudo-terminal, talking to d, with its own home, inputrc and history.
PtySession console(const Daemons& d, TempDir& home) {
    home.write("inputrc", "set enable-bracketed-paste off\n");
    return PtySession({}, {{"ASN_DAEMON", d.address()}, {"TERM", "xterm"}, {"HOME", home.path},
                           {"INPUTRC", home.path + "/inputrc"}, {"ASNA_HISTORY", home.path + "/history"}});
}

}  // namespace

TEST_CASE("The console completes agent handles and propositions") {
    Daemons d;
    TempDir home;
    PtySession asna = console(d, home);
    asna.expect("asna> ");
    asna.send("set s [ASNA-become-sensor $::asna::daemon_host $::asna::daemon_port tabs window-is-ajar F]\r");
    asna.expect("agent1\r\n");
    asna.expect("asna> ");
    // "agen" + Tab completes to the only handle.
    asna.send("ASNA-set-sensor agen\t");
    asna.expect("agent1");
    asna.send(" T\r");
    asna.expect("asna> ");
    // A proposition completes too.
    asna.send("puts window-is-a\t");
    asna.expect("window-is-ajar");
    asna.send("\r");
    asna.expect("window-is-ajar\r\n");
    asna.expect("asna> ");
    asna.send("lindex [ASNA-agents -long] 0 3\r");
    asna.expect("window-is-ajar T\r\n");
    asna.send("exit\r");
    CHECK(asna.wait_exit() == 0);
}

TEST_CASE("Ctrl-C during a long ASNA-send returns to the prompt with asna and its agents alive, the steps stopped") {
    Daemons d;
    TempDir home;
    PtySession asna = console(d, home);
    asna.expect("asna> ");
    asna.send("set u [ASNA-become-unregistered-agent $::asna::daemon_host $::asna::daemon_port slow]\r");
    asna.expect("agent1\r\n");
    asna.expect("asna> ");
    // Two steps a second: a spread of 10,000 steps would take well over an hour.
    asna.send("ASNA-send $u {ASNR-set rate 2}\r");
    asna.expect("asna> ");
    asna.send("ASNA-send $u {ASNR-spread-for 10000}\r");
    asna.expect("ASNA-send $u {ASNR-spread-for 10000}\r\n");
    // Ctrl-C once the registry has the command (earlier, it would stop ASNA-send before it sends).
    for (int i = 0; i < 1500 && d.log("slow.log").find("ASNR-spread-for 10000") == std::string::npos; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    asna.send("\x03");
    asna.expect("asna: interrupted: agent1 asked registry slow to stop spreading");
    asna.expect("interrupted");
    asna.expect("asna> ");
    asna.send("expr {1+1}\r");
    asna.expect("2\r\n");
    asna.expect("asna> ");
    // The agent still talks to its registry, which stopped the steps the interrupted command asked for.
    asna.send("set a [ASNA-send $u {ASNR-get step}]; after 1200; expr {[ASNA-send $u {ASNR-get step}] - $a}\r");
    asna.expect("\r\n0\r\n");
    asna.expect("asna> ");
    asna.send("ASNA-send $u {ASNR-get rate}\r");
    asna.expect("2\r\n");
    asna.expect("asna> ");
    asna.send("exit\r");
    CHECK(asna.wait_exit() == 0);
}

TEST_CASE("Ctrl-C stops a skill's endless body while the console waits, and the skill's next body reports its completion") {
    Daemons d;
    TempDir home;
    PtySession asna = console(d, home);
    asna.expect("asna> ");
    asna.send("set u [ASNA-become-unregistered-agent $::asna::daemon_host $::asna::daemon_port spinner]; "
              "set g [ASNA-become-goal $::asna::daemon_host $::asna::daemon_port spinner lamp-is-lit T]; "
              "set s [ASNA-become-sensor $::asna::daemon_host $::asna::daemon_port spinner power off]\r");
    asna.expect("asna> ");
    // The first body never ends; the later ones report completion at once.
    asna.send("set k [ASNA-become-skill $::asna::daemon_host $::asna::daemon_port spinner spin {{power on}} "
              "{{lamp-is-lit T}} -body {if {![info exists ::spun]} {set ::spun 1; puts SPINNING; while 1 {}}; "
              "ASNA-skill-completed [self]}]\r");
    asna.expect("asna> ");
    // Two steps a second, and the skill executable only once the console is back at its prompt:
    // the bodies run while it waits there.
    asna.send("ASNA-send $u {ASNR-set theta 5; ASNR-set rate 2; ASNR-start-spreading}\r");
    asna.expect("asna> ");
    asna.send("ASNA-set-sensor $s on\r");
    asna.expect("SPINNING\r\n");
    asna.send("\x03");
    asna.expect("body failed at step");
    for (int i = 0; i < 3000 && d.log("spinner.jsonl").find("\"type\":\"completed\"") == std::string::npos; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    asna.send("ASNA-send $u ASNR-stop-spreading\r");
    asna.expect("asna> ");
    asna.send("exit\r");
    CHECK(asna.wait_exit() == 0);
    // The interruption was the first body's alone: the next one ran to its completion.
    const std::string trace = d.log("spinner.jsonl");
    CHECK(trace.find("\"type\":\"completed\"") != std::string::npos);
    CHECK(trace.find("\"type\":\"execute-failed\"") == trace.rfind("\"type\":\"execute-failed\""));
}

TEST_CASE("Ctrl-C of a long ASNA-send interrupts only the body running then, the skill's later bodies run") {
    // Cancelling the console's command cancelled every agent's interpreter with it, and an
    // idle one kept the cancellation: the skill's every later body failed with "eval unwound".
    // And a Ctrl-C served by a body that ran while ASNA-send read the registry's answers
    // straight from the connection was not seen by ASNA-send's own wait, which slept on until
    // the next step's body, interrupted in its turn.
    Daemons d;
    TempDir home;
    PtySession asna = console(d, home);
    asna.expect("asna> ");
    asna.send("set u [ASNA-become-unregistered-agent $::asna::daemon_host $::asna::daemon_port cut]; "
              "set g [ASNA-become-goal $::asna::daemon_host $::asna::daemon_port cut lamp-is-lit T]; "
              "set s [ASNA-become-sensor $::asna::daemon_host $::asna::daemon_port cut power on]; "
              "set k [ASNA-become-skill $::asna::daemon_host $::asna::daemon_port cut light {{power on}} "
              "{{lamp-is-lit T}} -body {puts BODY-$::step; ASNA-skill-completed [self]}]\r");
    asna.expect("asna> ");
    asna.send("ASNA-send $u {ASNR-set theta 5; ASNR-set rate 4}\r");
    asna.expect("asna> ");
    asna.send("ASNA-send $u {ASNR-spread-for 10000}\r");
    asna.expect("BODY-1\r\n");
    asna.send("\x03");
    asna.expect("error: interrupted\r\n");
    asna.expect("asna> ");
    const std::size_t back = asna.transcript().size();
    asna.send("interp eval [ASNA-interp $k] {expr {6*7}}\r");
    asna.expect("\r\n42\r\n");
    asna.expect("asna> ");
    asna.send("ASNA-send $u {ASNR-spread-for 2}; puts SPREAD-DONE\r");
    asna.expect("BODY-");
    asna.expect("SPREAD-DONE\r\n");
    asna.expect("asna> ");
    asna.send("exit\r");
    CHECK(asna.wait_exit() == 0);
    const std::string& screen = asna.transcript();
    INFO(PtySession::printable(screen));
    // Only the body running at the Ctrl-C, if one was, failed.
    CHECK(screen.find("body failed") == screen.rfind("body failed"));
    CHECK(screen.find("body failed", back) == std::string::npos);
    CHECK(screen.find("eval unwound") == std::string::npos);
    const std::string trace = d.log("cut.jsonl");
    CHECK(trace.find("\"type\":\"execute-failed\"") == trace.rfind("\"type\":\"execute-failed\""));
}

TEST_CASE("asna's own notes, such as a failed body's, are printed above a half-typed line, which is drawn again") {
    Daemons d;
    TempDir home;
    PtySession asna = console(d, home);
    asna.expect("asna> ");
    asna.send("set u [ASNA-become-unregistered-agent $::asna::daemon_host $::asna::daemon_port noisy]; "
              "set g [ASNA-become-goal $::asna::daemon_host $::asna::daemon_port noisy lamp-is-lit T]; "
              "set s [ASNA-become-sensor $::asna::daemon_host $::asna::daemon_port noisy power on]; "
              "set k [ASNA-become-skill $::asna::daemon_host $::asna::daemon_port noisy light {{power on}} "
              "{{lamp-is-lit T}} -body {error no-bulb}]\r");
    asna.expect("asna> ");
    // The steps start once the line below is half typed.
    asna.send("after 300 {ASNA-send $u {ASNR-set theta 5; ASNR-set rate 2; ASNR-start-spreading}}\r");
    asna.expect("asna> ");
    asna.send("set half typed");
    asna.expect("set half typed");
    asna.expect("asna: agent4 (skill light of registry noisy): body failed at step");
    asna.expect("no-bulb\r\n");
    asna.expect("asna> set half typed");
    asna.send("\x15");  // Ctrl-U: the typed line is readline's still, and goes
    asna.send("ASNA-send $u ASNR-stop-spreading\r");
    asna.expect("asna> ");
    asna.send("exit\r");
    CHECK(asna.wait_exit() == 0);
}

TEST_CASE("Ctrl-C of a body that a timer's ASNA-send runs ends that ASNA-send too, and the steps stop") {
    // The skill is chosen at the first step, so its body runs while ASNA-send reads the answer
    // straight from the connection. Only the body used to be interrupted: the timer's ASNA-send
    // waited on, the steps went on, and the next body spun with the console stuck behind it.
    Daemons d;
    TempDir home;
    PtySession asna = console(d, home);
    asna.expect("asna> ");
    asna.send("set u [ASNA-become-unregistered-agent $::asna::daemon_host $::asna::daemon_port frames]; "
              "set g [ASNA-become-goal $::asna::daemon_host $::asna::daemon_port frames lamp-is-lit T]; "
              "set s [ASNA-become-sensor $::asna::daemon_host $::asna::daemon_port frames power on]; "
              "set k [ASNA-become-skill $::asna::daemon_host $::asna::daemon_port frames spin {{power on}} "
              "{{lamp-is-lit T}} -body {if {![info exists ::spun]} {set ::spun 1; puts SPINNING-$::step; while 1 {}}; "
              "ASNA-skill-completed [self]}]\r");
    asna.expect("asna> ");
    asna.send("ASNA-send $u {ASNR-set theta 5}\r");
    asna.expect("asna> ");
    asna.send("after 100 {ASNA-send $u {ASNR-spread-for 100000}}\r");
    asna.expect("asna> ");
    asna.expect("SPINNING-1\r\n");
    asna.send("\x03");
    asna.expect("body failed at step 1: interrupted");
    asna.expect("asna: interrupted: agent1 asked registry frames to stop spreading");
    asna.expect("(\"after\" script)");
    asna.send("expr {6*7}\r");
    asna.expect("\r\n42\r\n");
    asna.expect("asna> ");
    // The stop went before this on the same connection: no step is made after it.
    asna.send("set a [ASNA-send $u {ASNR-get step}]; after 500; expr {[ASNA-send $u {ASNR-get step}] - $a}\r");
    asna.expect("\r\n0\r\n");
    asna.expect("asna> ");
    asna.send("exit\r");
    CHECK(asna.wait_exit() == 0);
}

TEST_CASE("Ctrl-C stops a skill's body waiting in vwait while the console sits at its prompt") {
    // Served by the body's vwait, the Ctrl-C names no interpreter: it used to discard the typed
    // line only, and the body waited on, every agent of asna missing the registry's checks.
    Daemons d;
    TempDir home;
    PtySession asna = console(d, home);
    asna.expect("asna> ");
    asna.send("set u [ASNA-become-unregistered-agent $::asna::daemon_host $::asna::daemon_port waits]; "
              "set g [ASNA-become-goal $::asna::daemon_host $::asna::daemon_port waits lamp-is-lit T]; "
              "set s [ASNA-become-sensor $::asna::daemon_host $::asna::daemon_port waits power off]\r");
    asna.expect("asna> ");
    // The first body waits for a variable nobody sets; the later ones report completion.
    asna.send("set k [ASNA-become-skill $::asna::daemon_host $::asna::daemon_port waits light {{power on}} "
              "{{lamp-is-lit T}} -body {if {![info exists ::waited]} {set ::waited 1; puts WAITING; vwait ::never}; "
              "ASNA-skill-completed [self]}]\r");
    asna.expect("asna> ");
    asna.send("ASNA-send $u {ASNR-set theta 5; ASNR-set rate 2; ASNR-start-spreading}\r");
    asna.expect("asna> ");
    asna.send("ASNA-set-sensor $s on\r");
    asna.expect("WAITING\r\n");
    asna.send("\x03");
    // In vwait, or still at its puts on a loaded machine.
    asna.expect("body failed at step");
    asna.expect(": interrupted\r\n");
    for (int i = 0; i < 3000 && d.log("waits.jsonl").find("\"type\":\"completed\"") == std::string::npos; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    asna.send("ASNA-send $u ASNR-stop-spreading\r");
    asna.expect("asna> ");
    asna.send("exit\r");
    CHECK(asna.wait_exit() == 0);
    // The next body ran to its completion.
    CHECK(d.log("waits.jsonl").find("\"type\":\"completed\"") != std::string::npos);
}
