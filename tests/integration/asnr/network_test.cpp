// A real asnr on an ephemeral port, driven over real sockets by the test
// support client: many agents on one connection, roles, dead agents, bad input.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <sys/socket.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "appcom/listener.hpp"
#include "support/agent_client.hpp"
#include "support/process.hpp"
#include "temp_dir.hpp"
#include "thesis_runs.hpp"

using namespace asnr_test;
using asn::test::AgentClient;
using asn::test::ChildProcess;
using asn::test::Reply;

namespace {

// The registry's step once it reaches `step`, asked by agent 1 every `pause`, 600 times at most.
int step_reached(AgentClient& c, int step, std::chrono::milliseconds pause) {
  int now = 0;
  for (int i = 0; i < 600 && now < step; ++i) {
    now = std::stoi(c.request(1, "ASNR-get step").text);
    if (now < step) std::this_thread::sleep_for(pause);
  }
  return now;
}

struct Registry {
  TempDir dir;
  std::unique_ptr<ChildProcess> proc;
  std::uint16_t port = 0;
  explicit Registry(const std::string& name = "dude") {
    proc = std::make_unique<ChildProcess>(
        std::vector<std::string>{asnr_bin(), "--name", name, "--listen", "127.0.0.1:0",
                                 "--log-dir", dir / "logs", "--log", dir / "asnr.log"});
    port = proc->wait_for_port();
  }
  std::string jsonl(const std::string& name = "dude") { return dir / ("logs/" + name + ".jsonl"); }
};

// The cat run of thesis-logs.json: sensors and skills as agents on one
// connection, the control agent spreading.
void drive_cat(AgentClient& c, bool lockstep) {
  json ex = thesis_logs()["examples"]["cat"];
  std::map<std::string, std::uint32_t> sensor_tag, skill_tag;
  std::uint32_t tag = 100;
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  if (lockstep) REQUIRE(c.request(1, "ASNR-set lockstep on").ok);
  for (const auto& p : ex["sensors"]) {
    sensor_tag[p[0]] = ++tag;
    REQUIRE(c.request(tag, "ASNR-register-sensor " + p[0].get<std::string>() + " " + p[1].get<std::string>()).ok);
  }
  for (const auto& sk : ex["skills"]) {
    skill_tag[sk["name"]] = ++tag;
    REQUIRE(c.request(tag, register_skill(sk)).ok);
  }
  for (const Segment& seg : timeline(ex)) {
    for (const json& e : seg.events) {
      std::uint32_t from = e.contains("sense") ? sensor_tag[e["sense"][0]] : skill_tag[e["complete"]];
      REQUIRE(c.request(from, event_command(e)).ok);
    }
    Reply r = c.request(1, "ASNR-spread-for " + std::to_string(seg.steps));
    REQUIRE(r.ok);
  }
}


// Polls a log until it holds `text` (at most 30 s).
bool log_gets(const TempDir& dir, const std::string& file, const std::string& text) {
  for (int i = 0; i < 300; ++i) {
    if (dir.slurp(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

}  // namespace

TEST_CASE("the cat run over one connection matches the thesis and the script run") {
  Registry reg;
  {
    AgentClient c("127.0.0.1", reg.port);
    drive_cat(c, false);
    // Both reflexes were told to execute, each at the step the thesis selected it.
    std::vector<std::string> executes;
    for (const auto& m : c.received()) {
      if (m.payload.rfind("ASNA-execute", 0) == 0) executes.push_back(m.payload);
    }
    CHECK(executes == std::vector<std::string>{"ASNA-execute 36", "ASNA-execute 45"});
  }
  json ex = thesis_logs()["examples"]["cat"];
  auto net_steps = step_records(reg.jsonl());
  auto bad = compare(ex, net_steps);
  INFO((bad.empty() ? "" : bad.front()));
  CHECK(bad.empty());

  std::string script = reg.dir.file("cat.tcl", as_script(ex));
  REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", reg.dir / "s"}) == 0);
  auto script_steps = step_records(reg.dir / "s/cat.jsonl");
  REQUIRE(script_steps.size() == 46);
  CHECK(script_steps == net_steps);
}

TEST_CASE("lockstep: the same networked run twice gives byte-identical JSONL") {
  std::string first;
  for (int run = 0; run < 2; ++run) {
    Registry reg;
    {
      AgentClient c("127.0.0.1", reg.port);
      drive_cat(c, true);
      REQUIRE(c.request(1, "ASNR-get step").text == "46");
      // The run ends here: the client's departure (amputations that race
      // with the registry's shutdown below) is not part of the experiment.
      REQUIRE(c.request(1, "ASNR-set logging off").ok);
    }
    // Read the trace only once the registry has stopped and flushed it.
    reg.proc->signal(SIGTERM);
    reg.proc->wait();
    std::ifstream in(reg.jsonl());
    std::string text((std::istreambuf_iterator<char>(in)), {});
    REQUIRE(text.size() > 1000);
    if (run == 0) first = text; else CHECK(text == first);
  }
}

TEST_CASE("SIGHUP leaves a served registry serving its agents, with a line in its process log") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor door T").ok);
  reg.proc->signal(SIGHUP);
  CHECK(log_gets(reg.dir, "asnr.log", "SIGHUP ignored: the registry serves on (SIGTERM or SIGINT stops it)"));
  CHECK(c.request(1, "ASNR-spread-for 3").text == "3");
  CHECK(c.request(2, "ASNR-update-sensor-value {door F}").ok);
  reg.proc->signal(SIGTERM);
  CHECK(reg.proc->wait() == 0);
  CHECK_THAT(reg.dir.slurp("asnr.log"), Catch::Contains("registry dude stopped"));
}

TEST_CASE("roles are enforced and a refusal leaves the registry serving") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor a F").ok);
  REQUIRE(c.request(3, "ASNR-register-sensor b F").ok);
  REQUIRE(c.request(4, "ASNR-register-skill s {{a T}} {{b T}}").ok);
  REQUIRE(c.request(5, "ASNR-register-skill t {{{b T} {a T}}} {{{c T}}}").ok);

  struct Case { std::uint32_t tag; const char* cmd; const char* says; };
  const Case cases[] = {
      {2, "ASNR-update-sensor-value {b T}", "may only update its own value"},
      {2, "ASNR-spread-for 3", "invalid command name \"ASNR-spread-for\""},
      {4, "ASNR-mark-skill-as-completed t", "may only report its own completion"},
      {1, "ASNR-mark-skill-as-completed s", "not executing"},
      {6, "ASNR-register-skill s {{a T}} {{b T}}", "s"},
      {7, "ASNR-register-skill u {{a T} {b}} {{c T}}", "malformed condition list"},
      {8, "ASNR-register-frobnicator x", "first message from a new agent"},
      {1, "ASNR-frobnicate", "invalid command name"},
      {9, "ASNR-register-thing", "invalid command name"},
  };
  for (const Case& k : cases) {
    Reply r = c.request(k.tag, k.cmd);
    INFO(k.cmd << " -> " << r.text);
    CHECK_FALSE(r.ok);
    CHECK_FALSE(r.timed_out);
    CHECK(r.text.find(k.says) != std::string::npos);
  }
  for (std::uint32_t tag : {1u, 2u, 4u}) {
    for (const char* cmd : {"exec ls", "open /etc/passwd", "source /etc/passwd", "proc p {} {}",
                            "rename list {}", "interp create x", "after 1", "info script"}) {
      Reply r = c.request(tag, cmd);
      INFO(cmd << " -> " << r.text);
      CHECK_FALSE(r.ok);
      CHECK(r.text.find("invalid command name") != std::string::npos);
    }
    Reply r = c.request(tag, "while 1 {}");
    CHECK_FALSE(r.ok);
    CHECK(r.text.find("time limit") != std::string::npos);
  }
  // Nothing one agent leaves behind reaches the next.
  REQUIRE(c.request(2, "set secret 42").ok);
  CHECK_FALSE(c.request(3, "set secret").ok);
  CHECK(c.request(2, "expr {[llength [list a b]] + [string length abc]}").text == "5");
  // Still serving: the sensor updates its own value, the control agent spreads.
  CHECK(c.request(2, "ASNR-update-sensor-value {a T}").ok);
  CHECK(c.request(1, "ASNR-spread-for 2").text == "2");
}

TEST_CASE("an agent whose connection closes is amputated at once, a silent one is disabled and then amputated") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-set ping-interval 0.05").ok);
  REQUIRE(c.request(1, "ASNR-set ping-timeout 0.2").ok);
  REQUIRE(c.request(1, "ASNR-set ping-misses 2").ok);
  REQUIRE(c.request(2, "ASNR-register-skill walk-to-door {{a T}} {{b T}}").ok);
  {
    AgentClient other("127.0.0.1", reg.port);
    REQUIRE(other.request(7, "ASNR-register-sensor a T").ok);
  }
  // The sensor's connection closed: its sensor is gone.
  bool gone = false;
  for (int i = 0; i < 600 && !gone; ++i) {
    gone = c.request(1, "ASNR-update-sensor-value {a F}").text.find("no sensor") != std::string::npos;
    if (!gone) c.pump(std::chrono::milliseconds(10));
  }
  CHECK(gone);

  c.mute(2);
  CHECK(c.wait_for([](const asn::test::Message& m) { return m.tag == 2 && m.payload.rfind("ASNA-amputated", 0) == 0; },
                   std::chrono::seconds(60)));
  CHECK(c.request(1, "ASNR-show-agent walk-to-door").ok == false);
  std::string log = reg.dir.slurp("logs/dude.log");
  CHECK(log.find("agent <walk-to-door> has not responded to a message sent") != std::string::npos);
  CHECK(log.find("seconds ago - marking it disabled") != std::string::npos);
  CHECK(log.find("amputating agent <walk-to-door>") != std::string::npos);
}

TEST_CASE("a run ends when its last agent leaves, and the next agent begins a new one with new logs") {
  Registry reg;
  {
    AgentClient a("127.0.0.1", reg.port);
    REQUIRE(a.request(1, "ASNR-register-unregistered-agent").ok);
    REQUIRE(a.request(1, "ASNR-set gamma 80").ok);
    REQUIRE(a.request(1, "ASNR-set rate 100").ok);
    REQUIRE(a.request(1, "set x 5").ok);
    REQUIRE(a.request(2, "ASNR-register-sensor p T").ok);
    REQUIRE(a.request(3, "ASNR-register-skill s {{p T}} {{q T}}").ok);
    REQUIRE(a.request(1, "ASNR-spread-for 3").text == "3");
    {
      // An agent that comes and goes while others stay ends nothing.
      AgentClient b("127.0.0.1", reg.port);
      REQUIRE(b.request(9, "ASNR-register-sensor r F").ok);
    }
    REQUIRE(log_gets(reg.dir, "logs/dude.log", "amputating agent <r>"));
    CHECK(a.request(1, "ASNR-get step").text == "3");
    CHECK(a.request(1, "ASNR-get gamma").text == "80");
    CHECK(a.request(1, "ASNR-get run").text == "1");
  }
  REQUIRE(log_gets(reg.dir, "logs/dude.log", "the last agent has left: run 1 ends at step 3"));
  CHECK(reg.dir.slurp("logs/dude.jsonl").find("{\"type\":\"run-ended\",\"step\":3,\"reason\":\"the last agent has left\"}") !=
        std::string::npos);

  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  // A new network, with the defaults: no step, no skill, no parameter of run 1.
  CHECK(c.request(1, "ASNR-get step").text == "0");
  CHECK(c.request(1, "ASNR-get gamma").text == "70");
  CHECK(c.request(1, "ASNR-get theta").text == "45");
  CHECK(c.request(1, "ASNR-get rate").text == "0");
  CHECK(c.request(1, "ASNR-get n").text == "0");
  CHECK(c.request(1, "ASNR-get run").text == "2");
  CHECK(c.request(1, "ASNR-set run 1").text.find("run cannot be set") != std::string::npos);
  const Reply x = c.request(1, "set x");
  CHECK_FALSE(x.ok);
  CHECK(x.text.find("can't read \"x\"") != std::string::npos);
  REQUIRE(c.request(2, "ASNR-register-sensor p F").ok);
  REQUIRE(c.request(3, "ASNR-register-skill t {{p F}} {{q T}}").ok);
  REQUIRE(c.request(1, "ASNR-spread-for 2").text == "2");
  // Run 1's logs were kept beside the new ones, which hold run 2 alone.
  const std::string old_trace = reg.dir.slurp("logs/dude.jsonl.1"), trace = reg.dir.slurp("logs/dude.jsonl");
  CHECK(old_trace.find("\"type\":\"step\",\"step\":3,") != std::string::npos);
  CHECK(old_trace.find("run-ended") != std::string::npos);
  CHECK(reg.dir.slurp("logs/dude.log.1").find("skill <s>") != std::string::npos);
  CHECK(trace.find("\"type\":\"step\",\"step\":2,") != std::string::npos);
  CHECK(trace.find("\"step\":3") == std::string::npos);
  CHECK(trace.find("\"s\"") == std::string::npos);
  CHECK(trace.find("\"t\"") != std::string::npos);
  CHECK(reg.dir.slurp("logs/dude.log").find("skill <s>") == std::string::npos);
  CHECK(c.request(1, "ASNR-get log-files").text.find(reg.dir / "logs/dude.log") != std::string::npos);
}

TEST_CASE("logs cleared between two runs: the new run writes new logs, and nothing of the old run") {
  Registry reg;
  {
    AgentClient a("127.0.0.1", reg.port);
    REQUIRE(a.request(1, "ASNR-register-unregistered-agent").ok);
    REQUIRE(a.request(2, "ASNR-register-skill s {{p T}} {{q T}}").ok);
    REQUIRE(a.request(1, "ASNR-spread-for 2").text == "2");
  }
  REQUIRE(log_gets(reg.dir, "logs/dude.log", "the last agent has left"));
  std::filesystem::remove_all(reg.dir / "logs");
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-spread-for 1").text == "1");
  const std::string log = reg.dir.slurp("logs/dude.log");
  CHECK(log.find("ASNR-register-unregistered-agent") != std::string::npos);
  CHECK(log.find("removed or renamed") == std::string::npos);
  CHECK(log.find("skill <s>") == std::string::npos);
  CHECK_FALSE(std::filesystem::exists(reg.dir / "logs/dude.log.1"));
  CHECK_FALSE(std::filesystem::exists(reg.dir / "logs/dude.jsonl.1"));
}

TEST_CASE("a rate raised while spreading counts from the last step at once") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(2, "ASNR-register-skill s {{a T}} {{b T}}").ok);
  REQUIRE(c.request(1, "ASNR-set rate 0.001").ok);  // one step every 1,000 s
  REQUIRE(c.request(1, "ASNR-start-spreading").ok);
  REQUIRE(c.request(1, "ASNR-set rate 50").ok);
  // Three steps at 50 a second, not in three quarters of an hour.
  CHECK(step_reached(c, 3, std::chrono::milliseconds(100)) >= 3);
  REQUIRE(c.request(1, "ASNR-stop-spreading").ok);
}

TEST_CASE("a tick subscriber slower than the steps owes one tick, not one per step") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-set logging off").ok);
  REQUIRE(c.request(1, "ASNR-set ping-timeout 3600").ok);  // its tick is not dropped as a miss
  REQUIRE(c.request(2, "ASNR-register-skill s {{a T}} {{b T}}").ok);
  REQUIRE(c.request(3, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(3, "ASNR-subscribe-ticks").ok);
  c.mute(3);  // a frame loop busy with its first tick: it answers none
  REQUIRE(c.request(1, "ASNR-start-spreading").ok);
  REQUIRE(step_reached(c, 500, std::chrono::milliseconds(10)) >= 500);
  // The stop's answer comes after every tick sent before it, on the same connection.
  REQUIRE(c.request(1, "ASNR-stop-spreading").ok);
  int ticks = 0;
  for (const auto& m : c.received())
    if (m.tag == 3 && m.payload.rfind("ASNA-tick ", 0) == 0) ++ticks;
  CHECK(ticks == 1);
}

TEST_CASE("a ping-interval shortened after a long one counts from the last check at once") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-set ping-interval 3600").ok);
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // past the check scheduled at start
  REQUIRE(c.request(1, "ASNR-set ping-interval 0.05").ok);
  REQUIRE(c.request(1, "ASNR-set ping-timeout 0.2").ok);
  REQUIRE(c.request(1, "ASNR-set ping-misses 2").ok);
  REQUIRE(c.request(2, "ASNR-register-skill walk-to-door {{a T}} {{b T}}").ok);
  c.mute(2);
  // Disabled and amputated by the short interval, not an hour from now.
  CHECK(c.wait_for([](const asn::test::Message& m) { return m.tag == 2 && m.payload.rfind("ASNA-amputated", 0) == 0; },
                   std::chrono::seconds(60)));
}

TEST_CASE("what an idle registry logs reaches its files at once, with no message or check to follow") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  // The next check for disabled agents (which flushes too) is an hour
  // after the registry started.
  REQUIRE(c.request(1, "ASNR-set ping-interval 3600").ok);
  {
    AgentClient other("127.0.0.1", reg.port);
    REQUIRE(other.request(7, "ASNR-register-sensor a T").ok);
  }
  // The sensor's connection closed; the registry amputates it and sends
  // nothing to anyone. Only the files are read from here on.
  CHECK(log_gets(reg.dir, "logs/dude.jsonl", "\"type\":\"amputated-agent\""));
  CHECK(log_gets(reg.dir, "logs/dude.log", "amputating agent <a>"));
}

TEST_CASE("10,000 agents on one connection while another connection is answered") {
  Registry reg;
  AgentClient many("127.0.0.1", reg.port);
  AgentClient one("127.0.0.1", reg.port);
  REQUIRE(one.request(1, "ASNR-register-sensor watched F").ok);
  std::vector<std::uint32_t> seqs;
  for (std::uint32_t i = 0; i < 10000; ++i) {
    seqs.push_back(many.send_request(1000 + i, "ASNR-register-sensor p" + std::to_string(i) + " F"));
  }
  // The other connection is served while the burst is in the registry's hands.
  for (int i = 0; i < 20; ++i) {
    Reply r = one.request(1, std::string("ASNR-update-sensor-value {watched ") + (i % 2 ? "T" : "F") + "}");
    CHECK(r.ok);
  }
  int ok = 0;
  for (std::uint32_t s : seqs) ok += many.await(s).ok ? 1 : 0;
  CHECK(ok == 10000);
  REQUIRE(many.request(5, "ASNR-register-unregistered-agent").ok);
  CHECK(many.request(5, "llength [ASNR-list-agents]").text == "10002");
}

TEST_CASE("random bytes or an oversized frame close that connection only") {
  Registry reg;
  AgentClient good("127.0.0.1", reg.port);
  REQUIRE(good.request(1, "ASNR-register-unregistered-agent").ok);
  {
    AgentClient bad("127.0.0.1", reg.port);
    std::mt19937 rng(7);
    std::string junk(4096, '\0');
    for (char& ch : junk) ch = static_cast<char>(rng());
    REQUIRE(::send(bad.connection().fd(), junk.data(), junk.size(), MSG_NOSIGNAL) > 0);
    bad.pump(std::chrono::seconds(5));
    CHECK(bad.closed());
  }
  {
    AgentClient big("127.0.0.1", reg.port);
    // A header announcing a 100 MB payload.
    appcom::Frame f;
    f.flags = appcom::kString;
    f.payload = "x";
    std::string bytes;
    appcom::encode(f, bytes);
    std::uint32_t huge = htonl(100u << 20);
    std::memcpy(&bytes[4], &huge, 4);  // the length field
    REQUIRE(::send(big.connection().fd(), bytes.data(), appcom::kHeaderSize, MSG_NOSIGNAL) > 0);
    big.pump(std::chrono::seconds(5));
    CHECK(big.closed());
  }
  CHECK(good.request(1, "ASNR-get n").text == "0");
  std::string plog = reg.dir.slurp("asnr.log");
  CHECK(plog.find("closing connection") != std::string::npos);
}

TEST_CASE("an answer too large for one frame is refused with its size, and the registry goes on") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  // The listing's size is the point, not its time: a slow machine (a sanitizer build) may take
  // longer than the default limit to write it.
  REQUIRE(c.request(1, "ASNR-set eval-time-limit 60").ok);
  // Some 200 bytes of listing per skill: 6,000 skills are more than 1 MiB.
  for (std::uint32_t k = 0; k < 6000; ++k)
    REQUIRE(c.request(10 + k, "ASNR-register-skill skill-with-a-long-name-" + std::to_string(k) +
                                  " {{some-condition-" + std::to_string(k) + " T}} {{some-result-" +
                                  std::to_string(k) + " T}} {{some-other-" + std::to_string(k) + " T}}")
                .ok);
  Reply big = c.request(1, "ASNR-show-network");
  CHECK(!big.ok);
  CHECK(!big.timed_out);
  CHECK(big.text.find("answer too large for one frame (") != std::string::npos);
  CHECK(big.text.find(" bytes, at most 1048576)") != std::string::npos);
  Reply theta = c.request(1, "ASNR-get theta");
  CHECK(theta.ok);
  CHECK(theta.text == "45");
  std::string log = reg.dir.slurp("logs/dude.log");
  CHECK(log.find("network: n = 6000") != std::string::npos);
}

TEST_CASE("a registered agent that registers again is told its tag is taken, not that the command is unknown") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(2, "ASNR-register-sensor door-is-open F").ok);
  const Reply again = c.request(2, "ASNR-register-skill open-door {{door-is-open F}} {{door-is-open T}}");
  CHECK_FALSE(again.ok);
  CHECK(again.text == "invalid command name \"ASNR-register-skill\" (this tag is registered already, as a sensor "
                      "agent: each agent registers once, under a tag of its own)");
  // Another command a sensor may not send keeps its own words.
  CHECK(c.request(2, "ASNR-spread-for 1").text ==
        "invalid command name \"ASNR-spread-for\" (not available to a sensor agent)");
  // The same registration under a tag of its own is taken.
  CHECK(c.request(3, "ASNR-register-skill open-door {{door-is-open F}} {{door-is-open T}}").ok);
}

TEST_CASE("ASNR-start-spreading with a rate writes the rate's tunable record, as ASNR-set rate does") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-start-spreading 1e3").ok);
  REQUIRE(c.request(1, "ASNR-stop-spreading").ok);
  CHECK(c.request(1, "ASNR-get rate").text == "1000");
  CHECK_FALSE(c.request(1, "ASNR-start-spreading -1").ok);
  REQUIRE(c.request(1, "ASNR-start-spreading").ok);
  REQUIRE(c.request(1, "ASNR-stop-spreading").ok);
  // It used to change the rate with no record: a trace told a rate it no longer had.
  const std::string trace = reg.dir.slurp("logs/dude.jsonl");
  const std::string rec = "\"type\":\"tunable\",\"step\":0,\"name\":\"rate\",\"value\":\"1000\"}";
  CHECK(trace.find(rec) != std::string::npos);
  // One record: the refused rate and the start without one change nothing.
  CHECK(trace.find(rec) == trace.rfind("\"type\":\"tunable\""));
}

TEST_CASE("a refused word of a megabyte is shown by its start and its size, not echoed whole") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  const std::string big(1048576 - 64, 'x');
  const std::string cut = std::string(40, 'x') + "... (" + std::to_string(big.size()) + " bytes)";
  for (const std::string& cmd : {"ASNR-amputate " + big, "ASNR-show-agent " + big, "ASNR-spread-for " + big,
                                 "ASNR-set gamma " + big, "ASNR-set " + big + " 1", "ASNR-set rate " + big,
                                 "ASNR-set-weight skill " + big + " 1", "ASNR-disable " + big,
                                 "ASNR-set-weight " + big + " x 1", big, big + " 1"}) {
    const Reply r = c.request(1, cmd);
    INFO(cmd.substr(0, 30));
    CHECK_FALSE(r.ok);
    // The error names the word; it used to be the word itself, and the
    // answer, larger than a frame, was refused as "answer too large".
    CHECK(r.text.find(cut) != std::string::npos);
    CHECK(r.text.size() < 400);
  }
  CHECK(c.request(1, "ASNR-get theta").text == "45");
  // Each refusal's error record is short too: the command record holds the word once.
  std::ifstream in(reg.jsonl());
  for (std::string line; std::getline(in, line);)
    if (line.rfind("{\"type\":\"error\"", 0) == 0) CHECK(line.size() < big.size() + 600);
}

TEST_CASE("a goal held by two agents stays until the last one leaves, ASNR-amputate {p v} amputates its agents") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor door F").ok);
  REQUIRE(c.request(3, "ASNR-register-goal door T").ok);
  {
    AgentClient other("127.0.0.1", reg.port);
    REQUIRE(other.request(4, "ASNR-register-goal door T").ok);
    REQUIRE(other.request(5, "ASNR-register-goal door F").ok);
    // One holder changing its goal leaves the other's in place.
    REQUIRE(other.request(4, "ASNR-update-goal-value X").ok);
    CHECK(c.request(1, "ASNR-show-agent {door T}").ok);
    REQUIRE(other.request(4, "ASNR-update-goal-value T").ok);
  }
  REQUIRE(log_gets(reg.dir, "logs/dude.log", "amputating agent <door F>: "));
  // The agent that left took its own goal {door F} with it, and left {door T} to agent 3.
  CHECK(c.request(1, "ASNR-show-agent {door T}").ok);
  CHECK_FALSE(c.request(1, "ASNR-show-agent {door F}").ok);
  CHECK_FALSE(c.request(1, "ASNR-show-agent {door X}").ok);
  REQUIRE(c.request(1, "ASNR-amputate {door T}").ok);
  CHECK(c.wait_for([](const asn::test::Message& m) { return m.tag == 3 && m.payload.rfind("ASNA-amputated", 0) == 0; },
                   std::chrono::seconds(30)));
  CHECK_FALSE(c.request(1, "ASNR-show-agent {door T}").ok);
  CHECK(c.request(1, "ASNR-list-agents").text.find("goal") == std::string::npos);
  CHECK(reg.dir.slurp("logs/dude.jsonl").find("\"type\":\"amputated-agent\",\"step\":0,\"agent\":\"goal <door T>\"") !=
        std::string::npos);
}

TEST_CASE("a sensor update takes only the values a registration takes") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor door F").ok);
  const Reply one = c.request(2, "ASNR-update-sensor-value {door {wide open}}");
  CHECK_FALSE(one.ok);
  CHECK(one.text.find("value \"wide open\" contains a space or a control character") != std::string::npos);
  const Reply many = c.request(1, "ASNR-update-sensors-values {door T} {door \"a\nb\"}");
  CHECK_FALSE(many.ok);
  CHECK(many.text.find("contains a space or a control character") != std::string::npos);
  // Nothing of the refused pairs was applied.
  CHECK(c.request(1, "ASNR-show-agent door").text.find("value = F") != std::string::npos);
}

// A registry whose skill s (tag 3) is selected at its first step: a control agent (tag 1),
// sensor a (tag 2), theta 1. executes() counts the ASNA-execute messages s was sent.
struct OneSkill {
  Registry reg;
  AgentClient c{"127.0.0.1", reg.port};
  OneSkill() {
    REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
    REQUIRE(c.request(1, "ASNR-set theta 1").ok);
    REQUIRE(c.request(2, "ASNR-register-sensor a T").ok);
    REQUIRE(c.request(3, "ASNR-register-skill s {{a T}} {{b T}}").ok);
  }
  std::size_t executes() {
    std::size_t n = 0;
    for (const auto& m : c.received()) n += m.tag == 3 && m.payload.rfind("ASNA-execute", 0) == 0;
    return n;
  }
};

TEST_CASE("an ASNA-execute answered with an error, or not in time, ends that execution") {
  OneSkill one;
  Registry& reg = one.reg;
  AgentClient& c = one.c;
  auto executes = [&one] { return one.executes(); };
  c.fail(3);
  REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
  REQUIRE(executes() == 1);
  // Control agents' messages are handled before answers that came with them: wait for the log.
  REQUIRE(log_gets(reg.dir, "logs/dude.log", "skill <s> did not execute: its ASNA-execute was answered with an error"));
  CHECK(c.request(1, "ASNR-show-agent s").text.find("executing") == std::string::npos);
  REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
  CHECK(executes() == 2);  // selected again
  const std::string log = reg.dir.slurp("logs/dude.log");
  CHECK(log.find("skill <s> did not execute: its ASNA-execute was answered with an error") != std::string::npos);
  CHECK(reg.dir.slurp("logs/dude.jsonl").find("\"type\":\"execute-failed\",\"step\":1,\"skill\":\"s\"") !=
        std::string::npos);

  // An execute left unanswered: the check that marks the skill disabled ends the execution too.
  c.fail(3, false);
  REQUIRE(c.request(1, "ASNR-set ping-interval 0.05").ok);
  REQUIRE(c.request(1, "ASNR-set ping-timeout 0.2").ok);
  REQUIRE(c.request(1, "ASNR-set ping-misses 1000").ok);
  c.mute(3);
  REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
  REQUIRE(executes() == 3);
  REQUIRE(log_gets(reg.dir, "logs/dude.log", "its ASNA-execute was not answered within the ping-timeout (0.2 s)"));
  c.mute(3, false);
  // The client answers the registry's pings only while it reads.
  // Lines of the log that hold both texts.
  const auto lines_with = [&](const std::string& a, const std::string& b) {
    std::istringstream in(reg.dir.slurp("logs/dude.log"));
    std::size_t n = 0;
    for (std::string l; std::getline(in, l);) n += l.find(a) != std::string::npos && l.find(b) != std::string::npos;
    return n;
  };
  const auto answering_until = [&](const std::string& a, const std::string& b, std::size_t times) {
    for (int i = 0; i < 1500; ++i) {
      if (lines_with(a, b) >= times) return true;
      c.pump(std::chrono::milliseconds(20));
    }
    return false;
  };
  REQUIRE(answering_until("agent <s> has responded again", "marking it enabled", 1));
  CHECK(c.request(1, "ASNR-show-agent s").text.find("executing") == std::string::npos);
  REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
  CHECK(executes() == 4);

  // A skill ASNR-disable disabled is listed so, and stays so when its agent answers again.
  REQUIRE(c.request(1, "ASNR-mark-skill-as-completed s").ok);
  REQUIRE(c.request(1, "ASNR-disable s").ok);
  CHECK(c.request(1, "ASNR-list-agents").text.find("{skill s 3 1}") != std::string::npos);
  c.mute(3);
  REQUIRE(answering_until("agent <s> has not responded", "marking it disabled", 2));
  c.mute(3, false);
  REQUIRE(answering_until("agent <s> has responded again", "marking it enabled", 2));
  CHECK(c.request(1, "ASNR-show-agent s").text.find("disabled") != std::string::npos);
}

TEST_CASE("a completion that finds its skill not executing is told how the skill's last execution ended") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-set theta 1").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor a T").ok);
  REQUIRE(c.request(3, "ASNR-register-skill s {{a T}} {{b T}}").ok);
  // Never selected: nothing more to tell.
  Reply r = c.request(3, "ASNR-mark-skill-as-completed s");
  CHECK(r.text == "ASNR-mark-skill-as-completed: skill \"s\" is not executing");
  // Completed by its agent, then again.
  REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
  REQUIRE(c.request(3, "ASNR-mark-skill-as-completed s").ok);
  r = c.request(3, "ASNR-mark-skill-as-completed s");
  CHECK_FALSE(r.ok);
  CHECK(r.text == "ASNR-mark-skill-as-completed: skill \"s\" is not executing (its last execution was completed at "
                  "step 1 by its agent)");
  // Completed by a control agent while its agent was still at work.
  REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
  REQUIRE(c.request(1, "ASNR-mark-skill-as-completed s").ok);
  r = c.request(3, "ASNR-mark-skill-as-completed s");
  CHECK(r.text.find("is not executing (its last execution was completed at step 2 by control agent 1)") !=
        std::string::npos);
  // Ended because its ASNA-execute was answered with an error: the execute came before the
  // answer to the spread-for, so its error answer is ahead of the completion on the connection.
  c.fail(3);
  REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
  c.fail(3, false);
  CHECK(c.request(3, "ASNR-mark-skill-as-completed s").text == "ASNR-mark-skill-as-completed: skill \"s\" is not executing (its last execution ended at step 3: "
                "its ASNA-execute was answered with an error)");
}

TEST_CASE("ASNR-disable and ASNR-enable of a skill whose agent missed checks: only its answer enables it, if no ASNR-disable holds it") {
  OneSkill one;
  Registry& reg = one.reg;
  AgentClient& c = one.c;
  auto executes = [&one] { return one.executes(); };
  REQUIRE(c.request(1, "ASNR-set ping-interval 0.05").ok);
  REQUIRE(c.request(1, "ASNR-set ping-timeout 0.2").ok);
  REQUIRE(c.request(1, "ASNR-set ping-misses 1000").ok);
  const auto lines_with = [&](const std::string& text, const std::string& also = "") {
    std::istringstream in(reg.dir.slurp("logs/dude.log"));
    std::size_t n = 0;
    for (std::string l; std::getline(in, l);)
      n += l.find(text) != std::string::npos && l.find(also) != std::string::npos;
    return n;
  };
  // The client answers the registry's pings only while it reads.
  const auto answering_until = [&](const std::string& text, std::size_t times) {
    for (int i = 0; i < 1500; ++i) {
      if (lines_with(text, "marking it") >= times) return true;
      c.pump(std::chrono::milliseconds(20));
    }
    return false;
  };
  const auto disabled = [&c] { return c.request(1, "ASNR-show-agent s").text.find("disabled") != std::string::npos; };

  // ASNR-enable while the agent does not answer: the skill stays disabled, and is not selected.
  c.mute(3);
  REQUIRE(answering_until("agent <s> has not responded to", 1));
  REQUIRE(c.request(1, "ASNR-enable s").ok);
  CHECK(disabled());
  CHECK(lines_with("skill <s> stays disabled until its agent answers again: it missed") == 1);
  REQUIRE(c.request(1, "ASNR-spread-for 3").ok);
  CHECK(executes() == 0);

  // ASNR-disable while the agent does not answer: it stays disabled once the agent answers.
  REQUIRE(c.request(1, "ASNR-disable s").ok);
  CHECK(lines_with("skill <s> stays disabled when its agent answers again (ASNR-disable)") == 1);
  c.mute(3, false);
  REQUIRE(answering_until("agent <s> has responded again - marking it enabled", 1));
  CHECK(disabled());
  CHECK(c.request(1, "ASNR-list-agents").text.find("{skill s 3 1}") != std::string::npos);
  REQUIRE(c.request(1, "ASNR-spread-for 3").ok);
  CHECK(executes() == 0);
  REQUIRE(c.request(1, "ASNR-enable s").ok);
  CHECK_FALSE(disabled());
  REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
  CHECK(executes() == 1);

  // Disabled before the agent stopped answering, enabled while it does not: its answer enables it.
  REQUIRE(c.request(3, "ASNR-mark-skill-as-completed s").ok);
  REQUIRE(c.request(1, "ASNR-disable s").ok);
  c.mute(3);
  REQUIRE(answering_until("agent <s> has not responded to", 2));
  REQUIRE(c.request(1, "ASNR-enable s").ok);
  CHECK(disabled());
  c.mute(3, false);
  REQUIRE(answering_until("agent <s> has responded again - marking it enabled", 2));
  CHECK_FALSE(disabled());
  REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
  CHECK(executes() == 2);
}

namespace {

// The process log of a registry started where an earlier one left these logs.
std::string plog_after(const std::string& text_log, const std::string& trace, TempDir& dir) {
  std::filesystem::create_directories(dir / "logs");
  dir.file("logs/dude.log", text_log);
  dir.file("logs/dude.jsonl", trace);
  {
    ChildProcess proc({asnr_bin(), "--name", "dude", "--listen", "127.0.0.1:0", "--log-dir", dir / "logs", "--log",
                       dir / "asnr.log"});
    proc.wait_for_port();
  }
  return dir.slurp("asnr.log");
}

}  // namespace

TEST_CASE("logs an earlier registry left in the middle of a line are kept as they are, and the next one says so") {
  // As a registry killed between two writes of one turn (a step longer than its 64 KiB buffer) leaves them.
  const std::string text_log = "**** Time Step [1]:\nsending [20.000000] activation to sk";
  const std::string trace = "{\"type\":\"command\",\"step\":0,\"command\":\"ASNR-spread-for 1\"}\n{\"type\":\"step\",\"st";
  TempDir dir;
  const std::string plog = plog_after(text_log, trace, dir);
  const std::string log1 = dir / "logs/dude.log.1", jsonl1 = dir / "logs/dude.jsonl.1";
  CHECK_THAT(plog, Catch::Contains("left its logs here: kept as " + log1 + " and " + jsonl1 + "; the last line of " + log1 +
                                   " and " + jsonl1 + " is cut short: that registry was stopped while writing it"));
  CHECK(dir.slurp("logs/dude.log.1") == text_log);
  CHECK(dir.slurp("logs/dude.jsonl.1") == trace);
  // Whole logs are only kept.
  TempDir whole;
  const std::string said = plog_after(text_log + "\n", trace.substr(0, trace.find('\n') + 1), whole);
  CHECK_THAT(said, Catch::Contains("kept as " + (whole / "logs/dude.log.1") + " and " + (whole / "logs/dude.jsonl.1")));
  CHECK(said.find("cut short") == std::string::npos);
}

TEST_CASE("a --daemon that takes the connection and never answers is named in the process log") {
  TempDir dir;
  // A listener that accepts nothing: the registry's connection lands in its backlog, and no
  // answer ever comes, as from a port another program holds.
  std::error_code ec;
  auto silent = appcom::Listener::listen("127.0.0.1", 0, ec);
  REQUIRE(silent);
  const std::string daemon = "127.0.0.1:" + std::to_string(silent->port());
  ChildProcess reg({asnr_bin(), "--name", "dude", "--listen", "127.0.0.1:0", "--daemon", daemon, "--log-dir",
                    dir / "logs", "--log", dir / "asnr.log"});
  const std::uint16_t port = reg.wait_for_port();
  CHECK(log_gets(dir, "asnr.log",
                 "warn: asnd at " + daemon +
                     " has not answered the registration within 10 s: it may not be an asnd, and no agent can "
                     "find this registry through it"));
  // The registry serves its agents all the same.
  AgentClient c("127.0.0.1", port);
  CHECK(c.request(1, "ASNR-register-unregistered-agent").ok);
}

TEST_CASE("a second registry of one name in one log folder refuses to start, and leaves the first one's logs alone") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-spread-for 2").text == "2");
  const std::string before = reg.dir.slurp("logs/dude.jsonl");
  std::string err;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--name", "dude", "--listen", "127.0.0.1:0", "--log-dir",
                                      reg.dir / "logs"},
                                     &err) == 1);
  CHECK_THAT(err, Catch::Contains("another registry dude is running and writing its logs in "));
  // With no --log the process log is stderr: the reason is said there once, not twice.
  CHECK(err.find("two must not share them") == err.rfind("two must not share them"));
  const std::string script = reg.dir.file("dude.tcl", "ASNR-register-sensor a T\n");
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", reg.dir / "logs"}, &err) == 1);
  CHECK_THAT(err, Catch::Contains("two must not share them"));
  // The running registry's logs were neither renamed nor overwritten.
  CHECK_FALSE(std::filesystem::exists(reg.dir / "logs/dude.jsonl.1"));
  REQUIRE(c.request(1, "ASNR-spread-for 1").text == "3");
  const std::string after = reg.dir.slurp("logs/dude.jsonl");
  CHECK(after.rfind(before, 0) == 0);
  CHECK(after.find("\"type\":\"step\",\"step\":3,") != std::string::npos);
}

TEST_CASE("a registry whose logs another registry of its name took over does not write into them") {
  Registry reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(1, "ASNR-set ping-interval 60").ok);
  REQUIRE(c.request(1, "ASNR-spread-for 1").ok);
  // Its logs moved away, and a second registry of the name starts in their place before the
  // first one's next check could open them again.
  std::filesystem::rename(reg.dir / "logs/dude.jsonl", reg.dir / "logs/moved.jsonl");
  std::filesystem::rename(reg.dir / "logs/dude.log", reg.dir / "logs/moved.log");
  ChildProcess other({asnr_bin(), "--name", "dude", "--listen", "127.0.0.1:0", "--log-dir", reg.dir / "logs"});
  other.wait_for_port();
  REQUIRE(c.request(1, "ASNR-set ping-interval 0.05").ok);  // the check comes now
  REQUIRE(log_gets(reg.dir, "asnr.log", "another registry dude writes it now (this one was replaced)"));
  REQUIRE(c.request(1, "ASNR-spread-for 2").text == "3");
  c.pump(std::chrono::milliseconds(200));
  // The second registry's logs hold nothing of the first one's run.
  CHECK(reg.dir.slurp("logs/dude.jsonl").find("\"type\":\"step\"") == std::string::npos);
  CHECK(reg.dir.slurp("logs/dude.log").find("Time Step") == std::string::npos);
}
