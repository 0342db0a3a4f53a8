// Faults injected into running systems of real processes: agents killed
// with SIGKILL (one, then ten at once), an agent stopped with SIGSTOP so it
// neither reads nor answers, asnd killed and restarted under running
// registries and agents.
#include <catch2/catch.hpp>

#include <signal.h>

#include "rel.hpp"
#include "support/agent_client.hpp"

using asn::test::AgentClient;
using asn::test::ChildProcess;
using asn::test::Message;
using asn::test::Reply;

namespace {

// rel-agent registering `commands` on its own connection; returns once they are in.
std::unique_ptr<ChildProcess> agent_process(std::uint16_t port, std::vector<std::string> commands) {
  std::vector<std::string> argv{rel::bin("rel-agent"), "127.0.0.1", std::to_string(port)};
  argv.insert(argv.end(), commands.begin(), commands.end());
  auto p = std::make_unique<ChildProcess>(argv);
  REQUIRE(p->read_line() == "ready");
  return p;
}

bool listed(AgentClient& c, const std::string& name) {
  return c.request(1, "ASNR-list-agents").text.find(name) != std::string::npos;
}

std::size_t agent_count(AgentClient& c) { return std::stoul(c.request(1, "llength [ASNR-list-agents]").text); }

bool executed(const Message& m) { return m.payload.rfind("ASNA-execute", 0) == 0; }

}  // namespace

TEST_CASE("killing the process that hosts walk-to-door lets crawl-to-door win") {
  rel::Asnr reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(2, "ASNR-register-goal at-door T").ok);
  REQUIRE(c.request(3, "ASNR-register-sensor floor-clear T").ok);
  REQUIRE(c.request(4, "ASNR-register-skill crawl-to-door {} {{at-door T}}").ok);
  auto walker = agent_process(reg.port, {"ASNR-register-skill walk-to-door {{floor-clear T}} {{at-door T}}"});
  // walk-to-door has the sensor's activation besides the goal's: it wins.
  REQUIRE(c.request(1, "ASNR-spread-for 10").ok);
  for (const Message& m : c.received()) CHECK_FALSE((m.tag == 4 && executed(m)));
  std::size_t before = c.received().size();

  walker->signal(SIGKILL);
  CHECK(walker->wait() == 128 + SIGKILL);
  // The broken connection amputates it at once, before any check interval.
  CHECK(rel::eventually([&] { return !listed(c, "walk-to-door"); }));
  REQUIRE(c.request(1, "ASNR-spread-for 20").ok);
  CHECK(c.wait_for([](const Message& m) { return m.tag == 4 && executed(m); }, std::chrono::seconds(30), before));
  CHECK(reg.plog().find("amputating agent <walk-to-door>") != std::string::npos);
}

TEST_CASE("ten agent processes killed at once are all amputated and the rest carry on") {
  rel::Asnr reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor survivor T").ok);
  std::vector<std::unique_ptr<ChildProcess>> agents;
  for (int i = 0; i < 10; ++i)
    agents.push_back(agent_process(reg.port, {"ASNR-register-sensor s" + std::to_string(i) + " T",
                                              "ASNR-register-skill k" + std::to_string(i) + " {{s" +
                                                  std::to_string(i) + " T}} {{g T}}"}));
  REQUIRE(agent_count(c) == 22);
  REQUIRE(c.request(1, "ASNR-start-spreading").ok);
  for (auto& a : agents) a->signal(SIGKILL);
  for (auto& a : agents) CHECK(a->wait() == 128 + SIGKILL);
  CHECK(rel::eventually([&] { return agent_count(c) == 2; }));
  CHECK(c.request(2, "ASNR-update-sensor-value {survivor F}").ok);
  CHECK(c.request(1, "ASNR-stop-spreading").ok);
  std::string log = reg.plog();
  for (int i = 0; i < 10; ++i) CHECK(log.find("amputating agent <k" + std::to_string(i) + ">") != std::string::npos);
}

TEST_CASE("an agent stopped with SIGSTOP never blocks the registry: disabled, then amputated") {
  rel::Asnr reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-set ping-interval 0.1").ok);
  REQUIRE(c.request(1, "ASNR-set ping-timeout 0.3").ok);
  REQUIRE(c.request(1, "ASNR-set ping-misses 3").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor ready T").ok);
  auto hung = agent_process(reg.port, {"ASNR-register-skill walk-to-door {{ready T}} {{at-door T}}",
                                       "ASNR-subscribe-ticks"});
  hung->signal(SIGSTOP);
  // Spreading sends it a tick every step that it never reads; the registry
  // answers the control agent throughout.
  REQUIRE(c.request(1, "ASNR-start-spreading").ok);
  int served = 0;
  CHECK(rel::eventually([&] {
    served += c.request(2, std::string("ASNR-update-sensor-value {ready ") + (served % 2 ? "T" : "F") + "}").ok;
    return !listed(c, "walk-to-door");
  }));
  CHECK(served > 0);
  // Stopped first: while the test reads the log it answers no pings.
  Reply stop = c.request(1, "ASNR-stop-spreading");
  INFO("ASNR-stop-spreading: " << stop.text);
  CHECK(stop.ok);
  std::string log = reg.plog();
  CHECK(log.find("agent <walk-to-door> has not responded to a message sent") != std::string::npos);
  CHECK(log.find("marking it disabled") != std::string::npos);
  CHECK(log.find("amputating agent <walk-to-door>: missed 3 checks in a row") != std::string::npos);
  // Thousands of unanswered ticks are a few missed checks, not a line each.
  std::size_t lines = 0;
  for (std::size_t at = log.find("has not responded"); at != std::string::npos;
       at = log.find("has not responded", at + 1))
    ++lines;
  CHECK(lines <= 3);
  hung->signal(SIGCONT);
  hung->signal(SIGKILL);
  hung->wait();
}

TEST_CASE("asnd killed and restarted: registries and agents keep working, registries re-register") {
  auto locate = [](std::uint16_t daemon, const std::string& name) {
    AgentClient a("127.0.0.1", daemon);
    Reply r = a.request(0, "ASND-registry-info " + name, std::chrono::seconds(30));
    INFO(r.text);
    REQUIRE(r.ok);
    return static_cast<std::uint16_t>(std::stoi(r.text.substr(r.text.rfind(' ') + 1)));
  };
  auto first = std::make_unique<rel::Asnd>();
  std::uint16_t daemon_port = first->port;
  std::uint16_t reg_port = locate(daemon_port, "dude");
  AgentClient c("127.0.0.1", reg_port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor door F").ok);

  first->proc->signal(SIGKILL);
  CHECK(first->proc->wait() == 128 + SIGKILL);
  // Meanwhile the registry and its agents carry on.
  CHECK(c.request(2, "ASNR-update-sensor-value {door T}").ok);
  CHECK(c.request(1, "ASNR-spread-for 3").ok);

  rel::Asnd second({"--listen", "127.0.0.1:" + std::to_string(daemon_port)});
  // The registry calls back by itself (it retries every second) ...
  CHECK(rel::eventually([&] {
    AgentClient a("127.0.0.1", second.port);
    return a.request(0, "ASND-list", std::chrono::seconds(10)).text.find("dude") != std::string::npos;
  }));
  // ... so a new agent is sent to the same registry, not a fresh one.
  CHECK(locate(second.port, "dude") == reg_port);
  AgentClient late("127.0.0.1", reg_port);
  CHECK(late.request(7, "ASNR-register-sensor window F").ok);
  CHECK(c.request(1, "llength [ASNR-list-agents]").text == "3");
  CHECK(second.log().find("registry dude registered") != std::string::npos);
  // The registry outlived the first asnd: stop it through the second.
  AgentClient a("127.0.0.1", second.port);
  std::string row = a.request(0, "ASND-list").text;
  long pid = std::stol(row.substr(row.rfind(' ') + 1));
  CHECK(kill(static_cast<pid_t>(pid), SIGTERM) == 0);
}

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("the log directory removed while running: reported once, spreading goes on") {
  rel::Asnr reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-set ping-interval 0.05").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor door T").ok);
  REQUIRE(c.request(1, "ASNR-spread-for 3").ok);
  std::filesystem::remove_all(reg.dir / "logs");
  CHECK(rel::eventually([&] {
    c.request(1, "ASNR-spread-for 1");
    return reg.plog().find("dude.jsonl was removed (or its directory was)") != std::string::npos;
  }));
  CHECK(c.request(1, "ASNR-spread-for 5").ok);
  CHECK(c.request(2, "ASNR-update-sensor-value {door F}").ok);
  c.pump(std::chrono::milliseconds(300));  // several more checks
  std::string log = reg.plog();
  CHECK(count(log, "dude.log was removed") == 1);
  CHECK(count(log, "dude.jsonl was removed") == 1);
  CHECK(log.find("what is logged goes to the removed file and is lost") != std::string::npos);
}

TEST_CASE("a full disk under the logs: reported once, spreading goes on") {
  rel::TempDir dir;
  std::filesystem::create_directory(dir.path / "full");
  std::filesystem::create_symlink("/dev/full", dir.path / "full/dude.log");
  std::filesystem::create_symlink("/dev/full", dir.path / "full/dude.jsonl");
  ChildProcess proc({rel::bin("asnr"), "--name", "dude", "--listen", "127.0.0.1:0", "--log-dir", dir / "full",
                     "--log", dir / "asnr.log"});
  std::uint16_t port = proc.wait_for_port();
  AgentClient c("127.0.0.1", port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-set ping-interval 0.05").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor door T").ok);
  CHECK(rel::eventually([&] {
    c.request(1, "ASNR-spread-for 1");
    std::string log = dir.slurp("asnr.log");
    return log.find("dude.log: No space left on device") != std::string::npos &&
           log.find("dude.jsonl: No space left on device") != std::string::npos;
  }));
  CHECK(c.request(1, "ASNR-spread-for 20").ok);
  c.pump(std::chrono::milliseconds(300));
  std::string log = dir.slurp("asnr.log");
  CHECK(count(log, "dude.log: No space left on device") == 1);
  CHECK(log.find("what it should hold is lost") != std::string::npos);
}
