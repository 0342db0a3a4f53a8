// asna without a terminal: scripts, options, and commands piped on stdin.
#include <string>

#include <catch2/catch.hpp>

#include <asn/version.hpp>

#include "child_process.hpp"
#include "temp_dir.hpp"

TEST_CASE("asna FILE ARG... sets argv0, argv and argc and exits 0") {
    TempDir dir;
    const auto script = dir.write("args.tcl", "puts \"$argc|[join $argv ,]|[file tail $argv0]\"\n");
    const Outcome o = run_asna({script, "a", "b c"});
    CHECK(o.err.empty());
    CHECK(o.out == "2|a,b c|args.tcl\n");
    CHECK(o.status == 0);
}

TEST_CASE("a script that calls exit N makes asna exit N") {
    TempDir dir;
    const Outcome o = run_asna({dir.write("exit.tcl", "puts before\nexit 7\nputs after\n")});
    CHECK(o.out == "before\n");
    CHECK(o.status == 7);
}

TEST_CASE("a failing script exits 1 with its error and errorInfo on stderr") {
    TempDir dir;
    const Outcome o = run_asna({dir.write("fail.tcl", "proc f {} {error boom}\nf\nputs unreachable\n")});
    CHECK(o.status == 1);
    CHECK(o.out.empty());
    CHECK(o.err.find("error: boom") == 0);
    CHECK(o.err.find("while executing") != std::string::npos);
    CHECK(o.err.find("fail.tcl") != std::string::npos);
}

TEST_CASE("a missing script is reported and exits 1") {
    const Outcome o = run_asna({"/nonexistent/asna-no-such-script.tcl"});
    CHECK(o.status == 1);
    CHECK(o.err.find("couldn't read file") != std::string::npos);
    CHECK(o.err.find("asna-no-such-script.tcl") != std::string::npos);
}

TEST_CASE("the help and version options print and exit 0") {
    const Outcome help = run_asna({"--help"});
    CHECK(help.status == 0);
    CHECK(help.out.find("Usage: asna") == 0);
    CHECK(help.out.find("ASNA_HISTORY") != std::string::npos);
    CHECK(help.out.find("ASN_LOG_DIR") != std::string::npos);
    const Outcome version = run_asna({"--version"});
    CHECK(version.status == 0);
    CHECK(version.out == std::string("asna ") + asn::kVersion + "\n");
}

TEST_CASE("an unknown option or a missing -i FILE is an error with exit status 2") {
    const Outcome bad = run_asna({"--bogus"});
    CHECK(bad.status == 2);
    CHECK(bad.out.empty());
    CHECK(bad.err.find("unknown option '--bogus'") != std::string::npos);
    const Outcome lone_i = run_asna({"-i"});
    CHECK(lone_i.status == 2);
    CHECK(lone_i.err.find("-i needs a FILE") != std::string::npos);
}

// --secret-file= with nothing after it (an unset variable, say) used to run asna with no secret
// at all, to meet the daemons' refusal later; asnd refuses the same word at once.
TEST_CASE("an empty --secret-file is an error with exit status 2, as a missing one is") {
    TempDir dir;
    const std::string script = dir.write("a.tcl", "puts ran\n");
    for (const std::vector<std::string>& args : {std::vector<std::string>{"--secret-file=", script},
                                                 std::vector<std::string>{"--secret-file", "", script}}) {
        const Outcome o = run_asna(args);
        CHECK(o.status == 2);
        CHECK(o.out.empty());
        CHECK(o.err == "asna: option --secret-file needs a FILE, not an empty word (try 'asna --help')\n");
    }
}

TEST_CASE("options after FILE belong to the script") {
    TempDir dir;
    const Outcome o = run_asna({dir.write("a.tcl", "puts $argv\n"), "--bogus", "-i"});
    CHECK(o.status == 0);
    CHECK(o.out == "--bogus -i\n");
}

TEST_CASE("commands piped on stdin are evaluated, results not printed") {
    const Outcome o = run_asna({}, "set a 5\nproc twice {x} {\n  expr {$x*2}\n}\nputs [twice $a]\nexpr 99\n");
    CHECK(o.err.empty());
    CHECK(o.out == "10\n");
    CHECK(o.status == 0);
}

TEST_CASE("piped commands: errors go to stderr, the exit status follows the last command") {
    const Outcome recovered = run_asna({}, "error first\nputs ok\n");
    CHECK(recovered.err == "error: first\n");
    CHECK(recovered.out == "ok\n");
    CHECK(recovered.status == 0);
    const Outcome failed = run_asna({}, "puts ok\nerror last\n");
    CHECK(failed.out == "ok\n");
    CHECK(failed.err == "error: last\n");
    CHECK(failed.status == 1);
}

TEST_CASE("piped commands: an unfinished command at end of input fails") {
    const Outcome o = run_asna({}, "puts {never closed\n");
    CHECK(o.status == 1);
    CHECK(o.err.find("missing close-brace") != std::string::npos);
}

TEST_CASE("piped commands: Tcl events are served") {
    const Outcome o = run_asna({}, "set ::t 0\nafter 10 {set ::t fired}\nvwait ::t\nputs t=$::t\n");
    CHECK(o.out == "t=fired\n");
    CHECK(o.status == 0);
}

TEST_CASE("asna -i FILE sources the file, then reads stdin") {
    TempDir dir;
    const auto script = dir.write("lib.tcl", "proc hello {} {return hi-from-file}\n");
    const Outcome o = run_asna({"-i", script}, "puts [hello]\n");
    CHECK(o.err.empty());
    CHECK(o.out == "hi-from-file\n");
    CHECK(o.status == 0);
}

TEST_CASE("piped commands: a command that reads stdin waits for its line, as in tclsh") {
    // stdin was non-blocking under the command too: gets found no line yet and gave "".
    const Outcome o = run_asna({}, "puts asking; flush stdout; gets stdin name; puts name=$name\n", {},
                               {{"asking\n", "Alice\nputs next\n"}});
    CHECK(o.err.empty());
    CHECK(o.out == "asking\nname=Alice\nnext\n");
    CHECK(o.status == 0);
}

TEST_CASE("piped commands: a command that closes stdin ends the input") {
    // The reader went on with the closed channel, and asna waited for ever.
    const Outcome closed = run_asna({}, "puts before; close stdin\nputs never\n");
    CHECK(closed.err.empty());
    CHECK(closed.out == "before\n");
    CHECK(closed.status == 0);
    const Outcome failed = run_asna({}, "close stdin; error last\nputs never\n");
    CHECK(failed.err == "error: last\n");
    CHECK(failed.status == 1);
}
