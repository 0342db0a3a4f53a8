// bench-step: how fast the skill network steps, with logging off and with
// the JSONL trace on (to /dev/null), for the Dude network and for random
// networks of 100 to 100,000 skills; and how long registering and
// amputating one skill takes in the largest.
//
// A link-visit is one (spreader, entry on a proposition's list) pair
// processed by a step; ns per link-visit = time per step / visits per step.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <random>
#include <string>

#include "asn/logs/jsonl_log.hpp"
#include "asn/network/network.hpp"

using asn::net::Network;

namespace {

// Process CPU time: the figures stay meaningful on a shared machine.
double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void build_dude(Network& net) {
  for (auto [p, v] : std::vector<std::pair<const char*, const char*>>{
           {"door-is-viewable", "T"}, {"door-is-located", "F"}, {"door-is-open", "F"},
           {"glass-is-in-hand", "T"}, {"a-hand-is-free", "F"},  {"dude-is-sitting", "T"},
           {"dude-is-standing", "F"}, {"dude-is-at-chair", "T"}, {"dude-is-at-door", "F"}})
    net.register_sensor(p, v);
  net.register_goal("door-is-open", "T");
  using L = asn::net::PvList;
  auto sk = [&](const char* n, L c, L a, L d) { net.register_skill({n, c, a, d, {}}); };
  sk("locate-door", {{"door-is-viewable", "T"}, {"door-is-located", "F"}}, {{"door-is-located", "T"}}, {});
  sk("walk-to-door", {{"door-is-located", "T"}, {"dude-is-standing", "T"}, {"dude-is-at-door", "F"}},
     {{"dude-is-at-door", "T"}}, {});
  sk("open-door", {{"dude-is-at-door", "T"}, {"door-is-located", "T"}, {"door-is-open", "F"}},
     {{"door-is-open", "T"}}, {});
  sk("close-door", {{"dude-is-at-door", "T"}, {"door-is-located", "T"}, {"door-is-open", "F"}}, {},
     {{"door-is-open", "F"}});
  sk("stand-up", {{"dude-is-standing", "F"}, {"a-hand-is-free", "T"}}, {{"dude-is-standing", "T"}}, {});
  sk("sit-down", {{"dude-is-sitting", "F"}}, {{"dude-is-sitting", "T"}}, {});
  sk("pick-up-glass", {{"glass-is-in-hand", "F"}, {"a-hand-is-free", "T"}}, {{"glass-is-in-hand", "T"}},
     {{"a-hand-is-free", "F"}});
  sk("put-down-glass", {{"glass-is-in-hand", "T"}}, {{"a-hand-is-free", "T"}}, {{"glass-is-in-hand", "F"}});
}

// n skills over n propositions: 3 conditions, 2 adds, 1 delete each, so a
// proposition's condition list holds 3 entries on average, its add list 2,
// its delete list 1. Every proposition has a sensor (T or F at random).
asn::net::SkillSpec random_skill(std::mt19937& rng, int props, const std::string& name) {
  auto pv = [&] {
    return asn::net::PvPair{"p" + std::to_string(rng() % props), rng() % 2 ? "T" : "F"};
  };
  return {name, {pv(), pv(), pv()}, {pv(), pv()}, {pv()}, {}};
}

void build_random(Network& net, int n, unsigned seed) {
  std::mt19937 rng(seed);
  for (int p = 0; p < n; ++p) net.register_sensor("p" + std::to_string(p), rng() % 2 ? "T" : "F");
  for (int g = 0; g < 3; ++g) net.register_goal("p" + std::to_string(rng() % n), "T");
  for (int s = 0; s < n; ++s) net.register_skill(random_skill(rng, n, "s" + std::to_string(s)));
}

struct Figures {
  double steps_per_s;
  double visits_per_step;
  double ns_per_visit;
};

// Steps for about `budget` seconds; a selected skill completes in the next
// step so selection keeps happening.
Figures run(Network& net, double budget) {
  for (int i = 0; i < 3; ++i) net.step();  // warm up
  std::uint64_t visits0 = net.total_link_visits();
  std::uint64_t steps = 0;
  std::string pending;
  const double t0 = cpu_now();
  double el = 0;
  do {
    if (!pending.empty()) net.complete(pending);
    pending = net.step().selected;
    ++steps;
    if ((steps & 63) == 0 || steps < 64) el = cpu_now() - t0;
  } while (el < budget);
  el = cpu_now() - t0;
  double vps = static_cast<double>(net.total_link_visits() - visits0) / static_cast<double>(steps);
  double sps = static_cast<double>(steps) / el;
  return {sps, vps, vps > 0 ? 1e9 / sps / vps : 0};
}

void report(const char* name, const char* mode, const Figures& f) {
  std::printf("%-22s %-18s %14.0f steps/s %12.0f link-visits/step %8.2f ns/link-visit\n", name, mode,
              f.steps_per_s, f.visits_per_step, f.ns_per_visit);
}

template <class Build>
void bench(const char* name, Build build, double budget) {
  std::FILE* null = std::fopen("/dev/null", "w");
  {
    Network net;
    build(net);
    report(name, "logging off", run(net, budget));
  }
  for (bool flows : {false, true}) {
    Network net;
    build(net);
    asn::logs::JsonlLog log(null, asn::logs::JsonlOptions{flows});
    net.add_observer(&log);
    report(name, flows ? "jsonl, flows on" : "jsonl, flows off", run(net, budget));
  }
  std::fclose(null);
}

}  // namespace

int main() {
  std::printf("bench-step: random networks have n skills over n propositions, 3 conditions,\n"
              "2 adds and 1 delete per skill (lists of 3 / 2 / 1 entries on average), a sensor\n"
              "on every proposition, 3 goals; thesis semantics. Times are process CPU time.\n"
              "A link-visit is one (spreader, entry on a proposition's list) pair processed.\n\n");
  bench("dude (8 skills)", [](Network& n) { build_dude(n); }, 1.0);
  for (int n : {100, 1000, 10000, 100000}) {
    std::string name = "random " + std::to_string(n);
    bench(name.c_str(), [n](Network& net) { build_random(net, n, 42); }, n >= 100000 ? 2.0 : 1.0);
  }
  {
    Network net;
    build_random(net, 100000, 42);
    std::mt19937 rng(7);
    const int reps = 2000;
    const double t0 = cpu_now();
    for (int i = 0; i < reps; ++i) {
      net.register_skill(random_skill(rng, 100000, "newcomer"));
      net.amputate("newcomer");
    }
    double us = (cpu_now() - t0) * 1e6 / reps;
    // Amputating a skill from the middle moves the last one into its slot.
    const double t1 = cpu_now();
    for (int i = 0; i < reps; ++i) {
      std::string victim = "s" + std::to_string(i * 37);
      auto spec = random_skill(rng, 100000, victim);
      net.amputate(victim);
      net.register_skill(spec);
    }
    double us2 = (cpu_now() - t1) * 1e6 / reps;
    std::printf("\n100000 skills: register + amputate one new skill: %.2f us; amputate one from the "
                "middle + register it again: %.2f us\n", us, us2);
  }
  return 0;
}
