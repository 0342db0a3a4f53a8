// bench-agents: 10,000 agents on one registry from one client, through asnd
// on loopback. The agents are 5,000 sensors, 3 goals and 4,997 skills of
// 3 conditions, 2 adds and 1 delete over the sensors' propositions (tags
// 10 and up; tag 1 is the control agent). Measures how long registering
// them takes, pipelined (every request sent, then every answer awaited) and
// one request at a time; then the steps per second of the registry
// spreading as fast as it can while the client updates sensors and
// completes the skills told to execute, with logging off and with the
// default logging. Prints figures, asserts nothing.
#include <cstdio>
#include <random>
#include <string>

#include "../command_line.hpp"
#include "daemons.hpp"
#include "support/agent_client.hpp"

using namespace asn::bench;
using asn::test::AgentClient;

namespace {

constexpr int kSensors = 5000, kGoals = 3, kSkills = 4997;
constexpr std::uint32_t kControl = 1, kFirst = 10;

std::string pv(std::mt19937& rng) {
  return "{p" + std::to_string(rng() % kSensors) + (rng() % 2 ? " T}" : " F}");
}

// The registration requests, by tag.
std::vector<std::pair<std::uint32_t, std::string>> agents() {
  std::mt19937 rng(42);
  std::vector<std::pair<std::uint32_t, std::string>> out;
  std::uint32_t tag = kFirst;
  for (int p = 0; p < kSensors; ++p)
    out.push_back({tag++, "ASNR-register-sensor p" + std::to_string(p) + (rng() % 2 ? " T" : " F")});
  for (int g = 0; g < kGoals; ++g)
    out.push_back({tag++, "ASNR-register-goal p" + std::to_string(rng() % kSensors) + " T"});
  for (int s = 0; s < kSkills; ++s)
    out.push_back({tag++, "ASNR-register-skill s" + std::to_string(s) + " {" + pv(rng) + " " + pv(rng) +
                              " " + pv(rng) + "} {" + pv(rng) + " " + pv(rng) + "} {" + pv(rng) + "}"});
  return out;
}

double register_all(AgentClient& c, bool pipelined) {
  auto reqs = agents();
  const auto t0 = Clock::now();
  if (pipelined) {
    std::vector<std::uint32_t> seqs;
    seqs.reserve(reqs.size());
    for (const auto& [tag, cmd] : reqs) seqs.push_back(c.send_request(tag, cmd));
    for (std::uint32_t s : seqs)
      if (auto r = c.await(s); !r.ok) die("registration: " + r.text);
  } else {
    for (const auto& [tag, cmd] : reqs)
      if (auto r = c.request(tag, cmd); !r.ok) die("registration: " + r.text);
  }
  return seconds_since(t0);
}

std::uint64_t step_now(AgentClient& c) {
  auto r = c.request(kControl, "ASNR-get step");
  if (!r.ok) die("ASNR-get step: " + r.text);
  return std::stoull(r.text);
}

// Steps per second over `seconds` while sensors are updated in batches of
// 20 and every executed skill is completed; also reports updates/s.
double spreading(AgentClient& c, double seconds, double* updates_per_s) {
  std::vector<std::uint32_t> executed;
  c.on_message = [&](const asn::test::Message& m) {
    if (m.payload.rfind("ASNA-execute", 0) == 0) executed.push_back(m.tag);
  };
  std::mt19937 rng(3);
  const std::uint64_t s0 = step_now(c);
  const auto t0 = Clock::now();
  long updates = 0;
  while (seconds_since(t0) < seconds) {
    std::vector<std::uint32_t> seqs;
    for (int i = 0; i < 20; ++i) {
      const int p = static_cast<int>(rng() % kSensors);
      seqs.push_back(c.send_request(kFirst + static_cast<std::uint32_t>(p),
                                    "ASNR-update-sensor-value {p" + std::to_string(p) +
                                        (rng() % 2 ? " T}" : " F}")));
    }
    for (std::uint32_t tag : executed) {
      const int s = static_cast<int>(tag - kFirst) - kSensors - kGoals;
      seqs.push_back(c.send_request(tag, "ASNR-mark-skill-as-completed s" + std::to_string(s)));
    }
    executed.clear();
    for (std::uint32_t s : seqs) c.await(s);  // a completion may be refused after an amputation
    updates += 20;
  }
  const std::uint64_t s1 = step_now(c);
  const double el = seconds_since(t0);
  c.on_message = nullptr;
  *updates_per_s = static_cast<double>(updates) / el;
  return static_cast<double>(s1 - s0) / el;
}

}  // namespace

int main(int argc, char** argv) {
  asn::bench::command_line(argc, argv, "bench-agents", "10,000 agents registered on one registry from one client through asnd, and the steps/s\nof that registry spreading while the client updates sensors. Medians of 3 runs.");
  Asnd asnd;
  std::printf("bench-agents: 10,000 agents (5,000 sensors, 3 goals, 4,997 skills) from one client\n");
  std::vector<double> piped, seq;
  for (int i = 0; i < 3; ++i) {
    const std::string name = "agents-" + std::to_string(i);
    AgentClient c("127.0.0.1", asnd.locate(name));
    if (!c.request(kControl, "ASNR-register-unregistered-agent").ok) die("control");
    if (!c.request(kControl, "ASNR-set logging off").ok) die("logging");
    piped.push_back(register_all(c, true));
  }
  {
    AgentClient c("127.0.0.1", asnd.locate("agents-seq"));
    if (!c.request(kControl, "ASNR-register-unregistered-agent").ok) die("control");
    if (!c.request(kControl, "ASNR-set logging off").ok) die("logging");
    seq.push_back(register_all(c, false));
  }
  std::printf("  register 10,000 agents: %.3f s pipelined (median of 3), %.3f s one at a time\n",
              median(piped), median(seq));
  result("agents.register_s", median(piped));
  result("agents.register_sequential_s", median(seq));

  for (bool logging : {false, true}) {
    const std::string name = logging ? "agents-logged" : "agents-quiet";
    AgentClient c("127.0.0.1", asnd.locate(name));
    if (!c.request(kControl, "ASNR-register-unregistered-agent").ok) die("control");
    if (!logging && !c.request(kControl, "ASNR-set logging off").ok) die("logging");
    register_all(c, true);
    if (!c.request(kControl, "ASNR-start-spreading").ok) die("start-spreading");
    std::vector<double> rates, ups;
    for (int i = 0; i < (logging ? 1 : 3); ++i) {
      double u = 0;
      rates.push_back(spreading(c, 1.0, &u));
      ups.push_back(u);
    }
    c.request(kControl, "ASNR-stop-spreading");
    std::printf("  spreading with 10,000 agents, %s: %.0f steps/s while %.0f sensor updates/s\n",
                logging ? "default logging" : "logging off", median(rates), median(ups));
    result(std::string("agents.steps_per_s.") + (logging ? "logged" : "quiet"), median(rates));
    result(std::string("agents.updates_per_s.") + (logging ? "logged" : "quiet"), median(ups));
  }
  return 0;
}
