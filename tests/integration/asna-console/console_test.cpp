// The console in a real pseudo-terminal: keys in, screen text out.
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "pty_session.hpp"
#include "temp_dir.hpp"

namespace {

constexpr const char* kPrompt = "asna> ";
constexpr const char* kMore = "...> ";
constexpr const char* kUp = "\x1b[A";
constexpr const char* kCtrlC = "\x03";
constexpr const char* kCtrlD = "\x04";

// A home of its own for each test: history file, and an inputrc without bracketed paste so
// the screen holds only what asna and readline print for the keys.
struct Home {
    TempDir dir;
    Home() { dir.write("inputrc", "set enable-bracketed-paste off\n"); }
    std::string history() const { return dir.path + "/history"; }
    std::map<std::string, std::string> env() const {
        return {{"ASNA_HISTORY", history()}, {"TERM", "xterm"}, {"INPUTRC", dir.path + "/inputrc"},
                {"HOME", dir.path}};
    }
    std::vector<std::string> history_lines() const {
        std::ifstream in(history());
        std::vector<std::string> lines;
        for (std::string line; std::getline(in, line);) lines.push_back(line);
        return lines;
    }
};

void quit(PtySession& asna) {
    asna.expect(kPrompt);
    asna.send(kCtrlD);
    CHECK(asna.wait_exit() == 0);
}

}  // namespace

TEST_CASE("the console evaluates a command and prints its result") {
    Home home;
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send("expr {6*7}\r");
    asna.expect("\r\n42\r\n");
    quit(asna);
}

TEST_CASE("Ctrl-D on an empty line exits 0, exit N exits N") {
    Home home;
    {
        PtySession asna({}, home.env());
        asna.expect(kPrompt);
        asna.send(kCtrlD);
        CHECK(asna.wait_exit() == 0);
    }
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send("exit 3\r");
    CHECK(asna.wait_exit() == 3);
}

TEST_CASE("errors are printed as error: MESSAGE and asna::errorinfo shows the trace") {
    Home home;
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send("proc f {} {error boom}; f\r");
    asna.expect("error: boom\r\n");
    asna.expect(kPrompt);
    asna.send("asna::errorinfo\r");
    asna.expect("boom\r\n    while executing\r\n\"error boom\"");
    quit(asna);
}

TEST_CASE("history is recalled with the up arrow after a restart") {
    Home home;
    {
        PtySession asna({}, home.env());
        asna.expect(kPrompt);
        asna.send("expr {1234+1}\r");
        asna.expect("1235\r\n");
        quit(asna);
    }
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send(kUp);
    asna.expect("expr {1234+1}");
    asna.send("\r");
    asna.expect("1235\r\n");
    quit(asna);
}

TEST_CASE("a repeated command is stored in the history once") {
    Home home;
    PtySession asna({}, home.env());
    for (const char* line : {"expr 1\r", "expr 1\r", "expr 2\r"}) {
        asna.expect(kPrompt);
        asna.send(line);
    }
    quit(asna);
    CHECK(home.history_lines() == std::vector<std::string>{"expr 1", "expr 2"});
}

TEST_CASE("a history file that cannot be written is said once, and the history still works") {
    Home home;
    auto env = home.env();
    env["ASNA_HISTORY"] = home.dir.path + "/no-such-folder/history";
    PtySession asna({}, env);
    asna.expect(kPrompt);
    asna.send("expr 1\r");
    asna.expect("asna: cannot write the history file " + home.dir.path +
                "/no-such-folder/history: No such file or directory; this session's history is kept in memory only");
    asna.expect("\r\n1\r\n");
    asna.expect(kPrompt);
    asna.send("expr 2\r");
    asna.expect("\r\n2\r\n");
    asna.expect(kPrompt);
    CHECK(asna.unmatched().find("cannot write") == std::string::npos);
    asna.send(std::string(kUp) + kUp + "\r");  // back to "expr 1", from memory
    asna.expect("\r\n1\r\n");
    quit(asna);
    CHECK(asna.transcript().find("cannot write the history file") ==
          asna.transcript().rfind("cannot write the history file"));
}

TEST_CASE("an unfinished command continues on the next line and is one history entry") {
    Home home;
    {
        PtySession asna({}, home.env());
        asna.expect(kPrompt);
        asna.send("proc twice {x} {\r");
        asna.expect(kMore);
        asna.send("expr {$x*2}\r");
        asna.expect(kMore);
        asna.send("}\r");
        asna.expect(kPrompt);
        asna.send("twice 21\r");
        asna.expect("42\r\n");
        quit(asna);
    }
    CHECK(home.history_lines() ==
          std::vector<std::string>{"proc twice {x} {\\nexpr {$x*2}\\n}", "twice 21"});
    // After a restart the whole proc comes back as one entry and defines it again.
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send(kUp);
    asna.expect("twice 21");
    asna.send(kUp);
    asna.expect("}");
    asna.send("\r");
    asna.expect(kPrompt);
    asna.send("twice 5\r");
    asna.expect("10\r\n");
    quit(asna);
}

TEST_CASE("Tab completes a unique command prefix") {
    Home home;
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send("proc zebra-frobnicate {} {return striped}\r");
    asna.expect(kPrompt);
    asna.send("zebra-fr\t");
    asna.expect("obnicate");
    asna.send("\r");
    asna.expect("striped\r\n");
    quit(asna);
}

TEST_CASE("Tab completes a word added to ::asna::completions from Tcl") {
    Home home;
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send("lappend ::asna::completions quokka-banana-42\r");
    asna.expect(kPrompt);
    asna.send("string toupper quokka-ba\t");
    asna.expect("nana-42");
    asna.send("\r");
    asna.expect("QUOKKA-BANANA-42\r\n");
    quit(asna);
}

TEST_CASE("Ctrl-C stops a busy loop and asna stays alive") {
    Home home;
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send("puts started; while 1 {}\r");
    asna.expect("started\r\n");
    asna.send(kCtrlC);
    asna.expect("error: interrupted\r\n");
    asna.expect(kPrompt);
    asna.send("expr 1+1\r");
    asna.expect("\r\n2\r\n");
    quit(asna);
}

TEST_CASE("Ctrl-C stops a command waiting in vwait") {
    Home home;
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send("puts started; vwait ::never\r");
    asna.expect("started\r\n");
    asna.send(kCtrlC);
    asna.expect("error: interrupted\r\n");
    asna.expect(kPrompt);
    asna.send("expr 1+1\r");
    asna.expect("\r\n2\r\n");
    quit(asna);
}

TEST_CASE("Ctrl-C stops a loop that serves events with update") {
    Home home;
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send("puts started; while 1 {update}\r");
    asna.expect("started\r\n");
    asna.send(kCtrlC);
    asna.expect("error: interrupted\r\n");
    asna.expect(kPrompt);
    asna.send("expr 1+1\r");
    asna.expect("\r\n2\r\n");
    quit(asna);
}

TEST_CASE("Ctrl-C unwinds through catch") {
    Home home;
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send("catch {puts started; while 1 {}}; puts [string toupper after-catch]\r");
    asna.expect("started\r\n");
    asna.send(kCtrlC);
    asna.expect("error: interrupted\r\n");
    asna.expect(kPrompt);
    asna.send("expr 1+1\r");
    asna.expect("\r\n2\r\n");
    quit(asna);
    CHECK(asna.transcript().find("AFTER-CATCH") == std::string::npos);
}

TEST_CASE("Ctrl-C at the prompt discards the line and any unfinished command") {
    Home home;
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send("expr 1+");
    asna.expect("expr 1+");
    asna.send(kCtrlC);
    asna.expect(kPrompt);
    asna.send("expr 2+3\r");
    asna.expect("\r\n5\r\n");
    asna.expect(kPrompt);
    asna.send("proc p {} {\r");
    asna.expect(kMore);
    asna.send(kCtrlC);
    asna.expect(kPrompt);
    asna.send("expr 3*3\r");
    asna.expect("\r\n9\r\n");
    quit(asna);
}

TEST_CASE("Tcl events are served while the user types") {
    Home home;
    PtySession asna({}, home.env());
    asna.expect(kPrompt);
    asna.send("after 200 {puts TIMER-FIRED; set ::x fired}\r");
    asna.expect("after#");
    asna.expect(kPrompt);
    asna.send("set ::");
    asna.expect("TIMER-FIRED");  // while the line is only half typed
    asna.send("x\r");
    asna.expect("\r\nfired\r\n");
    quit(asna);
}

TEST_CASE("asna -i FILE sources the file, then stays in the console") {
    Home home;
    const auto script = home.dir.write("lib.tcl", "proc hello {} {return hi-from-file}\n");
    PtySession asna({"-i", script}, home.env());
    asna.expect(kPrompt);
    asna.send("hello\r");
    asna.expect("hi-from-file\r\n");
    quit(asna);
}

TEST_CASE("Ctrl-C during the -i FILE script returns to a working console") {
    Home home;
    const auto script = home.dir.write("spin.tcl", "puts started\nwhile 1 {}\n");
    PtySession asna({"-i", script}, home.env());
    asna.expect("started\r\n");
    asna.send(kCtrlC);
    asna.expect("error: interrupted\r\n");
    asna.expect(kPrompt);
    asna.send("expr 1+1\r");
    asna.expect("\r\n2\r\n");
    quit(asna);
}

TEST_CASE("Ctrl-C stops a timer's endless script while the console sits at its prompt") {
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("after 100 {puts spinning; while 1 {}}\r");
  asna.expect(kPrompt);
  asna.expect("spinning\r\n");
  asna.send(kCtrlC);
  asna.expect("interrupted");
  // The console reads and evaluates again.
  asna.send("expr 1+1\r");
  asna.expect("2\r\n");
  quit(asna);
}

TEST_CASE("Ctrl-C stops a timer's script waiting in vwait while the console sits at its prompt") {
  // Served by vwait's event loop, the Ctrl-C names no interpreter: it used to discard the
  // typed line only, and the timer's script waited on.
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("after 100 {puts waiting; vwait ::never; puts WOKE}\r");
  asna.expect(kPrompt);
  asna.expect("waiting\r\n");
  asna.send(kCtrlC);
  // Ending the script wherever it is: in vwait, or still at its puts on a loaded machine.
  asna.expect("interrupted\r\n    while executing\r\n");
  asna.expect("    (\"after\" script)\r\n");
  asna.send("set ::never 1\r");
  asna.expect("\r\n1\r\n");
  asna.send("expr 1+1\r");
  asna.expect("\r\n2\r\n");
  quit(asna);
  CHECK(asna.transcript().find("WOKE\r\n") == std::string::npos);
}

TEST_CASE("Ctrl-C stops an endless script in another interpreter, and the console's commands still run") {
  // As a skill's body runs in its agent's own interpreter while the console waits.
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("interp create c1; interp eval c1 {after 100 {puts spinning; while 1 {}}}\r");
  asna.expect(kPrompt);
  asna.expect("spinning\r\n");
  asna.send(kCtrlC);
  asna.expect("interrupted");
  asna.send("expr 1+1\r");
  asna.expect("\r\n2\r\n");
  asna.send("puts [string toupper second]\r");
  asna.expect("\r\nSECOND\r\n");
  quit(asna);
}

TEST_CASE("output from a timer while a line is half typed is printed above it, and the line drawn again") {
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("after 300 {puts TIMER-FIRED}\r");
  asna.expect(kPrompt);
  asna.send("set half typed");
  asna.expect("set half typed");
  asna.expect("TIMER-FIRED\r\n");
  // The prompt and the typed text come back after the output, and the line goes on.
  asna.expect("asna> set half typed");
  asna.send("\x01");  // Ctrl-A: the cursor to the start of the line, as readline keeps it
  asna.send("puts [list \x05]\r");  // Ctrl-E: back to the end
  asna.expect("\r\nset half typed\r\n");
  quit(asna);
}

TEST_CASE("a typed byte that is not UTF-8 stays in its own line, read as a script reads it") {
  // A Latin-1 terminal's é (0xe9) before an ASCII byte: readline used to hold it back as the
  // start of a character, drop it from this line and put it into the next one.
  Home home;
  auto env = home.env();
  env["LC_ALL"] = "C.UTF-8";
  PtySession asna({}, env);
  asna.expect(kPrompt);
  asna.send("set v \"a\xe9z\"; scan [string index $v 1] %c\r");
  asna.expect("\r\n233\r\n");
  asna.expect(kPrompt);
  asna.send("set w \"\xc3(\"; string length $w\r");
  asna.expect("\r\n2\r\n");
  asna.expect(kPrompt);
  asna.send("string length \"caf\xc3\xa9\"\r");
  asna.expect("\r\n4\r\n");
  quit(asna);
}

TEST_CASE("Ctrl-C of a console command leaves the other interpreters working") {
  // Agents' scripts run in interpreters of their own, children of the main one: cancelling
  // the console's command cancelled them all, and an idle one never took it back, so a
  // skill's every later body failed with "eval unwound".
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("interp create idle; interp eval idle {set n 6}\r");
  asna.expect("\r\n6\r\n");
  asna.send("puts started; vwait ::never\r");
  asna.expect("started\r\n");
  asna.send(kCtrlC);
  asna.expect("error: interrupted\r\n");
  asna.expect(kPrompt);
  asna.send("interp eval idle {expr {$n*7}}\r");
  asna.expect("\r\n42\r\n");
  quit(asna);
}

TEST_CASE("Ctrl-C of a timer's script leaves the other interpreters' timers working") {
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("interp create idle; interp eval idle {after 1500 {puts [expr {6*7}]-from-idle}}\r");
  asna.expect(kPrompt);
  asna.send("after 100 {puts spinning; while 1 {}}\r");
  asna.expect(kPrompt);
  asna.expect("spinning\r\n");
  asna.send(kCtrlC);
  asna.expect("interrupted");
  asna.expect("42-from-idle");
  quit(asna);
}

TEST_CASE("a timer's long output while a line is half typed comes whole, the line drawn after it") {
  // Tcl writes a long puts in pieces of its buffer's size; the prompt used to be drawn after
  // each piece, in the middle of an output line, and taken off again with that line's start.
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("after 300 {for {set i 0} {$i < 2000} {incr i} {append t [format line-%04d\\n $i]};"
            " puts -nonewline $t; puts END-OF-OUTPUT}\r");
  asna.expect(kPrompt);
  asna.send("set half typed");
  asna.expect("END-OF-OUTPUT\r\n");
  asna.expect("asna> set half typed");
  const std::string& screen = asna.transcript();
  for (int i = 1; i < 2000; ++i) {
    char line[32];
    std::snprintf(line, sizeof line, "\nline-%04d\r\n", i);
    INFO("line " << i);
    REQUIRE(screen.find(line) != std::string::npos);
  }
  asna.send("\r");
  asna.expect("\r\ntyped\r\n");
  quit(asna);
}

TEST_CASE("a timer's output that ends mid-line while a line is half typed ends its line, the prompt on the next") {
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("after 300 {puts -nonewline PARTIAL; flush stdout}\r");
  asna.expect(kPrompt);
  asna.send("set half typed");
  asna.expect("PARTIAL\r\n");
  asna.expect("asna> set half typed");
  asna.send("\r");
  asna.expect("\r\ntyped\r\n");
  quit(asna);
}

TEST_CASE("a line ending in a backslash continues on the next, as in a script") {
  // Without the newline the line ended with, the backslash was taken for the last character
  // of the command: "puts \" printed a backslash, and the next line ran as a command.
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("puts \\\r");
  asna.expect(kMore);
  asna.send("word\r");
  asna.expect("\r\nword\r\n");
  quit(asna);
  CHECK(home.history_lines() == std::vector<std::string>{"puts \\\\\\nword"});
}

TEST_CASE("exit from a timer while a line is half typed ends the prompt's line") {
  // The shell's prompt used to come after the half-typed line, on the same line.
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("after 300 {puts -nonewline bye; exit 4}\r");
  asna.expect(kPrompt);
  asna.send("half typed");
  asna.expect("bye\r\n");
  asna.expect("asna> half typed");
  CHECK(asna.wait_exit() == 4);
  CHECK(PtySession::printable(asna.unmatched()) == PtySession::printable("\r\n"));
}

TEST_CASE("close stdin at the console ends it, as end of input does") {
  // The console went on waiting for keys from the closed terminal, for ever.
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("close stdin\r");
  CHECK(asna.wait_exit() == 0);
}

TEST_CASE("Ctrl-Z at the prompt, then fg: the console takes the terminal again and draws its line") {
  // Resumed, asna went on in the mode the shell had set: no prompt, and every key echoed twice,
  // once by the terminal and once by readline.
  Home home;
  PtySession asna({}, home.env());
  asna.expect(kPrompt);
  asna.send("set half typed");
  asna.expect("set half typed");
  asna.stop();
  const std::size_t stopped_at = asna.transcript().size();
  asna.resume_as_shell();
  asna.expect("asna> set half typed");
  asna.send("-and-more\r");
  asna.expect("\r\ntyped-and-more\r\n");
  quit(asna);
  // Once as readline draws the line, once in the result.
  const std::string since = asna.transcript().substr(stopped_at);
  std::size_t seen = 0;
  for (auto at = since.find("-and-more"); at != std::string::npos; at = since.find("-and-more", at + 1)) ++seen;
  CHECK(seen == 2);
}
