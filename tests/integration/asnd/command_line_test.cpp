// asnd's command line, start-up errors, daemonizing and the pid file.
#include <signal.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "harness.hpp"

using namespace asnd_test;

namespace {

// The pid a daemonized asnd wrote in its pid file.
pid_t pid_in(const std::string& pidfile) {
  long pid = 0;
  std::ifstream(pidfile) >> pid;
  REQUIRE(pid > 0);
  return static_cast<pid_t>(pid);
}

void stop(pid_t pid) {
  kill(pid, SIGTERM);
  CHECK(eventually([&] { return !process_exists(pid); }));
}

}  // namespace

TEST_CASE("asnd --help and --version") {
  Outcome help = run({bin("asnd"), "--help"});
  CHECK(help.status == 0);
  CHECK(help.out.find("Usage: asnd") == 0);
  for (const char* opt : {"--listen", "--foreground", "--log", "--pidfile", "--config", "--asnr", "--log-dir"})
    CHECK(help.out.find(opt) != std::string::npos);
  Outcome version = run({bin("asnd"), "--version"});
  CHECK(version.status == 0);
  CHECK(version.out.find("asnd ") == 0);
}

TEST_CASE("bad command lines are refused with status 2 and the reason") {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  for (const Case& c : std::vector<Case>{
           {{"--bogus"}, "asnd: unknown option '--bogus'"},
           {{"--listen"}, "asnd: option --listen needs a value"},
           {{"--listen", "nonsense"}, "asnd: bad --listen address"},
           {{"--listen", " 127.0.0.1:0"}, "asnd: bad --listen address: address ' 127.0.0.1:0' has a blank in its host"},
           {{"--spawn-timeout", "soon"}, "asnd: option --spawn-timeout expects a number of seconds"},
           {{"--log-level", "loud"}, "asnd: bad log level 'loud'"},
           {{"--foreground=yes"}, "asnd: option --foreground takes no value"},
           {{"--version=1"}, "asnd: option --version takes no value"},
           {{"--help=me"}, "asnd: option --help takes no value"},
           // Help is not given when the rest of the line is a mistake.
           {{"--help", "extra"}, "asnd: unexpected argument 'extra': asnd takes options only"},
           {{"--foreground", "127.0.0.1:0"}, "asnd: unexpected argument '127.0.0.1:0'"},
           {{"--spawn-timeout", "86401"},
            "asnd: option --spawn-timeout expects a number of seconds above 0 and at most 86400, not '86401'"},
           // Blanks around a number, on either side, for every numeric option.
           {{"--spawn-timeout", " 5"}, "asnd: option --spawn-timeout expects a number of seconds"},
           {{"--spawn-timeout", "5 "}, "asnd: option --spawn-timeout expects a number of seconds"},
           {{"--info-timeout", " 5"}, "asnd: option --info-timeout expects a number of seconds"},
           {{"--frame-timeout=5 "}, "asnd: option --frame-timeout expects a number of seconds"},
           {{"--max-connections", " 5"}, "asnd: option --max-connections expects a whole number"},
           {{"--max-connections", "5 "}, "asnd: option --max-connections expects a whole number"},
           {{"--max-registries", "0"},
            "asnd: option --max-registries expects a whole number from 1 to 1000000, not '0'"},
           {{"--max-registries=many"}, "asnd: option --max-registries expects a whole number"}}) {
    std::vector<std::string> argv = {bin("asnd")};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    Outcome o = run(argv);
    INFO(o.err);
    CHECK(o.status == 2);
    CHECK(o.err.find(c.message) == 0);
    CHECK(o.err.find("\nTry 'asnd --help'.\n") != std::string::npos);
    CHECK(o.out.empty());
  }
  Outcome extra = run({bin("asnd"), "--help", "extra"});
  CHECK(extra.err == "asnd: unexpected argument 'extra': asnd takes options only\nTry 'asnd --help'.\n");
}

TEST_CASE("the largest timeouts and connection limit are accepted") {
  Asnd d({"--spawn-timeout", "86400", "--info-timeout=86400", "--frame-timeout", "86400", "--max-connections",
          "1000000", "--max-registries", "1000000"});
  CHECK(ask(d.address, "ASND-ping").payload == "pong");
}

TEST_CASE("a taken port gives a clear error and a non-zero status") {
  Asnd d;
  Outcome o = run({bin("asnd"), "--foreground", "--listen", d.address});
  CHECK(o.status == 1);
  CHECK(o.err == "asnd: cannot listen on " + d.address + ": address already in use\n");
  Outcome daemonized = run({bin("asnd"), "--listen", d.address});
  CHECK(daemonized.status == 1);
  CHECK(daemonized.err == "asnd: cannot listen on " + d.address + ": address already in use\n");
}

TEST_CASE("localhost is listened on at 127.0.0.1, and a port taken there is reported") {
  // Where the hosts file puts localhost on ::1 too (Debian's default), the resolver gives ::1
  // first: asnd used to take it, and asna, finding nobody at 127.0.0.1, started a second asnd
  // on the same port. (The order itself is appcom's unit test.)
  TempDir dir;
  Process d({bin("asnd"), "--foreground", "--listen", "localhost:0", "--log", dir.path + "/asnd.log"});
  std::string address;
  REQUIRE(d.read_line(address));
  CHECK(address.rfind("127.0.0.1:", 0) == 0);
  const std::string port = address.substr(address.rfind(':') + 1);
  CHECK(ask("127.0.0.1:" + port, "ASND-ping").payload == "pong");
  // Another asnd on the same name and port is told the port is taken, rather than listening beside it.
  Outcome second = run({bin("asnd"), "--foreground", "--listen", "localhost:" + port});
  CHECK(second.status == 1);
  CHECK(second.err == "asnd: cannot listen on localhost:" + port + ": address already in use\n");
}

TEST_CASE("without --foreground asnd returns once the daemon listens, and the pid file names it") {
  TempDir dir;
  const std::string pidfile = dir.path + "/asnd.pid";
  Outcome o = run({bin("asnd"), "--listen", "127.0.0.1:0", "--pidfile", pidfile, "--log", dir.path + "/asnd.log"});
  INFO(o.err);
  REQUIRE(o.status == 0);
  std::string address = o.out.substr(0, o.out.find('\n'));
  // Connecting at once works: the parent waited for the daemon.
  CHECK(ask(address, "ASND-ping").payload == "pong");
  const pid_t pid = pid_in(pidfile);
  CHECK(dir.read("asnd.log").find("asnd[" + std::to_string(pid) + "] info: asnd ") != std::string::npos);
  stop(pid);
  CHECK(eventually([&] { return !std::filesystem::exists(pidfile); }));
  CHECK(dir.read("asnd.log").find("info: stopped") != std::string::npos);
}

TEST_CASE("an asnd that stops leaves a pid file another asnd has written since") {
  TempDir dir;
  const std::string pidfile = dir.path + "/asnd.pid";
  auto start = [&] {
    Outcome o = run({bin("asnd"), "--listen", "127.0.0.1:0", "--pidfile", pidfile, "--log", dir.path + "/asnd.log"});
    INFO(o.err);
    REQUIRE(o.status == 0);
    return pid_in(pidfile);
  };
  pid_t first = start();
  pid_t second = start();
  REQUIRE(second != first);
  kill(first, SIGTERM);
  REQUIRE(eventually([&] { return !process_exists(first); }));
  long named = 0;
  std::ifstream(pidfile) >> named;
  CHECK(named == second);
  kill(second, SIGTERM);
  CHECK(eventually([&] { return !std::filesystem::exists(pidfile); }));
  CHECK(eventually([&] { return !process_exists(second); }));
}

TEST_CASE("an unwritable pid file or log file stops asnd at start-up") {
  TempDir dir;
  Outcome o = run({bin("asnd"), "--listen", "127.0.0.1:0", "--pidfile", dir.path + "/missing/asnd.pid"});
  CHECK(o.status == 1);
  CHECK(o.err.find("asnd: cannot write pid file " + dir.path + "/missing/asnd.pid") == 0);
  Outcome l = run({bin("asnd"), "--foreground", "--listen", "127.0.0.1:0", "--log", dir.path + "/missing/asnd.log"});
  CHECK(l.status == 1);
  CHECK(l.err.find("asnd: cannot open log file " + dir.path + "/missing/asnd.log") == 0);
  // Opened before detaching, so the command that starts the daemon fails too.
  Outcome d = run({bin("asnd"), "--listen", "127.0.0.1:0", "--log", dir.path + "/missing/asnd.log"});
  CHECK(d.status == 1);
  CHECK(d.err.find("asnd: cannot open log file " + dir.path + "/missing/asnd.log") == 0);
  CHECK(d.out.empty());
}

// /dev/full opens, and takes no line: a full disk.
static const char* const kLostLog =
    "asnd: cannot write the log file /dev/full: No space left on device; asnd runs on, and what it logs is lost\n";

TEST_CASE("a log file that takes no line is reported once on stderr, and the daemon runs on") {
  TempDir dir;
  const std::string pidfile = dir.path + "/asnd.pid";
  Outcome o = run({bin("asnd"), "--listen", "127.0.0.1:0", "--pidfile", pidfile, "--log", "/dev/full"});
  REQUIRE(o.status == 0);
  CHECK(o.err == kLostLog);
  std::string address = o.out.substr(0, o.out.find('\n'));
  CHECK(o.out == address + "\n");
  CHECK(ask(address, "ASND-ping").payload == "pong");
  stop(pid_in(pidfile));
}

TEST_CASE("in the foreground, a log file that takes no line is reported once on the stderr asnd started with") {
  TempDir dir;
  Process p({bin("asnd"), "--foreground", "--listen", "127.0.0.1:0", "--log", "/dev/full"}, {},
            dir.path + "/stderr");
  std::string address;
  REQUIRE(p.read_line(address));
  CHECK(dir.read("stderr") == kLostLog);  // written before the address
  // More lines fail to be written; the report is not repeated.
  CHECK(ask(address, "ASND-ping").payload == "pong");
  CHECK(ask(address, "ASND-ping").payload == "pong");
  p.signal(SIGTERM);
  CHECK(p.wait() == 0);
  CHECK(dir.read("stderr") == kLostLog);
}

TEST_CASE("a registry executable that is not there is warned of at start-up, and asnd runs on") {
  TempDir dir;
  const std::string missing = dir.path + "/no-such-asnr";
  const std::string pidfile = dir.path + "/asnd.pid";
  Outcome o = run({bin("asnd"), "--listen", "127.0.0.1:0", "--pidfile", pidfile, "--asnr", missing});
  REQUIRE(o.status == 0);
  CHECK(o.err == "asnd: warning: registry executable " + missing +
                     ": no such file; starting a registry on this machine fails until it is there (--asnr)\n");
  std::string address = o.out.substr(0, o.out.find('\n'));
  CHECK(ask(address, "ASND-ping").payload == "pong");
  stop(pid_in(pidfile));
  // A folder is no program either; in the foreground the warning is a log line.
  Process p({bin("asnd"), "--foreground", "--listen", "127.0.0.1:0", "--asnr", dir.path}, {}, dir.path + "/stderr");
  REQUIRE(p.read_line(address));
  CHECK(dir.read("stderr").find("warn: registry executable " + dir.path + ": a directory, not a program") !=
        std::string::npos);
  p.signal(SIGTERM);
  CHECK(p.wait() == 0);
}

TEST_CASE("a bad configuration file stops asnd with the file and line") {
  TempDir dir;
  std::string conf = dir.write("dudes.conf", "# where the dudes live\nregistry dude-* on farm\nspawn farm ssh {hots} asnr\n");
  Outcome o = run({bin("asnd"), "--foreground", "--listen", "127.0.0.1:0", "--config", conf});
  CHECK(o.status == 2);
  CHECK(o.err.find("asnd: " + conf + ":3: unknown placeholder {hots}") == 0);
  Outcome missing = run({bin("asnd"), "--foreground", "--config", dir.path + "/nope.conf"});
  CHECK(missing.status == 2);
  CHECK(missing.err.find("asnd: cannot read config file " + dir.path + "/nope.conf") == 0);
  // A folder would open and read as an empty file.
  Outcome folder = run({bin("asnd"), "--foreground", "--listen", "127.0.0.1:0", "--config", dir.path});
  CHECK(folder.status == 2);
  CHECK(folder.err.find("asnd: cannot read config file " + dir.path + ": it is a directory") == 0);
}
