// The logs' flow limit: a step with more flows than the limit lists none of
// them (the text log says how many in one line, the trace carries
// "flows_omitted" and "flow_limit"); every other line and field is what an
// unlimited writer writes. Also records larger than the writers' spill size
// and skill names that change between steps.
#include <sstream>

#include "asn/logs/jsonl_log.hpp"
#include "asn/logs/text_log.hpp"
#include "thesis_logs.hpp"

namespace {

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// n skills over n propositions, each with 3 conditions, 2 adds and 1 delete
// picked by a fixed linear congruential sequence; a sensor on every proposition.
void build(asn::net::Network& net, int n) {
  std::uint32_t x = 12345;
  auto next = [&x, n] {
    x = x * 1103515245u + 12345u;
    return static_cast<int>((x >> 8) % static_cast<std::uint32_t>(n));
  };
  auto pv = [&] {
    int p = next();
    return asn::net::PvPair{"p" + std::to_string(p), p % 2 ? "T" : "F"};
  };
  for (int p = 0; p < n; ++p) REQUIRE(net.register_sensor("p" + std::to_string(p), p % 3 ? "T" : "F").ok());
  REQUIRE(net.register_goal("p1", "T").ok());
  for (int k = 0; k < n; ++k) {
    asn::net::SkillSpec s;
    s.name = "s" + std::to_string(k);
    s.condition = {pv(), pv(), pv()};
    s.add = {pv(), pv()};
    s.del = {pv()};
    REQUIRE(net.register_skill(s).ok());
  }
}

// Steps `steps` times with an unlimited and a limited writer of each kind.
struct Run {
  std::ostringstream jsonl_all, jsonl_limited, text_all, text_limited;
};

void run(int skills, int steps, std::uint64_t limit, Run& out) {
  asn::net::Network net;
  build(net, skills);
  asn::logs::JsonlLog ja(out.jsonl_all), jl(out.jsonl_limited);
  asn::logs::TextLog ta(out.text_all), tl(out.text_limited);
  jl.set_flow_limit(limit);
  tl.set_flow_limit(limit);
  for (asn::net::Observer* o : std::initializer_list<asn::net::Observer*>{&ja, &jl, &ta, &tl})
    net.add_observer(o);
  std::string pending;
  for (int t = 0; t < steps; ++t) {
    if (!pending.empty()) net.complete(pending);
    pending = net.step().selected;
  }
}

// A limit some steps of run(60, 12, ...) pass and others do not: the
// middle of their flow counts.
std::uint64_t middle_limit() {
  Run r;
  run(60, 12, 0, r);
  std::vector<std::uint64_t> counts;
  for (const auto& l : lines_of(r.jsonl_all.str())) {
    auto j = nlohmann::json::parse(l);
    if (j["type"] == "step") counts.push_back(j["flows"].size());
  }
  std::sort(counts.begin(), counts.end());
  REQUIRE(counts.front() < counts.back());
  return counts.front() + (counts.back() - counts.front()) / 2;
}

bool is_flow_line(const std::string& l) {
  return l.rfind("sending [", 0) == 0 || l.rfind("protected goal ", 0) == 0 ||
         l.find(" decreases (inhibits) skill ") != std::string::npos;
}

}  // namespace

TEST_CASE("flow limit: a step over the limit lists no flow in the trace, and says how many") {
  const std::uint64_t limit = middle_limit();
  Run r;
  run(60, 12, limit, r);
  auto all = lines_of(r.jsonl_all.str()), limited = lines_of(r.jsonl_limited.str());
  REQUIRE(all.size() == limited.size());
  int over = 0, under = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    auto a = nlohmann::json::parse(all[i]), l = nlohmann::json::parse(limited[i]);
    if (a["type"] != "step") {  // completions
      CHECK(all[i] == limited[i]);
      continue;
    }
    const std::size_t n = a["flows"].size();
    if (n > limit) {
      ++over;
      CHECK_FALSE(l.contains("flows"));
      CHECK(l["flows_omitted"] == n);
      CHECK(l["flow_limit"] == limit);
      // Everything else is what the unlimited writer wrote.
      a.erase("flows");
      l.erase("flows_omitted");
      l.erase("flow_limit");
      CHECK(a == l);
    } else {
      ++under;
      CHECK(all[i] == limited[i]);
    }
  }
  CHECK(over > 0);  // steps on both sides of the limit
  CHECK(under > 0);
}

TEST_CASE("flow limit: the text log writes one line in place of the flow lines") {
  const std::uint64_t limit = middle_limit();
  Run r;
  run(60, 12, limit, r);
  auto all = lines_of(r.text_all.str()), limited = lines_of(r.text_limited.str());
  std::vector<std::string> expected;
  int over = 0;
  for (std::size_t i = 0; i < all.size();) {
    expected.push_back(all[i]);  // a step's header
    REQUIRE(all[i].rfind("**** Time Step [", 0) == 0);
    std::size_t j = i + 1, flows = 0;
    while (j < all.size() && is_flow_line(all[j])) ++j, ++flows;
    if (flows > limit) {
      ++over;
      expected.push_back(std::to_string(flows) + " flows in this step, more than log-flow-limit " +
                         std::to_string(limit) + ": not listed (ASNR-set log-flow-limit 0 lists them all).");
    } else {
      expected.insert(expected.end(), all.begin() + static_cast<long>(i) + 1, all.begin() + static_cast<long>(j));
    }
    for (i = j; i < all.size() && all[i].rfind("**** Time Step [", 0) != 0; ++i) expected.push_back(all[i]);
  }
  CHECK(over > 0);
  CHECK(over < 12);
  CHECK(limited == expected);
}

TEST_CASE("flow limit 0 and a limit above every step list every flow") {
  for (std::uint64_t limit : {std::uint64_t{0}, std::uint64_t{1000000}}) {
    Run r;
    run(60, 12, limit, r);
    CHECK(r.jsonl_all.str() == r.jsonl_limited.str());
    CHECK(r.text_all.str() == r.text_limited.str());
  }
}

TEST_CASE("records longer than the writers' spill size stay one whole line each") {
  Run r;
  run(4000, 3, 0, r);
  auto lines = lines_of(r.jsonl_all.str());
  REQUIRE(lines.size() == 3);
  for (const auto& l : lines) {
    CHECK(l.size() > 2 * asn::logs::kSpill);
    auto j = nlohmann::json::parse(l);
    CHECK(j["before"].size() == 4000);
    CHECK(j["before"].contains("s3999"));
  }
  auto text = lines_of(r.text_all.str());
  CHECK(std::count(text.begin(), text.end(), "Skills' activation level before decay:") == 3);
  CHECK(std::count_if(text.begin(), text.end(), [](const std::string& l) { return l.rfind("skill <s0> = ", 0) == 0; }) >= 3);
}

TEST_CASE("jsonl: skill names follow amputations and registrations, even for a writer attached late") {
  asn::net::Network net;
  build(net, 6);
  std::ostringstream out;
  asn::logs::JsonlLog log(out);
  net.add_observer(&log);  // after the registrations: it saw none of them
  net.step();
  REQUIRE(net.amputate("s2").ok());
  asn::net::SkillSpec s;
  s.name = "newcomer";
  s.condition = {{"p0", "T"}};
  s.add = {{"p1", "T"}};
  REQUIRE(net.register_skill(s).ok());
  net.remove_observer(&log);
  REQUIRE(net.amputate("s0").ok());  // unseen by the writer
  net.add_observer(&log);
  net.step();
  std::vector<std::vector<std::string>> keys;
  for (const auto& l : lines_of(out.str())) {
    auto j = nlohmann::ordered_json::parse(l);  // keeps the record's order of keys
    if (j["type"] != "step") continue;
    std::vector<std::string> k;
    for (auto it = j["before"].begin(); it != j["before"].end(); ++it) k.push_back(it.key());
    keys.push_back(k);
  }
  REQUIRE(keys.size() == 2);
  CHECK(keys[0] == std::vector<std::string>{"s0", "s1", "s2", "s3", "s4", "s5"});
  std::vector<std::string> now;
  for (const auto& k : net.skills()) now.push_back(k.name);
  CHECK(keys[1] == now);
  CHECK(std::find(now.begin(), now.end(), "newcomer") != now.end());
  CHECK(std::find(now.begin(), now.end(), "s0") == now.end());
}
