// The library against the naive reference (tests/reference): random small
// networks of every shape (values beyond T and F, unsensed propositions,
// empty and repeated list entries), random parameters, weights and follower
// links, in both semantics, with every kind of event between the steps.
// After each step the two must agree on the selection, the threshold, the
// decay and every skill's activation and executability.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "asn/network/network.hpp"
#include "reference_network.hpp"

using asn::bench::ReferenceNetwork;
using asn::net::Network;
using asn::net::PvPair;
using asn::net::SkillSpec;

namespace {

std::string text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

bool near(double x, double y) {
  return std::abs(x - y) <= 1e-9 * std::max({1.0, std::abs(x), std::abs(y)});
}

// One run: a network, then `steps` steps with random events between them.
// Returns the steps compared; stops early (and says so in *cut) at the first
// step whose outcome the reference reports as a close call.
class Run {
 public:
  Run(unsigned seed, bool effects) : rng_(seed) {
    props_ = 2 + pick(7);
    values_ = pick(2) ? std::vector<std::string>{"T", "F"} : std::vector<std::string>{"T", "F", "X"};
    if (effects) both([](auto& n) { set_semantics(n, true); });
    if (pick(2)) {
      set_param("gamma", real(20, 100));
      set_param("phi", real(0, 40));
      set_param("delta", real(0, 80));
      set_param("pi", real(5, 40));
      set_param("theta", real(10, 60));
      set_param("theta-decay", real(0.5, 1.0));
    }
    for (int p = 0; p < props_; ++p)
      if (pick(5) != 0) sense(prop(p), value());
    for (int g = pick(4); g > 0; --g) {
      const PvPair pv = pair();
      both([&](auto& n) { n.register_goal(pv.proposition, pv.value); });
    }
    for (int k = 1 + pick(9); k > 0; --k) new_skill();
  }

  int go(int steps, bool* cut) {
    for (int t = 1; t <= steps; ++t) {
      events();
      const auto got = lib_.step();
      const std::string want = ref_.step();
      if (ref_.close_calls() > 0) {
        *cut = true;
        return t - 1;
      }
      INFO("step " << t);
      REQUIRE(got.selected == want);
      REQUIRE(got.decayed == ref_.decayed());
      REQUIRE(near(got.threshold, ref_.threshold()));
      const auto lib_skills = lib_.skills();
      REQUIRE(lib_skills.size() == ref_.skills().size());
      for (std::size_t i = 0; i < lib_skills.size(); ++i) {
        const auto& r = ref_.skills()[i];
        INFO("skill " << r.name << ": library " << text(lib_skills[i].activation) << ", reference "
                      << text(r.activation));
        REQUIRE(lib_skills[i].name == r.name);
        REQUIRE(near(lib_skills[i].activation, r.activation));
        REQUIRE(lib_skills[i].executable == r.executable);
      }
      if (!want.empty()) busy_[want] = 1 + pick(4);
    }
    return steps;
  }

 private:
  static void set_semantics(Network& n, bool effects) {
    REQUIRE(n.set("semantics", effects ? "effects" : "thesis").ok());
  }
  static void set_semantics(ReferenceNetwork& n, bool effects) { n.set_effects(effects); }

  template <class F>
  void both(F f) {
    f(lib_);
    f(ref_);
  }

  int pick(int n) { return static_cast<int>(rng_() % static_cast<unsigned>(n)); }
  double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::string prop(int p) const { return "p" + std::to_string(p); }
  std::string value() { return values_[pick(static_cast<int>(values_.size()))]; }
  PvPair pair() { return {prop(pick(props_)), value()}; }
  asn::net::PvList pairs(int most) {
    asn::net::PvList l;
    for (int i = pick(most + 1); i > 0; --i) l.push_back(pair());
    if (!l.empty() && pick(6) == 0) l.push_back(l.front());  // a repeated entry
    return l;
  }

  void set_param(const std::string& name, double v) {
    REQUIRE(lib_.set(name, text(v)).ok());
    ref_.set(name, std::stod(text(v)));
  }

  void sense(const std::string& p, const std::string& v) {
    REQUIRE(lib_.register_sensor(p, v).ok());
    ref_.register_sensor(p, v);
    sensed_[p] = true;
  }

  void new_skill() {
    SkillSpec s{"s" + std::to_string(next_++), pairs(3), pairs(2), pairs(2), {}};
    if (pick(4) == 0) s.max_invocations = 1 + pick(4);
    REQUIRE(lib_.register_skill(s).ok());
    ref_.register_skill(s);
  }

  std::string some_skill() { return ref_.skills()[pick(static_cast<int>(ref_.skills().size()))].name; }

  // What the world does between two steps: each kind of event now and then.
  void events() {
    for (auto it = busy_.begin(); it != busy_.end();) {
      if (--it->second > 0) {
        ++it;
        continue;
      }
      const auto done = lib_.complete(it->first);
      REQUIRE(done.ok());
      ref_.complete(it->first);
      const auto& rs = ref_.skills();
      for (const auto& r : rs)
        if (r.name == it->first) REQUIRE(near(*done.value, r.activation));
      it = busy_.erase(it);
    }
    if (pick(3) == 0) {
      const std::string p = prop(pick(props_));
      sense(p, value());
    }
    if (pick(12) == 0) {
      const std::string p = prop(pick(props_));
      if (sensed_[p]) {
        REQUIRE(lib_.amputate_sensor(p).ok());
        ref_.amputate_sensor(p);
        sensed_[p] = false;
      }
    }
    if (pick(10) == 0) {
      const PvPair g = pair();
      if (pick(2))
        both([&](auto& n) { n.register_goal(g.proposition, g.value); });
      else if (lib_.remove_goal(g.proposition, g.value).ok())
        ref_.remove_goal(g.proposition, g.value);
    }
    if (pick(10) == 0) new_skill();
    if (pick(14) == 0 && ref_.skills().size() > 1) {
      const std::string s = some_skill();
      REQUIRE(lib_.amputate(s).ok());
      ref_.amputate(s);
      busy_.erase(s);
    }
    if (pick(10) == 0) {
      const std::string s = some_skill();
      const bool off = pick(2) == 0;
      REQUIRE((off ? lib_.disable(s) : lib_.enable(s)).ok());
      ref_.set_disabled(s, off);
    }
    if (pick(10) == 0) {
      const std::string s = some_skill();
      const double w = std::stod(text(real(0, 2)));
      REQUIRE(lib_.set_skill_weight(s, w).ok());
      ref_.set_skill_weight(s, w);
    }
    if (pick(14) == 0) {
      const std::string p = prop(pick(props_));
      const double w = std::stod(text(real(0, 2)));
      if (lib_.set_sensor_weight(p, w).ok()) ref_.set_sensor_weight(p, w);
    }
    if (pick(14) == 0) {
      const PvPair g = pair();
      const double w = std::stod(text(real(0, 2)));
      if (lib_.set_goal_weight(g.proposition, g.value, w).ok())
        ref_.set_goal_weight(g.proposition, g.value, w);
    }
    if (pick(8) == 0) {
      const std::string from = some_skill(), to = some_skill();
      const double w = std::stod(text(real(0, 2)));
      REQUIRE(lib_.add_follower(from, to, w).ok());
      ref_.add_follower(from, to, w);
    }
    if (pick(25) == 0) set_param("phi", real(0, 40));
    if (pick(40) == 0) {
      const bool effects = pick(2) == 0;
      both([&](auto& n) { set_semantics(n, effects); });
    }
  }

  std::mt19937 rng_;
  int props_ = 0;
  std::vector<std::string> values_;
  Network lib_;
  ReferenceNetwork ref_;
  std::map<std::string, bool> sensed_;
  std::map<std::string, int> busy_;  // executing skills: steps until each completes
  int next_ = 0;
};

void agree_over_runs(bool effects) {
  int compared = 0, cut_runs = 0;
  const int runs = 300;
  for (unsigned seed = 1; seed <= runs; ++seed) {
    INFO("seed " << seed);
    bool cut = false;
    Run run(seed, effects);
    compared += run.go(60, &cut);
    cut_runs += cut;
  }
  // Close calls end a run early; most runs must still be compared in full.
  INFO(compared << " steps compared; " << cut_runs << " runs ended at a close call");
  CHECK(cut_runs < runs / 5);
  CHECK(compared > runs * 60 * 3 / 4);
}

}  // namespace

TEST_CASE("the library agrees with the naive reference: thesis semantics, random networks and events") {
  agree_over_runs(false);
}

TEST_CASE("the library agrees with the naive reference: effects semantics, random networks and events") {
  agree_over_runs(true);
}
