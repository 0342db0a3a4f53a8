// Network::replay: a fresh network built from nothing but the replayed
// events holds the same network, and steps to the same numbers.
#include <catch2/catch.hpp>

#include "asn/network/network.hpp"

using asn::net::Network;

namespace {

// Builds `to` from the events a replay tells.
struct Rebuild : asn::net::Observer {
  explicit Rebuild(Network& n) : to(n) {}
  Network& to;
  std::vector<std::string> order;  // the kinds of event heard, in order
  void ok(const asn::net::Status& s) { CHECK(s.error == ""); }
  void on_param(const Network&, std::string_view name, std::string_view value) override {
    order.push_back("param");
    ok(to.set(name, value));
  }
  void on_register_sensor(const Network&, std::string_view p, std::string_view v) override {
    order.push_back("sensor");
    ok(to.register_sensor(p, v));
  }
  void on_register_goal(const Network&, std::string_view p, std::string_view v) override {
    order.push_back("goal");
    ok(to.register_goal(p, v));
  }
  void on_register_skill(const Network& net, std::string_view name) override {
    order.push_back("skill");
    auto s = net.skill(name);
    REQUIRE(s);
    ok(to.register_skill({s->name, s->condition, s->add, s->del, s->max_invocations}));
  }
  void on_disabled(const Network&, std::string_view name) override {
    order.push_back("disabled");
    ok(to.disable(name));
  }
  void on_follower(const Network&, std::string_view from, std::string_view t, double w) override {
    order.push_back("follower");
    ok(to.add_follower(from, t, w));
  }
  void on_weight(const Network&, std::string_view kind, std::string_view name, double w) override {
    order.push_back("weight");
    std::string n(name);
    if (kind == "sensor") ok(to.set_sensor_weight(n, w));
    if (kind == "skill") ok(to.set_skill_weight(n, w));
    if (kind == "goal") ok(to.set_goal_weight(n.substr(0, n.find(' ')), n.substr(n.find(' ') + 1), w));
  }
};

// A network with something of every kind, some of it changed after it was made.
void build(Network& net) {
  REQUIRE(net.set("gamma", "55").ok());
  REQUIRE(net.set("semantics", "effects").ok());
  REQUIRE(net.set("max-invocations", "2").ok());
  for (const char* p : {"a", "b", "c", "gone"}) REQUIRE(net.register_sensor(p, "F").ok());
  REQUIRE(net.update_sensor("a", "T").ok());
  REQUIRE(net.register_goal("c", "T").ok());
  REQUIRE(net.register_goal("b", "T").ok());
  REQUIRE(net.register_skill({"x", {{"a", "T"}}, {{"b", "T"}}, {{"a", "T"}}, {}}).ok());
  REQUIRE(net.register_skill({"y", {{"b", "T"}}, {{"c", "T"}}, {}, 5}).ok());
  REQUIRE(net.register_skill({"z", {{"a", "T"}}, {{"c", "T"}}, {{"b", "T"}}, {}}).ok());
  REQUIRE(net.register_skill({"old", {{"gone", "T"}}, {{"c", "T"}}, {}, {}}).ok());
  REQUIRE(net.add_follower("y", "x", 0.5).ok());  // named before x is known to a replay in order
  REQUIRE(net.add_follower("x", "z").ok());
  REQUIRE(net.set_sensor_weight("a", 1.5).ok());
  REQUIRE(net.set_goal_weight("c", "T", 0.25).ok());
  REQUIRE(net.set_skill_weight("z", 3).ok());
  REQUIRE(net.disable("z").ok());
  REQUIRE(net.amputate("old").ok());
  REQUIRE(net.remove_goal("b", "T").ok());
}

}  // namespace

TEST_CASE("replay: a network rebuilt from the replayed events is the same network and steps the same") {
  Network net, copy;
  build(net);
  Rebuild r(copy);
  net.replay(r);
  CHECK(copy.describe() == net.describe());
  // Parameters first, followers last (once every skill they name exists).
  REQUIRE_FALSE(r.order.empty());
  CHECK(r.order.front() == "param");
  CHECK(r.order.back() == "follower");
  for (int i = 0; i < 30; ++i) {
    if (i == 10) {
      REQUIRE(net.enable("z").ok());
      REQUIRE(copy.enable("z").ok());
    }
    auto a = net.step(), b = copy.step();
    CHECK(a.selected == b.selected);
    CHECK(a.threshold == b.threshold);
    if (!a.selected.empty()) {
      REQUIRE(net.complete(a.selected).ok());
      REQUIRE(copy.complete(b.selected).ok());
    }
    for (const auto& s : net.skills()) CHECK(copy.activation(s.name) == s.activation);
  }
}

TEST_CASE("replay in the middle of a run tells the structure as it is now, not its history") {
  Network net, copy;
  build(net);
  for (int i = 0; i < 5; ++i) net.step();
  REQUIRE(net.update_sensor("b", "T").ok());
  Rebuild r(copy);
  net.replay(r);
  CHECK(copy.sensor_value("b") == "T");
  CHECK(copy.sensors().size() == net.sensors().size());
  CHECK(copy.goals().size() == 1);
  CHECK_FALSE(copy.has_skill("old"));
  auto z = copy.skill("z");
  REQUIRE(z);
  CHECK(z->disabled);
  CHECK(z->weight == 3);
  CHECK(copy.skill("y")->max_invocations == 5);
  CHECK(copy.skill("x")->max_invocations == 2);
  CHECK(copy.get("gamma").value == "55");
  CHECK(copy.get("semantics").value == "effects");
  // Activations and the threshold are state the next step reports, not events.
  CHECK(copy.activation("x") == 0.0);
}
