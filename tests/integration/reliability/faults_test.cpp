// Faults injected into running systems of real processes: agents killed
// with SIGKILL (one, then ten at once), an agent stopped with SIGSTOP so it
// neither reads nor answers, asnd killed and restarted under running
// registries and agents.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rel.hpp"
#include "support/agent_client.hpp"
#include "support/file_size_limit.hpp"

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

namespace {

// The port of registry `name`, located (and so spawned if need be) through the asnd at `daemon`.
std::uint16_t locate(std::uint16_t daemon, const std::string& name) {
  AgentClient a("127.0.0.1", daemon);
  Reply r = a.request(0, "ASND-registry-info " + name, std::chrono::seconds(30));
  INFO(r.text);
  REQUIRE(r.ok);
  return static_cast<std::uint16_t>(std::stoi(r.text.substr(r.text.rfind(' ') + 1)));
}

}  // namespace

TEST_CASE("asnd killed and restarted: registries and agents keep working, registries re-register") {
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

TEST_CASE("an agent that asks a restarted asnd before the surviving registry is back gets that registry") {
  auto first = std::make_unique<rel::Asnd>();
  const std::uint16_t daemon_port = first->port;
  const std::uint16_t reg_port = locate(daemon_port, "dude");
  AgentClient c("127.0.0.1", reg_port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  AgentClient lister("127.0.0.1", daemon_port);
  const std::string row = lister.request(0, "ASND-list").text;
  const long pid = std::stol(row.substr(row.rfind(' ') + 1));
  REQUIRE(pid > 0);
  // The registry outlives both asnd: it is stopped here, woken first if a check failed while
  // it was held stopped.
  struct Stop {
    pid_t pid;
    ~Stop() {
      kill(pid, SIGCONT);
      kill(pid, SIGTERM);
    }
  } stop{static_cast<pid_t>(pid)};

  first->proc->signal(SIGKILL);
  CHECK(first->proc->wait() == 128 + SIGKILL);
  // The registry has seen its channel break; held stopped, it cannot call the next asnd back
  // before the agent below asks for it, as a registry in its second of waiting cannot.
  REQUIRE(rel::eventually([&] { return first->log().find("lost the asnd channel") != std::string::npos; }));
  REQUIRE(kill(static_cast<pid_t>(pid), SIGSTOP) == 0);

  // The same port and the same log folder, as a user restarts asnd.
  rel::Asnd second({"--listen", "127.0.0.1:" + std::to_string(daemon_port), "--log-dir", first->dir / "logs"});
  AgentClient asker("127.0.0.1", second.port);
  const std::uint32_t seq = asker.send_request(0, "ASND-registry-info dude");
  // asnd spawns a registry dude, which finds the survivor holding the logs; it used to fail
  // at once, and the agent was told "another registry dude is running ...".
  REQUIRE(rel::eventually([&] {
    const std::string log = second.log();
    return log.find("two must not share them") != std::string::npos;
  }));
  REQUIRE(kill(static_cast<pid_t>(pid), SIGCONT) == 0);
  Reply r = asker.await(seq, std::chrono::seconds(60));
  INFO(r.text);
  INFO(second.log());
  REQUIRE(r.ok);
  CHECK(std::stoi(r.text.substr(r.text.rfind(' ') + 1)) == reg_port);
  const std::string log = second.log();
  CHECK(log.find("registry dude came back by itself; stopping the one being spawned") != std::string::npos);
  CHECK(log.find("did not call back") == std::string::npos);
  CHECK(locate(second.port, "dude") == reg_port);
  CHECK(c.request(1, "llength [ASNR-list-agents]").text == "1");
}

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

namespace {

// The JSONL lines of a file, parsed.
std::vector<nlohmann::json> records(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

// A small network with a parameter, a weight and a follower link set, spread for 3 steps.
void build(AgentClient& c) {
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-set ping-interval 0.05").ok);
  REQUIRE(c.request(1, "ASNR-set gamma 60").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor door T").ok);
  REQUIRE(c.request(3, "ASNR-register-goal done T").ok);
  REQUIRE(c.request(4, "ASNR-register-skill s1 {{door T}} {{open T}}").ok);
  REQUIRE(c.request(5, "ASNR-register-skill s2 {{open T}} {{done T}} {{door T}}").ok);
  REQUIRE(c.request(1, "ASNR-add-follower s1 s2 0.5").ok);
  REQUIRE(c.request(1, "ASNR-set-weight skill s2 2").ok);
  REQUIRE(c.request(1, "ASNR-spread-for 3").ok);
}

// Steps until the registry's process log says the log file (dude.log, dude.jsonl) is open again.
bool opened_again(rel::Asnr& reg, AgentClient& c, const std::string& file) {
  return rel::eventually([&] {
    c.request(1, "ASNR-spread-for 1");
    return reg.plog().find(file + " was removed or renamed (or its directory was); it is open again") !=
           std::string::npos;
  });
}

}  // namespace

TEST_CASE("the text log alone removed while running: it is opened again beside the trace") {
  rel::Asnr reg;
  AgentClient c("127.0.0.1", reg.port);
  build(c);
  std::filesystem::remove(reg.dir / "logs/dude.log");
  // The registry's own lock on the trace, still in place, is not taken for another registry's.
  CHECK(opened_again(reg, c, "dude.log"));
  CHECK(reg.plog().find("another registry dude writes it now") == std::string::npos);
  CHECK(c.request(1, "ASNR-spread-for 2").ok);
  c.pump(std::chrono::milliseconds(300));
  CHECK(reg.dir.slurp("logs/dude.log").find("**** Time Step [") != std::string::npos);
  CHECK(reg.plog().find("dude.jsonl was removed") == std::string::npos);
}

TEST_CASE("the log directory removed while running: the logs begin again with the network, spreading goes on") {
  rel::Asnr reg;
  AgentClient c("127.0.0.1", reg.port);
  build(c);
  std::filesystem::remove_all(reg.dir / "logs");
  CHECK(opened_again(reg, c, "dude.jsonl"));
  CHECK(c.request(2, "ASNR-update-sensor-value {door F}").ok);
  CHECK(c.request(1, "ASNR-spread-for 5").ok);
  c.pump(std::chrono::milliseconds(300));  // several more checks
  std::string log = reg.plog();
  CHECK(count(log, "dude.log was removed or renamed") == 1);
  CHECK(count(log, "dude.jsonl was removed or renamed") == 1);
  CHECK(log.find("went to the old file, and is lost if that was removed") != std::string::npos);

  // The new trace reads on its own: the network as it was, then the steps.
  auto trace = records(reg.dir.slurp("logs/dude.jsonl"));
  REQUIRE(trace.size() > 10);
  CHECK(trace[0]["type"] == "reopened");
  std::uint64_t from = trace[0]["step"].get<std::uint64_t>();
  CHECK(from >= 3);
  auto has = [&](const nlohmann::json& want) {
    for (const auto& r : trace) {
      bool all = true;
      for (auto& [k, v] : want.items()) all = all && r.contains(k) && r[k] == v;
      if (all) return true;
    }
    return false;
  };
  CHECK(has({{"type", "param"}, {"name", "gamma"}, {"value", 60}}));
  CHECK(has({{"type", "register"}, {"agent", "sensor"}, {"proposition", "door"}, {"value", "T"}}));
  CHECK(has({{"type", "register"}, {"agent", "goal"}, {"proposition", "done"}, {"value", "T"}}));
  CHECK(has({{"type", "register"}, {"agent", "skill"}, {"name", "s2"},
             {"delete", nlohmann::json::array({nlohmann::json::array({"door", "T"})})}}));
  CHECK(has({{"type", "follower"}, {"from", "s1"}, {"to", "s2"}, {"weight", 0.5}}));
  CHECK(has({{"type", "weight"}, {"kind", "skill"}, {"name", "s2"}, {"weight", 2}}));
  CHECK(has({{"type", "sensor"}, {"proposition", "door"}, {"value", "F"}}));
  std::uint64_t last = 0;
  for (const auto& r : trace) {
    CHECK(r["step"].get<std::uint64_t>() >= from);
    if (r["type"] == "step") {
      CHECK(r["step"].get<std::uint64_t>() == (last ? last + 1 : from + 1));
      last = r["step"].get<std::uint64_t>();
      CHECK(r["before"].size() == 2);
    }
  }
  CHECK(last >= from + 5);
  std::string text = reg.dir.slurp("logs/dude.log");
  CHECK(text.rfind("the log file was removed or renamed while the registry ran; this one begins at step ", 0) == 0);
  CHECK(text.find("registered skill <s1>.") != std::string::npos);
  auto first_step = text.find("**** Time Step [" + std::to_string(from + 1) + "]:");
  REQUIRE(first_step != std::string::npos);
  // The trace's beginning, printed by asn-log, is the text log's, line for line.
  std::string out, err;
  REQUIRE(asn::test::run_to_completion({rel::bin("asn-log"), "steps", reg.dir / "logs/dude.jsonl"}, &err, &out) == 0);
  CHECK(out.substr(0, out.find("**** Time Step [")) == text.substr(0, first_step));
  // summary says where the log begins, and counts the replayed network as its start.
  REQUIRE(asn::test::run_to_completion({rel::bin("asn-log"), "summary", reg.dir / "logs/dude.jsonl"}, &err, &out) == 0);
  std::string at = "after " + std::to_string(from);
  at += std::string(at.size() < 10 ? 10 - at.size() : 0, ' ') + " ";  // as summary pads it
  CHECK(out.find(at + "the log begins here: the log file was removed") != std::string::npos);
  CHECK(out.find(at + "registered 1 sensor, 1 goal, 2 skills") != std::string::npos);
}

TEST_CASE("a removed log that cannot be opened again: reported once, tried at every check, spreading goes on") {
  rel::Asnr reg;
  AgentClient c("127.0.0.1", reg.port);
  build(c);
  std::filesystem::remove_all(reg.dir / "logs");
  { std::ofstream(reg.dir / "logs") << "a file where the log directory was\n"; }
  CHECK(rel::eventually([&] {
    c.request(1, "ASNR-spread-for 1");
    return reg.plog().find("dude.jsonl was removed or renamed (or its directory was) and cannot be opened again") !=
           std::string::npos;
  }));
  CHECK(c.request(1, "ASNR-spread-for 5").ok);
  c.pump(std::chrono::milliseconds(300));
  std::string log = reg.plog();
  CHECK(count(log, "dude.log was removed or renamed") == 1);
  CHECK(count(log, "dude.jsonl was removed or renamed") == 1);
  CHECK(log.find("what is logged goes to the old file, and is lost if that was removed") != std::string::npos);
  // Once the way is clear, the next check opens the logs again.
  std::filesystem::remove(reg.dir / "logs");
  CHECK(rel::eventually([&] {
    c.request(1, "ASNR-spread-for 1");
    return reg.plog().find("dude.jsonl was removed or renamed (or its directory was); it is open again") != std::string::npos;
  }));
  CHECK(records(reg.dir.slurp("logs/dude.jsonl")).at(0)["type"] == "reopened");
}

TEST_CASE("a log renamed while running (rotated): the old file keeps what it had, a new one begins at the path") {
  rel::Asnr reg;
  AgentClient c("127.0.0.1", reg.port);
  build(c);
  std::filesystem::rename(reg.dir / "logs/dude.jsonl", reg.dir / "logs/dude.jsonl.1");
  CHECK(rel::eventually([&] {
    c.request(1, "ASNR-spread-for 1");
    return reg.plog().find("dude.jsonl was removed or renamed (or its directory was); it is open again") !=
           std::string::npos;
  }));
  CHECK(c.request(1, "ASNR-spread-for 2").ok);
  auto old_steps = 0, new_steps = 0;
  for (const auto& r : records(reg.dir.slurp("logs/dude.jsonl.1"))) old_steps += r["type"] == "step";
  auto now = records(reg.dir.slurp("logs/dude.jsonl"));
  for (const auto& r : now) new_steps += r["type"] == "step";
  CHECK(old_steps >= 3);  // the steps before the rename, and any before the check
  CHECK(now.at(0)["type"] == "reopened");
  CHECK(new_steps >= 2);
  // Every step is in one of the two files, none in both.
  CHECK(static_cast<std::uint64_t>(old_steps + new_steps) == std::stoull(c.request(1, "ASNR-get step").text));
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

TEST_CASE("a disk that fills under the logs: told once, every line stays whole, the logs go on once there is room") {
  rel::TempDir dir;
  ChildProcess proc({rel::bin("asnr"), "--name", "dude", "--listen", "127.0.0.1:0", "--log-dir", dir.path,
                     "--log", dir / "asnr.log"});
  AgentClient c("127.0.0.1", proc.wait_for_port());
  build(c);
  REQUIRE(c.request(1, "ASNR-spread-for 5").ok);
  // Full: no log may grow past 32 KiB more than the larger holds now (the process log stays far below).
  const auto size = [&](const std::string& f) { return std::filesystem::file_size(dir / f); };
  asn::test::limit_file_size(proc.pid(), std::max(size("dude.log"), size("dude.jsonl")) + 32 * 1024);
  const std::string full = std::strerror(EFBIG);
  // The registry answers and steps throughout; each log says once that it is failing.
  REQUIRE(rel::eventually([&] {
    REQUIRE(c.request(1, "ASNR-spread-for 5").ok);
    return count(dir.slurp("asnr.log"), full) == 2;
  }));
  const std::string log = dir.slurp("asnr.log");
  const std::string told = "dude.jsonl: " + full + "; what it should hold is lost from the end of step ";
  REQUIRE(log.find(told) != std::string::npos);
  const std::uint64_t lost_after = std::stoull(log.substr(log.find(told) + told.size()));
  CHECK(c.request(1, "ASNR-spread-for 20").ok);
  asn::test::lift_file_size_limit(proc.pid());
  REQUIRE(rel::eventually([&] {
    REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
    return count(dir.slurp("asnr.log"), "takes writes again") == 2;
  }));
  const std::uint64_t resumed_at = std::stoull(c.request(1, "ASNR-get step").text);
  CHECK(c.request(1, "ASNR-spread-for 3").ok);
  CHECK(count(dir.slurp("asnr.log"), full) == 2);
  // Every line reads: the steps up to the full disk in order, then the network told again, then the steps on.
  const std::string text = dir.slurp("dude.jsonl");
  REQUIRE_FALSE(text.empty());
  CHECK(text.back() == '\n');
  const auto recs = records(text);
  std::uint64_t expect = 1, reopened = 0;
  for (const auto& r : recs) {
    if (r["type"] == "reopened") {
      ++reopened;
      CHECK(expect > lost_after);  // every step it said it holds
      CHECK(r["note"].get<std::string>().find("the log could not be written after step " + std::to_string(lost_after) +
                                              " (" + full + ")") == 0);
      expect = r["step"].get<std::uint64_t>() + 1;
    } else if (r["type"] == "step") {
      CHECK(r["step"] == expect);
      ++expect;
    }
  }
  CHECK(reopened == 1);
  CHECK(expect - 1 == std::stoull(c.request(1, "ASNR-get step").text));
  CHECK(expect > resumed_at + 3);
  const std::string tlog = dir.slurp("dude.log");
  CHECK(count(tlog, "the log could not be written after step ") == 1);
  CHECK(tlog.back() == '\n');
}

TEST_CASE("logs rotated while their disk is full: the old files end with a whole line, the process log says what they hold") {
  rel::TempDir dir;
  ChildProcess proc({rel::bin("asnr"), "--name", "dude", "--listen", "127.0.0.1:0", "--log-dir", dir.path,
                     "--log", dir / "asnr.log"});
  const std::uint16_t port = proc.wait_for_port();
  AgentClient c("127.0.0.1", port);
  build(c);
  // No check until a new connection comes: on a full disk a check finds no room, and leaves the
  // failed write's half line where it is.
  REQUIRE(c.request(1, "ASNR-set ping-interval 86400").ok);
  REQUIRE(c.request(1, "ASNR-spread-for 5").ok);
  const auto size = [&](const std::string& f) { return std::filesystem::file_size(dir / f); };
  const std::uint64_t limit = std::max(size("dude.log"), size("dude.jsonl")) + 32 * 1024;
  asn::test::limit_file_size(proc.pid(), limit);
  // Both logs fill to the byte, the last write cut in the middle of a line.
  REQUIRE(rel::eventually([&] {
    REQUIRE(c.request(1, "ASNR-spread-for 5").ok);
    return size("dude.log") == limit && size("dude.jsonl") == limit;
  }));
  // Rotated (a user moving the logs away, or logrotate), onto a disk that is still full.
  for (const std::string f : {"dude.log", "dude.jsonl"}) {
    std::filesystem::rename(dir.path / f, dir.path / (f + ".1"));
    std::filesystem::create_symlink("/dev/full", dir.path / f);
  }
  // Two new connections, two checks: the first finds the logs failed and gone, and opens new
  // ones; the second finds those failing too.
  AgentClient(std::string("127.0.0.1"), port).request(7, "ASNR-register-unregistered-agent");
  REQUIRE(c.request(1, "ASNR-spread-for 2").ok);
  AgentClient(std::string("127.0.0.1"), port).request(8, "ASNR-register-unregistered-agent");
  REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
  const std::string plog = dir.slurp("asnr.log");
  const auto step_after = [&](const std::string& what) -> std::uint64_t {
    const std::size_t at = plog.find(what);
    return at == std::string::npos ? 0 : std::stoull(plog.substr(at + what.size()));
  };
  const std::string big = std::strerror(EFBIG), full = std::strerror(ENOSPC);
  const std::string lost = "; what it should hold is lost from the end of step ";
  const std::uint64_t text_whole = step_after("dude.log: " + big + lost);
  const std::uint64_t trace_whole = step_after("dude.jsonl: " + big + lost);
  REQUIRE(trace_whole > 0);
  // Each old file ends with its last whole line (they used to end in the middle of the line
  // the failed write cut), and holds every step it was said to.
  const std::string old_trace = dir.slurp("dude.jsonl.1"), old_text = dir.slurp("dude.log.1");
  REQUIRE_FALSE(old_trace.empty());
  CHECK(old_trace.back() == '\n');
  REQUIRE_FALSE(old_text.empty());
  CHECK(old_text.back() == '\n');
  std::uint64_t last = 0;
  if (old_trace.back() == '\n') {
    for (const auto& r : records(old_trace)) last = r["type"] == "step" ? r["step"].get<std::uint64_t>() : last;
  }
  CHECK(last == trace_whole);
  CHECK(old_text.find("**** Time Step [" + std::to_string(text_whole) + "]:") != std::string::npos);
  // The process log says what the old file holds: it used to say the steps logged after the
  // last check had gone there.
  const std::string again = "dude.jsonl was removed or renamed (or its directory was); it is open again, from step ";
  const std::uint64_t reopened = step_after(again);
  REQUIRE(reopened > trace_whole);
  CHECK_THAT(plog, Catch::Contains(again + std::to_string(reopened) +
                                   ", beginning with the network as it is now (the old file holds the run until step " +
                                   std::to_string(trace_whole) + ": it could not be written after that)"));
  // The new file could not take even its beginning: lost from the step it began at (it used to
  // say from the end of step 0).
  CHECK(step_after("dude.jsonl: " + full + lost) == reopened);
}

TEST_CASE("a registry started by hand under a name asnd already knows stops with the reason, exit status 1") {
  rel::Asnd d;
  const std::string at = "127.0.0.1:" + std::to_string(d.port);
  rel::Asnr first({"--daemon", at}, "twin");
  REQUIRE(rel::eventually([&] { return first.plog().find("registered with asnd as twin") != std::string::npos; }));
  // Its own log folder, so the logs' lock does not stop it first: asnd refuses it.
  rel::TempDir other;
  std::string err;
  const int rc = asn::test::run_to_completion({rel::bin("asnr"), "--name", "twin", "--listen", "127.0.0.1:0", "--daemon",
                                               at, "--log-dir", other / "logs"},
                                              &err);
  CHECK(rc == 1);
  CHECK_THAT(err, Catch::Contains("asnd refused the registration: asnd: registry twin is already registered"));
  CHECK_THAT(err, Catch::Contains("; the registry stops"));
  // The first one serves on.
  AgentClient c("127.0.0.1", first.port);
  CHECK(c.request(1, "ASNR-register-unregistered-agent").ok);
}

namespace {

// True once process `pid` has ended: gone, or a zombie nobody reaps.
bool ended(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), {});
  auto paren = text.rfind(')');
  return paren == std::string::npos || text.compare(paren + 2, 1, "Z") == 0;
}

}  // namespace

TEST_CASE("a test or benchmark killed outright takes the daemon it started with it") {
  int p[2];
  REQUIRE(pipe(p) == 0);
  pid_t runner = fork();
  REQUIRE(runner >= 0);
  if (runner == 0) {
    close(p[0]);
    rel::Asnd asnd;  // what a test or benchmark starts
    std::string words = std::to_string(asnd.proc->pid()) + " " + asnd.dir.path.string() + "\n";
    if (write(p[1], words.data(), words.size()) < 0) _exit(1);
    for (;;) pause();  // until killed, with no destructor to stop asnd
  }
  close(p[1]);
  std::string words;
  char c;
  while (read(p[0], &c, 1) == 1 && c != '\n') words += c;
  close(p[0]);
  REQUIRE(!words.empty());
  pid_t daemon = static_cast<pid_t>(std::stol(words));
  std::string dir = words.substr(words.find(' ') + 1);
  REQUIRE(!ended(daemon));

  kill(runner, SIGKILL);
  int st = 0;
  waitpid(runner, &st, 0);
  bool gone = rel::eventually([&] { return ended(daemon); }, std::chrono::seconds(20));
  if (!gone) kill(daemon, SIGKILL);
  CHECK(gone);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}
