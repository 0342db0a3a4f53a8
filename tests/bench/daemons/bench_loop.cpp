// bench-loop: closed loops per second through the daemons on loopback, with
// one client. The registry is located (and spawned) through asnd; one loop
// is a sensor update, one step (ASNR-spread-for 1), the ASNA-execute the
// registry sends the selected skill (answered), and that skill's
// completion. "Sequential" waits for every answer before the next message;
// "pipelined" sends the sensor update and the spread-for together. Both
// with the registry's default logging (text log and JSONL with flows) and
// with logging off. Prints figures, asserts nothing.
#include <cstdio>
#include <string>

#include "../command_line.hpp"
#include "daemons.hpp"
#include "support/agent_client.hpp"

using namespace asn::bench;
using asn::test::AgentClient;

namespace {

constexpr std::uint32_t kControl = 1, kSensor = 2, kSkill = 3;

void must(const asn::test::Reply& r, const char* what) {
  if (!r.ok) die(std::string(what) + ": " + r.text);
}

// One sensor that changes every loop, one that keeps the skill executable,
// and a skill the goal selects in every step (theta 1; pi keeps its
// activation at 20 after decay).
void set_up(AgentClient& c, bool logging) {
  must(c.request(kControl, "ASNR-register-unregistered-agent"), "control");
  if (!logging) must(c.request(kControl, "ASNR-set logging off"), "logging off");
  must(c.request(kControl, "ASNR-set theta 1"), "theta");
  must(c.request(kSensor, "ASNR-register-sensor light T"), "sensor");
  must(c.request(4, "ASNR-register-sensor ready T"), "sensor");
  must(c.request(5, "ASNR-register-goal done T"), "goal");
  must(c.request(kSkill, "ASNR-register-skill act {{ready T}} {{done T}} {} -max-invocations 1000000"),
       "skill");
}

// Loops per second over `seconds`.
double loops(AgentClient& c, bool pipelined, double seconds) {
  std::size_t seen = c.received().size();
  long n = 0;
  const auto t0 = Clock::now();
  double el = 0;
  do {
    const std::string update = n % 2 ? "ASNR-update-sensor-value {light T}" : "ASNR-update-sensor-value {light F}";
    if (pipelined) {
      std::uint32_t u = c.send_request(kSensor, update);
      std::uint32_t s = c.send_request(kControl, "ASNR-spread-for 1");
      must(c.await(u), "update");
      must(c.await(s), "spread-for");
    } else {
      must(c.request(kSensor, update), "update");
      must(c.request(kControl, "ASNR-spread-for 1"), "spread-for");
    }
    // The execute is sent during the step, before the spread-for answer.
    if (!c.wait_for([](const asn::test::Message& m) { return m.tag == kSkill; },
                    std::chrono::seconds(10), seen))
      die("no ASNA-execute for the selected skill");
    seen = c.received().size();
    must(c.request(kSkill, "ASNR-mark-skill-as-completed act"), "completion");
    ++n;
    if ((n & 63) == 0) el = seconds_since(t0);
  } while (el < seconds);
  return static_cast<double>(n) / seconds_since(t0);
}

}  // namespace

int main(int argc, char** argv) {
  asn::bench::command_line(argc, argv, "bench-loop", "Closed loops/s through asnd and asnr with one client (a sensor update, one step, the\nexecution of the selected skill, its completion). Medians of 5 runs.");
  Asnd asnd;
  std::printf("bench-loop: closed loops (sensor update, one step, ASNA-execute to the selected "
              "skill, its completion) with one client, medians of 5 runs of 0.5 s\n");
  for (bool logging : {true, false}) {
    const std::string name = logging ? "loop-logged" : "loop-quiet";
    AgentClient c("127.0.0.1", asnd.locate(name));
    set_up(c, logging);
    for (bool pipelined : {false, true}) {
      std::vector<double> runs;
      for (int i = 0; i < 5; ++i) runs.push_back(loops(c, pipelined, 0.5));
      const double m = median(runs);
      std::printf("  %-22s %-10s %10.0f loops/s  (%.1f us per loop)\n",
                  logging ? "default logging" : "logging off", pipelined ? "pipelined" : "sequential", m,
                  1e6 / m);
      result(std::string("loop.") + (logging ? "logged" : "quiet") + (pipelined ? ".pipelined" : ".sequential"), m);
    }
  }
  return 0;
}
