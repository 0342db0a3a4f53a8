// The agent commands' argument checks and failures that need no daemon.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>

#include "tcl_session.hpp"

TEST_CASE("ASNA- commands check their arguments") {
    TclSession s;
    CHECK(s.error("ASNA-become-sensor h 9500 r p") ==
          "wrong # args: should be \"ASNA-become-sensor host port registry proposition value ?-init script?\"");
    CHECK(s.error("ASNA-become-goal") ==
          "wrong # args: should be \"ASNA-become-goal host port registry proposition value ?-init script?\"");
    CHECK(s.error("ASNA-become-skill h 9500 r s {}") ==
          "wrong # args: should be \"ASNA-become-skill host port registry name condition-list add-list "
          "?delete-list? ?-body script? ?-max-invocations n? ?-init script?\"");
    CHECK(s.error("ASNA-become-unregistered-agent h 9500") ==
          "wrong # args: should be \"ASNA-become-unregistered-agent host port registry ?-on-tick script? ?-init script?\"");
    CHECK(s.error("ASNA-send agent1") == "wrong # args: should be \"ASNA-send handle command\"");
    CHECK(s.error("ASNA-set-sensor agent1") == "wrong # args: should be \"ASNA-set-sensor handle value\"");
    CHECK(s.error("ASNA-skill-completed") == "wrong # args: should be \"ASNA-skill-completed handle\"");
    CHECK(s.error("ASNA-disable a b") == "wrong # args: should be \"ASNA-disable handle\"");
    CHECK(s.error("ASNA-enable") == "wrong # args: should be \"ASNA-enable handle\"");
    CHECK(s.error("ASNA-kill") == "wrong # args: should be \"ASNA-kill handle\"");
    CHECK(s.error("ASNA-agents x") == "wrong # args: should be \"ASNA-agents ?-long?\"");
    CHECK(s.error("ASNA-history a b") == "wrong # args: should be \"ASNA-history ?handle?\"");
    CHECK(s.error("ASNA-history nosuch") == "no agent named \"nosuch\" (ASNA-agents lists them)");
    CHECK(s.eval("ASNA-history -") == "");
    // An empty handle is no agent's either (it used to give every agent's history).
    CHECK(s.error("ASNA-history {}") == "no agent named \"\" (ASNA-agents lists them)");
}

TEST_CASE("ASNA- commands name what was wrong") {
    TclSession s;
    CHECK(s.error("ASNA-become-sensor h 0 r p T") ==
          "bad daemon port \"0\": expected an integer from 1 to 65535");
    CHECK(s.error("ASNA-become-sensor h x r p T") ==
          "bad daemon port \"x\": expected an integer from 1 to 65535");
    CHECK(s.error("ASNA-become-sensor {} 9500 r p T") == "empty daemon host");
    CHECK(s.error("ASNA-become-sensor h 9500 r p T -bogus 1") == "bad option \"-bogus\": must be one of -init");
    CHECK(s.error("ASNA-become-skill h 9500 r s {{a T}} {{b T}} {} -max-invocations 0") ==
          "bad -max-invocations \"0\": expected a whole number from 1 to 2147483647");
    CHECK(s.error("ASNA-become-skill h 9500 r s {{a T}} {{b T}} {} -max-invocations 99999999999") ==
          "bad -max-invocations \"99999999999\": expected a whole number from 1 to 2147483647");
    CHECK(s.error("ASNA-become-skill h 9500 r s {{a T}} {{b T}} {{d F}} -max-invocations") ==
          "option \"-max-invocations\" needs a value");
    CHECK(s.error("ASNA-become-skill h 9500 r s {{a T}} {{b T}} -init") == "option \"-init\" needs a value");
    CHECK(s.error("ASNA-become-skill h 9500 r s {{a T}} {{b T}} {{d F}} {{e F}}") ==
          "unexpected \"{e F}\" after the condition, add and delete lists: options are -body, -max-invocations, -init");
    CHECK(s.error("ASNA-become-skill h 9500 r s {{a T} {b}} {{b T}}") ==
          "malformed condition list \"{a T} {b}\": expected a list of {proposition value} pairs");
    CHECK(s.error("ASNA-become-skill h 9500 r s {{a T}} {{b T} c}") ==
          "malformed add list \"{b T} c\": expected a list of {proposition value} pairs");
    CHECK(s.error("ASNA-send agent7 {ASNR-spread-for 1}") ==
          "no agent named \"agent7\" (ASNA-agents lists them)");
    CHECK(s.error("ASNA-set-sensor nobody T") == "no agent named \"nobody\" (ASNA-agents lists them)");
    CHECK(s.eval("ASNA-agents") == "");
}

TEST_CASE("ASNA-become-skill reads -max-invocations in decimal, as the registry does") {
    TclSession s;
    // 08 is a whole number (to Tcl's own integer reading, a bad octal one): the daemon is looked for.
    CHECK_THAT(s.error("ASNA-become-skill no-such-host.invalid 20001 r s {{a T}} {{b T}} {} -max-invocations 08"),
               Catch::StartsWith("cannot reach the daemon at no-such-host.invalid:20001: "));
    CHECK(s.error("ASNA-become-skill h 20001 r s {{a T}} {{b T}} {} -max-invocations 0x10") ==
          "bad -max-invocations \"0x10\": expected a whole number from 1 to 2147483647");
    CHECK(s.eval("ASNA-agents") == "");
}

TEST_CASE("ASNA-become- commands read the daemon port in decimal, as ASN_DAEMON does") {
    TclSession s;
    // To Tcl's own integer reading 010 is 8 and 0x10 is 16: asna went to (and started a daemon on) that port.
    CHECK_THAT(s.error("ASNA-become-sensor no-such-host.invalid 020001 r p T"),
               Catch::StartsWith("cannot reach the daemon at no-such-host.invalid:20001: "));
    CHECK_THAT(s.error("ASNA-become-goal no-such-host.invalid 010 r p T"),
               Catch::StartsWith("cannot reach the daemon at no-such-host.invalid:10: "));
    for (const char* port : {"0x10", "0o20", "0b10000", " 20001", "20001 ", "+20001", "-1", "1e3", "65536", ""}) {
        CHECK(s.error(std::string("ASNA-become-unregistered-agent h {") + port + "} r") ==
              std::string("bad daemon port \"") + port + "\": expected an integer from 1 to 65535");
    }
    CHECK(s.eval("ASNA-agents") == "");
}

TEST_CASE("ASN_DAEMON sets the default daemon address for scripts") {
    {
        EnvVar unset("ASN_DAEMON", nullptr);
        TclSession s;
        CHECK(s.eval("list $::asna::daemon_host $::asna::daemon_port") == "127.0.0.1 9500");
    }
    {
        EnvVar set("ASN_DAEMON", "localhost:9612");
        TclSession s;
        CHECK(s.eval("list $::asna::daemon_host $::asna::daemon_port") == "localhost 9612");
    }
    {
        EnvVar bad("ASN_DAEMON", "nonsense");
        Tcl_Interp* interp = Tcl_CreateInterp();
        CHECK(asna::register_agent_commands(interp) == TCL_ERROR);
        CHECK_THAT(Tcl_GetStringResult(interp), Catch::Contains("ASN_DAEMON=nonsense is not a daemon address"));
        Tcl_DeleteInterp(interp);
    }
    {
        EnvVar zero("ASN_DAEMON", "127.0.0.1:0");
        Tcl_Interp* interp = Tcl_CreateInterp();
        CHECK(asna::register_agent_commands(interp) == TCL_ERROR);
        CHECK_THAT(Tcl_GetStringResult(interp),
                   Catch::Contains("is not a daemon address (port 0): expected host:port, the port from 1 to 65535"));
        Tcl_DeleteInterp(interp);
    }
    {
        // A blank before the host, as a shell line with a stray space gives it: refused at once,
        // where it used to be taken for a host " 127.0.0.1" no connection could reach.
        EnvVar blank("ASN_DAEMON", " 127.0.0.1:9612");
        Tcl_Interp* interp = Tcl_CreateInterp();
        CHECK(asna::register_agent_commands(interp) == TCL_ERROR);
        CHECK_THAT(Tcl_GetStringResult(interp),
                   Catch::Contains("ASN_DAEMON= 127.0.0.1:9612 is not a daemon address (address ' 127.0.0.1:9612' "
                                   "has a blank in its host)"));
        Tcl_DeleteInterp(interp);
    }
}

TEST_CASE("A daemon that cannot be reached is a clear error") {
    TclSession s;
    const std::string e = s.error("ASNA-become-sensor no-such-host.invalid 9500 r p T");
    CHECK_THAT(e, Catch::StartsWith("cannot reach the daemon at no-such-host.invalid:9500: "));
    CHECK(s.eval("ASNA-agents") == "");
}

TEST_CASE("A log folder that cannot be made stops asna starting a daemon, with the reason") {
    // A file where ASN_LOG_DIR names a folder: the daemon and its registries could write no log.
    char path[] = "/tmp/asna-log-dir-XXXXXX";
    const int fd = mkstemp(path);
    REQUIRE(fd >= 0);
    close(fd);
    int s = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
    close(s);  // a port nothing listens on
    EnvVar logs("ASN_LOG_DIR", path);
    TclSession t;
    const std::string e = t.error("ASNA-become-sensor 127.0.0.1 " + std::to_string(ntohs(a.sin_port)) + " r p T");
    CHECK_THAT(e, Catch::Contains(std::string("cannot start the daemon: cannot make its log folder ") + path +
                                  " (ASN_LOG_DIR): "));
    CHECK(t.eval("ASNA-agents") == "");
    unlink(path);
}
