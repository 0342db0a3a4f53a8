// The JSONL trace: records and fields, exact round-trip of numbers, JSON
// escaping of awkward names, flows on and off, and that writing a log
// changes none of the network's numbers.
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "asn/logs/json.hpp"
#include "asn/logs/jsonl_log.hpp"
#include "thesis_logs.hpp"

namespace {

std::vector<nlohmann::json> records(const std::string& s) {
  std::vector<nlohmann::json> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(nlohmann::json::parse(l));
  return out;
}

// Activations after every step, read from the network itself.
struct Levels : asn::net::Observer {
  std::vector<std::map<std::string, double>> before;
  void on_step_end(const asn::net::Network&, const asn::net::StepReport& r) override {
    std::map<std::string, double> m;
    for (auto& l : r.before) m[std::string(l.name)] = l.activation;
    before.push_back(m);
  }
};

std::string run_take(const std::string& which, asn::logs::JsonlOptions opt, Levels* levels) {
  const auto& ex = thesis::logs().at("examples").at(which);
  std::ostringstream out;
  asn::logs::JsonlLog log(out, opt);
  asn::net::Network net;
  net.add_observer(&log);
  if (levels) net.add_observer(levels);
  thesis::build(net, ex);
  for (int t = 1; t <= ex.at("steps").get<int>(); ++t) {
    thesis::events_before(net, ex, t);
    log.command(net, "ASNR-spread-for 1");
    net.step();
  }
  return out.str();
}

}  // namespace

TEST_CASE("jsonl: step records read back exactly, with the fields of interfaces.md") {
  Levels levels;
  auto recs = records(run_take("dude-take3", {}, &levels));
  std::size_t steps = 0;
  std::uint64_t last_step = 0;
  for (const auto& r : recs) {
    REQUIRE(r.contains("type"));
    REQUIRE(r.contains("step"));
    if (r["type"] != "step") {
      CHECK(r["step"].get<std::uint64_t>() == last_step);  // the last completed step
      continue;
    }
    last_step = r["step"].get<std::uint64_t>();
    CHECK(last_step == steps + 1);
    const auto& want = levels.before.at(steps++);
    REQUIRE(r["before"].size() == want.size());
    for (const auto& [name, v] : want) CHECK(r["before"][name].get<double>() == v);  // exact
    CHECK((r["after"].is_null() || r["after"].is_object()));
    CHECK((r["selected"].is_null() || r["selected"].is_string()));
    CHECK(r["threshold"].is_number());
    CHECK(r["flows"].is_array());
  }
  CHECK(steps == 36);
  // Skills in registration order: the crawl-to-door registered late comes last.
  // nlohmann sorts object keys, so the order is checked on the raw text.
  auto text = run_take("dude-take3", {}, nullptr);
  auto p20 = text.find("{\"type\":\"step\",\"step\":20,");
  REQUIRE(p20 != std::string::npos);
  auto line = text.substr(p20, text.find('\n', p20) - p20);
  CHECK(line.find("\"put-down-glass\"") < line.find("\"crawl-to-door\""));
  CHECK(line.find("\"locate-door\"") < line.find("\"open-door\""));
  CHECK(line.find("\"walk-to-door\"") == std::string::npos);  // amputated at 14
}

TEST_CASE("jsonl: event records") {
  auto recs = records(run_take("dude-take3", {}, nullptr));
  auto find = [&](const std::string& type, const std::string& key, const std::string& val) {
    for (const auto& r : recs)
      if (r["type"] == type && r.contains(key) && r[key] == val) return r;
    return nlohmann::json();
  };
  auto reg = find("register", "name", "crawl-to-door");
  REQUIRE(!reg.is_null());
  CHECK(reg["agent"] == "skill");
  CHECK(reg["step"] == 12);
  CHECK(reg["condition"][1][0] == "dude-is-standing");
  CHECK(reg["max_invocations"] == 3);
  auto dis = find("disabled", "skill", "walk-to-door");
  CHECK(dis["step"] == 11);
  auto amp = find("amputated", "name", "walk-to-door");
  CHECK(amp["step"] == 13);
  auto done = find("completed", "skill", "locate-door");
  CHECK(done["activation"] == 0.0);
  CHECK(done["cur"] == 0);
  CHECK(done["made"] == 1);
  CHECK(done["true"] == 1);
  CHECK(done["before"].get<double>() > 0);
  auto sensor = find("sensor", "proposition", "door-is-located");
  CHECK(sensor["value"] == "T");
  CHECK(sensor["step"] == 2);
  auto cmd = find("command", "command", "ASNR-spread-for 1");
  CHECK(cmd["step"] == 0);
  auto goal = find("register", "agent", "goal");
  CHECK(goal["proposition"] == "door-is-open");
  auto param = find("param", "name", "gamma");
  CHECK(param["value"] == 70);
}

TEST_CASE("jsonl: flows can be switched off, and carry what the step sent") {
  auto with = records(run_take("cat", {}, nullptr));
  auto without = records(run_take("cat", asn::logs::JsonlOptions{false}, nullptr));
  REQUIRE(with.size() == without.size());
  for (const auto& r : without) CHECK_FALSE(r.contains("flows"));
  auto s11 = std::find_if(with.begin(), with.end(),
                          [](const auto& r) { return r["type"] == "step" && r["step"] == 11; });
  REQUIRE(s11 != with.end());
  const auto& f = (*s11)["flows"];
  REQUIRE(f.size() == 2);
  for (const auto& x : f) {
    CHECK(x["kind"] == "state");
    CHECK(x["from"] == "tap-on-foot");
    CHECK(x["via"] == "tap-on-foot");
    CHECK(x["amount"] == 5.0);
  }
  CHECK(f[0]["to"] == "flexion-reflex");
  CHECK(f[1]["to"] == "extension-reflex");
}

TEST_CASE("jsonl: awkward names are escaped and read back unchanged") {
  const std::string names[] = {"say \"hi\"", "back\\slash", "new\nline", "tab\there",
                               std::string("nul\0byte", 8), "bell\x07", "\x1f", "caf\xc3\xa9 \xe2\x98\x83",
                               "del\x7f"};
  std::ostringstream out;
  asn::logs::JsonlLog log(out);
  asn::net::Network net;
  net.add_observer(&log);
  REQUIRE(net.register_sensor("p \"q\"", "T\n").ok());
  for (const auto& n : names) REQUIRE(net.register_skill({n, {{"p \"q\"", "T\n"}}, {{"r\\", "T"}}, {}, {}}).ok());
  log.command(net, "ASNR-register-skill \"x\\y\"\n");
  net.step();
  auto recs = records(out.str());
  CHECK(recs[0]["proposition"] == "p \"q\"");
  CHECK(recs[0]["value"] == "T\n");
  for (std::size_t i = 0; i < std::size(names); ++i) CHECK(recs[1 + i]["name"] == names[i]);
  CHECK(recs[1 + std::size(names)]["command"] == "ASNR-register-skill \"x\\y\"\n");
  const auto& step = recs.back();
  for (const auto& n : names) CHECK(step["before"].contains(n));
  // Raw text: one record per line, no raw control characters.
  for (char c : out.str()) CHECK((c == '\n' || static_cast<unsigned char>(c) >= 0x20));
}

TEST_CASE("json numbers: shortest form that reads back exactly") {
  const double vs[] = {0.0, 1.0, 0.1, 1.0 / 3.0, 73.33333333333333, 1e-300, 5e-324, 1.7976931348623157e308,
                       -2.5, 123456789.123456789, 28.133335};
  for (double v : vs) {
    std::string s;
    asn::logs::append_json_number(s, v);
    INFO(s);
    CHECK(nlohmann::json::parse(s).get<double>() == v);
    CHECK(std::strtod(s.c_str(), nullptr) == v);
  }
  std::string s;
  asn::logs::append_json_number(s, 0.1);
  CHECK(s == "0.1");
  s.clear();
  asn::logs::append_json_number(s, std::numeric_limits<double>::quiet_NaN());
  CHECK(s == "null");
  s.clear();
  asn::logs::append_json_string(s, std::string("a\"b\\c\n\x01", 7));
  CHECK(s == "\"a\\\"b\\\\c\\n\\u0001\"");
}

TEST_CASE("logging changes no number: the same run with and without observers") {
  for (const char* which : {"cat", "dude-take1", "dude-take2", "dude-take3"}) {
    INFO(which);
    const auto& ex = thesis::logs().at("examples").at(which);
    asn::net::Network quiet, loud;
    std::ostringstream o1, o2;
    asn::logs::JsonlLog j(o1);
    thesis::build(quiet, ex);
    thesis::build(loud, ex);
    loud.add_observer(&j);
    for (int t = 1; t <= ex.at("steps").get<int>(); ++t) {
      thesis::events_before(quiet, ex, t);
      thesis::events_before(loud, ex, t);
      auto a = quiet.step(), b = loud.step();
      CHECK(a.selected == b.selected);
      CHECK(a.threshold == b.threshold);
      auto sa = quiet.skills(), sb = loud.skills();
      REQUIRE(sa.size() == sb.size());
      for (std::size_t i = 0; i < sa.size(); ++i) CHECK(sa[i].activation == sb[i].activation);
    }
  }
}
