// `effects` semantics: deletions as effects, many-valued propositions, and
// the sprayer/sander robot of scenarios.md in a closed loop with a world.
#include <map>
#include <random>

#include "thesis_logs.hpp"

using asn::net::FlowKind;
using asn::net::Network;
using asn::net::Semantics;

namespace {

struct Flows : asn::net::Observer {
  std::vector<std::tuple<FlowKind, std::string, std::string, double>> all;
  void on_flow(const Network&, const asn::net::Flow& f) override {
    all.emplace_back(f.kind, std::string(f.from), std::string(f.to), f.amount);
  }
  bool has(FlowKind k, const std::string& from, const std::string& to) const {
    for (auto& [kk, f, t, a] : all)
      if (kk == k && f == from && t == to && a > 0) return true;
    return false;
  }
};

// A world that carries out each selected skill 2..8 steps later: it sets
// every effect's proposition to the effect's value, then reports completion.
struct World {
  struct Job {
    std::uint64_t due;
    std::string skill;
  };
  std::vector<Job> jobs;
  std::mt19937 rng;
  int lo, hi;
  World(unsigned seed, int lo_, int hi_) : rng(seed), lo(lo_), hi(hi_) {}

  void selected(const Network& net, const std::string& s) {
    std::uniform_int_distribution<int> d(lo, hi);
    jobs.push_back({net.steps() + static_cast<std::uint64_t>(d(rng)), s});
  }
  void tick(Network& net) {
    for (auto it = jobs.begin(); it != jobs.end();) {
      if (it->due > net.steps()) {
        ++it;
        continue;
      }
      auto sk = net.skill(it->skill);
      REQUIRE(sk);
      for (const auto* l : {&sk->add, &sk->del})
        for (const auto& pv : *l) REQUIRE(net.update_sensor(pv.proposition, pv.value).ok());
      REQUIRE(net.complete(it->skill).ok());
      it = jobs.erase(it);
    }
  }
};

void build_robot(Network& net) {
  REQUIRE(net.set_semantics(Semantics::effects).ok());
  for (auto [p, v] : std::vector<std::pair<const char*, const char*>>{
           {"sprayer-somewhere", "T"}, {"sprayer-in-hand", "F"}, {"sander-somewhere", "T"},
           {"sander-in-hand", "F"},    {"board-somewhere", "T"}, {"board-in-hand", "F"},
           {"hand-is-empty", "T"},     {"operational", "T"},     {"self-painted", "F"},
           {"board-sanded", "F"},      {"board-in-vise", "F"}})
    REQUIRE(net.register_sensor(p, v).ok());
  REQUIRE(net.register_goal("board-sanded", "T").ok());
  REQUIRE(net.register_goal("self-painted", "T").ok());
  using L = asn::net::PvList;
  auto sk = [&](const char* n, L c, L a, L d) { REQUIRE(net.register_skill({n, c, a, d, {}}).ok()); };
  sk("pick-up-sprayer", {{"sprayer-somewhere", "T"}, {"hand-is-empty", "T"}}, {{"sprayer-in-hand", "T"}},
     {{"sprayer-somewhere", "F"}, {"hand-is-empty", "F"}});
  sk("pick-up-sander", {{"sander-somewhere", "T"}, {"hand-is-empty", "T"}}, {{"sander-in-hand", "T"}},
     {{"sander-somewhere", "F"}, {"hand-is-empty", "F"}});
  sk("pick-up-board", {{"board-somewhere", "T"}, {"hand-is-empty", "T"}}, {{"board-in-hand", "T"}},
     {{"board-somewhere", "F"}, {"hand-is-empty", "F"}});
  sk("put-down-sprayer", {{"sprayer-in-hand", "T"}}, {{"sprayer-somewhere", "T"}, {"hand-is-empty", "T"}},
     {{"sprayer-in-hand", "F"}});
  sk("put-down-sander", {{"sander-in-hand", "T"}}, {{"sander-somewhere", "T"}, {"hand-is-empty", "T"}},
     {{"sander-in-hand", "F"}});
  sk("put-down-board", {{"board-in-hand", "T"}}, {{"board-somewhere", "T"}, {"hand-is-empty", "T"}},
     {{"board-in-hand", "F"}});
  sk("sand-board-in-hand", {{"operational", "T"}, {"board-in-hand", "T"}, {"sander-in-hand", "T"}},
     {{"board-sanded", "T"}}, {});
  sk("sand-board-in-vise", {{"operational", "T"}, {"board-in-vise", "T"}, {"sander-in-hand", "T"}},
     {{"board-sanded", "T"}}, {});
  sk("spray-paint-self", {{"operational", "T"}, {"sprayer-in-hand", "T"}}, {{"self-painted", "T"}},
     {{"operational", "F"}});
  sk("place-board-in-vise", {{"board-in-hand", "T"}}, {{"hand-is-empty", "T"}, {"board-in-vise", "T"}},
     {{"board-in-hand", "F"}});
}

}  // namespace

TEST_CASE("effects: Take 2's window goal feeds close-window, under thesis it does not") {
  const auto& ex = thesis::logs().at("examples").at("dude-take2");
  for (Semantics s : {Semantics::thesis, Semantics::effects}) {
    Network net;
    thesis::build(net, ex);
    REQUIRE(net.set_semantics(s).ok());
    Flows flows;
    net.add_observer(&flows);
    net.step();
    bool fed = flows.has(FlowKind::goal, "window-is-open", "close-window");
    CHECK(fed == (s == Semantics::effects));
    // open-door is fed by its goal in both.
    CHECK(flows.has(FlowKind::goal, "door-is-open", "open-door"));
  }
}

TEST_CASE("effects: a three-valued proposition drives the dude to the window") {
  Network net;
  REQUIRE(net.set_semantics(Semantics::effects).ok());
  REQUIRE(net.register_sensor("dude-is-at", "chair").ok());
  REQUIRE(net.register_goal("dude-is-at", "window").ok());
  REQUIRE(net.register_skill({"walk-chair-to-door", {{"dude-is-at", "chair"}}, {{"dude-is-at", "door"}}, {}, {}}).ok());
  REQUIRE(net.register_skill({"walk-door-to-window", {{"dude-is-at", "door"}}, {{"dude-is-at", "window"}}, {}, {}}).ok());
  REQUIRE(net.register_skill({"walk-door-to-chair", {{"dude-is-at", "door"}}, {{"dude-is-at", "chair"}}, {}, {}}).ok());
  REQUIRE(net.register_skill({"walk-window-to-door", {{"dude-is-at", "window"}}, {{"dude-is-at", "door"}}, {}, {}}).ok());
  World world(7, 2, 4);
  std::vector<std::string> chosen;
  for (int t = 0; t < 300 && !net.all_goals_achieved(); ++t) {
    world.tick(net);
    if (net.all_goals_achieved()) break;
    auto r = net.step();
    if (!r.selected.empty()) {
      chosen.push_back(r.selected);
      world.selected(net, r.selected);
    }
  }
  CHECK(net.all_goals_achieved());
  REQUIRE(chosen.size() >= 2);
  CHECK(chosen[0] == "walk-chair-to-door");
  CHECK(chosen.back() == "walk-door-to-window");
  for (const auto& c : chosen) CHECK(c != "walk-window-to-door");
  // Once there, the goal is protected: walking away loses activation.
  Flows flows;
  net.add_observer(&flows);
  net.step();
  CHECK(flows.has(FlowKind::protected_goal, "dude-is-at", "walk-window-to-door"));
}

TEST_CASE("effects: the sprayer/sander robot sands, then paints") {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
    INFO("world seed " << seed);
    Network net;
    build_robot(net);
    World world(seed, 2, 8);
    std::uint64_t sanded_at = 0, painted_at = 0;
    for (int t = 0; t < 2000 && !(sanded_at && painted_at); ++t) {
      world.tick(net);
      if (!sanded_at && net.goal_achieved("board-sanded", "T")) sanded_at = net.steps() + 1;
      if (!painted_at && net.goal_achieved("self-painted", "T")) painted_at = net.steps() + 1;
      if (sanded_at && painted_at) break;
      auto r = net.step();
      if (!r.selected.empty()) world.selected(net, r.selected);
    }
    CHECK(sanded_at > 0);
    CHECK(painted_at > 0);
    CHECK(sanded_at < painted_at);
  }
}
