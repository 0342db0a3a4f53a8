// All four logged runs of the thesis, replayed in `thesis` semantics: every
// logged activation (before and after decay), every logged "no decay",
// selection and threshold.
#include <map>

#include "thesis_logs.hpp"

namespace {

struct Observed {
  std::map<std::string, double> before, after;
  bool decayed = false;
};

// Captures the step's dumps through the observer interface.
class Capture : public asn::net::Observer {
 public:
  Observed last;
  void on_step_end(const asn::net::Network&, const asn::net::StepReport& r) override {
    last = {};
    for (const auto& l : r.before) last.before[std::string(l.name)] = l.activation;
    for (const auto& l : r.after) last.after[std::string(l.name)] = l.activation;
    last.decayed = r.decayed;
  }
};

void check_levels(const std::map<std::string, double>& got, const nlohmann::json& want) {
  REQUIRE(got.size() == want.size());
  for (const auto& [name, v] : want.items()) {
    INFO("skill " << name);
    REQUIRE(got.count(name) == 1);
    double w = v.get<double>();
    INFO("got " << got.at(name) << " want " << w);
    CHECK(thesis::close(got.at(name), w));
  }
}

void replay(const std::string& which) {
  const auto& ex = thesis::logs().at("examples").at(which);
  asn::net::Network net;
  Capture cap;
  net.add_observer(&cap);
  thesis::build(net, ex);
  const int steps = ex.at("steps").get<int>();
  int checked = 0;
  for (int t = 1; t <= steps; ++t) {
    thesis::events_before(net, ex, t);
    auto r = net.step();
    REQUIRE(r.step == static_cast<std::uint64_t>(t));
    const std::string key = std::to_string(t);
    INFO(which << " step " << t);
    if (ex.at("logged").contains(key)) {
      const auto& l = ex["logged"][key];
      check_levels(cap.last.before, l.at("before"));
      if (l.at("after").is_null()) {
        CHECK_FALSE(cap.last.decayed);
        CHECK_FALSE(r.decayed);
      } else {
        CHECK(r.decayed);
        check_levels(cap.last.after, l.at("after"));
      }
      ++checked;
    }
    if (ex.at("logged_selections").contains(key))
      CHECK(r.selected == ex["logged_selections"][key].get<std::string>());
    if (ex.at("logged_thresholds").contains(key)) {
      INFO("threshold " << r.threshold);
      CHECK(thesis::close(r.threshold, ex["logged_thresholds"][key].get<double>()));
      CHECK(thesis::close(net.threshold(), ex["logged_thresholds"][key].get<double>()));
    }
  }
  CHECK(checked == static_cast<int>(ex.at("logged").size()));
  // Events after the last step (the final completions) are accepted too.
  thesis::events_before(net, ex, steps + 1);
}

}  // namespace

TEST_CASE("the file says what it holds") {
  const auto& j = thesis::logs();
  std::string about = j.at("about").get<std::string>();
  CHECK(about.find("events_before_step[t]") != std::string::npos);
  CHECK(about.find("'thesis'") != std::string::npos);
  CHECK(j.at("examples").size() == 4);
}

// The suite reads the thesis' values from the checkout itself: a clone anywhere runs it whole
// (they were read from beside the checkout, where a fresh clone has nothing).
TEST_CASE("the thesis' logged values are read from the checkout itself") {
  const std::string path = ASN_THESIS_LOGS, top = std::string(ASN_SOURCE_DIR) + "/";
  CHECK(path.rfind(top, 0) == 0);
  CHECK(path.find("..") == std::string::npos);
  CHECK(std::ifstream(path).good());
}

TEST_CASE("thesis replay: cat walk cycle") { replay("cat"); }
TEST_CASE("thesis replay: dude take 1") { replay("dude-take1"); }
TEST_CASE("thesis replay: dude take 2") { replay("dude-take2"); }
TEST_CASE("thesis replay: dude take 3") { replay("dude-take3"); }

TEST_CASE("thesis: locate-door feeds its whole activation back to itself, close-door at 5") {
  const auto& ex = thesis::logs().at("examples").at("dude-take1");
  asn::net::Network net;
  thesis::build(net, ex);
  struct SelfFlow : asn::net::Observer {
    double amount = -1;
    void on_flow(const asn::net::Network&, const asn::net::Flow& f) override {
      if (f.kind == asn::net::FlowKind::backward && f.from == "locate-door" && f.to == "locate-door")
        amount = f.amount;
    }
  } self;
  Capture cap;
  net.add_observer(&cap);
  for (int t = 1; t <= 13; ++t) {
    thesis::events_before(net, ex, t);
    double before = *net.activation("locate-door");
    if (t >= 8) net.add_observer(&self);
    net.step();
    if (t >= 8) {
      // door-is-located is now T: its condition (door-is-located F) fails and
      // the only add entry on that proposition is its own.
      INFO("step " << t);
      CHECK(self.amount == Approx(before).epsilon(1e-12));
    }
  }
  CHECK(cap.last.before.at("close-door") == Approx(5.0).epsilon(1e-12));
}
