// bench-memory: the resident memory (VmRSS from /proc/PID/status) of a real
// asnr, located through asnd, before and after 100,000 skills are
// registered through the protocol from one client: 100,000 sensor agents
// (one per proposition), 3 goals and 100,000 skill agents of 3 conditions,
// 2 adds and 1 delete, with the registry's default logging on. Prints
// figures, asserts nothing.
#include <cstdio>
#include <random>
#include <string>

#include "../command_line.hpp"
#include "daemons.hpp"
#include "support/agent_client.hpp"

using namespace asn::bench;
using asn::test::AgentClient;

namespace {

constexpr int kN = 100000;

std::string pv(std::mt19937& rng) {
  return "{p" + std::to_string(rng() % kN) + (rng() % 2 ? " T}" : " F}");
}

// Sends every request, then awaits every answer, in windows of 5,000.
void send_all(AgentClient& c, const std::vector<std::pair<std::uint32_t, std::string>>& reqs) {
  for (std::size_t i = 0; i < reqs.size(); i += 5000) {
    std::vector<std::uint32_t> seqs;
    for (std::size_t k = i; k < std::min(reqs.size(), i + 5000); ++k)
      seqs.push_back(c.send_request(reqs[k].first, reqs[k].second));
    for (std::uint32_t s : seqs)
      if (auto r = c.await(s); !r.ok) die("registration: " + r.text);
  }
}

}  // namespace

int main(int argc, char** argv) {
  asn::bench::command_line(argc, argv, "bench-memory", "VmRSS of a real asnr after 100,000 sensors, 3 goals and 100,000 skills are registered\nthrough the protocol from one client. Takes about a minute.");
  Asnd asnd;
  AgentClient c("127.0.0.1", asnd.locate("memory"));
  const pid_t pid = asnd.pid_of("memory");
  if (!c.request(1, "ASNR-register-unregistered-agent").ok) die("control");
  const long empty = rss_kib(pid);

  std::mt19937 rng(42);
  std::vector<std::pair<std::uint32_t, std::string>> sensors, skills;
  std::uint32_t tag = 10;
  for (int p = 0; p < kN; ++p)
    sensors.push_back({tag++, "ASNR-register-sensor p" + std::to_string(p) + (rng() % 2 ? " T" : " F")});
  for (int g = 0; g < 3; ++g)
    sensors.push_back({tag++, "ASNR-register-goal p" + std::to_string(rng() % kN) + " T"});
  for (int s = 0; s < kN; ++s)
    skills.push_back({tag++, "ASNR-register-skill s" + std::to_string(s) + " {" + pv(rng) + " " + pv(rng) +
                                 " " + pv(rng) + "} {" + pv(rng) + " " + pv(rng) + "} {" + pv(rng) + "}"});
  const auto t0 = Clock::now();
  send_all(c, sensors);
  const long with_sensors = rss_kib(pid);
  send_all(c, skills);
  const double secs = seconds_since(t0);
  const long full = rss_kib(pid);
  // One step over the full network, to count what the step's arrays add.
  if (!c.request(1, "ASNR-spread-for 1").ok) die("spread-for");
  const long stepped = rss_kib(pid);
  std::printf("bench-memory: asnr VmRSS %.1f MiB empty, %.1f MiB with 100,000 sensors, %.1f MiB with "
              "100,000 skills too (%.1f MiB after one step); registering 200,003 agents took %.2f s\n",
              empty / 1024.0, with_sensors / 1024.0, full / 1024.0, stepped / 1024.0, secs);
  result("memory.empty_mib", empty / 1024.0);
  result("memory.rss_mib", stepped / 1024.0);
  result("memory.register_s", secs);
  return 0;
}
