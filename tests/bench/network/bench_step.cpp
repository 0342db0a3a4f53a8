// bench-step: how fast the skill network steps, with logging off and with
// the JSONL trace on (to /dev/null), for the Dude network and for random
// networks of 100 to 100,000 skills, beside the naive reference step; how
// long registering and amputating one skill takes in the largest; and a
// check that the library and the reference compute the same activations.
//
// A link-visit is one (spreader, entry on a proposition's list) pair
// processed by a step; ns per link-visit = time per step / visits per step.
// Each figure is the median of five runs. Lines starting with "result" are
// for scripts/bench: result KEY VALUE.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "asn/logs/jsonl_log.hpp"
#include "asn/network/network.hpp"
#include "reference_network.hpp"
#include "figures.hpp"
#include "sample_networks.hpp"

using asn::bench::NetworkSpec;
using asn::bench::cpu_now;
using asn::bench::wall_now;
using asn::bench::median;
using asn::bench::result;
using asn::bench::ReferenceNetwork;
using asn::net::Network;

namespace {

struct Figures {
  double steps_per_s;
  double visits_per_step;
};

std::string step_of(Network& net) { return net.step().selected; }
std::string step_of(ReferenceNetwork& net) { return net.step(); }
std::uint64_t lib_visits(const Network& n) { return n.total_link_visits(); }
std::uint64_t no_visits(const ReferenceNetwork&) { return 0; }

// Steps for about `budget` seconds; a selected skill completes in the next
// step so selection keeps happening.
template <class Net>
Figures run(Net& net, double budget, std::uint64_t (*visits)(const Net&), int warm_up = 3,
            double (*now)() = cpu_now) {
  std::string pending;
  for (int i = 0; i < warm_up; ++i) {
    if (!pending.empty()) net.complete(pending);
    pending = step_of(net);
  }
  const std::uint64_t visits0 = visits(net);
  std::uint64_t steps = 0;
  const double t0 = now();
  double el = 0;
  bool slow = false;  // steps of over 50 us: read the clock after each
  do {
    if (!pending.empty()) net.complete(pending);
    pending = step_of(net);
    ++steps;
    if (slow || (steps & 63) == 0 || steps < 64) el = now() - t0;
    if (steps == 1) slow = el > 50e-6;
  } while (el < budget);
  el = now() - t0;
  return {static_cast<double>(steps) / el,
          static_cast<double>(visits(net) - visits0) / static_cast<double>(steps)};
}

enum class Mode { off, jsonl_no_flows, jsonl };

// threads > 1: the step shared by that many threads, timed by the wall clock.
Figures median_run(const NetworkSpec& spec, Mode mode, double budget, int runs, unsigned threads = 1) {
  std::vector<double> sps;
  double vps = 0;
  std::FILE* null = std::fopen("/dev/null", "w");
  for (int i = 0; i < runs; ++i) {
    Network net;
    net.set_threads(threads);
    asn::bench::build(net, spec);
    asn::logs::JsonlLog log(null, asn::logs::JsonlOptions{mode == Mode::jsonl});
    if (mode != Mode::off) net.add_observer(&log);
    Figures f = run<Network>(net, budget, lib_visits, 3, threads > 1 ? wall_now : cpu_now);
    sps.push_back(f.steps_per_s);
    vps = f.visits_per_step;
    if (mode != Mode::off) net.remove_observer(&log);
  }
  std::fclose(null);
  return {median(sps), vps};
}

double reference_run(const NetworkSpec& spec, double budget, int runs) {
  std::vector<double> sps;
  for (int i = 0; i < runs; ++i) {
    ReferenceNetwork ref;
    for (const auto& s : spec.sensors) ref.register_sensor(s.proposition, s.value);
    for (const auto& g : spec.goals) ref.register_goal(g.proposition, g.value);
    for (const auto& k : spec.skills) ref.register_skill(k);
    sps.push_back(run<ReferenceNetwork>(ref, budget, no_visits, 0).steps_per_s);
  }
  return median(sps);
}

// Steps the library and the reference side by side, with the same
// completions and sensor flips, and compares every activation, selection
// and threshold (1e-9 as |d| / max(1, |v|)).
bool agree(const NetworkSpec& spec, int steps, unsigned seed, double* worst) {
  Network net;
  asn::bench::build(net, spec);
  ReferenceNetwork ref;
  for (const auto& s : spec.sensors) ref.register_sensor(s.proposition, s.value);
  for (const auto& g : spec.goals) ref.register_goal(g.proposition, g.value);
  for (const auto& k : spec.skills) ref.register_skill(k);
  std::mt19937 rng(seed);
  auto off = [](double x, double y) { return std::fabs(x - y) / std::max(1.0, std::fabs(y)); };
  std::string pending;
  *worst = 0;
  for (int t = 0; t < steps; ++t) {
    if (!pending.empty()) {
      net.complete(pending);
      ref.complete(pending);
    }
    if (t % 3 == 2) {  // flip a sensor now and then
      const auto& s = spec.sensors[rng() % spec.sensors.size()];
      const std::string v = rng() % 2 ? "T" : "F";
      net.update_sensor(s.proposition, v);
      ref.update_sensor(s.proposition, v);
    }
    const std::string a = net.step().selected;
    const std::string b = ref.step();
    if (a != b) return false;
    *worst = std::max(*worst, off(net.threshold(), ref.threshold()));
    for (const auto& s : ref.skills()) *worst = std::max(*worst, off(*net.activation(s.name), s.activation));
    if (*worst > 1e-9) return false;
    pending = a;
  }
  return true;
}

// Prints agree/DISAGREE for the dude network and a random one.
void check_agreement() {
  double worst = 0;
  bool ok_dude = agree(asn::bench::dude_network(), 500, 1, &worst);
  std::printf("library vs reference, dude network, 500 steps: %s (worst difference %.2g)\n",
              ok_dude ? "agree" : "DISAGREE", worst);
  bool ok_rand = agree(asn::bench::random_network(300, 9), 300, 2, &worst);
  std::printf("library vs reference, random 300-skill network, 300 steps: %s (worst difference %.2g)\n\n",
              ok_rand ? "agree" : "DISAGREE", worst);
  result("agree.dude", ok_dude);
  result("agree.random", ok_rand);
}

}  // namespace

// bench-step [--only NAME]: NAME is dude, 100, 1000, 10000 or 100000 (to
// profile one network; skips the agreement check and the registration timing).
int main(int argc, char** argv) {
  asn::bench::command_line(argc, argv, "bench-step [--only dude|100|1000|10000|100000]",
                           "Steps/s of the skill network, logging off and with the JSONL trace, beside the\n"
                           "naive reference; register/amputate in 100,000 skills. --only NAME runs one\n"
                           "network (to profile it) and skips the agreement check.",
                           true);
  const std::string only = argc == 3 && std::string(argv[1]) == "--only" ? argv[2] : "";
  if (argc != 1 && only.empty()) {
    std::fprintf(stderr, "usage: bench-step [--only dude|100|1000|10000|100000]\n");
    return 2;
  }
  std::printf("bench-step: random networks have n skills over n propositions, 3 conditions,\n"
              "2 adds and 1 delete per skill (lists of 3 / 2 / 1 entries on average), a sensor\n"
              "on every proposition, 3 goals; thesis semantics. Times are process CPU time\n"
              "(wall-clock time for the step shared by threads), medians of 5 runs (3 for\n"
              "100,000 skills). A link-visit is one (spreader, entry on a proposition's list)\n"
              "pair processed. The reference is the naive transcription of the formulas.\n\n");

  if (only.empty()) check_agreement();

  struct Case {
    std::string key, label;
    NetworkSpec spec;
    double budget;
    double ref_budget;  // 0: the reference is not run (it would take minutes)
  };
  std::vector<Case> cases;
  cases.push_back({"dude", "dude (8 skills)", asn::bench::dude_network(), 0.2, 0.2});
  for (int n : {100, 1000, 10000, 100000})
    cases.push_back({std::to_string(n), "random " + std::to_string(n), asn::bench::random_network(n, 42),
                     n >= 10000 ? 0.5 : 0.2, n <= 1000 ? 0.3 : n == 10000 ? 1.0 : 0.0});

  std::printf("%-16s %14s %12s %10s %14s %14s %14s %9s\n", "network", "off steps/s", "visits/step",
              "ns/visit", "jsonl steps/s", "+flows steps/s", "reference", "speed-up");
  for (const Case& c : cases) {
    if (!only.empty() && c.key != only) continue;
    const int runs = c.key == "100000" ? 3 : 5;
    Figures off = median_run(c.spec, Mode::off, c.budget, runs);
    Figures nof = median_run(c.spec, Mode::jsonl_no_flows, c.budget, runs);
    Figures fl = median_run(c.spec, Mode::jsonl, c.budget, runs);
    double ref = c.ref_budget > 0 ? reference_run(c.spec, c.ref_budget, c.key == "10000" ? 1 : 3) : 0.0;
    const double ns = off.visits_per_step > 0 ? 1e9 / off.steps_per_s / off.visits_per_step : 0;
    char refs[32] = "not run", speed[32] = "-";
    if (ref > 0) {
      std::snprintf(refs, sizeof refs, "%.4g", ref);
      std::snprintf(speed, sizeof speed, "%.0fx", off.steps_per_s / ref);
    }
    std::printf("%-16s %14.0f %12.0f %10.2f %14.0f %14.0f %14s %9s\n", c.label.c_str(), off.steps_per_s,
                off.visits_per_step, ns, nof.steps_per_s, fl.steps_per_s, refs, speed);
    result("step." + c.key + ".off", off.steps_per_s);
    result("step." + c.key + ".jsonl", nof.steps_per_s);
    result("step." + c.key + ".jsonl_flows", fl.steps_per_s);
    result("step." + c.key + ".visits", off.visits_per_step);
    result("step." + c.key + ".ns_per_visit", ns);
    if (ref > 0) result("step." + c.key + ".reference", ref);
  }

  // The large networks' step shared by two threads (the machine's cores).
  if (only.empty() || only == "10000" || only == "100000")
    std::printf("\n%-16s %8s %20s %10s %12s\n", "network", "threads", "wall steps/s, off", "ns/visit",
              "vs 1 thread");
  for (const Case& c : cases) {
    if (c.key != "10000" && c.key != "100000") continue;
    if (!only.empty() && c.key != only) continue;
    const int runs = c.key == "100000" ? 3 : 5;
    Figures one = median_run(c.spec, Mode::off, c.budget, runs, 1);
    Figures two = median_run(c.spec, Mode::off, c.budget, runs, 2);
    const double ns = 1e9 / two.steps_per_s / two.visits_per_step;
    std::printf("%-16s %8d %20.0f %10.2f %11.2fx\n", c.label.c_str(), 2, two.steps_per_s, ns,
                two.steps_per_s / one.steps_per_s);
    result("step." + c.key + ".threads2", two.steps_per_s);
    result("step." + c.key + ".threads2_ns_per_visit", ns);
  }

  if (only.empty()) {
    NetworkSpec spec = asn::bench::random_network(100000, 42);
    Network net;
    asn::bench::build(net, spec);
    std::mt19937 rng(7);
    const int reps = 2000;
    const double t0 = cpu_now();
    for (int i = 0; i < reps; ++i) {
      net.register_skill(asn::bench::random_skill(rng, 100000, "newcomer"));
      net.amputate("newcomer");
    }
    const double us = (cpu_now() - t0) * 1e6 / reps;
    // Amputating a skill from the middle moves the last one into its slot.
    const double t1 = cpu_now();
    for (int i = 0; i < reps; ++i) {
      std::string victim = "s" + std::to_string(i * 37);
      auto skill = asn::bench::random_skill(rng, 100000, victim);
      net.amputate(victim);
      net.register_skill(skill);
    }
    const double us2 = (cpu_now() - t1) * 1e6 / reps;
    std::printf("\n100000 skills: register + amputate one new skill: %.2f us; amputate one from the "
                "middle + register it again: %.2f us\n", us, us2);
    result("register_amputate_us", us);
    result("amputate_middle_us", us2);
  }
  return 0;
}
