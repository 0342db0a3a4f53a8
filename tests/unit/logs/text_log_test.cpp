// The cat walk cycle (reference-traces.md) through the thesis-style text
// log: the lines the thesis printed, in its wording, with its numbers.
#include <cstdio>
#include <sstream>

#include "asn/logs/text_log.hpp"
#include "thesis_logs.hpp"

namespace {

// "<prefix><number with six decimals><suffix>": the number, or -1 when the
// line has another form.
double number_in(const std::string& line, const std::string& prefix, const std::string& suffix = "") {
  if (line.rfind(prefix, 0) != 0 || line.size() < prefix.size() + suffix.size()) return -1;
  if (line.compare(line.size() - suffix.size(), suffix.size(), suffix) != 0) return -1;
  std::string num = line.substr(prefix.size(), line.size() - prefix.size() - suffix.size());
  auto dot = num.find('.');
  if (dot == std::string::npos || num.size() - dot - 1 != 6) return -1;
  if (num.find_first_not_of("0123456789.") != std::string::npos) return -1;
  return std::stod(num);
}

bool is_sensor_input(const std::string& line) {
  auto close = line.find("] activation to skill <");
  return line.rfind("sending [", 0) == 0 && close != std::string::npos &&
         number_in(line.substr(0, close), "sending [") >= 0 &&
         line.find("> from sensor <", close) != std::string::npos && line.back() == '.';
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Runs the cat example with a text log; returns the whole log.
std::string cat_log() {
  const auto& ex = thesis::logs().at("examples").at("cat");
  std::ostringstream out;
  asn::logs::TextLog log(out);
  asn::net::Network net;
  net.add_observer(&log);
  thesis::build(net, ex);
  for (int t = 1; t <= ex.at("steps").get<int>() + 1; ++t) {
    thesis::events_before(net, ex, t);
    if (t <= ex.at("steps").get<int>()) {
      log.command("ASNR-spread-for 1");
      net.step();
    }
  }
  return out.str();
}

// The lines of one step's block (from its header to the threshold line).
std::vector<std::string> block(const std::vector<std::string>& log, int step) {
  std::string head = "**** Time Step [" + std::to_string(step) + "]:";
  auto it = std::find(log.begin(), log.end(), head);
  REQUIRE(it != log.end());
  std::vector<std::string> out;
  for (++it; it != log.end(); ++it) {
    out.push_back(*it);
    if (it->rfind("lowering threshold to ", 0) == 0 || it->rfind("resetting threshold to ", 0) == 0)
      break;
  }
  return out;
}

}  // namespace

TEST_CASE("cat: step 11 prints exactly what the thesis printed") {
  auto log = lines_of(cat_log());
  std::vector<std::string> want = {
      "sending [5.000000] activation to skill <flexion-reflex> from sensor <tap-on-foot>.",
      "sending [5.000000] activation to skill <extension-reflex> from sensor <tap-on-foot>.",
      "Skills' activation level before decay:",
      "skill <flexion-reflex> = 5.000000",
      "skill <extension-reflex> = 5.000000",
      "Didn't need to decay skills' activation level this time.",
      "lowering threshold to 14.121477",
  };
  CHECK(block(log, 11) == want);
}

TEST_CASE("cat: step 46 inputs, and the selection at step 36") {
  auto log = lines_of(cat_log());
  auto b46 = block(log, 46);
  REQUIRE(b46.size() >= 3);
  CHECK(b46[0] == "sending [5.000000] activation to skill <flexion-reflex> from sensor <tap-on-foot>.");
  CHECK(b46[1] == "sending [5.000000] activation to skill <extension-reflex> from sensor <tap-on-foot>.");
  CHECK(b46[2] ==
        "sending [10.000000] activation to skill <extension-reflex> from sensor <leg-in-stance-phase>.");
  auto b36 = block(log, 36);
  REQUIRE(b36.size() >= 2);
  CHECK(b36[b36.size() - 2] == "skill <flexion-reflex> has been determined to be active.");
  CHECK(b36.back() == "resetting threshold to 45.000000");
  auto b10 = block(log, 10);
  CHECK(b10.front() == "Skills' activation level before decay:");  // no inputs: nothing tapped
  auto all = cat_log();
  CHECK(all.find("just reset skill <flexion-reflex>'s activation level to 0.0\n") != std::string::npos);
  CHECK(all.find("just reset skill <extension-reflex>'s activation level to 0.0\n") != std::string::npos);
  CHECK(all.find("Evaluating command: ASNR-spread-for 1\n**** Time Step [1]:") != std::string::npos);
}

TEST_CASE("cat: every logged step's dump has the thesis' form and numbers") {
  const auto& ex = thesis::logs().at("examples").at("cat");
  auto log = lines_of(cat_log());
  for (const auto& [key, want] : ex.at("logged").items()) {
    int t = std::stoi(key);
    INFO("step " << t);
    auto b = block(log, t);
    std::size_t i = 0;
    while (i < b.size() && is_sensor_input(b[i])) ++i;
    REQUIRE(i < b.size());
    CHECK(b[i++] == "Skills' activation level before decay:");
    auto dump = [&](const nlohmann::json& values) {
      for (const auto& name : {"flexion-reflex", "extension-reflex"}) {
        REQUIRE(i < b.size());
        double v = number_in(b[i], std::string("skill <") + name + "> = ");
        REQUIRE(v >= 0);
        CHECK(thesis::close(v, values.at(name).get<double>()));
        ++i;
      }
    };
    dump(want.at("before"));
    if (want.at("after").is_null()) {
      CHECK(b[i++] == "Didn't need to decay skills' activation level this time.");
    } else {
      CHECK(b[i++] == "Skills' activation level after decay:");
      dump(want.at("after"));
    }
    if (ex.at("logged_selections").contains(key))
      CHECK(b[i++] == "skill <" + ex["logged_selections"][key].get<std::string>() +
                          "> has been determined to be active.");
    REQUIRE(i < b.size());
    std::string verb = ex.at("logged_selections").contains(key) ? "resetting" : "lowering";
    double thr = number_in(b[i], verb + " threshold to ");
    REQUIRE(thr >= 0);
    CHECK(thesis::close(thr, ex.at("logged_thresholds").at(key).get<double>()));
    CHECK(i + 1 == b.size());
  }
}

TEST_CASE("dude take 1, step 1: sensor inputs and the zero inhibition the thesis printed") {
  const auto& ex = thesis::logs().at("examples").at("dude-take1");
  std::ostringstream out;
  asn::logs::TextLog log(out);
  asn::net::Network net;
  thesis::build(net, ex);
  net.add_observer(&log);
  net.step();
  auto b = block(lines_of(out.str()), 1);
  auto has = [&](const std::string& l) { return std::find(b.begin(), b.end(), l) != b.end(); };
  CHECK(has("sending [10.000000] activation to skill <locate-door> from sensor <door-is-viewable>."));
  CHECK(has("sending [2.500000] activation to skill <locate-door> from sensor <door-is-located>."));
  CHECK(has("skill <open-door> decreases (inhibits) skill <close-door> with 0.000000 for <door-is-open>."));
  CHECK(has("sending [70.000000] activation to skill <open-door> from goal <door-is-open> = <T>."));
  CHECK(has("skill <open-door> = 73.333333"));
  CHECK(has("lowering threshold to 40.500000"));
}

TEST_CASE("text log: registration, sensor update, disabling, amputation lines") {
  std::ostringstream out;
  asn::logs::TextLog log(out);
  asn::net::Network net;
  net.add_observer(&log);
  REQUIRE(net.register_sensor("tap-on-foot", "F").ok());
  REQUIRE(net.register_skill({"flexion-reflex", {{"tap-on-foot", "T"}}, {{"leg-is-lifted", "T"}}, {}, {}}).ok());
  REQUIRE(net.update_sensor("tap-on-foot", "T").ok());
  REQUIRE(net.disable("flexion-reflex").ok());
  REQUIRE(net.amputate("flexion-reflex").ok());
  log.note("a line of the dispatcher's own");
  auto l = lines_of(out.str());
  auto has = [&](const std::string& s) { return std::find(l.begin(), l.end(), s) != l.end(); };
  CHECK(has("registered sensor <tap-on-foot> with value <F>."));
  CHECK(has("added the skill <flexion-reflex> and the pv <tap-on-foot> = <T> to sensor <tap-on-foot>'s sk_c list."));
  CHECK(has("added the skill <flexion-reflex> and the pv <leg-is-lifted> = <T> to sensor <leg-is-lifted>'s sk_a list."));
  CHECK(has("the newly updated sensor looks like this:"));
  CHECK(has("    pv pair: proposition = tap-on-foot value = T"));
  CHECK(has("    sk_c member: skill name = flexion-reflex"));
  CHECK(has("marked skill <flexion-reflex> as disabled."));
  CHECK(has("amputated skill <flexion-reflex> from the skill network."));
  CHECK(l.back() == "a line of the dispatcher's own");
}

TEST_CASE("text log writes to a FILE* and flushes every line") {
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  {
    asn::logs::TextLog log(f);
    log.command("ASNR-spread-for 1");
    // Read back through the same FILE: flushed, so it is all there.
    long end = std::ftell(f);
    std::rewind(f);
    char buf[128] = {};
    REQUIRE(std::fgets(buf, sizeof buf, f));
    CHECK(std::string(buf) == "Evaluating command: ASNR-spread-for 1\n");
    CHECK(end == static_cast<long>(std::string(buf).size()));
  }
  std::fclose(f);
}
