// asnd locating and spawning registries: real asnd, the real asnr (and, for
// the faults the real one does not have, asnd-faulty-registry), real sockets.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "appcom/connection.hpp"
#include "appcom/endpoint.hpp"
#include "appcom/errors.hpp"
#include "harness.hpp"

using namespace asnd_test;
using namespace std::chrono_literals;

namespace {

// ASND-ping on a fresh connection; false, not a failed test, when refused.
bool answers_ping(const std::string& address) {
  appcom::Endpoint ep;
  std::string err;
  std::error_code ec;
  if (!appcom::parse_endpoint(address, ep, err)) return false;
  auto c = appcom::Connection::connect(ep.host, ep.port, 10s, ec);
  if (!c) return false;
  appcom::Frame req, reply;
  req.flags = appcom::kString;
  req.payload = "ASND-ping";
  return !c->request(req, reply, 10s) && reply.payload == "pong";
}

// registry-info that must succeed: {host, port}.
std::vector<std::string> locate(const std::string& daemon, const std::string& name) {
  appcom::Frame reply = ask(daemon, "ASND-registry-info " + name);
  INFO(reply.payload);
  REQUIRE_FALSE(reply.has(appcom::kError));
  std::vector<std::string> hp = split(reply.payload);
  REQUIRE(hp.size() == 2);
  return hp;
}

std::string error_of(const std::string& daemon, const std::string& request) {
  appcom::Frame reply = ask(daemon, request);
  INFO(reply.payload);
  REQUIRE(reply.has(appcom::kError));
  return reply.payload;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

bool listed(const std::string& daemon, const std::string& name) {
  for (auto& row : list_registries(daemon))
    if (!row.empty() && row[0] == name) return true;
  return false;
}

// A connection asnd closed: the next receive ends with the close, not with a frame.
bool closed_by_asnd(appcom::Connection& c) {
  appcom::Frame f;
  return c.receive(f, 30s) == appcom::errc::connection_closed;
}

}  // namespace

TEST_CASE("the first request spawns the registry, the second reaches the same one") {
  Asnd d;
  auto first = locate(d.address, "dtrt");
  CHECK(first[0] == "127.0.0.1");
  auto second = locate(d.address, "dtrt");
  CHECK(second == first);
  REQUIRE(d.spawns("dtrt").size() == 1);

  // The relayed address is the registry itself.
  d.check_is_registry(first, "dtrt");
  // asnd asked the registry for its address for the second request; that is
  // not part of the dude's run, and stays out of its logs.
  CHECK(d.dir.read("logs/dtrt.log").find("ASNR-info") == std::string::npos);
  CHECK(d.dir.read("logs/dtrt.jsonl").find("ASNR-info") == std::string::npos);

  auto rows = list_registries(d.address);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0] == std::vector<std::string>{"dtrt", "127.0.0.1", first[1], std::to_string(d.spawned_pids("dtrt")[0])});

  // The fixed argument vector, with asnd's own address to call back.
  CHECK(d.spawns("dtrt")[0].command == bin("asnr") + " --name dtrt --daemon " + d.address + " --listen 127.0.0.1:0");
  std::string log = d.log();
  CHECK(log.find("spawning registry dtrt") != std::string::npos);
  CHECK(log.find("registry dtrt registered") != std::string::npos);
  CHECK(log.find("request from 127.0.0.1:") != std::string::npos);
}

TEST_CASE("every line of asnd's log is timed: a spawned registry's address is logged once") {
  Asnd d;
  auto at = locate(d.address, "timed");
  kill(d.spawned_pids("timed").at(0), SIGKILL);
  CHECK(eventually([&] { return !listed(d.address, "timed"); }));
  auto again = locate(d.address, "timed");
  CHECK(again != at);
  const std::string log = d.log();
  // Each registry's "registry timed listening on" line, and no untimed "asnr timed listening
  // on" beside it (the registry's stdout went into the log too).
  std::size_t lines = 0, listening = 0;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line); ++lines) {
    INFO(line);
    CHECK(std::regex_search(line, std::regex(R"(^\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3} (asnd|asnr)\[\d+\] )")));
    listening += line.find("registry timed listening on 127.0.0.1:") != std::string::npos;
  }
  CHECK(lines > 10);
  CHECK(listening == 2);
  CHECK(log.find("asnr timed listening on") == std::string::npos);
}

TEST_CASE("a registry killed with SIGKILL is noticed and respawned on the next request") {
  Asnd d;
  auto first = locate(d.address, "cat");
  pid_t old = d.spawned_pids("cat").at(0);
  kill(old, SIGKILL);
  CHECK(eventually([&] { return !listed(d.address, "cat"); }));
  CHECK(eventually([&] { return !process_exists(old); }));  // reaped by asnd: no zombie

  auto again = locate(d.address, "cat");
  auto pids = d.spawned_pids("cat");
  REQUIRE(pids.size() == 2);
  CHECK(pids[1] != old);
  CHECK(again != first);
  d.check_is_registry(again, "cat");
  auto rows = list_registries(d.address);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0][3] == std::to_string(pids[1]));
  CHECK(d.log().find("registry cat (pid " + std::to_string(old)) != std::string::npos);
}

TEST_CASE("asnd's log folder removed while it runs: the log is opened again, and tells the respawn") {
  TempDir outside;
  const std::string folder = outside.path + "/logs-of-asnd";
  std::filesystem::create_directories(folder);
  Asnd d({"--log", folder + "/asnd.log"});
  locate(d.address, "cat");
  auto rows = list_registries(d.address);
  REQUIRE(rows.size() == 1);
  const pid_t old = std::stoi(rows[0][3]);
  std::filesystem::remove_all(folder);  // a user clearing the logs between two runs
  kill(old, SIGKILL);
  CHECK(eventually([&] { return !listed(d.address, "cat"); }));
  auto again = locate(d.address, "cat");
  d.check_is_registry(again, "cat");
  // The log is back at its path, saying so, with what asnd and the new registry logged since.
  std::string log;
  CHECK(eventually([&] {
    log = outside.read("logs-of-asnd/asnd.log");
    return log.find("registry cat listening on") != std::string::npos;
  }));
  INFO(log);
  CHECK(log.find("the log " + folder + "/asnd.log was removed or renamed") != std::string::npos);
  CHECK(log.find("registry cat (pid " + std::to_string(old) + " at ") != std::string::npos);
  CHECK(log.find("spawning registry cat") != std::string::npos);
}

TEST_CASE("simultaneous first requests for a new registry spawn exactly one") {
  Asnd d;
  std::vector<std::unique_ptr<appcom::Connection>> conns;
  std::vector<std::uint32_t> seqs;
  // Every request is on the wire before any answer is read.
  for (int i = 0; i < 8; ++i) {
    std::uint32_t seq = 0;
    conns.push_back(send_request(d.address, "ASND-registry-info crowd", &seq));
    seqs.push_back(seq);
  }
  // And two more from other processes at the same moment.
  Process a({bin("asnd-ask"), d.address, "ASND-registry-info crowd"});
  Process b({bin("asnd-ask"), d.address, "ASND-registry-info crowd"});
  std::set<std::string> answers;
  for (std::size_t i = 0; i < conns.size(); ++i) {
    appcom::Frame reply;
    REQUIRE_FALSE(conns[i]->await_reply(seqs[i], reply, 60s));
    CHECK_FALSE(reply.has(appcom::kError));
    answers.insert(reply.payload);
  }
  for (Process* p : {&a, &b}) {
    std::string line;
    REQUIRE(p->read_line(line));
    answers.insert(line);
    CHECK(p->wait() == 0);
  }
  CHECK(answers.size() == 1);
  CHECK(d.spawns("crowd").size() == 1);
  auto rows = list_registries(d.address);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0][3] == std::to_string(d.spawned_pids("crowd").at(0)));
}

TEST_CASE("a registry that exits before calling back fails every waiting request with the reason") {
  Asnd d({}, Registries::faulty);
  Process a({bin("asnd-ask"), d.address, "ASND-registry-info fail-1"});
  std::string msg = error_of(d.address, "ASND-registry-info fail-1");
  CHECK(msg.find("asnd: registry fail-1 did not call back before its process ended (spawned: ") == 0);
  CHECK(msg.find("--name fail-1") != std::string::npos);
  CHECK(msg.find("; exit status 1)") != std::string::npos);
  std::string line;
  REQUIRE(a.read_line(line));
  CHECK(line.find("error: asnd: registry fail-1 did not call back") == 0);
  CHECK(a.wait() == 1);
  // Each failed spawn is one line of the log, however many requests it fails.
  CHECK(count(d.log(), "did not call back") == d.spawns("fail-1").size());
  CHECK(count(d.log(), "error: asnd: registry fail-1 did not call back") == d.spawns("fail-1").size());
  for (pid_t pid : d.spawned_pids("fail-1")) CHECK(eventually([&] { return !process_exists(pid); }));
  CHECK_FALSE(listed(d.address, "fail-1"));
  CHECK(ask(d.address, "ASND-ping").payload == "pong");
  // The next request tries again.
  std::size_t before = d.spawns("fail-1").size();
  error_of(d.address, "ASND-registry-info fail-1");
  CHECK(d.spawns("fail-1").size() == before + 1);
}

TEST_CASE("a timeout under a millisecond is a millisecond, not none") {
  Asnd d({"--spawn-timeout", "0.0001"}, Registries::faulty);
  std::string msg = error_of(d.address, "ASND-registry-info hang-1");
  CHECK(msg.find("asnd: registry hang-1 did not call back within 0.001 s (spawned: ") == 0);
}

TEST_CASE("a registry that never calls back is stopped at the spawn timeout") {
  Asnd d({"--spawn-timeout", "2"}, Registries::faulty);
  Process other({bin("asnd-ask"), d.address, "ASND-registry-info hang-1"});
  std::string msg = error_of(d.address, "ASND-registry-info hang-1");
  CHECK(msg.find("asnd: registry hang-1 did not call back within 2 s (spawned: ") == 0);
  CHECK(msg.find("still running; asnd stopped it)") != std::string::npos);
  std::string line;
  REQUIRE(other.read_line(line));
  CHECK(line.find("error: asnd: registry hang-1 did not call back") == 0);
  CHECK(other.wait() == 1);
  // Logged once per spawn (both requests may have waited for the same one), as an error.
  CHECK(count(d.log(), "did not call back") == d.spawns("hang-1").size());
  CHECK(count(d.log(), "error: asnd: registry hang-1 did not call back within 2 s") == d.spawns("hang-1").size());
  pid_t pid = d.spawned_pids("hang-1").at(0);
  CHECK(eventually([&] { return !process_exists(pid); }));
  // asnd writes this line just after it reaps the process, so it may come a moment later.
  CHECK(eventually([&] { return d.log().find("started for registry hang-1) ended: killed by signal 15") != std::string::npos; }));
}

TEST_CASE("a registry executable that cannot be run is reported") {
  TempDir elsewhere;
  Asnd d({"--asnr", elsewhere.path + "/no-such-asnr"});
  std::string msg = error_of(d.address, "ASND-registry-info dtrt");
  CHECK(msg.find("asnd: cannot spawn registry dtrt: cannot execute " + elsewhere.path +
                 "/no-such-asnr: No such file or directory") == 0);
  CHECK(ask(d.address, "ASND-ping").payload == "pong");
  CHECK(count(d.log(), "cannot spawn registry dtrt") == 1);
}

TEST_CASE("a spawn that times out stops what its command started too, not just the command") {
  // A wrapper in a template's place that never calls back: what it starts
  // records its pid, then waits far past the spawn timeout.
  TempDir scratch;
  const std::string pidfile = scratch.path + "/grandchild.pid";
  std::string wrapper = scratch.write("wrapper",
                                      "#!/bin/sh\n"
                                      "sh -c 'echo $$ > \"$0.tmp\"; mv \"$0.tmp\" \"$0\"; exec sleep 100' \"$1\"\n",
                                      true);
  std::string conf = scratch.write("dudes.conf", "spawn local " + wrapper + " " + pidfile + "\n");
  Asnd d({"--config", conf, "--spawn-timeout", "2"});
  std::string msg = error_of(d.address, "ASND-registry-info wrapped");
  CHECK(msg.find("asnd: registry wrapped did not call back within 2 s") == 0);
  REQUIRE(eventually([&] { return !scratch.read("grandchild.pid").empty(); }));
  const pid_t grandchild = static_cast<pid_t>(std::stol(scratch.read("grandchild.pid")));
  REQUIRE(grandchild > 0);
  CHECK(grandchild != d.spawned_pids("wrapped").at(0));
  CHECK(eventually([&] { return !running(grandchild); }));
  if (running(grandchild)) kill(grandchild, SIGKILL);  // not left behind by a failing test
}

TEST_CASE("a peer that resets its connection is named in the log line about it") {
  Asnd d;
  appcom::Endpoint ep;
  std::string err;
  REQUIRE(appcom::parse_endpoint(d.address, ep, err));
  // asnd stopped: the kernel completes the connection, and the reset arrives
  // before asnd accepts it, when the socket can no longer say who its peer was.
  d.proc->signal(SIGSTOP);
  int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  REQUIRE(fd >= 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(ep.port);
  REQUIRE(inet_pton(AF_INET, ep.host.c_str(), &to.sin_addr) == 1);
  bool connected = connect(fd, reinterpret_cast<sockaddr*>(&to), sizeof to) == 0;
  sockaddr_in me{};
  socklen_t len = sizeof me;
  getsockname(fd, reinterpret_cast<sockaddr*>(&me), &len);
  linger reset{1, 0};  // close() sends RST
  setsockopt(fd, SOL_SOCKET, SO_LINGER, &reset, sizeof reset);
  close(fd);
  d.proc->signal(SIGCONT);
  REQUIRE(connected);
  const std::string peer = "127.0.0.1:" + std::to_string(ntohs(me.sin_port));
  CHECK(eventually([&] { return d.log().find("connection from " + peer + " ended: ") != std::string::npos; }));
  INFO(d.log());
  CHECK(d.log().find(" ? ") == std::string::npos);
  CHECK(d.log().find("from ?") == std::string::npos);
  CHECK(ask(d.address, "ASND-ping").payload == "pong");
}

TEST_CASE("a registry that stops answering ASNR-info is taken for dead and replaced") {
  Asnd d({"--info-timeout", "0.5"}, Registries::faulty);
  auto first = locate(d.address, "mute-1");  // relayed from the call-back itself
  pid_t old = d.spawned_pids("mute-1").at(0);
  auto second = locate(d.address, "mute-1");  // ASNR-info unanswered: a new one
  CHECK(second != first);
  auto pids = d.spawned_pids("mute-1");
  REQUIRE(pids.size() == 2);
  CHECK(eventually([&] { return !process_exists(old); }));
  CHECK(d.log().find("did not answer ASNR-info within 0.5 s") != std::string::npos);
}

TEST_CASE("a registry taken for dead that ignores SIGTERM is killed, then replaced") {
  Asnd d({"--info-timeout", "0.5"}, Registries::faulty);
  auto first = locate(d.address, "stuck-1");
  pid_t old = d.spawned_pids("stuck-1").at(0);
  auto second = locate(d.address, "stuck-1");  // waits for the old process to end
  CHECK(second != first);
  CHECK_FALSE(process_exists(old));
  CHECK(d.spawned_pids("stuck-1").size() == 2);
  CHECK(d.log().find("registry stuck-1's process " + std::to_string(old) +
                     " did not end within 0.5 s of SIGTERM: sending SIGKILL") != std::string::npos);
}

TEST_CASE("a registry listening on every address is relayed at its channel's address") {
  Asnd d({}, Registries::faulty);
  auto first = locate(d.address, "wild-1");
  CHECK(first[0] == "127.0.0.1");
  auto second = locate(d.address, "wild-1");  // through ASNR-info this time
  CHECK(second == first);
  CHECK(d.spawns("wild-1").size() == 1);
}

TEST_CASE("a registry asnd starts calls back past the connection limit, and its channel keeps no one out") {
  Asnd d({"--max-connections", "1"});
  auto first = locate(d.address, "crowded");  // the asker holds the one place meanwhile
  d.check_is_registry(first, "crowded");
  // The registry's channel stays; the place is free again once asnd has seen the asker leave.
  CHECK(eventually([&] { return answers_ping(d.address); }));
}

TEST_CASE("connections left open do not lock askers out: the one idle longest makes room, a waiting one stays") {
  Asnd d({"--max-connections", "3", "--spawn-timeout", "86400", "--log-level", "debug"}, Registries::faulty);
  appcom::Endpoint ep;
  std::string err;
  REQUIRE(appcom::parse_endpoint(d.address, ep, err));
  std::error_code ec;
  // An asker waiting for a registry that never calls back holds a place asnd must not take.
  auto waiting = send_request(d.address, "ASND-registry-info hang-1");
  REQUIRE(eventually([&] { return d.spawns("hang-1").size() == 1; }));
  // Three connections that send nothing fill the table: three places, and one kept for hang-1's
  // call back, which never comes.
  std::vector<std::unique_ptr<appcom::Connection>> idle;
  for (int i = 0; i < 3; ++i) {
    idle.push_back(appcom::Connection::connect(ep.host, ep.port, 10s, ec));
    REQUIRE(idle.back());
  }
  // Full: a newcomer is served, and the connection idle longest is the one closed for it. The
  // newcomers stay connected, so the table stays full and each one is idle in its turn.
  auto ping_on = [](appcom::Connection& c) {
    appcom::Frame f;
    f.flags = appcom::kString | appcom::kReplyExpected;
    f.seq = c.next_seq();
    f.payload = "ASND-ping";
    return f;
  };
  std::vector<std::unique_ptr<appcom::Connection>> askers;
  auto ask_and_stay = [&] {
    askers.push_back(appcom::Connection::connect(ep.host, ep.port, 10s, ec));
    REQUIRE(askers.back());
    appcom::Frame pong;
    return !askers.back()->request(ping_on(*askers.back()), pong, 30s) && pong.payload == "pong";
  };
  CHECK(ask_and_stay());
  CHECK(closed_by_asnd(*idle[0]));
  CHECK(ask_and_stay());
  CHECK(closed_by_asnd(*idle[1]));
  CHECK(ask_and_stay());
  CHECK(closed_by_asnd(*idle[2]));
  CHECK(ask_and_stay());
  CHECK(closed_by_asnd(*askers[0]));
  // The waiting asker was never taken: its request is still asnd's.
  appcom::Frame reply;
  REQUIRE_FALSE(waiting->request(ping_on(*waiting), reply, 30s));
  CHECK(reply.payload == "pong");
  std::string log = d.log();
  CHECK(log.find("closed to make room for a new connection: idle for ") != std::string::npos);
  CHECK(log.find("idle connection(s), the last from ") != std::string::npos);
  CHECK(log.find("the limit (--max-connections)") != std::string::npos);
  CHECK(log.find("refused ") == std::string::npos);
}

TEST_CASE("a registry stopped with SIGSTOP is replaced once its process has ended, and the request gets the new one") {
  Asnd d({"--info-timeout", "1"});
  auto first = locate(d.address, "dude");
  auto pids = d.spawned_pids("dude");
  REQUIRE(pids.size() == 1);
  REQUIRE(kill(pids[0], SIGSTOP) == 0);
  // It does not answer ASNR-info, and holds its logs until it has ended: the new one starts after.
  auto second = locate(d.address, "dude");
  CHECK(second != first);
  d.check_is_registry(second, "dude");
  CHECK_FALSE(process_exists(pids[0]));
  CHECK(d.spawns("dude").size() == 2);
  const std::string log = d.log();
  CHECK(log.find("did not answer ASNR-info within 1 s: taking it for dead") != std::string::npos);
  CHECK(log.find("registry dude: waiting for its process " + std::to_string(pids[0]) +
                 " to end before starting a new one") != std::string::npos);
  CHECK(log.find("another registry dude is running") == std::string::npos);
  CHECK(locate(d.address, "dude") == second);
}

TEST_CASE("two asnd sharing one log folder: the second one's asker is told why its registry cannot start") {
  Asnd a;
  Asnd b({"--log-dir", a.logs});
  auto first = locate(a.address, "dude");
  a.check_is_registry(first, "dude");
  // b's registry dude finds a's holding the logs, and says so to b before it exits.
  std::string msg = error_of(b.address, "ASND-registry-info dude");
  CHECK(msg.find("asnd: registry dude did not call back before its process ended (spawned: ") == 0);
  CHECK(msg.find("; exit status 1): another registry dude is running and writing its logs in ") !=
        std::string::npos);
  CHECK(msg.find("two must not share them") != std::string::npos);
  CHECK(b.log().find("error: " + msg) != std::string::npos);
  CHECK(locate(a.address, "dude") == first);
  // Nobody else can put words in a spawn's mouth.
  CHECK(error_of(a.address, "ASND-registry-failed dude 1 {it failed}") ==
        "asnd: no spawn of registry dude by pid 1 is under way");
  CHECK(error_of(a.address, "ASND-registry-failed dude").find("asnd: wrong # args") == 0);
}

TEST_CASE("a registry that cannot open its log tells the asker the path and why") {
  Asnd d;
  // A folder where the text log should be: even root cannot open it as a file.
  std::filesystem::create_directories(d.logs + "/dude.log");
  std::string msg = error_of(d.address, "ASND-registry-info dude");
  CHECK(msg.find("asnd: registry dude did not call back before its process ended (spawned: ") == 0);
  CHECK(msg.find("; exit status 1): cannot open " + d.logs + "/dude.log for writing: Is a directory") !=
        std::string::npos);
}

TEST_CASE("the registries asnd starts are bounded by --max-registries, and one that ends makes room") {
  Asnd d({"--max-registries", "2"});
  auto a = locate(d.address, "dude-a");
  auto b = locate(d.address, "dude-b");
  std::string msg = error_of(d.address, "ASND-registry-info dude-c");
  CHECK(msg == "asnd: cannot start registry dude-c: 2 registries are running or starting, the limit "
               "(--max-registries 2); ASND-list names them");
  CHECK(d.spawns("dude-c").empty());
  CHECK(d.log().find("error: " + msg) != std::string::npos);
  CHECK(locate(d.address, "dude-a") == a);  // those running are served as before
  auto pids = d.spawned_pids("dude-b");
  REQUIRE(pids.size() == 1);
  REQUIRE(kill(pids[0], SIGKILL) == 0);
  REQUIRE(eventually([&] { return list_registries(d.address).size() == 1; }));
  d.check_is_registry(locate(d.address, "dude-c"), "dude-c");
}

TEST_CASE("registry names that are not plain identifiers are refused") {
  Asnd d;
  const std::string too_long(65, 'a');
  for (const std::string& bad : {std::string("{}"), std::string("-rf"), std::string(".hidden"), std::string("{a b}"),
                                 std::string("a/b"), std::string("../x"), std::string("\"x;y\""), too_long,
                                 std::string("caf\xc3\xa9")}) {
    std::string msg = error_of(d.address, "ASND-registry-info " + bad);
    INFO(bad);
    CHECK(msg.find("asnd: bad registry name") == 0);
  }
  // 64 characters is still a name.
  locate(d.address, std::string(64, 'b'));
  CHECK(d.spawns(too_long).empty());
  CHECK(d.spawns(std::string(64, 'b')).size() == 1);
}

TEST_CASE("requests with wrong arguments, unknown requests and non-Tcl text get error replies") {
  Asnd d;
  CHECK(error_of(d.address, "ASND-registry-info") == "asnd: wrong # args: should be \"ASND-registry-info name\"");
  CHECK(error_of(d.address, "ASND-registry-info a b") == "asnd: wrong # args: should be \"ASND-registry-info name\"");
  CHECK(error_of(d.address, "ASND-list all") == "asnd: wrong # args: should be \"ASND-list\"");
  CHECK(error_of(d.address, "ASND-register-registry x") ==
        "asnd: wrong # args: should be \"ASND-register-registry name host port pid\"");
  CHECK(error_of(d.address, "exec ls").find("asnd: unknown request \"exec\"") == 0);
  CHECK(error_of(d.address, "ASND-registry-info {dtrt").find("a request must be a Tcl command") != std::string::npos);
  CHECK(error_of(d.address, "").find("empty request") != std::string::npos);
  CHECK(error_of(d.address, "ASND-register-registry x 127.0.0.1 0 12").find("asnd: bad port \"0\"") == 0);
  CHECK(error_of(d.address, "ASND-register-registry x 127.0.0.1 80 -1").find("asnd: bad pid \"-1\"") == 0);
  CHECK(error_of(d.address, "ASND-register-registry x {a b} 80 1").find("asnd: bad host") == 0);
  CHECK(list_registries(d.address).empty());
  CHECK(ask(d.address, "ASND-ping").payload == "pong");
}

TEST_CASE("random bytes, oversized frames and binary frames do not stop asnd serving others") {
  Asnd d;
  appcom::Endpoint ep;
  std::string err;
  REQUIRE(appcom::parse_endpoint(d.address, ep, err));
  std::error_code ec;
  auto bystander = appcom::Connection::connect(ep.host, ep.port, 10s, ec);
  REQUIRE(bystander);

  {  // not appcom at all: told why, then closed
    auto c = appcom::Connection::connect(ep.host, ep.port, 10s, ec);
    REQUIRE(c);
    std::string junk = "GET / HTTP/1.0\r\n\r\n\x01\xff\x00garbage";
    REQUIRE(::send(c->fd(), junk.data(), junk.size(), 0) == static_cast<ssize_t>(junk.size()));
    appcom::Frame f;
    REQUIRE_FALSE(c->receive(f, 30s));
    CHECK(f.has(appcom::kError));
    CHECK(f.payload.find("is not appcom (bad magic): first byte 0x47, expected 0x41") != std::string::npos);
    CHECK(c->receive(f, 30s) == appcom::errc::connection_closed);
  }
  {  // a frame over asnd's 64 KiB limit: told why, then closed
    auto c = appcom::Connection::connect(ep.host, ep.port, 10s, ec);
    REQUIRE(c);
    appcom::Frame big, reply;
    big.flags = appcom::kString;
    big.payload = "ASND-ping " + std::string(100000, 'x');
    CHECK(c->request(big, reply, 30s) == appcom::errc::connection_closed);
    REQUIRE(c->pending().size() == 1);  // the refusal has seq 0, so it answers no request
    CHECK(c->pending()[0].has(appcom::kError));
    CHECK(c->pending()[0].payload.find("too large: 100010 > 65536 bytes") != std::string::npos);
  }
  {  // a binary frame: an error reply, and the connection stays usable
    auto c = appcom::Connection::connect(ep.host, ep.port, 10s, ec);
    REQUIRE(c);
    appcom::Frame bin, reply;
    bin.payload = std::string("\x00\x01\x02", 3);
    REQUIRE_FALSE(c->request(bin, reply, 30s));
    CHECK(reply.has(appcom::kError));
    CHECK(reply.payload.find("is not a string frame") != std::string::npos);
    appcom::Frame nul;
    nul.flags = appcom::kString;
    nul.payload = std::string("ASND-ping\0x", 11);
    REQUIRE_FALSE(c->request(nul, reply, 30s));
    CHECK(reply.payload.find("NUL byte") != std::string::npos);
    appcom::Frame ping;
    ping.flags = appcom::kString;
    ping.payload = "ASND-ping";
    REQUIRE_FALSE(c->request(ping, reply, 30s));
    CHECK(reply.payload == "pong");
  }
  appcom::Frame ping, reply;
  ping.flags = appcom::kString;
  ping.payload = "ASND-ping";
  REQUIRE_FALSE(bystander->request(ping, reply, 30s));
  CHECK(reply.payload == "pong");
  std::string log = d.log();
  CHECK(log.find("is not appcom (bad magic)") != std::string::npos);
  CHECK(log.find("too large") != std::string::npos);
}

TEST_CASE("a second registry under a live name is refused") {
  Asnd d;
  auto at = locate(d.address, "dtrt");
  std::string msg = error_of(d.address, "ASND-register-registry dtrt 127.0.0.1 4000 4242");
  CHECK(msg.find("asnd: registry dtrt is already registered (pid " + std::to_string(d.spawned_pids("dtrt").at(0))) ==
        0);
  CHECK(locate(d.address, "dtrt") == at);
}

TEST_CASE("a registry asnd did not start is learnt when it registers") {
  Asnd d;
  Process reg({bin("asnr"), "--name", "byhand", "--daemon", d.address, "--listen", "127.0.0.1:0"},
              {{"ASN_LOG_DIR", d.logs}});
  CHECK(eventually([&] { return listed(d.address, "byhand"); }));
  auto at = locate(d.address, "byhand");
  d.check_is_registry(at, "byhand");
  CHECK(d.spawns("byhand").empty());  // started by hand, not by asnd
  CHECK(list_registries(d.address).at(0).at(3) == std::to_string(reg.pid()));
  CHECK(d.log().find("(not started by this asnd)") != std::string::npos);
}

TEST_CASE("a restarted asnd re-learns the registries that outlived it") {
  Asnd d;
  auto at = locate(d.address, "survivor");
  pid_t pid = d.spawned_pids("survivor").at(0);
  // A registry outlives its asnd while it has agents to serve.
  const auto agent = sensor_agent(at, "served");
  d.proc->signal(SIGKILL);
  d.proc->wait();
  CHECK(process_exists(pid));
  d.start({}, d.address);  // the same port: the registries know no other
  CHECK(eventually([&] { return listed(d.address, "survivor"); }));
  auto rows = list_registries(d.address);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0][3] == std::to_string(pid));
  CHECK(locate(d.address, "survivor") == at);
  CHECK(d.spawns("survivor").size() == 1);
}

TEST_CASE("a registry with no agent left stops when its asnd is gone, its logs kept") {
  Asnd d;
  auto at = locate(d.address, "idle");
  pid_t pid = d.spawned_pids("idle").at(0);
  sensor_agent(at, "once");  // registers, and leaves at once
  CHECK(eventually([&] { return d.dir.read("logs/idle.log").find("the last agent has left") != std::string::npos; }));
  CHECK(running(pid));  // asnd is still there: the registry waits for the next run
  d.proc->signal(SIGKILL);
  CHECK(d.proc->wait() == 128 + SIGKILL);
  d.proc.reset();  // gone: nothing for the fixture to stop
  CHECK(eventually([&] { return !running(pid); }));
  CHECK(eventually([&] { return d.log().find("asnd is gone and no agent is left: the registry stops") != std::string::npos; }));
  CHECK(d.dir.read("logs/idle.log").find("registered sensor <once> with value <T>.") != std::string::npos);
}

TEST_CASE("a flood of requests is answered in full and logged a few lines a second, with the count") {
  Asnd d;
  auto c = connect_to(d.address);
  const int asked = 600;
  int answered = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < asked; ++i) {
    appcom::Frame ping, pong;
    ping.flags = appcom::kString | appcom::kReplyExpected;
    ping.seq = c->next_seq();
    ping.payload = "ASND-ping";
    answered += !c->request(ping, pong, 30s) && pong.payload == "pong";
  }
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(std::chrono::steady_clock::now() - start);
  CHECK(answered == asked);
  // The lines held back are told once their second is over, by count.
  const std::string held = " more request and relay lines in the last second not logged one by one (50 a second are)";
  REQUIRE(eventually([&] { return d.log().find(held) != std::string::npos; }));
  std::string log = d.log();
  std::size_t own = 0, counted = 0;
  for (std::size_t at = 0; (at = log.find('\n', at)) != std::string::npos;) {
    std::size_t end = log.find('\n', ++at);
    std::string line = log.substr(at, end - at);
    own += line.find("request from ") != std::string::npos;
    if (auto h = line.find(held); h != std::string::npos) {
      std::size_t b = line.rfind(' ', h - 1) + 1;
      counted += std::stoul(line.substr(b, h - b));
    }
  }
  // At most 50 a second had lines of their own; none went untold (the harness' pings count too).
  CHECK(own <= 50 * (static_cast<std::size_t>(seconds.count()) + 2));
  CHECK(own + counted >= static_cast<std::size_t>(asked));
}
