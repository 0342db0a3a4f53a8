// Parameters, refused events, followers, weights and the completion
// formula, each on a small hand-computed case.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "asn/network/network.hpp"

using asn::net::Network;

namespace {

struct Last : asn::net::Observer {
  std::vector<std::pair<std::string, double>> before;
  std::vector<int> curs;
  void on_step_end(const Network&, const asn::net::StepReport& r) override {
    before.clear();
    for (auto& l : r.before) before.emplace_back(std::string(l.name), l.activation);
  }
  void on_completed(const Network&, std::string_view, double, double, int cur, int, int, int) override {
    curs.push_back(cur);
  }
  double of(const std::string& n) const {
    for (auto& [k, v] : before)
      if (k == n) return v;
    FAIL("no skill " << n);
    return 0;
  }
};

}  // namespace

TEST_CASE("disabling a disabled skill, or enabling an enabled one, changes and tells nothing") {
  struct Switches : asn::net::Observer {
    std::vector<std::string> told;
    void on_disabled(const Network&, std::string_view n) override { told.push_back("off " + std::string(n)); }
    void on_enabled(const Network&, std::string_view n) override { told.push_back("on " + std::string(n)); }
  } seen;
  Network net;
  net.add_observer(&seen);
  REQUIRE(net.register_skill({"a", {}, {{"q", "T"}}, {}, {}}).ok());
  REQUIRE(net.enable("a").ok());
  REQUIRE(net.disable("a").ok());
  REQUIRE(net.disable("a").ok());
  CHECK(net.skill("a")->disabled);
  REQUIRE(net.enable("a").ok());
  REQUIRE(net.enable("a").ok());
  CHECK_FALSE(net.skill("a")->disabled);
  CHECK(seen.told == std::vector<std::string>{"off a", "on a"});
}

TEST_CASE("parameters: set and get by name, with validation") {
  Network net;
  CHECK(net.get("gamma").value == "70");
  CHECK(net.get("theta-decay").value == "0.9");
  CHECK(net.get("semantics").value == "thesis");
  CHECK(net.set("gamma", "65.5").ok());
  CHECK(net.get("gamma").value == "65.5");
  CHECK(net.params().gamma == 65.5);
  for (const char* bad : {"0", "-1", "nan", "inf", "-inf", "abc", "", "70x", "1e999"})
    CHECK_FALSE(net.set("gamma", bad).ok());
  CHECK(net.params().gamma == 65.5);
  CHECK(net.set("phi", "0").ok());
  CHECK_FALSE(net.set("phi", "-0.5").ok());
  CHECK(net.set("delta", "0").ok());
  CHECK_FALSE(net.set("pi", "0").ok());
  CHECK(net.set("theta-decay", "1").ok());
  CHECK_FALSE(net.set("theta-decay", "0").ok());
  CHECK_FALSE(net.set("theta-decay", "1.01").ok());
  CHECK(net.set("theta", "30").ok());
  CHECK(net.threshold() == 30);  // the current threshold too
  CHECK(net.get("threshold").value == "30");
  CHECK_FALSE(net.set("threshold", "10").ok());
  CHECK(net.set("semantics", "effects").ok());
  CHECK(net.params().semantics == asn::net::Semantics::effects);
  auto bad = net.set("semantics", "maes");
  CHECK(bad.error.find("maes") != std::string::npos);
  auto unknown = net.set("gama", "1");
  CHECK(unknown.error.find("gama") != std::string::npos);
  CHECK_FALSE(net.get("gama").ok());
  CHECK(net.set("max-invocations", "2").ok());
  CHECK_FALSE(net.set("max-invocations", "2.5").ok());
  CHECK_FALSE(net.set("max-invocations", "0").ok());
  REQUIRE(net.register_skill({"a", {}, {{"q", "T"}}, {}, {}}).ok());
  CHECK(net.skill("a")->max_invocations == 2);
  // The default takes every count a skill's own -max-invocations takes, and says where it stops.
  CHECK(net.set("max-invocations", "2147483647").ok());
  REQUIRE(net.register_skill({"b", {}, {{"q", "T"}}, {}, {}}).ok());
  CHECK(net.skill("b")->max_invocations == 2147483647);
  auto big = net.set("max-invocations", "2147483648");
  CHECK(big.error.find("at most 2147483647") != std::string::npos);
  asn::net::Params p;
  p.theta_decay = 2;
  CHECK_FALSE(net.set_params(p).ok());
}

TEST_CASE("a gamma small enough to overflow phi/gamma is refused, the smallest taken stays finite") {
  // gamma divides phi and delta (forward and conflicter flows). With phi 1e15 and gamma 1e-300
  // a skill's forward flow was 1e15 * 1e15 / 1e-300: infinite, and the decay after it NaN.
  Network net;
  REQUIRE(net.register_sensor("p", "T").ok());
  REQUIRE(net.register_goal("q", "T").ok());
  REQUIRE(net.register_skill({"a", {{"p", "T"}}, {{"q", "T"}}, {}, {}}).ok());
  REQUIRE(net.register_skill({"b", {{"q", "T"}}, {{"r", "T"}}, {{"p", "F"}}, {}}).ok());
  REQUIRE(net.register_skill({"c", {{"p", "T"}}, {}, {{"q", "F"}}, {}}).ok());
  REQUIRE(net.add_follower("a", "b", 1e15).ok());
  REQUIRE(net.set_skill_weight("a", 1e15).ok());
  REQUIRE(net.set("phi", "1e15").ok());
  REQUIRE(net.set("delta", "1e15").ok());
  REQUIRE(net.set("pi", "1e15").ok());
  auto tiny = net.set("gamma", "1e-300");
  CHECK(tiny.error.find("gamma must be at least 1e-15, not 1e-300") != std::string::npos);
  CHECK_FALSE(net.set("gamma", "9.9e-16").ok());
  CHECK(net.params().gamma == 70);
  REQUIRE(net.set("gamma", "1e-15").ok());
  for (int t = 0; t < 6; ++t) {
    net.step();
    for (const auto& s : net.skills()) {
      INFO("step " << t + 1 << " skill " << s.name);
      CHECK(std::isfinite(s.activation));
      CHECK(s.activation >= 0);
    }
  }
  CHECK(net.skill("a")->executing);  // a was selected, so its follower link carried flow
}

TEST_CASE("a refused parameter is told the range it missed, and a number too small to hold is not called infinite") {
  Network net;
  // theta-decay past 1e15 was told "must be at most 1e15", which 1e15 itself is not in (0, 1].
  CHECK(net.set("theta-decay", "1e16").error == "theta-decay must be in (0, 1], not 1e+16");
  CHECK(net.set("theta-decay", "1e15").error == "theta-decay must be in (0, 1], not 1e+15");
  CHECK(net.set("gamma", "1e16").error == "gamma must be at most 1e15, not 1e+16");
  // 1e-400 is not 0, nor is it infinite, as 1e400 is.
  for (const char* tiny : {"1e-400", "-1e-400", "+0.0000001e-320", "100e-402"}) {
    INFO(tiny);
    CHECK(net.set("phi", tiny).error == "phi: \"" + std::string(tiny) +
                                            "\" is too small to hold: the least number above 0 is 5e-324 (write 0 for 0)");
  }
  CHECK(net.set("phi", "1e400").error == "phi: \"1e400\" is not a finite number");
  CHECK(net.set("phi", "-1e400").error == "phi: \"-1e400\" is not a finite number");
  CHECK(net.set("phi", "+-1e-400").error == "phi: \"+-1e-400\" is not a finite number");
  CHECK(net.set("phi", "5e-324").ok());
  CHECK(net.get("phi").value == "5e-324");
  CHECK(net.get("theta-decay").value == "0.9");
}

TEST_CASE("refused events change nothing and say why") {
  Network net;
  REQUIRE(net.register_sensor("p", "T").ok());
  REQUIRE(net.register_skill({"a", {{"p", "T"}}, {{"q", "T"}}, {}, {}}).ok());
  auto s = net.update_sensor("nobody", "T");
  CHECK(s.error.find("nobody") != std::string::npos);
  CHECK(net.complete("ghost").error.find("ghost") != std::string::npos);
  CHECK(net.complete("a").error.find("not executing") != std::string::npos);
  CHECK(net.register_skill({"a", {}, {}, {}, {}}).error.find("already") != std::string::npos);
  CHECK_FALSE(net.register_skill({"", {}, {}, {}, {}}).ok());
  CHECK_FALSE(net.register_skill({"b", {{"", "T"}}, {}, {}, {}}).ok());
  CHECK_FALSE(net.register_skill({"b", {{"p", ""}}, {}, {}, {}}).ok());
  CHECK_FALSE(net.register_skill({"b", {}, {}, {}, 0}).ok());
  CHECK_FALSE(net.amputate("ghost").ok());
  CHECK_FALSE(net.disable("ghost").ok());
  CHECK_FALSE(net.add_follower("a", "ghost").ok());
  CHECK_FALSE(net.add_follower("a", "a", -1).ok());
  CHECK_FALSE(net.set_skill_weight("a", std::nan("")).ok());
  CHECK_FALSE(net.set_sensor_weight("nobody", 1).ok());
  CHECK_FALSE(net.set_goal_weight("p", "T", 1).ok());
  CHECK_FALSE(net.register_sensor("", "T").ok());
  CHECK_FALSE(net.amputate_sensor("nobody").ok());
  CHECK_FALSE(net.remove_goal("p", "T").ok());
  CHECK(net.skill_count() == 1);
  CHECK(net.sensor_value("p") == std::string("T"));
  // An executing skill amputated at once; its completion is then refused.
  REQUIRE(net.set("theta", "1").ok());
  REQUIRE(net.step().selected == "a");
  REQUIRE(net.skill("a")->executing);
  REQUIRE(net.amputate("a").ok());
  CHECK(net.skill_count() == 0);
  CHECK_FALSE(net.complete("a").ok());
  // A repeated entry in one list counts once; a second goal pv is one goal.
  REQUIRE(net.register_skill({"c", {{"p", "T"}, {"p", "T"}}, {}, {}, {}}).ok());
  CHECK(net.skill("c")->condition.size() == 1);
  REQUIRE(net.register_goal("q", "T").ok());
  REQUIRE(net.register_goal("q", "T").ok());
  CHECK(net.goals().size() == 1);
  REQUIRE(net.register_sensor("p", "F").ok());  // registered again: new value
  CHECK(net.sensors().size() == 1);
  CHECK(net.sensor_value("p") == std::string("F"));
}

TEST_CASE("followers: a_x * w * phi/gamma / F_x while x executes") {
  Network net;
  Last last;
  net.add_observer(&last);
  REQUIRE(net.set("theta", "10").ok());
  REQUIRE(net.register_sensor("p", "T").ok());
  REQUIRE(net.register_skill({"a", {{"p", "T"}}, {{"q", "T"}}, {}, {}}).ok());
  REQUIRE(net.register_skill({"b", {{"z", "T"}}, {{"w", "T"}}, {}, {}}).ok());
  REQUIRE(net.register_skill({"c", {{"y", "T"}}, {{"v", "T"}}, {}, {}}).ok());
  REQUIRE(net.add_follower("a", "b", 0.25).ok());
  REQUIRE(net.add_follower("a", "b", 0.5).ok());  // again: sets the weight
  REQUIRE(net.add_follower("a", "c").ok());
  // Step 1: a gets phi = 20 and is selected; not yet executing, no follower flow.
  auto r1 = net.step();
  REQUIRE(r1.selected == "a");
  CHECK(last.of("b") == 0.0);
  // Step 2: a executing with a(t-1) = 20, two followers.
  net.step();
  CHECK(last.of("a") == Approx(40.0));
  CHECK(last.of("b") == Approx(20.0 * 0.5 * 20.0 / 70.0 / 2.0));
  CHECK(last.of("c") == Approx(20.0 * 1.0 * 20.0 / 70.0 / 2.0));
  CHECK(net.skill("a")->followers.size() == 2);
  REQUIRE(net.amputate("b").ok());
  CHECK(net.skill("a")->followers.size() == 1);
}

TEST_CASE("weights multiply what an agent sends, inside the clamps") {
  Network net;
  Last last;
  net.add_observer(&last);
  REQUIRE(net.register_sensor("p", "T").ok());
  REQUIRE(net.register_sensor("g", "F").ok());
  REQUIRE(net.register_goal("g", "T").ok());
  REQUIRE(net.register_skill({"a", {{"p", "T"}}, {{"g", "T"}}, {}, {}}).ok());
  REQUIRE(net.set_sensor_weight("p", 2).ok());
  REQUIRE(net.set_goal_weight("g", "T", 0.5).ok());
  net.step();
  // state 2 * 20/1/1 + goal 0.5 * 70/1/1
  CHECK(last.of("a") == Approx(40.0 + 35.0));
  // A conflicter with weight 3: b (true condition p) owes a skill deleting p.
  Network n2;
  n2.add_observer(&last);
  REQUIRE(n2.set("pi", "1000").ok());  // no decay in this case
  REQUIRE(n2.register_sensor("p", "T").ok());
  REQUIRE(n2.register_skill({"b", {{"p", "T"}}, {{"q", "T"}}, {}, {}}).ok());
  REQUIRE(n2.register_skill({"d", {{"p", "T"}}, {{"r", "T"}}, {{"p", "F"}}, {}}).ok());
  REQUIRE(n2.set_skill_weight("b", 3).ok());
  n2.step();  // b = 10, d = 10 (phi / #C(p)=2 / 1); nothing owed yet (a(t-1) = 0)
  CHECK(last.of("b") == Approx(10));
  CHECK(last.of("d") == Approx(10));
  n2.step();
  // Forward flows: b and d are executable with q, r false; C(q), C(r) empty.
  // b takes min(3 * 10 * 50/70 / #D(p)=1 / #d=1, 10) = 10 from d (the clamp).
  CHECK(last.of("b") == Approx(20));
  CHECK(last.of("d") == Approx(10 + 10 - 10));
}

TEST_CASE("completion: the Appendix A reset and cur for A A B A") {
  Network net;
  Last last;
  net.add_observer(&last);
  REQUIRE(net.set("theta", "1").ok());
  REQUIRE(net.set("pi", "1000").ok());
  REQUIRE(net.register_sensor("p", "T").ok());
  REQUIRE(net.register_sensor("q", "F").ok());
  REQUIRE(net.register_sensor("r", "F").ok());
  REQUIRE(net.register_skill({"A", {{"p", "T"}}, {{"q", "T"}, {"r", "T"}}, {}, 4}).ok());
  REQUIRE(net.register_skill({"B", {{"p", "T"}}, {{"s", "T"}}, {}, 1}).ok());
  auto select_only = [&](const char* who, const char* other) {
    REQUIRE(net.disable(other).ok());
    REQUIRE(net.enable(who).ok());
    REQUIRE(net.step().selected == who);
  };
  select_only("A", "B");
  double a = *net.activation("A");
  // cur 0, max 4, made 2, true 0: keeps everything.
  CHECK(*net.complete("A").value == a);
  select_only("A", "B");
  a = *net.activation("A");
  REQUIRE(net.update_sensor("q", "T").ok());
  // cur 1, max 4, made 2, true 1: 1 - 4/3 * 1/2 = 1/3.
  CHECK(*net.complete("A").value == Approx(a / 3.0));
  select_only("B", "A");
  // B: cur 0, max 1, made 1, true 0: keeps.
  double b = *net.activation("B");
  CHECK(*net.complete("B").value == b);
  select_only("A", "B");
  REQUIRE(net.update_sensor("r", "T").ok());
  // cur 0 again (B came between), made 2, true 2: 1 - 1 * 1 = 0.
  CHECK(*net.complete("A").value == 0.0);
  CHECK(last.curs == std::vector<int>{0, 1, 0, 0});
  // cur >= max gives 0 whatever came true: B twice in a row with max 1.
  select_only("B", "A");
  REQUIRE(net.complete("B").ok());
  select_only("B", "A");
  CHECK(net.activation("B") > 0.0);
  CHECK(*net.complete("B").value == 0.0);
  CHECK(last.curs.back() == 1);
}

TEST_CASE("describe: the sensors' sk_c / sk_a / sk_d lists, skills, goals") {
  Network net;
  REQUIRE(net.register_sensor("door-is-open", "F").ok());
  REQUIRE(net.register_goal("door-is-open", "T").ok());
  REQUIRE(net.register_skill({"open-door", {{"door-is-open", "F"}}, {{"door-is-open", "T"}}, {}, {}}).ok());
  REQUIRE(net.register_skill({"close-door", {{"door-is-open", "T"}}, {}, {{"door-is-open", "F"}}, {}}).ok());
  auto d = net.describe();
  CHECK(d.find("    pv pair: proposition = door-is-open value = F\n  sk_c list:\n"
               "    sk_c member: skill name = open-door\n") != std::string::npos);
  CHECK(d.find("    sk_d member: skill name = close-door\n      pv pair: proposition = door-is-open value = F\n") !=
        std::string::npos);
  CHECK(d.find("goal <door-is-open> = <T> not achieved") != std::string::npos);
  CHECK(d.find("skill <close-door> activation = 0") != std::string::npos);
  CHECK(net.describe_agent("open-door").value->find("add list: {door-is-open T}") != std::string::npos);
  CHECK(net.describe_agent("door-is-open T").ok());
  CHECK(net.describe_agent("door-is-open").ok());
  CHECK_FALSE(net.describe_agent("window").ok());
}

TEST_CASE("Maes' exception: a weaker skill takes nothing from one whose true condition it deletes") {
  // x needs p and deletes q; y needs q, deletes p and achieves the goal g,
  // so from step 2 on y is the stronger. x's true p is owed by y (y deletes
  // p), but y's true q is one x deletes: x takes nothing from y. y takes
  // from x as usual. With q false, y's q is not true and x takes from y.
  struct Conflicts : asn::net::Observer {
    std::vector<std::pair<std::string, std::string>> pairs;
    void on_flow(const Network&, const asn::net::Flow& f) override {
      if (f.kind == asn::net::FlowKind::conflicter && f.amount > 0)
        pairs.emplace_back(std::string(f.from), std::string(f.to));
    }
  };
  for (auto sem : {asn::net::Semantics::thesis, asn::net::Semantics::effects}) {
    INFO(asn::net::to_string(sem));
    for (const char* q : {"T", "F"}) {
      INFO("q " << q);
      Network heard, silent;
      Conflicts seen;
      heard.add_observer(&seen);
      for (Network* n : {&heard, &silent}) {
        REQUIRE(n->set_semantics(sem).ok());
        n->register_sensor("p", "T");
        n->register_sensor("q", q);
        n->register_sensor("g", "F");
        n->register_goal("g", "T");
        REQUIRE(n->register_skill({"x", {{"p", "T"}}, {{"r", "T"}}, {{"q", "F"}}, {}}).ok());
        REQUIRE(n->register_skill({"y", {{"q", "T"}}, {{"g", "T"}}, {{"p", "F"}}, {}}).ok());
        n->step();
      }
      seen.pairs.clear();
      REQUIRE(*heard.activation("x") < *heard.activation("y"));
      heard.step();
      silent.step();
      const bool x_takes = std::count(seen.pairs.begin(), seen.pairs.end(),
                                      std::pair<std::string, std::string>{"x", "y"}) > 0;
      const bool y_takes = std::count(seen.pairs.begin(), seen.pairs.end(),
                                      std::pair<std::string, std::string>{"y", "x"}) > 0;
      CHECK(x_takes == (std::string(q) == "F"));
      CHECK(y_takes == (std::string(q) == "T"));
      // The silent step computes the same numbers.
      CHECK(*heard.activation("x") == *silent.activation("x"));
      CHECK(*heard.activation("y") == *silent.activation("y"));
    }
  }
}

TEST_CASE("the state's input follows every change made between steps") {
  // No observer: the silent step, which keeps the state's shares between
  // steps. a has one condition, p, and nothing else sends it anything, so
  // each step adds exactly phi * w(p) / #C(p) / #c_a to it (no decay).
  Network net;
  REQUIRE(net.set("pi", "1e9").ok());
  REQUIRE(net.register_sensor("p", "T").ok());
  REQUIRE(net.register_skill({"a", {{"p", "T"}}, {{"q", "T"}}, {}, {}}).ok());
  double before = 0;
  auto gained = [&] {
    net.step();
    const double now = *net.activation("a");
    const double g = now - before;
    before = now;
    return g;
  };
  CHECK(gained() == Approx(20));  // phi 20 / #C(p) 1 / #c 1
  CHECK(gained() == Approx(20));
  REQUIRE(net.set("phi", "40").ok());
  CHECK(gained() == Approx(40));
  REQUIRE(net.set_sensor_weight("p", 2).ok());
  CHECK(gained() == Approx(80));
  // A second skill on p halves a's share; b sends a nothing (its add list
  // is not a's condition, and neither deletes anything).
  REQUIRE(net.register_skill({"b", {{"p", "T"}}, {{"r", "T"}}, {}, {}}).ok());
  CHECK(gained() == Approx(40));
  REQUIRE(net.amputate("b").ok());
  CHECK(gained() == Approx(80));
  REQUIRE(net.amputate_sensor("p").ok());
  CHECK(gained() == Approx(0));
  // Registered again: weight 1, phi still 40.
  REQUIRE(net.register_sensor("p", "T").ok());
  CHECK(gained() == Approx(40));
  // A sensor's new value changes the truth, not the shares.
  REQUIRE(net.update_sensor("p", "F").ok());
  CHECK(gained() == Approx(0));
  REQUIRE(net.update_sensor("p", "T").ok());
  CHECK(gained() == Approx(40));
}

TEST_CASE("a sensor's values that no goal or skill names are not kept, and a later one sees it") {
  Network net;
  REQUIRE(net.register_sensor("health", "100").ok());
  REQUIRE(net.register_goal("door", "T").ok());
  const std::size_t held = net.value_count();
  // A sensor reporting a number, 500 times a different one.
  for (int i = 0; i < 500; ++i) REQUIRE(net.update_sensor("health", std::to_string(i)).ok());
  CHECK(net.value_count() == held);
  CHECK(net.sensor_value("health") == "499");
  CHECK(net.sensors().at(0).value == "499");
  CHECK(net.describe_agent("health").value->find("value = 499\n") != std::string::npos);
  // A goal and a skill that name the value the sensor reports now find it true.
  REQUIRE(net.register_goal("health", "499").ok());
  CHECK(net.goal_achieved("health", "499"));
  REQUIRE(net.register_skill({"heal", {{"health", "499"}}, {{"door", "T"}}, {}, {}}).ok());
  // Executable as the sensors are now, before any step and between steps.
  CHECK(net.skill("heal")->executable);
  CHECK(net.describe_agent("heal").value->find(", executable") != std::string::npos);
  net.step();
  CHECK(net.skill("heal")->executable);
  // Away from it and back: the entries follow.
  REQUIRE(net.update_sensor("health", "500").ok());
  CHECK_FALSE(net.goal_achieved("health", "499"));
  CHECK_FALSE(net.skill("heal")->executable);
  CHECK(net.describe_agent("heal").value->find(", executable") == std::string::npos);
  net.step();
  CHECK_FALSE(net.skill("heal")->executable);
  REQUIRE(net.update_sensor("health", "499").ok());
  CHECK(net.skill("heal")->executable);
  net.step();
  CHECK(net.skill("heal")->executable);
  CHECK(net.value_count() == held + 1);
}

TEST_CASE("propositions nothing names any more are given back, and their slots serve new names") {
  Network net;
  REQUIRE(net.register_sensor("door", "T").ok());
  // 300 characters come and go, each with propositions of its own.
  for (int i = 0; i < 300; ++i) {
    const std::string me = "npc" + std::to_string(i);
    REQUIRE(net.register_sensor(me + "-hungry", "T").ok());
    REQUIRE(net.register_goal(me + "-fed", "T").ok());
    REQUIRE(net.register_skill({me + "-eat", {{me + "-hungry", "T"}, {"door", "T"}}, {{me + "-fed", "T"}},
                                {{me + "-hungry", "T"}}, {}})
                .ok());
    net.step();
    REQUIRE(net.amputate(me + "-eat").ok());
    REQUIRE(net.remove_goal(me + "-fed", "T").ok());
    REQUIRE(net.amputate_sensor(me + "-hungry").ok());
  }
  CHECK(net.proposition_count() == 1);
  // A proposition still named by one agent stays: a goal on a sensor's proposition, here.
  REQUIRE(net.register_sensor("light", "F").ok());
  REQUIRE(net.register_goal("light", "T").ok());
  REQUIRE(net.amputate_sensor("light").ok());
  CHECK(net.proposition_count() == 2);
  CHECK_FALSE(net.goal_achieved("light", "T"));
  REQUIRE(net.register_sensor("light", "T").ok());
  CHECK(net.goal_achieved("light", "T"));
  // A new name in a given-back slot starts afresh.
  REQUIRE(net.register_skill({"open", {{"door", "T"}}, {{"opened", "T"}}, {}, {}}).ok());
  net.step();
  CHECK(net.skill("open")->executable);
  CHECK(net.proposition_count() == 3);
  CHECK(net.describe().find("npc") == std::string::npos);
}
