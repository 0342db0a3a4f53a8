// Invariants on seeded random networks, in both semantics.
#include <cmath>
#include <map>
#include <random>

#include <catch2/catch.hpp>

#include "random_net.hpp"

using asn::net::Network;
using asn::net::Semantics;

namespace {

bool rel_close(double a, double b, double tol) {
  return std::fabs(a - b) <= tol * std::max(1.0, std::max(std::fabs(a), std::fabs(b)));
}

// The same event script for every network of a comparison: sensor flips
// and completions chosen by a seeded generator, by name.
struct Script {
  std::mt19937 rng;
  explicit Script(unsigned seed) : rng(seed) {}
  void between_steps(Network& net, const RandomNet& r) {
    if (!r.sensors.empty() && rng() % 2) {
      const auto& s = r.sensors[rng() % r.sensors.size()];
      net.update_sensor(s.first, rng() % 2 ? "T" : "F");
    }
    for (const auto& k : net.skills())
      if (k.executing && rng() % 3 == 0) net.complete(k.name);
  }
};

std::vector<double> levels(const Network& net) {
  std::vector<double> v;
  for (const auto& s : net.skills()) v.push_back(s.activation);
  return v;
}

}  // namespace

TEST_CASE("random networks: decay keeps n*pi, nothing negative or NaN") {
  for (Semantics sem : {Semantics::thesis, Semantics::effects}) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
      INFO("seed " << seed << " semantics " << asn::net::to_string(sem));
      RandomNet r = random_net(seed, 30, 25);
      Network net;
      REQUIRE(net.set_semantics(sem).ok());
      register_all(net, r);
      Script script(seed * 31);
      int decays = 0;
      for (int t = 0; t < 150; ++t) {
        script.between_steps(net, r);
        auto res = net.step();
        double sum = 0;
        for (double a : levels(net)) {
          REQUIRE(std::isfinite(a));
          REQUIRE(a >= 0.0);
          sum += a;
        }
        if (res.decayed) {
          ++decays;
          CHECK(rel_close(sum, static_cast<double>(net.skill_count()) * net.params().pi, 1e-9));
        } else {
          CHECK(sum <= static_cast<double>(net.skill_count()) * net.params().pi);
        }
      }
      CHECK(decays > 0);  // the property was exercised
    }
  }
}

TEST_CASE("random networks: the order sensors and goals registered in changes nothing") {
  for (Semantics sem : {Semantics::thesis, Semantics::effects}) {
    for (unsigned seed = 1; seed <= 10; ++seed) {
      INFO("seed " << seed << " semantics " << asn::net::to_string(sem));
      RandomNet r = random_net(seed, 25, 20);
      RandomNet shuffled = r;
      std::mt19937 rng(seed);
      std::shuffle(shuffled.sensors.begin(), shuffled.sensors.end(), rng);
      std::reverse(shuffled.goals.begin(), shuffled.goals.end());
      REQUIRE(shuffled.sensors != r.sensors);
      Network a, b;
      REQUIRE(a.set_semantics(sem).ok());
      REQUIRE(b.set_semantics(sem).ok());
      register_all(a, r);
      register_all(b, shuffled);
      Script sa(seed), sb(seed);
      for (int t = 0; t < 100; ++t) {
        sa.between_steps(a, r);
        sb.between_steps(b, r);
        auto ra = a.step(), rb = b.step();
        REQUIRE(ra.selected == rb.selected);
        auto la = levels(a), lb = levels(b);
        for (std::size_t i = 0; i < la.size(); ++i) REQUIRE(rel_close(la[i], lb[i], 1e-9));
        REQUIRE(rel_close(ra.threshold, rb.threshold, 1e-9));
      }
    }
  }
}

TEST_CASE("random networks: a skill registered and amputated leaves no trace") {
  for (Semantics sem : {Semantics::thesis, Semantics::effects}) {
    for (unsigned seed = 1; seed <= 10; ++seed) {
      INFO("seed " << seed << " semantics " << asn::net::to_string(sem));
      RandomNet r = random_net(seed, 25, 20);
      RandomNet extra = random_net(seed + 1000, 3, 20);
      Network a, b;
      REQUIRE(a.set_semantics(sem).ok());
      REQUIRE(b.set_semantics(sem).ok());
      register_all(a, r);
      // b: the same, with three strangers registered among the skills (one
      // also a follower target) and amputated again before any step.
      register_state(b, r);
      for (std::size_t i = 0; i < r.skills.size(); ++i) {
        if (i % 10 == 3) {
          auto s = extra.skills[i / 10];
          s.name = "stranger-" + std::to_string(i);
          REQUIRE(b.register_skill(s).ok());
          REQUIRE(b.add_follower(r.skills[0].name, s.name).ok());
        }
        REQUIRE(b.register_skill(r.skills[i]).ok());
      }
      for (std::size_t i = 3; i < r.skills.size(); i += 10)
        REQUIRE(b.amputate("stranger-" + std::to_string(i)).ok());
      REQUIRE(a.skill_count() == b.skill_count());
      REQUIRE(b.skill(r.skills[0].name)->followers.empty());
      Script sa(seed), sb(seed);
      for (int t = 0; t < 100; ++t) {
        sa.between_steps(a, r);
        sb.between_steps(b, r);
        auto ra = a.step(), rb = b.step();
        REQUIRE(ra.selected == rb.selected);
        auto la = levels(a), lb = levels(b);
        for (std::size_t i = 0; i < la.size(); ++i) REQUIRE(rel_close(la[i], lb[i], 1e-9));
      }
      // Amputating the same skill mid-run in both keeps them equal.
      REQUIRE(a.amputate(r.skills[5].name).ok());
      REQUIRE(b.amputate(r.skills[5].name).ok());
      for (int t = 0; t < 30; ++t) {
        a.step();
        b.step();
        auto la = levels(a), lb = levels(b);
        for (std::size_t i = 0; i < la.size(); ++i) REQUIRE(rel_close(la[i], lb[i], 1e-9));
      }
    }
  }
}

TEST_CASE("random networks: heavy churn of strangers leaves the same network") {
  // Hundreds of skills come and go in random order between the real ones,
  // so every packed list is moved, holes are left and the stores compacted.
  for (Semantics sem : {Semantics::thesis, Semantics::effects}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      INFO("seed " << seed << " semantics " << asn::net::to_string(sem));
      RandomNet r = random_net(seed, 30, 12);
      RandomNet extra = random_net(seed + 2000, 400, 12);
      Network a, b;
      REQUIRE(a.set_semantics(sem).ok());
      REQUIRE(b.set_semantics(sem).ok());
      register_all(a, r);
      register_state(b, r);
      std::mt19937 rng(seed);
      std::vector<std::string> strangers;
      std::size_t next_extra = 0;
      auto churn = [&](int count) {
        for (int i = 0; i < count; ++i) {
          if (!strangers.empty() && rng() % 3 == 0) {
            const std::size_t k = rng() % strangers.size();
            REQUIRE(b.amputate(strangers[k]).ok());
            strangers[k] = strangers.back();
            strangers.pop_back();
          } else if (next_extra < extra.skills.size()) {
            auto s = extra.skills[next_extra++];
            s.name = "stranger-" + std::to_string(next_extra);
            REQUIRE(b.register_skill(s).ok());
            strangers.push_back(s.name);
          }
        }
      };
      for (const auto& s : r.skills) {
        churn(12);
        REQUIRE(b.register_skill(s).ok());
      }
      churn(100);
      for (const auto& name : strangers) REQUIRE(b.amputate(name).ok());
      // Every list on every proposition holds the same entries in the same
      // (registration) order; propositions may be interned in another order.
      for (int p = 0; p < 12; ++p) {
        const std::string prop = "p" + std::to_string(p);
        REQUIRE(a.describe_sensor(prop) == b.describe_sensor(prop));
      }
      for (const auto& s : r.skills) REQUIRE(a.describe_agent(s.name).value == b.describe_agent(s.name).value);
      Script sa(seed), sb(seed);
      for (int t = 0; t < 60; ++t) {
        sa.between_steps(a, r);
        sb.between_steps(b, r);
        auto ra = a.step(), rb = b.step();
        REQUIRE(ra.selected == rb.selected);
        auto la = levels(a), lb = levels(b);
        for (std::size_t i = 0; i < la.size(); ++i) REQUIRE(rel_close(la[i], lb[i], 1e-9));
      }
    }
  }
}

TEST_CASE("random networks: sensor changes leave every entry's truth as a fresh network's") {
  for (Semantics sem : {Semantics::thesis, Semantics::effects}) {
    for (unsigned seed = 1; seed <= 8; ++seed) {
      INFO("seed " << seed << " semantics " << asn::net::to_string(sem));
      RandomNet r = random_net(seed, 40, 20);
      Network a;
      REQUIRE(a.set_semantics(sem).ok());
      register_all(a, r);
      // Many changes on a: new values, amputated sensors, sensors registered
      // again, some with values no entry has.
      std::mt19937 rng(seed);
      std::map<std::string, std::string> now(r.sensors.begin(), r.sensors.end());
      const char* vals[] = {"T", "F", "maybe"};
      for (int i = 0; i < 300; ++i) {
        const std::string p = "p" + std::to_string(rng() % 20);
        const std::string v = vals[rng() % 3];
        switch (rng() % 4) {
          case 0:
            if (now.count(p)) REQUIRE(a.amputate_sensor(p).ok());
            now.erase(p);
            break;
          case 1:
            REQUIRE(a.register_sensor(p, v).ok());
            now[p] = v;
            break;
          default:
            if (now.count(p)) {
              REQUIRE(a.update_sensor(p, v).ok());
              now[p] = v;
            }
        }
      }
      // b: the same skills, the final sensor values registered once.
      Network b;
      REQUIRE(b.set_semantics(sem).ok());
      for (const auto& [p, v] : r.goals) b.register_goal(p, v);
      for (const auto& s : r.skills) REQUIRE(b.register_skill(s).ok());
      for (const auto& [p, v] : now) REQUIRE(b.register_sensor(p, v).ok());
      for (int t = 0; t < 10; ++t) {
        auto ra = a.step(), rb = b.step();
        REQUIRE(ra.selected == rb.selected);
        auto ia = a.skills(), ib = b.skills();
        REQUIRE(ia.size() == ib.size());
        for (std::size_t i = 0; i < ia.size(); ++i) {
          INFO("skill " << ia[i].name);
          REQUIRE(rel_close(ia[i].activation, ib[i].activation, 1e-9));
          REQUIRE(ia[i].executable == ib[i].executable);
        }
      }
    }
  }
}

TEST_CASE("random networks: the state input kept between steps is worked out anew's, to the bit") {
  // a keeps each skill's state input between steps and works it out again
  // only for the skills whose conditions a sensor event touched; b is made
  // to work out every skill's at every step (a sensor weight set again to
  // what it was). Between steps: sensor events, completions, and now and
  // then an amputation or a registration, which move skills to other slots.
  for (unsigned seed = 1; seed <= 8; ++seed) {
    INFO("seed " << seed);
    RandomNet r = random_net(seed, 40, 20);
    RandomNet extra = random_net(seed + 3000, 10, 20);
    REQUIRE(!r.sensors.empty());
    const std::string anchor = r.sensors[0].first;
    Network a, b;
    register_all(a, r);
    register_all(b, r);
    Script sa(seed), sb(seed);
    std::mt19937 rng(seed);
    std::size_t next_extra = 0;
    for (int t = 0; t < 150; ++t) {
      for (int i = 0; i < 3; ++i) {
        sa.between_steps(a, r);
        sb.between_steps(b, r);
      }
      if (t % 20 == 7) {
        const std::string gone = r.skills[rng() % r.skills.size()].name;
        REQUIRE(a.amputate(gone).ok() == b.amputate(gone).ok());
      }
      if (t % 20 == 13 && next_extra < extra.skills.size()) {
        auto s = extra.skills[next_extra++];
        s.name = "late-" + s.name;
        REQUIRE(a.register_skill(s).ok());
        REQUIRE(b.register_skill(s).ok());
      }
      REQUIRE(b.set_sensor_weight(anchor, 1.0).ok());
      auto ra = a.step(), rb = b.step();
      REQUIRE(ra.selected == rb.selected);
      REQUIRE(levels(a) == levels(b));
    }
  }
}

TEST_CASE("random networks: the step shared by threads gives one thread's numbers, to the bit") {
  struct Quiet : asn::net::Observer {
    bool wants_flows() const override { return false; }
    void on_step_end(const Network&, const asn::net::StepReport& r) override {
      before.assign(r.before.begin(), r.before.end());
    }
    std::vector<asn::net::SkillLevel> before;
  };
  struct Listener : asn::net::Observer {
    void on_flow(const Network&, const asn::net::Flow&) override { ++flows; }
    std::uint64_t flows = 0;
  };
  for (unsigned seed = 1; seed <= 3; ++seed) {
    INFO("seed " << seed);
    // Big enough for the step to be shared (2,048 skills or more).
    RandomNet r = random_net(seed, 2600, 900);
    Network one, two, three, heard;
    REQUIRE(two.set_threads(2).ok());
    REQUIRE(three.set_threads(3).ok());
    REQUIRE(heard.set_threads(2).ok());
    CHECK_FALSE(one.set_threads(0).ok());
    CHECK_FALSE(one.set_threads(65).ok());
    CHECK(two.threads() == 2);
    Quiet quiet;  // wants no flows, so `three` still shares its step
    three.add_observer(&quiet);
    Listener listener;  // wants every flow: `heard` steps on one thread
    heard.add_observer(&listener);
    Network* nets[] = {&one, &two, &three, &heard};
    for (Network* n : nets) register_all(*n, r);
    Script s1(seed), s2(seed), s3(seed), s4(seed);
    Script* scripts[] = {&s1, &s2, &s3, &s4};
    for (int t = 0; t < 40; ++t) {
      for (int i = 0; i < 4; ++i) scripts[i]->between_steps(*nets[i], r);
      if (t == 20)  // lanes resized: one skill fewer, then a new one
        for (Network* n : nets) {
          REQUIRE(n->amputate(r.skills[7].name).ok());
          auto extra = r.skills[11];
          extra.name = "extra";
          REQUIRE(n->register_skill(extra).ok());
        }
      auto r1 = one.step();
      for (Network* n : {&two, &three, &heard}) {
        auto rn = n->step();
        REQUIRE(rn.selected == r1.selected);
        REQUIRE(rn.threshold == r1.threshold);
        // (A listened-to step also walks the pairs of skills with nothing
        // to send, for the log, and counts them.)
        if (n != &heard) CHECK(n->last_step_link_visits() == one.last_step_link_visits());
      }
      // The same sums in the same order: equal, not merely close.
      auto l1 = levels(one), l2 = levels(two), l3 = levels(three), l4 = levels(heard);
      REQUIRE(l1 == l2);
      REQUIRE(l1 == l3);
      REQUIRE(l1 == l4);
      REQUIRE(quiet.before.size() == l1.size());
    }
    CHECK(listener.flows > 0);
  }
}

TEST_CASE("random networks: flows over every observer's limit are counted, not reported, exactly") {
  // Hears every flow, and what the step said it had.
  struct Counter : asn::net::Observer {
    explicit Counter(std::uint64_t limit) : limit(limit) {}
    std::uint64_t flow_limit() const override { return limit; }
    void on_step_begin(const Network&, std::uint64_t) override { heard = 0; }
    void on_flow(const Network&, const asn::net::Flow&) override { ++heard; }
    void on_step_end(const Network&, const asn::net::StepReport& r) override { had = r.flows; }
    std::uint64_t limit, heard = 0, had = 0;
  };
  for (Semantics sem : {Semantics::thesis, Semantics::effects}) {
    for (int size : {40, 400, 2600}) {
      INFO((sem == Semantics::thesis ? "thesis" : "effects") << ", " << size << " skills");
      RandomNet r = random_net(static_cast<unsigned>(size), size, size / 2);
      Network all, capped, mid;
      Counter every(0), one(1), some(0);
      all.add_observer(&every);
      capped.add_observer(&one);
      mid.add_observer(&some);
      Network* nets[] = {&all, &capped, &mid};
      for (Network* n : nets) {
        REQUIRE(n->set_semantics(sem).ok());
        REQUIRE(n->set_threads(2).ok());
        register_all(*n, r);
        // Followers (every skill leads the next, so whichever runs sends to
        // one), a silent skill (weight 0: it sends nothing, yet its pairs
        // are logged) and a weighted sensor, so every kind of flow occurs.
        for (std::size_t i = 0; i < r.skills.size(); ++i)
          REQUIRE(n->add_follower(r.skills[i].name, r.skills[(i + 1) % r.skills.size()].name, 0.5)
                      .ok());
        REQUIRE(n->add_follower(r.skills[2].name, r.skills[2].name, 1).ok());
        REQUIRE(n->set_skill_weight(r.skills[3].name, 0).ok());
        REQUIRE(n->set_sensor_weight(r.sensors[0].first, 2).ok());
      }
      Script s1(7), s2(7), s3(7);
      Script* scripts[] = {&s1, &s2, &s3};
      bool counted = false, listed = false;
      for (int t = 0; t < 30; ++t) {
        for (int i = 0; i < 3; ++i) scripts[i]->between_steps(*nets[i], r);
        // `mid` lists a step's flows when there are at most as many as the
        // last step had: some steps are listed, some counted.
        some.limit = every.had;
        auto ra = all.step();
        auto rc = capped.step();
        auto rm = mid.step();
        REQUIRE(every.heard == every.had);
        REQUIRE(one.had == every.had);
        REQUIRE(some.had == every.had);
        if (sem == Semantics::effects || every.had <= 1) {
          CHECK(one.heard == every.had);  // the effects step always reports
        } else {
          CHECK(one.heard == 0);
          counted = true;
        }
        if (sem == Semantics::thesis && some.limit != 0 && every.had <= some.limit) listed = true;
        CHECK(some.heard == (sem == Semantics::effects || some.limit == 0 || every.had <= some.limit
                                 ? every.had
                                 : 0));
        REQUIRE(rc.selected == ra.selected);
        REQUIRE(rm.selected == ra.selected);
        REQUIRE(levels(capped) == levels(all));
        REQUIRE(levels(mid) == levels(all));
      }
      CHECK(every.had > 0);
      if (sem == Semantics::thesis) {
        CHECK(counted);
        CHECK(listed);
      }
    }
  }
}
