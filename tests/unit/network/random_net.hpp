// Seeded random networks for property tests: propositions drawn so that
// lists have a few entries each, T/F values, sensors on most propositions.
#pragma once

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "asn/network/network.hpp"

struct RandomNet {
  std::vector<std::pair<std::string, std::string>> sensors, goals;
  std::vector<asn::net::SkillSpec> skills;
};

inline RandomNet random_net(unsigned seed, int n_skills, int n_props) {
  std::mt19937 rng(seed);
  auto prop = [&] { return "p" + std::to_string(std::uniform_int_distribution<int>(0, n_props - 1)(rng)); };
  auto val = [&] { return std::string(rng() % 2 ? "T" : "F"); };
  RandomNet r;
  for (int p = 0; p < n_props; ++p)
    if (rng() % 5 != 0) r.sensors.emplace_back("p" + std::to_string(p), val());
  for (int g = 0; g < 3; ++g) r.goals.emplace_back(prop(), val());
  for (int s = 0; s < n_skills; ++s) {
    asn::net::SkillSpec k;
    k.name = "s" + std::to_string(s);
    int nc = 1 + static_cast<int>(rng() % 3), na = 1 + static_cast<int>(rng() % 2),
        nd = static_cast<int>(rng() % 2);
    for (int i = 0; i < nc; ++i) k.condition.push_back({prop(), val()});
    for (int i = 0; i < na; ++i) k.add.push_back({prop(), val()});
    for (int i = 0; i < nd; ++i) k.del.push_back({prop(), val()});
    r.skills.push_back(k);
  }
  return r;
}

// The sensors and goals only, for tests that register the skills their own way.
inline void register_state(asn::net::Network& net, const RandomNet& r) {
  for (auto& [p, v] : r.sensors) net.register_sensor(p, v);
  for (auto& [p, v] : r.goals) net.register_goal(p, v);
}

inline void register_all(asn::net::Network& net, const RandomNet& r) {
  register_state(net, r);
  for (auto& s : r.skills) net.register_skill(s);
}
