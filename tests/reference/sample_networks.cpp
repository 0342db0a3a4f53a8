#include "sample_networks.hpp"

namespace asn::bench {

NetworkSpec dude_network() {
  using L = asn::net::PvList;
  NetworkSpec s;
  s.sensors = {{"door-is-viewable", "T"}, {"door-is-located", "F"}, {"door-is-open", "F"},
               {"glass-is-in-hand", "T"}, {"a-hand-is-free", "F"},  {"dude-is-sitting", "T"},
               {"dude-is-standing", "F"}, {"dude-is-at-chair", "T"}, {"dude-is-at-door", "F"}};
  s.goals = {{"door-is-open", "T"}};
  auto sk = [&](const char* n, L c, L a, L d) { s.skills.push_back({n, c, a, d, {}}); };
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
  return s;
}

asn::net::SkillSpec random_skill(std::mt19937& rng, int props, const std::string& name) {
  auto pv = [&] {
    return asn::net::PvPair{"p" + std::to_string(rng() % props), rng() % 2 ? "T" : "F"};
  };
  return {name, {pv(), pv(), pv()}, {pv(), pv()}, {pv()}, {}};
}

NetworkSpec random_network(int n, unsigned seed) {
  std::mt19937 rng(seed);
  NetworkSpec s;
  for (int p = 0; p < n; ++p) s.sensors.push_back({"p" + std::to_string(p), rng() % 2 ? "T" : "F"});
  for (int g = 0; g < 3; ++g) s.goals.push_back({"p" + std::to_string(rng() % n), "T"});
  for (int k = 0; k < n; ++k) s.skills.push_back(random_skill(rng, n, "s" + std::to_string(k)));
  return s;
}

void build(asn::net::Network& net, const NetworkSpec& spec) {
  for (const auto& s : spec.sensors) net.register_sensor(s.proposition, s.value);
  for (const auto& g : spec.goals) net.register_goal(g.proposition, g.value);
  for (const auto& k : spec.skills) net.register_skill(k);
}

}  // namespace asn::bench
