// Both daemons end to end: agents ask asnd for their registry, asnd spawns the
// real asnr, and the agents drive the thesis' logged runs over the network.
// The registry's JSONL, written into the ASN_LOG_DIR asnd hands its
// registries, must match every value the thesis logged.
#include <signal.h>
#include <sys/socket.h>

#include <catch2/catch.hpp>
#include <random>

#include "appcom/endpoint.hpp"
#include "appcom/errors.hpp"
#include "harness.hpp"
#include "support/agent_client.hpp"
#include "thesis_runs.hpp"

using asn::test::AgentClient;
using asn::test::Message;
using asn::test::Reply;
using asnd_test::Asnd;
using nlohmann::json;
using namespace std::chrono_literals;

namespace {

constexpr std::uint32_t kControl = 1;

// The registration process of the thesis: ask asnd, then connect to the registry.
std::unique_ptr<AgentClient> connect_through(const Asnd& d, const std::string& registry) {
  appcom::Frame reply = asnd_test::ask(d.address, "ASND-registry-info " + registry);
  INFO(reply.payload);
  REQUIRE_FALSE(reply.has(appcom::kError));
  auto hp = asnd_test::split(reply.payload);
  REQUIRE(hp.size() == 2);
  return std::make_unique<AgentClient>(hp[0], static_cast<std::uint16_t>(std::stoi(hp[1])));
}

void ok(AgentClient& c, std::uint32_t tag, const std::string& cmd) {
  Reply r = c.request(tag, cmd);
  INFO(cmd << " -> " << r.text);
  REQUIRE(r.ok);
}

// {role name tag disabled} rows from the control agent.
bool disabled(AgentClient& c, const std::string& name) {
  Reply r = c.request(kControl, "ASNR-list-agents");
  for (const std::string& row : asnd_test::split(r.text)) {
    auto w = asnd_test::split(row);
    if (w.size() == 4 && w[1] == name) return w[3] == "1";
  }
  return false;
}

// One example of thesis-logs.json, every sensor, goal and skill its own
// agent (its own tag) on one connection, as asna hosts them; a control agent
// spreads, in lockstep. Events come from the agent they belong to. In Take 3
// walk-to-door really stops answering: the registry's own checks disable it
// and later amputate it, at the steps the thesis' operator did.
struct Drive {
  Drive(json example, AgentClient& client) : ex(std::move(example)), c(client) {}
  const json ex;
  AgentClient& c;
  std::map<std::string, std::uint32_t> tags;  // sensor proposition or skill name -> tag
  std::uint32_t next_tag = 100;

  void run() {
    ok(c, kControl, "ASNR-register-unregistered-agent");
    ok(c, kControl, "ASNR-set lockstep on");
    ok(c, kControl, "ASNR-set ping-interval 0.05");
    ok(c, kControl, "ASNR-set ping-timeout 1000");  // nobody is late until a test says so
    for (const auto& p : ex["sensors"]) {
      tags[p[0]] = ++next_tag;
      ok(c, next_tag, "ASNR-register-sensor " + p[0].get<std::string>() + " " + p[1].get<std::string>());
    }
    for (const auto& g : ex["goals"])
      ok(c, ++next_tag, "ASNR-register-goal " + g[0].get<std::string>() + " " + g[1].get<std::string>());
    for (const auto& sk : ex["skills"]) {
      tags[sk["name"]] = ++next_tag;
      ok(c, next_tag, asnr_test::register_skill(sk));
    }
    for (const asnr_test::Segment& seg : asnr_test::timeline(ex)) {
      for (const json& e : seg.events) apply(e);
      Reply r = c.request(kControl, "ASNR-spread-for " + std::to_string(seg.steps));
      INFO(r.text);
      REQUIRE(r.ok);
    }
  }

  void apply(const json& e) {
    if (e.contains("sense")) {
      ok(c, tags.at(e["sense"][0]), asnr_test::event_command(e));
    } else if (e.contains("complete")) {
      ok(c, tags.at(e["complete"]), asnr_test::event_command(e));
    } else if (e.contains("register-skill")) {
      tags[e["register-skill"]["name"]] = ++next_tag;  // a new agent, mid-run
      ok(c, next_tag, asnr_test::event_command(e));
    } else if (e.contains("disable")) {
      std::uint32_t tag = tags.at(e["disable"]);
      c.mute(tag);
      ok(c, kControl, "ASNR-set ping-timeout 0.3");
      bool off = false;
      for (int i = 0; i < 600 && !off; ++i) {
        c.pump(20ms);
        off = disabled(c, e["disable"]);
      }
      REQUIRE(off);
      ok(c, kControl, "ASNR-set ping-timeout 1000");  // its one miss so far stays one
    } else if (e.contains("amputate")) {
      std::uint32_t tag = tags.at(e["amputate"]);
      std::size_t from = c.received().size();
      ok(c, kControl, "ASNR-set ping-misses 1");
      ok(c, kControl, "ASNR-set ping-timeout 0.3");
      REQUIRE(c.wait_for([tag](const Message& m) { return m.tag == tag && m.payload.rfind("ASNA-amputated", 0) == 0; },
                         60s, from));
      ok(c, kControl, "ASNR-set ping-timeout 1000");
      ok(c, kControl, "ASNR-set ping-misses 3");
    }
  }

  // Each selection the thesis logged reached the selected skill's agent.
  void check_executes() {
    for (const auto& [step, skill] : ex["logged_selections"].items()) {
      std::uint32_t tag = tags.at(skill.get<std::string>());
      bool told = false;
      for (const Message& m : c.received()) told = told || (m.tag == tag && m.payload == "ASNA-execute " + step);
      INFO(skill << " at step " << step);
      CHECK(told);
    }
  }
};

void check_against_thesis(const Asnd& d, const std::string& name, const json& ex) {
  auto steps = asnr_test::step_records(d.logs + "/" + name + ".jsonl");
  CHECK(steps.size() == ex["steps"].get<std::size_t>());
  auto bad = asnr_test::compare(ex, steps);
  for (const std::string& b : bad) UNSCOPED_INFO(b);
  CHECK(bad.empty());
}

void run_example(const std::string& example) {
  Asnd d;
  const json ex = asnr_test::thesis_logs()["examples"][example];
  {
    auto c = connect_through(d, example);
    Drive drive(ex, *c);
    drive.run();
    drive.check_executes();
  }
  check_against_thesis(d, example, ex);
  auto rows = asnd_test::list_registries(d.address);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0][0] == example);
}

}  // namespace

TEST_CASE("the cat walk cycle, registered through asnd and driven over the network, matches the thesis") {
  run_example("cat");
}

TEST_CASE("Dude Take 1 over the network reproduces the thesis' selections and values") { run_example("dude-take1"); }

TEST_CASE("Dude Take 2 over the network reproduces the thesis' selections and values") { run_example("dude-take2"); }

TEST_CASE("Dude Take 3: a skill that stops answering is disabled and amputated, one registered mid-run is used") {
  Asnd d;
  const json ex = asnr_test::thesis_logs()["examples"]["dude-take3"];
  auto c = connect_through(d, "dude-take3");
  Drive drive(ex, *c);
  drive.run();
  drive.check_executes();
  std::string log = d.dir.read("logs/dude-take3.log");
  CHECK(log.find("agent <walk-to-door> has not responded to a message sent") != std::string::npos);
  CHECK(log.find("marking it disabled") != std::string::npos);
  check_against_thesis(d, "dude-take3", ex);
}

TEST_CASE("a registry killed mid-run is respawned by asnd for the next agent, which starts afresh") {
  Asnd d;
  auto c = connect_through(d, "cat");
  ok(*c, kControl, "ASNR-register-unregistered-agent");
  ok(*c, 2, "ASNR-register-sensor tap-on-foot F");
  auto rows = asnd_test::list_registries(d.address);
  REQUIRE(rows.size() == 1);
  pid_t pid = static_cast<pid_t>(std::stol(rows[0][3]));
  kill(pid, SIGKILL);
  CHECK(asnd_test::eventually([&] { return asnd_test::list_registries(d.address).empty(); }));
  auto again = connect_through(d, "cat");
  ok(*again, kControl, "ASNR-register-unregistered-agent");
  CHECK(again->request(kControl, "ASNR-get n").text == "0");
  rows = asnd_test::list_registries(d.address);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0][3] != std::to_string(pid));
}

TEST_CASE("bad input on every port gets errors and both daemons keep serving the other agents") {
  Asnd d;
  auto good = connect_through(d, "dude");
  ok(*good, kControl, "ASNR-register-unregistered-agent");
  ok(*good, 2, "ASNR-register-sensor door-is-open F");
  auto rows = asnd_test::list_registries(d.address);
  REQUIRE(rows.size() == 1);
  const std::string registry = rows[0][1] + ":" + rows[0][2];
  appcom::Endpoint asnd_ep, reg_ep;
  std::string err;
  REQUIRE(appcom::parse_endpoint(d.address, asnd_ep, err));
  REQUIRE(appcom::parse_endpoint(registry, reg_ep, err));

  // Random bytes and an oversized frame, at each daemon: the peer is told why, and that
  // connection closes.
  std::mt19937 rng(1991);
  for (const appcom::Endpoint& ep : {asnd_ep, reg_ep}) {
    std::error_code ec;
    auto junk = appcom::Connection::connect(ep.host, ep.port, 10s, ec);
    REQUIRE(junk);
    std::string bytes(4096, '\0');
    for (char& ch : bytes) ch = static_cast<char>(rng());
    REQUIRE(::send(junk->fd(), bytes.data(), bytes.size(), MSG_NOSIGNAL) > 0);
    appcom::Frame f;
    REQUIRE_FALSE(junk->receive(f, 30s));
    CHECK(f.has(appcom::kError));
    CHECK_THAT(f.payload, Catch::Contains("is not appcom (bad magic)"));
    CHECK(junk->receive(f, 30s) == appcom::errc::connection_closed);
    auto big = appcom::Connection::connect(ep.host, ep.port, 10s, ec);
    REQUIRE(big);
    big->set_max_payload(std::size_t{4} << 20);
    appcom::Frame huge, reply;
    huge.flags = appcom::kString;
    huge.payload = std::string(std::size_t{2} << 20, 'x');
    CHECK(big->request(huge, reply, 30s) != std::error_code{});
  }

  // Valid frames with bad Tcl, and a sensor that tries what it may not.
  CHECK(asnd_test::ask(d.address, "ASND-registry-info {dude").has(appcom::kError));
  CHECK(asnd_test::ask(d.address, "exec ls").has(appcom::kError));
  CHECK(asnd_test::ask(d.address, "ASND-registry-info ../../etc").has(appcom::kError));
  AgentClient sensor(reg_ep.host, reg_ep.port);
  ok(sensor, 7, "ASNR-register-sensor window-is-open F");
  for (const char* cmd : {"exec ls", "ASNR-spread-for 3", "ASNR-set gamma 1", "ASNR-update-sensor-value {door-is-open T}",
                          "ASNR-update-sensor-value {window-is-open", "open /etc/passwd w"}) {
    Reply r = sensor.request(7, cmd);
    INFO(cmd << " -> " << r.text);
    CHECK_FALSE(r.ok);
    CHECK_FALSE(r.timed_out);
  }

  // Everyone else is still served, by both.
  CHECK(asnd_test::ask(d.address, "ASND-ping").payload == "pong");
  CHECK(asnd_test::list_registries(d.address).size() == 1);
  ok(*good, 2, "ASNR-update-sensor-value {door-is-open T}");
  CHECK(good->request(kControl, "ASNR-get gamma").text.find("70") == 0);
  ok(sensor, 7, "ASNR-update-sensor-value {window-is-open T}");
}
