// asnd's command line, start-up errors, daemonizing and the pid file.
#include <signal.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "harness.hpp"

using namespace asnd_test;

TEST_CASE("--help and --version") {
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
           {{"--spawn-timeout", "soon"}, "asnd: option --spawn-timeout expects a number of seconds"},
           {{"--log-level", "loud"}, "asnd: bad log level 'loud'"},
           {{"--foreground=yes"}, "asnd: option --foreground takes no value"}}) {
    std::vector<std::string> argv = {bin("asnd")};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    Outcome o = run(argv);
    INFO(o.err);
    CHECK(o.status == 2);
    CHECK(o.err.find(c.message) == 0);
  }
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

TEST_CASE("without --foreground asnd returns once the daemon listens, and the pid file names it") {
  TempDir dir;
  const std::string pidfile = dir.path + "/asnd.pid";
  Outcome o = run({bin("asnd"), "--listen", "127.0.0.1:0", "--pidfile", pidfile, "--log", dir.path + "/asnd.log"});
  INFO(o.err);
  REQUIRE(o.status == 0);
  std::string address = o.out.substr(0, o.out.find('\n'));
  // Connecting at once works: the parent waited for the daemon.
  CHECK(ask(address, "ASND-ping").payload == "pong");
  long pid = 0;
  std::ifstream(pidfile) >> pid;
  REQUIRE(pid > 0);
  CHECK(dir.read("asnd.log").find("asnd[" + std::to_string(pid) + "] info: asnd ") != std::string::npos);
  kill(static_cast<pid_t>(pid), SIGTERM);
  CHECK(eventually([&] { return !std::filesystem::exists(pidfile); }));
  CHECK(eventually([&] { return !process_exists(static_cast<pid_t>(pid)); }));
  CHECK(dir.read("asnd.log").find("info: stopped") != std::string::npos);
}

TEST_CASE("an unwritable pid file or log file stops asnd at start-up") {
  TempDir dir;
  Outcome o = run({bin("asnd"), "--listen", "127.0.0.1:0", "--pidfile", dir.path + "/missing/asnd.pid"});
  CHECK(o.status == 1);
  CHECK(o.err.find("asnd: cannot write pid file " + dir.path + "/missing/asnd.pid") == 0);
  Outcome l = run({bin("asnd"), "--foreground", "--listen", "127.0.0.1:0", "--log", dir.path + "/missing/asnd.log"});
  CHECK(l.status == 1);
  CHECK(l.err.find("asnd: cannot open log file " + dir.path + "/missing/asnd.log") == 0);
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
