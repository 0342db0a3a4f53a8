// asn-log on real traces of the thesis' runs: the story, the flows of one
// step, the thesis-style text, the pictures, diff, bad lines, usage.
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "replay.hpp"
#include "tool.hpp"

using namespace asnlog_test;
using Json = nlohmann::ordered_json;

namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The whitespace-separated words of a line.
std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The first line of `text` whose words start with `first`, or "".
std::string line_starting(const std::string& text, const std::string& first) {
  for (const auto& l : lines(text)) {
    auto w = words(l);
    if (!w.empty() && w[0] == first) return l;
  }
  return {};
}

// The line of the DOT text that declares node `id` (quoted as written).
std::string node_line(const std::string& dot, const std::string& id) {
  for (const auto& l : lines(dot))
    if (l.rfind("  " + id + " [", 0) == 0) return l;
  return {};
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A number in an XML attribute `name="..."` inside `tag`, or -1.
double attribute(const std::string& tag, const std::string& name) {
  auto at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return -1;
  return std::stod(tag.substr(at + name.size() + 3));
}

std::string f6(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%f", v);
  return buf;
}

// The trace's records, parsed by the test itself.
std::vector<Json> records(const std::string& path) {
  std::vector<Json> out;
  for (const auto& l : lines(read_file(path))) out.push_back(Json::parse(l));
  return out;
}

Json step_record(const std::string& path, int step) {
  for (auto& r : records(path))
    if (r["type"] == "step" && r["step"] == step) return r;
  FAIL("no step " << step << " in " << path);
  return {};
}

std::vector<std::string> skill_names(const std::string& path) {
  std::vector<std::string> out;
  for (auto& r : records(path))
    if (r["type"] == "register" && r["agent"] == "skill") out.push_back(r["name"]);
  return out;
}

// The lines of `out` below the heading that starts with `title`, up to the next heading.
std::vector<std::string> section(const std::string& out, const std::string& title) {
  std::vector<std::string> got;
  bool in = false;
  for (const auto& l : lines(out)) {
    bool heading = !l.empty() && l[0] != ' ';
    if (heading) in = l.rfind(title, 0) == 0;
    else if (in) got.push_back(l);
  }
  return got;
}

struct Png {
  bool signature = false;
  unsigned width = 0, height = 0;
};

Png png_of(const std::string& bytes) {
  Png p;
  const std::string sig = "\x89PNG\r\n\x1a\n";
  p.signature = bytes.size() > 24 && bytes.compare(0, 8, sig) == 0 &&
                bytes.compare(12, 4, "IHDR") == 0;
  if (!p.signature) return p;
  auto be32 = [&](std::size_t at) {
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  p.width = be32(16);
  p.height = be32(20);
  return p;
}

// SVG text with its character references decoded (Graphviz writes '-' as &#45;).
std::string svg_text(const std::string& svg) {
  std::string out;
  for (std::size_t i = 0; i < svg.size(); ++i) {
    if (svg[i] == '&' && i + 2 < svg.size() && svg[i + 1] == '#') {
      std::size_t end = svg.find(';', i);
      if (end != std::string::npos) {
        out += static_cast<char>(std::stoi(svg.substr(i + 2, end - i - 2)));
        i = end;
        continue;
      }
    }
    out += svg[i];
  }
  return out;
}

// An SVG document: the root element with a width and a height, closed.
void check_svg(const std::string& svg) {
  auto open = svg.find("<svg");
  REQUIRE(open != std::string::npos);
  std::string tag = svg.substr(open, svg.find('>', open) - open);
  CHECK(attribute(tag, "width") > 100);
  CHECK(attribute(tag, "height") > 100);
  CHECK(contains(svg, "</svg>"));
}

}  // namespace

TEST_CASE("summary lists the thesis' logged selections in order, at their steps") {
  Scratch dir;
  for (std::string name : {"cat", "dude-take1", "dude-take2", "dude-take3"}) {
    INFO(name);
    std::string trace = make_trace(name, dir);
    Outcome r = run("asn-log", {"summary", trace});
    INFO(r.out << r.err);
    REQUIRE(r.status == 0);
    // Every "step N  selected S" line, in output order.
    std::vector<std::pair<int, std::string>> told;
    for (const auto& l : lines(r.out)) {
      auto w = words(l);
      if (w.size() >= 5 && w[0] == "step" && w[2] == "selected" && w[4] == "(activation")
        told.push_back({std::stoi(w[1]), w[3]});
    }
    // The thesis' logged selections are a subsequence of them, in step order.
    const auto& logged = thesis_logs()["examples"][name]["logged_selections"];
    std::map<int, std::string> want;
    for (const auto& [step, skill] : logged.items()) want[std::stoi(step)] = skill;
    REQUIRE(!want.empty());
    std::size_t at = 0;
    for (const auto& [step, skill] : want) {
      while (at < told.size() && told[at].first < step) ++at;
      REQUIRE(at < told.size());
      CHECK(told[at].first == step);
      CHECK(told[at].second == skill);
    }
    // Steps only grow.
    for (std::size_t i = 1; i < told.size(); ++i) CHECK(told[i - 1].first < told[i].first);
  }
}

TEST_CASE("summary tells completions, sensors, goals, disabling and amputation") {
  Scratch dir;
  Outcome r2 = run("asn-log", {"summary", make_trace("dude-take2", dir)});
  REQUIRE(r2.status == 0);
  CHECK(contains(r2.out, "after 22   completed close-window"));
  CHECK(contains(r2.out, "after 20   sensor dude-is-at-window = T"));
  CHECK(contains(r2.out, "goal window-is-open = F achieved"));
  CHECK(contains(r2.out, "window-is-open = F: achieved after step 22"));
  Outcome r3 = run("asn-log", {"summary", make_trace("dude-take3", dir)});
  REQUIRE(r3.status == 0);
  CHECK(contains(r3.out, "disabled walk-to-door"));
  CHECK(contains(r3.out, "amputated skill walk-to-door"));
  CHECK(contains(r3.out, "registered skill crawl-to-door"));
  // The per-skill row: selected once, at step 10, never completed, amputated.
  auto row = words(line_starting(r3.out.substr(r3.out.find("completions")), "walk-to-door"));
  REQUIRE(row.size() == 8);
  CHECK(row[1] == "1");
  CHECK(row[2] == "10");
  CHECK(row[3] == "10");
  CHECK(row[4] == "0");
  CHECK(row[7] == "(amputated)");
}

TEST_CASE("flows at Take 2 step 22: walk-to-door feeds itself forward, stand-up inhibits pick-up-glass") {
  Scratch dir;
  std::string trace = make_trace("dude-take2", dir);
  Json step = step_record(trace, 22);
  double self_forward = -1, inhibition = -1;
  for (const auto& f : step["flows"]) {
    if (f["kind"] == "forward" && f["from"] == "walk-to-door" && f["to"] == "walk-to-door")
      self_forward = f["amount"];
    if (f["kind"] == "conflicter" && f["from"] == "stand-up" && f["to"] == "pick-up-glass")
      inhibition = f["amount"];
  }
  REQUIRE(self_forward > 0);
  REQUIRE(inhibition > 0);

  Outcome r = run("asn-log", {"flows", trace, "--step", "22"});
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  auto forward = section(r.out, "forward");
  auto conflicters = section(r.out, "conflicters");
  auto is = [](const std::string& l, std::vector<std::string> want) { return words(l) == want; };
  CHECK(std::any_of(forward.begin(), forward.end(), [&](auto& l) {
    return is(l, {"walk-to-door", "->", "walk-to-door", "+" + f6(self_forward), "via", "dude-is-at-door"});
  }));
  CHECK(std::any_of(conflicters.begin(), conflicters.end(), [&](auto& l) {
    return is(l, {"stand-up", "-|", "pick-up-glass", "-" + f6(inhibition), "via", "a-hand-is-free"});
  }));
  // Every flow of the step is listed once.
  std::size_t listed = 0;
  for (const auto& l : lines(r.out)) listed += contains(l, " -> ") || contains(l, " -| ");
  CHECK(listed == step["flows"].size());
  // The ranking says why: close-window was selected, open-door could not be.
  std::string ranking = r.out.substr(r.out.find("activation (ranked"));
  CHECK(ends_with(line_starting(ranking, "close-window"), "  SELECTED"));
  CHECK(ends_with(line_starting(ranking, "open-door"), "  not executable: wants dude-is-at-door T"));
  // A skill that gained or lost nothing shows a plain 0, never "+0" or "-0".
  std::size_t untouched = 0;
  for (const auto& l : lines(ranking)) {
    auto w = words(l);
    if (w.size() < 3 || !contains(step["after"].dump(), "\"" + w[0] + "\"")) continue;
    CHECK(w[1] != "+0");
    CHECK(w[2] != "-0");
    untouched += w[1] == "0" || w[2] == "0";
  }
  CHECK(untouched > 0);

  Outcome only = run("asn-log", {"flows", trace, "--step", "22", "--to", "pick-up-glass"});
  REQUIRE(only.status == 0);
  for (const auto& l : lines(only.out))
    if (contains(l, " -> ") || contains(l, " -| ")) CHECK(words(l).at(2) == "pick-up-glass");
  CHECK(contains(only.out, "stand-up -| pick-up-glass"));

  CHECK(run("asn-log", {"flows", trace, "--step", "99"}).status == 1);
  CHECK(run("asn-log", {"flows", trace}).status == 2);
}

TEST_CASE("steps prints the thesis-style text of a range, for some skills if asked") {
  Scratch dir;
  std::string cat = make_trace("cat", dir);
  Outcome r = run("asn-log", {"steps", cat, "--from", "11", "--to", "11"});
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("**** Time Step [11]:") != std::string::npos);
  CHECK(!contains(r.out, "Time Step [10]"));
  CHECK(!contains(r.out, "Time Step [12]"));
  // reference-traces.md: tap-on-foot sends 5.0 to each reflex; no decay; threshold 14.121477.
  CHECK(contains(r.out, "sending [5.000000] activation to skill <flexion-reflex> from sensor <tap-on-foot>."));
  CHECK(contains(r.out, "sending [5.000000] activation to skill <extension-reflex> from sensor <tap-on-foot>."));
  CHECK(contains(r.out, "Skills' activation level before decay:\nskill <flexion-reflex> = 5.000000\nskill <extension-reflex> = 5.000000\nDidn't need to decay skills' activation level this time.\nlowering threshold to 14.121477"));
  CHECK(contains(r.out, "sensor <tap-on-foot>"));  // the sensor update just before step 11

  std::string take2 = make_trace("dude-take2", dir);
  Json step = step_record(take2, 22);
  Outcome s = run("asn-log", {"steps", take2, "--from", "22", "--to", "22", "--skill", "close-window"});
  INFO(s.out << s.err);
  REQUIRE(s.status == 0);
  CHECK(contains(s.out, "skill <close-window> = " + f6(step["after"]["close-window"].get<double>())));
  CHECK(contains(s.out, "skill <close-window> has been determined to be active.\nresetting threshold to 45.000000"));
  for (const auto& name : skill_names(take2))
    if (name != "close-window") CHECK(!contains(s.out, "skill <" + name + "> = "));
  // An unknown skill is said, and nothing of the run is printed before it.
  const Outcome unknown = run("asn-log", {"steps", take2, "--skill", "no-such-skill"});
  CHECK(unknown.status == 1);
  CHECK(unknown.out.empty());
  CHECK(contains(unknown.err, "no skill 'no-such-skill' in this run"));
  CHECK(run("asn-log", {"steps", take2, "--from", "5", "--to", "2"}).status == 2);
}

TEST_CASE("steps of a range that holds no step of the run says so and exits 1, as flows does") {
  Scratch dir;
  std::string cat = make_trace("cat", dir);  // steps 1 to 46
  Outcome past = run("asn-log", {"steps", cat, "--from", "47"});
  CHECK(past.status == 1);
  CHECK(!contains(past.out, "Time Step"));
  CHECK(contains(past.err, ": no step 47 or later in this run (its last step is 46)"));
  Outcome range = run("asn-log", {"steps", cat, "--from", "50", "--to", "60"});
  CHECK(range.status == 1);
  CHECK(contains(range.err, ": no step from 50 to 60 in this run (its last step is 46)"));
  Outcome zero = run("asn-log", {"steps", cat, "--from", "0", "--to", "0"});
  CHECK(zero.status == 1);
  CHECK(contains(zero.err, ": no step 0 in this run (its first step is 1)"));
  // A range reaching into the run prints what it holds, and a run with no step at all prints its
  // events when no range is asked for.
  Outcome edge = run("asn-log", {"steps", cat, "--from", "46", "--to", "50"});
  CHECK(edge.status == 0);
  CHECK(contains(edge.out, "**** Time Step [46]:"));
  const std::string none = dir.file("none.jsonl");
  write_file(none, "{\"type\":\"command\",\"step\":0,\"command\":\"ASNR-get n\"}\n");
  Outcome all = run("asn-log", {"steps", none});
  CHECK(all.status == 0);
  CHECK(all.out == "Evaluating command: ASNR-get n\n");
  CHECK(run("asn-log", {"steps", none, "--to", "3"}).status == 1);
}

TEST_CASE("output that cannot be written to stdout is a failure, said on stderr") {
  Scratch dir;
  std::string cat = make_trace("cat", dir);
  // stdout on a full disk: /dev/full fails every write with ENOSPC.
  REQUIRE(std::filesystem::exists("/dev/full"));
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"summary", cat}, {"flows", cat, "--step", "36"}, {"steps", cat, "--to", "2"}}) {
    Outcome r = run("asn-log", args, "/dev/full");
    INFO(args[0] << ": " << r.err);
    CHECK(r.status == 1);
    CHECK(contains(r.err, "asn-log: write error on stdout"));
    CHECK(contains(r.err, ": the output is incomplete"));
  }
  // diff, which follows cmp, calls it trouble.
  Outcome d = run("asn-log", {"diff", cat, cat}, "/dev/full");
  CHECK(d.status == 2);
  CHECK(d.err == "asn-log: write error on stdout: " + std::string(std::strerror(ENOSPC)) + ": the output is incomplete\n");
  CHECK(run("asn-log", {"summary", cat}).status == 0);
}

TEST_CASE("plot writes a valid PNG and an SVG naming every skill") {
  Scratch dir;
  std::string trace = make_trace("dude-take2", dir);
  std::string png = dir.file("plot.png"), svg = dir.file("plot.svg");
  Outcome a = run("asn-log", {"plot", trace, "-o", png});
  INFO(a.err);
  REQUIRE(a.status == 0);
  Png p = png_of(read_file(png));
  CHECK(p.signature);
  CHECK(p.width >= 900);
  CHECK(p.height >= 500);
  Outcome b = run("asn-log", {"plot", trace, "-o", svg});
  REQUIRE(b.status == 0);
  std::string text = svg_text(read_file(svg));
  check_svg(text);
  for (const auto& name : skill_names(trace)) CHECK(contains(text, ">" + name + "<"));
  CHECK(contains(text, "threshold"));

  Outcome one = run("asn-log", {"plot", trace, "-o", svg, "--skill", "open-door"});
  REQUIRE(one.status == 0);
  text = svg_text(read_file(svg));
  CHECK(contains(text, ">open-door<"));
  CHECK(!contains(text, ">close-window<"));
  CHECK(run("asn-log", {"plot", trace, "-o", dir.file("plot.gif")}).status == 2);
  CHECK(run("asn-log", {"plot", trace}).status == 2);
}

TEST_CASE("graph writes DOT with every node, and valid PNG and SVG") {
  Scratch dir;
  std::string trace = make_trace("dude-take2", dir);
  std::string dot = dir.file("net.dot"), png = dir.file("net.png"), svg = dir.file("net.svg");
  REQUIRE(run("asn-log", {"graph", trace, "-o", dot}).status == 0);
  std::string text = read_file(dot);
  CHECK(text.rfind("digraph ", 0) == 0);
  const auto& ex = thesis_logs()["examples"]["dude-take2"];
  for (const auto& s : ex["skills"]) CHECK(contains(text, "\"skill:" + s["name"].get<std::string>() + "\" ["));
  for (const auto& s : ex["sensors"]) CHECK(contains(text, "\"sensor:" + s[0].get<std::string>() + "\" ["));
  for (const auto& g : ex["goals"])
    CHECK(contains(text, "\"goal:" + g[0].get<std::string>() + " = " + g[1].get<std::string>() + "\" ["));
  // Excitatory links solid, inhibitory dashed.
  CHECK(contains(text, R"("skill:walk-to-door" -> "skill:open-door" [label="dude-is-at-door", color)"));
  CHECK(contains(text, R"("skill:stand-up" -> "skill:pick-up-glass" [label="a-hand-is-free", style=dashed, arrowhead=tee)"));

  Outcome p = run("asn-log", {"graph", trace, "-o", png, "--step", "22"});
  INFO(p.err);
  REQUIRE(p.status == 0);
  Png info = png_of(read_file(png));
  CHECK(info.signature);
  CHECK(info.width > 200);
  CHECK(info.height > 200);
  REQUIRE(run("asn-log", {"graph", trace, "-o", svg, "--step", "22"}).status == 0);
  std::string s = svg_text(read_file(svg));
  check_svg(s);
  for (const auto& k : ex["skills"]) CHECK(contains(s, ">" + k["name"].get<std::string>() + "</text>"));

  // At step 22 close-window is the selected one, outlined thick.
  REQUIRE(run("asn-log", {"graph", trace, "-o", dot, "--step", "22"}).status == 0);
  CHECK(contains(node_line(read_file(dot), "\"skill:close-window\""), "penwidth=3"));
  CHECK(!contains(node_line(read_file(dot), "\"skill:open-door\""), "penwidth=3"));
  CHECK(run("asn-log", {"graph", trace, "-o", dot, "--step", "500"}).status == 1);
}

TEST_CASE("graph rebuilds the network from registrations and amputations (Take 3)") {
  Scratch dir;
  std::string trace = make_trace("dude-take3", dir);
  std::string dot = dir.file("net.dot");
  REQUIRE(run("asn-log", {"graph", trace, "-o", dot, "--step", "13"}).status == 0);
  std::string before = read_file(dot);
  CHECK(contains(node_line(before, "\"skill:walk-to-door\""), "(disabled)"));
  CHECK(contains(before, "\"skill:crawl-to-door\" ["));
  REQUIRE(run("asn-log", {"graph", trace, "-o", dot}).status == 0);
  std::string after = read_file(dot);
  CHECK(!contains(after, "skill:walk-to-door"));
  CHECK(contains(after, "\"skill:crawl-to-door\" ["));
}

// Take 1's trace as asnr --script writes it: its text, the number of its
// last step (for records appended after it, as a served run's departures
// are) and its lines.
struct Take1 {
  std::string text, last_step;
  std::vector<std::string> lines;
};
Take1 take1_trace(const Scratch& dir) {
  Take1 t;
  t.text = read_file(make_trace("dude-take1", dir));
  t.lines = lines(t.text);
  for (const auto& l : t.lines)
    if (l.rfind("{\"type\":\"step\",\"step\":", 0) == 0) t.last_step = l.substr(22, l.find(',', 22) - 22);
  REQUIRE(t.last_step == "23");  // Take 1's last logged step
  return t;
}

TEST_CASE("graph without --step draws the network of the last step, not the agents' departures after it") {
  Scratch dir;
  const Take1 take1 = take1_trace(dir);
  const std::string& n = take1.last_step;
  std::string text = take1.text;
  // How a served run ends: every agent leaves after the last step.
  for (const char* skill : {"locate-door", "walk-to-door", "open-door", "close-door", "stand-up", "sit-down",
                            "pick-up-glass", "put-down-glass"})
    text += "{\"type\":\"amputated\",\"step\":" + n + ",\"agent\":\"skill\",\"name\":\"" + skill + "\"}\n";
  text += "{\"type\":\"amputated\",\"step\":" + n + ",\"agent\":\"sensor\",\"name\":\"door-is-open\"}\n";
  const std::string left = dir.file("left.jsonl"), dot = dir.file("net.dot");
  write_file(left, text);
  Outcome r = run("asn-log", {"graph", left, "-o", dot});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string drawn = read_file(dot);
  CHECK(contains(drawn, "\"skill:open-door\" ["));
  CHECK(contains(drawn, "\"skill:put-down-glass\" ["));
  CHECK(contains(drawn, "door-is-open"));
  // A trace of registrations and no step draws what was registered.
  std::string registrations;
  for (const auto& l : take1.lines)
    if (l.find("\"type\":\"register\"") != std::string::npos) registrations += l + "\n";
  write_file(left, registrations);
  REQUIRE(run("asn-log", {"graph", left, "-o", dot}).status == 0);
  CHECK(contains(read_file(dot), "\"skill:open-door\" ["));
}

TEST_CASE("diff finds a planted divergence and calls identical runs identical") {
  Scratch dir;
  std::string a = make_trace("dude-take2", dir);
  Outcome same = run("asn-log", {"diff", a, a});
  CHECK(same.status == 0);
  CHECK(contains(same.out, "are identical"));

  auto recs = records(a);
  for (int k : {1, 14, 23}) {
    INFO("planted at step " << k);
    std::string text;
    for (auto r : recs) {
      if (r["type"] == "step" && r["step"] == k) {
        auto& levels = r["after"].is_null() ? r["before"] : r["after"];
        levels["stand-up"] = levels["stand-up"].get<double>() + 1e-9;
      }
      text += r.dump() + "\n";
    }
    std::string b = dir.file("planted.jsonl");
    write_file(b, text);
    Outcome d = run("asn-log", {"diff", a, b});
    INFO(d.out << d.err);
    CHECK(d.status == 1);
    CHECK(contains(d.out, "runs differ at step " + std::to_string(k) + " "));
    CHECK(contains(d.out, "stand-up"));
    CHECK(run("asn-log", {"diff", a, b, "--tolerance", "1e-6"}).status == 0);
  }
  // A run cut short differs where it ends.
  std::string text;
  for (const auto& r : recs) {
    if (r["type"] == "step" && r["step"] == 20) break;
    text += r.dump() + "\n";
  }
  write_file(dir.file("short.jsonl"), text);
  Outcome shorter = run("asn-log", {"diff", a, dir.file("short.jsonl")});
  CHECK(shorter.status == 1);
  CHECK(contains(shorter.out, "runs differ at step 20"));
  CHECK(run("asn-log", {"diff", a, dir.file("missing.jsonl")}).status == 2);
}

TEST_CASE("summary says where a run ended because its last agent left, and which goals were reached first") {
  Scratch dir;
  const Take1 take1 = take1_trace(dir);
  const std::string& n = take1.last_step;
  std::string text = take1.text;
  // The agents leave: a skill amputated, the goal removed after it was achieved.
  text += "{\"type\":\"amputated\",\"step\":" + n + ",\"agent\":\"skill\",\"name\":\"open-door\"}\n";
  text += "{\"type\":\"goal\",\"step\":" + n + ",\"change\":\"removed\",\"proposition\":\"door-is-open\",\"value\":\"T\"}\n";
  text += "{\"type\":\"run-ended\",\"step\":" + n + ",\"reason\":\"the last agent has left\"}\n";
  const std::string ended = dir.file("ended.jsonl");
  write_file(ended, text);
  Outcome r = run("asn-log", {"summary", ended});
  CHECK(r.status == 0);
  std::vector<std::string> said;  // the words of the line that tells it
  for (const auto& l : lines(r.out))
    if (contains(l, "the run ends")) said = words(l);
  CHECK(said == std::vector<std::string>{"after", n, "the", "run", "ends:", "the", "last", "agent", "has", "left"});
  INFO(r.out);
  const auto goal = r.out.find("  door-is-open = T: achieved after step ");
  REQUIRE(goal != std::string::npos);
  const std::string verdict = r.out.substr(goal, r.out.find('\n', goal) - goal);
  CHECK(verdict.size() > 42);
  CHECK(verdict.substr(verdict.size() - 14) == ", then removed");
  // A skill that left with the run's end is not marked amputated in its row.
  CHECK(contains(r.out, "after " + n));
  CHECK(!contains(line_starting(r.out.substr(r.out.find("completions")), "open-door"), "(amputated)"));
}

TEST_CASE("a malformed or truncated line is reported with its line number, and the rest still works") {
  Scratch dir;
  std::string good = make_trace("dude-take2", dir);
  auto all = lines(read_file(good));
  REQUIRE(all.size() > 40);
  std::string bad = dir.file("bad.jsonl");
  std::string text;
  for (std::size_t i = 0; i < all.size(); ++i)
    text += (i == 29 ? all[i].substr(0, all[i].size() / 2) : all[i]) + "\n";  // line 30 cut
  write_file(bad, text);
  Outcome r = run("asn-log", {"summary", bad});
  CHECK(r.status == 1);
  CHECK(contains(r.err, "asn-log: " + bad + ":30: malformed JSON"));
  CHECK(lines(r.err).size() == 1);
  CHECK(contains(r.out, "selected open-door"));  // step 23, after the bad line
  CHECK(contains(r.out, "selected close-window"));

  // The file ends in the middle of its last line.
  std::string cut = dir.file("cut.jsonl");
  std::string whole = read_file(good);
  write_file(cut, whole.substr(0, whole.size() - 30));
  Outcome t = run("asn-log", {"summary", cut});
  CHECK(t.status == 1);
  CHECK(contains(t.err, cut + ":" + std::to_string(all.size()) + ": truncated record"));
  CHECK(contains(t.out, "selected close-window"));

  // Well-formed JSON that is not a record.
  write_file(bad, all[0] + "\n[1, 2]\n{\"type\":\"step\",\"step\":\"x\"}\n" + all[1] + "\n");
  Outcome j = run("asn-log", {"steps", bad});
  CHECK(j.status == 1);
  CHECK(contains(j.err, bad + ":2: a record must be a JSON object"));
  CHECK(contains(j.err, bad + ":3: record has no whole-number \"step\""));

  // Each command finishes its job; diff reports trouble with status 2.
  std::string png = dir.file("p.png");
  CHECK(run("asn-log", {"plot", cut, "-o", png}).status == 1);
  CHECK(png_of(read_file(png)).signature);
  CHECK(run("asn-log", {"diff", good, cut}).status == 2);
}

TEST_CASE("a line nested thousands deep is a bad line, not a crash, in every command that reads it") {
  Scratch dir;
  std::string good = make_trace("dude-take2", dir);
  auto all = lines(read_file(good));
  REQUIRE(all.size() > 40);
  // Printing, comparing or freeing such a value recursed once per level and overflowed the stack.
  std::string deep = std::string(300000, '[') + std::string(300000, ']');
  std::string bad = dir.file("deep.jsonl");
  std::string text;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i == 29) text += "{\"type\":\"param\",\"step\":0,\"name\":\"gamma\",\"value\":" + deep + "}\n";
    text += all[i] + "\n";
  }
  write_file(bad, text);
  const std::string why = bad + ":30: arrays and objects nested more than 64 deep: no registry writes such a record";
  Outcome r = run("asn-log", {"summary", bad});
  CHECK(r.status == 1);
  CHECK(lines(r.err) == std::vector<std::string>{"asn-log: " + why});
  CHECK(contains(r.out, "selected open-door"));  // after the bad line
  for (std::vector<std::string> args : {std::vector<std::string>{"steps", bad}, {"flows", bad, "--step", "1"},
                                        {"graph", bad, "-o", dir.file("net.dot")}}) {
    Outcome c = run("asn-log", args);
    CHECK(c.status == 1);
    CHECK(contains(c.err, why));
  }
  Outcome d = run("asn-log", {"diff", bad, bad});
  CHECK(d.status == 2);
  CHECK(contains(d.err, why));
  // 64 levels are read: the limit is far above the three a registry's records nest.
  write_file(bad, all[0] + "\n{\"type\":\"note\",\"step\":0,\"x\":" + std::string(63, '[') + std::string(63, ']') +
                      "}\n");
  CHECK(run("asn-log", {"summary", bad}).status == 0);
}

TEST_CASE("counts past an int's range in register and completed records are bad records, not wrapped") {
  Scratch dir;
  std::string trace = dir.file("counts.jsonl");
  const std::string sensor = "{\"type\":\"register\",\"step\":0,\"agent\":\"sensor\",\"proposition\":\"a\",\"value\":\"T\"}\n";
  auto skill = [](const std::string& name, const std::string& max) {
    return "{\"type\":\"register\",\"step\":0,\"agent\":\"skill\",\"name\":\"" + name +
           "\",\"condition\":[[\"a\",\"T\"]],\"add\":[[\"b\",\"T\"]],\"delete\":[],\"max_invocations\":" + max + "}\n";
  };
  // 4294967297 read as an int is 1: the skill was drawn with one invocation, without a word.
  write_file(trace, sensor + skill("s", "4294967297") + skill("t", "-4294967295") + skill("u", "2"));
  Outcome g = run("asn-log", {"graph", trace, "-o", dir.file("net.dot")});
  CHECK(g.status == 1);
  CHECK(contains(g.err, trace + ":2: register record: \"max_invocations\" is not a whole number from 1 to 2147483647"));
  CHECK(contains(g.err, trace + ":3: register record: \"max_invocations\" is not a whole number from 1 to 2147483647"));
  CHECK(lines(g.err).size() == 2);
  CHECK(!node_line(read_file(dir.file("net.dot")), "\"skill:u\"").empty());
  CHECK(node_line(read_file(dir.file("net.dot")), "\"skill:s\"").empty());
  // The reset formula's counts: 1e300 as an int is undefined behaviour.
  write_file(trace, sensor + skill("s", "3") +
                      "{\"type\":\"completed\",\"step\":0,\"skill\":\"s\",\"before\":1,\"activation\":0,"
                      "\"cur\":1e300,\"max\":3,\"true\":-1,\"made\":1}\n");
  Outcome s = run("asn-log", {"steps", trace});
  CHECK(s.status == 1);
  CHECK(contains(s.err, trace + ":3: completed record: \"cur\" is not a whole number from 0 to 2147483647"));
  CHECK(contains(s.err, trace + ":3: completed record: \"true\" is not a whole number from 0 to 2147483647"));
  CHECK(contains(s.out, "just reset skill <s>'s activation level to 0.0"));
}

TEST_CASE("a file that is no trace (the text log, say) lists its first 100 bad lines, then one line for the rest") {
  Scratch dir;
  std::string text_log = dir.file("dude.log");
  std::string text;
  for (int i = 0; i < 250; ++i) text += "skill <walk-to-door> = 11.268104\n";
  write_file(text_log, text);
  Outcome r = run("asn-log", {"summary", text_log});
  CHECK(r.status == 1);
  auto err = lines(r.err);
  REQUIRE(err.size() == 101);
  CHECK(contains(err[99], "asn-log: " + text_log + ":100: malformed JSON"));
  CHECK(err[100] == "asn-log: " + text_log +
                        ": more than 100 unreadable lines: the rest are not listed (is it a registry's .jsonl trace?)");
  CHECK(contains(r.out, "0 steps, 0 selections, 0 commands, 250 unreadable lines"));
  // plot reads it quietly first to learn the skills; it lists the bad lines all the same.
  Outcome p = run("asn-log", {"plot", text_log, "-o", dir.file("p.png")});
  CHECK(p.status == 1);
  auto perr = lines(p.err);
  REQUIRE(perr.size() == 102);
  CHECK(contains(perr[0], "asn-log: " + text_log + ":1: malformed JSON"));
  CHECK(perr[101] == "asn-log: " + text_log + ": no step records: nothing to plot");
}

TEST_CASE("usage errors exit 2, --help and --version answer") {
  Outcome none = run("asn-log", {});
  CHECK(none.status == 2);
  CHECK(contains(none.err, "usage: asn-log"));
  Outcome v = run("asn-log", {"--version"});
  CHECK(v.status == 0);
  REQUIRE(v.out.rfind("asn-log ", 0) == 0);
  CHECK(ends_with(v.out, "\n"));
  std::string version = v.out.substr(8, v.out.size() - 9);
  CHECK(!version.empty());
  CHECK(version.find_first_not_of("0123456789.") == std::string::npos);
  for (std::string sub : {"summary", "steps", "flows", "plot", "graph", "diff"}) {
    Outcome h = run("asn-log", {sub, "--help"});
    CHECK(h.status == 0);
    CHECK(contains(h.out, "usage: asn-log " + sub));
  }
  Outcome topic = run("asn-log", {"help", "flows"});
  CHECK(topic.status == 0);
  CHECK(contains(topic.out, "usage: asn-log flows"));
  for (std::string first : {"--version", "--help", "help"}) {
    Outcome extra = run("asn-log", {first, "extra"});
    CHECK(extra.status == 2);
    CHECK(contains(extra.err, "unexpected argument 'extra' after " + first));
  }
  Outcome unknown = run("asn-log", {"frobnicate"});
  CHECK(unknown.status == 2);
  CHECK(contains(unknown.err, "unknown command 'frobnicate'"));
  Outcome opt = run("asn-log", {"summary", "x.jsonl", "--bogus"});
  CHECK(opt.status == 2);
  CHECK(contains(opt.err, "unknown option '--bogus'"));
  Outcome step = run("asn-log", {"flows", "x.jsonl", "--step", "seven"});
  CHECK(step.status == 2);
  CHECK(contains(step.err, "--step wants a whole number"));
  Outcome missing = run("asn-log", {"summary", "no-such-run"});
  CHECK(missing.status == 1);
  CHECK(contains(missing.err, "no-such-run.jsonl"));
  // A folder would open and read as an empty run.
  Scratch dir;
  Outcome folder = run("asn-log", {"summary", dir.path + "/"});
  CHECK(folder.status == 1);
  CHECK(contains(folder.err, "cannot open " + dir.path + "/: it is a directory, not a run"));
}

TEST_CASE("a step over the registry's log-flow-limit: flows says so, steps prints the line, the rest works") {
  Scratch dir;
  write_file(dir.file("limit.tcl"),
             "ASNR-register-sensor a T\n"
             "ASNR-register-goal b T\n"
             "ASNR-register-skill s {{a T}} {{b T}}\n"
             "ASNR-set log-flow-limit 1\n"
             "ASNR-spread-for 2\n"
             "ASNR-set log-flow-limit 0\n"
             "ASNR-spread-for 1\n");
  REQUIRE(run("asnr", {"--script", dir.file("limit.tcl"), "--log-dir", dir.path}).status == 0);
  const std::string trace = dir.file("limit.jsonl");
  Outcome omitted = run("asn-log", {"flows", trace, "--step", "2"});
  CHECK(omitted.status == 1);
  CHECK(contains(omitted.err, "step 2 had 2 flows, more than the registry's log-flow-limit of 1"));
  CHECK(contains(omitted.err, "ASNR-set log-flow-limit 0"));
  Outcome listed = run("asn-log", {"flows", trace, "--step", "3"});
  CHECK(listed.status == 0);
  CHECK(contains(listed.out, "a -> s"));
  Outcome steps = run("asn-log", {"steps", trace, "--from", "1", "--to", "1"});
  CHECK(steps.status == 0);
  CHECK(contains(steps.out, "**** Time Step [1]:\n2 flows in this step, more than log-flow-limit 1: not listed"));
  CHECK(contains(read_file(dir.file("limit.log")), line_starting(steps.out, "2") + "\nSkills'"));
  CHECK(run("asn-log", {"summary", trace}).status == 0);
  CHECK(run("asn-log", {"graph", trace, "--step", "1", "-o", dir.file("g.dot")}).status == 0);
  CHECK(run("asn-log", {"plot", trace, "-o", dir.file("p.svg")}).status == 0);
}

namespace {

// The skill-to-skill links of a DOT graph, one "from -> to [label=...," each.
std::vector<std::string> skill_links(const std::string& dot) {
  std::vector<std::string> out;
  for (const auto& l : lines(dot))
    if (l.rfind("  \"skill:", 0) == 0 && contains(l, " -> \"skill:"))
      out.push_back(l.substr(2, l.find(", ") - 2) + (contains(l, "style=dashed") ? " inhibits" : ""));
  return out;
}

}  // namespace

TEST_CASE("graph draws exactly the links each semantics makes") {
  Scratch dir;
  const std::string skills =
      "ASNR-register-sensor q T\n"
      "ASNR-register-skill a {{q T}} {{p T}} {{r T}}\n"
      "ASNR-register-skill b {{p T} {r T}} {{s T}}\n"
      "ASNR-register-skill c {{p F}} {{q T}}\n"
      "ASNR-spread-for 1\n";
  write_file(dir.file("thesis.tcl"), skills);
  write_file(dir.file("effects.tcl"), "ASNR-set semantics effects\n" + skills);
  for (const char* run_name : {"thesis", "effects"})
    REQUIRE(run("asnr", {"--script", dir.file(std::string(run_name) + ".tcl"), "--log-dir", dir.path}).status == 0);

  // Thesis: through the proposition, whatever the value; a adds p, which b
  // and c need; c adds q, which a needs; a deletes r, which b needs.
  REQUIRE(run("asn-log", {"graph", dir.file("thesis.jsonl"), "-o", dir.file("t.dot")}).status == 0);
  CHECK(skill_links(read_file(dir.file("t.dot"))) ==
        std::vector<std::string>{R"("skill:a" -> "skill:b" [label="p")", R"("skill:a" -> "skill:c" [label="p")",
                                 R"("skill:b" -> "skill:a" [label="r" inhibits)", R"("skill:c" -> "skill:a" [label="q")"});

  // Effects: by exact pv; a's effects p := T and r := T are b's conditions,
  // c's q := T is a's; c needs p F, which a's p := T undoes.
  REQUIRE(run("asn-log", {"graph", dir.file("effects.jsonl"), "-o", dir.file("e.dot")}).status == 0);
  CHECK(skill_links(read_file(dir.file("e.dot"))) ==
        std::vector<std::string>{R"("skill:a" -> "skill:b" [label="p\nr")", R"("skill:c" -> "skill:a" [label="q")",
                                 R"("skill:c" -> "skill:a" [label="p" inhibits)"});
}

TEST_CASE("graph draws two goals whose names hold '=' as two nodes") {
  Scratch dir;
  // Goal a=b = c is achieved, goal a = b=c is not; s needs the first and achieves the second.
  write_file(dir.file("eq.tcl"),
             "ASNR-register-sensor a=b c\n"
             "ASNR-register-goal a=b c\n"
             "ASNR-register-goal a b=c\n"
             "ASNR-register-skill s {{a=b c}} {{a b=c}}\n"
             "ASNR-spread-for 1\n");
  REQUIRE(run("asnr", {"--script", dir.file("eq.tcl"), "--log-dir", dir.path}).status == 0);
  REQUIRE(run("asn-log", {"graph", dir.file("eq.jsonl"), "-o", dir.file("eq.dot")}).status == 0);
  const std::string dot = read_file(dir.file("eq.dot"));
  const std::string first = node_line(dot, R"("goal:a=b = c")"), second = node_line(dot, R"("goal:a = b=c")");
  INFO(dot);
  CHECK(contains(first, R"x(label="goal\na=b = c\n(achieved)")x"));
  CHECK(contains(second, R"(label="goal\na = b=c")"));
  CHECK(!contains(second, "(achieved)"));
  // s achieves the second only.
  CHECK(contains(dot, R"("skill:s" -> "goal:a = b=c" [dir=back)"));
  CHECK(!contains(dot, R"("skill:s" -> "goal:a=b = c")"));
}

TEST_CASE("a step record listing a skill twice is refused, the rest still read") {
  Scratch dir;
  std::string bad = dir.file("twice.jsonl");
  write_file(bad,
             "{\"type\":\"step\",\"step\":1,\"before\":{\"a\":1,\"b\":2,\"a\":3},\"after\":null,"
             "\"selected\":null,\"threshold\":45}\n"
             "{\"type\":\"step\",\"step\":2,\"before\":{\"a\":1,\"b\":2},\"after\":null,"
             "\"selected\":\"b\",\"threshold\":45}\n");
  Outcome r = run("asn-log", {"steps", bad});
  CHECK(r.status == 1);
  CHECK(contains(r.err, bad + ":1: step record: \"before\" lists skill 'a' twice"));
  CHECK(lines(r.err).size() == 1);
  CHECK(contains(r.out, "**** Time Step [2]:"));
  CHECK(!contains(r.out, "**** Time Step [1]:"));
}

TEST_CASE("plot refuses a PNG too tall for its legend and says how to draw one") {
  Scratch dir;
  write_file(dir.file("wide.tcl"),
             "ASNR-register-sensor p T\n"
             "for {set i 0} {$i < 2000} {incr i} {ASNR-register-skill s$i {{p T}} {{q T}}}\n"
             "ASNR-spread-for 2\n");
  REQUIRE(run("asnr", {"--script", dir.file("wide.tcl"), "--log-dir", dir.path}).status == 0);
  Outcome r = run("asn-log", {"plot", dir.file("wide.jsonl"), "-o", dir.file("w.png")});
  CHECK(r.status == 1);
  CHECK(contains(r.err, "2000 skills are more than one PNG holds (1914)"));
  CHECK(contains(r.err, "--skill S"));
  CHECK(contains(run("asn-log", {"plot", "--help"}).out, "at most 1914 skills"));
  Outcome some = run("asn-log", {"plot", dir.file("wide.jsonl"), "-o", dir.file("w.png"), "--skill", "s7",
                                 "--skill", "s1999"});
  INFO(some.err);
  CHECK(some.status == 0);
  CHECK(png_of(read_file(dir.file("w.png"))).signature);
}

TEST_CASE("summary counts the registrations before the first step on one line, refused ones between them or not") {
  Scratch dir;
  write_file(dir.file("refused.tcl"),
             "ASNR-register-sensor p T\n"
             "ASNR-register-sensor {a b} T\n"
             "ASNR-register-goal q T\n"
             "ASNR-register-skill s {{p T}} {{q T}}\n"
             "ASNR-register-skill s {{p T}} {{q T}}\n"
             "ASNR-set rate 5\n"
             "ASNR-register-skill t {{p T}} {{q T}}\n"
             "ASNR-spread-for 1\n");
  REQUIRE(run("asnr", {"--script", dir.file("refused.tcl"), "--log-dir", dir.path, "--keep-going"}).status == 1);
  Outcome r = run("asn-log", {"summary", dir.file("refused.jsonl")});
  INFO(r.out << r.err);
  CHECK(r.status == 0);
  // The two refusals and the tunable used to cut it into three lines.
  CHECK(contains(r.out, "  start      registered 1 sensor, 1 goal, 2 skills\n"));
  CHECK(r.out.find("registered") == r.out.rfind("registered"));
}

TEST_CASE("summary tells a goal two agents registered once: it is one goal") {
  Scratch dir;
  std::string trace = dir.file("shared.jsonl");
  write_file(trace,
             "{\"type\":\"register\",\"step\":0,\"agent\":\"sensor\",\"proposition\":\"door\",\"value\":\"F\"}\n"
             "{\"type\":\"register\",\"step\":0,\"agent\":\"goal\",\"proposition\":\"door\",\"value\":\"T\"}\n"
             "{\"type\":\"register\",\"step\":0,\"agent\":\"goal\",\"proposition\":\"door\",\"value\":\"T\"}\n"
             "{\"type\":\"step\",\"step\":1,\"before\":{},\"after\":null,\"selected\":null,\"threshold\":40.5}\n"
             "{\"type\":\"register\",\"step\":1,\"agent\":\"goal\",\"proposition\":\"door\",\"value\":\"T\"}\n");
  Outcome r = run("asn-log", {"summary", trace});
  INFO(r.out << r.err);
  CHECK(r.status == 0);
  CHECK(contains(r.out, "registered 1 sensor, 1 goal, 0 skills"));
  CHECK(!contains(r.out, "registered goal door = T"));
  const auto at = r.out.find("goals:\n");
  REQUIRE(at != std::string::npos);
  const std::string goals = r.out.substr(at);
  CHECK(goals.find("door = T") == goals.rfind("door = T"));
}

TEST_CASE("flows and summary take a log opened again mid-run at its threshold, not at theta") {
  Scratch dir;
  std::string trace = dir.file("reopened.jsonl");
  // As asnr writes it when its trace was renamed at step 3 (threshold 21.87) and theta is 30.
  write_file(trace,
             "{\"type\":\"reopened\",\"step\":3,\"threshold\":21.87,\"note\":\"the log file was removed or renamed\"}\n"
             "{\"type\":\"param\",\"step\":3,\"name\":\"theta\",\"value\":30}\n"
             "{\"type\":\"register\",\"step\":3,\"agent\":\"sensor\",\"proposition\":\"a\",\"value\":\"T\"}\n"
             "{\"type\":\"register\",\"step\":3,\"agent\":\"skill\",\"name\":\"s\",\"condition\":[[\"a\",\"T\"]],"
             "\"add\":[],\"delete\":[],\"max_invocations\":3}\n"
             "{\"type\":\"command\",\"step\":3,\"command\":\"ASNR-spread-for 2\"}\n"
             "{\"type\":\"step\",\"step\":4,\"before\":{\"s\":40},\"after\":{\"s\":20},\"selected\":\"s\",\"threshold\":30,"
             "\"flows\":[{\"from\":\"a\",\"to\":\"s\",\"kind\":\"state\",\"amount\":20,\"via\":\"a\"}]}\n"
             "{\"type\":\"command\",\"step\":4,\"command\":\"ASNR-set theta 10\"}\n"
             "{\"type\":\"param\",\"step\":4,\"name\":\"theta\",\"value\":10}\n"
             "{\"type\":\"step\",\"step\":5,\"before\":{\"s\":40},\"after\":{\"s\":20},\"selected\":null,\"threshold\":9,"
             "\"flows\":[{\"from\":\"a\",\"to\":\"s\",\"kind\":\"state\",\"amount\":20,\"via\":\"a\"}]}\n");
  Outcome flows = run("asn-log", {"flows", trace, "--step", "4"});
  INFO(flows.out << flows.err);
  CHECK(flows.status == 0);
  CHECK(contains(flows.out, "threshold in force: 21.87;"));
  Outcome summary = run("asn-log", {"summary", trace});
  INFO(summary.out << summary.err);
  CHECK(contains(summary.out, "selected s (activation 20, threshold 21.87)"));
  // A theta set after the replay is a change of the threshold, as at any other time.
  Outcome later = run("asn-log", {"flows", trace, "--step", "5"});
  INFO(later.out << later.err);
  CHECK(contains(later.out, "threshold in force: 10;"));
}

TEST_CASE("steps tells a command's error where the text log does") {
  Scratch dir;
  std::string trace = dir.file("failed.jsonl");
  write_file(trace,
             "{\"type\":\"command\",\"step\":0,\"command\":\"ASNR-register-sensor a T\"}\n"
             "{\"type\":\"register\",\"step\":0,\"agent\":\"sensor\",\"proposition\":\"a\",\"value\":\"T\"}\n"
             "{\"type\":\"command\",\"step\":0,\"command\":\"ASNR-mark-skill-as-completed s\"}\n"
             "{\"type\":\"error\",\"step\":0,\"command\":\"ASNR-mark-skill-as-completed s\","
             "\"error\":\"ASNR-mark-skill-as-completed: no skill \\\"s\\\"\"}\n");
  Outcome r = run("asn-log", {"steps", trace});
  INFO(r.out << r.err);
  CHECK(r.status == 0);
  CHECK(r.out ==
        "Evaluating command: ASNR-register-sensor a T\n"
        "registered sensor <a> with value <T>.\n"
        "Evaluating command: ASNR-mark-skill-as-completed s\n"
        "error: ASNR-mark-skill-as-completed: no skill \"s\"\n");
}

TEST_CASE("a log switched on again mid-run: the network it goes on with is rebuilt, not told as news") {
  Scratch dir;
  std::string trace = dir.file("gap.jsonl");
  // As asnr writes it: logging off after step 1, skill u amputated and t registered meanwhile,
  // the trace switched on again at step 3 (threshold 36.45).
  write_file(trace,
             "{\"type\":\"register\",\"step\":0,\"agent\":\"sensor\",\"proposition\":\"a\",\"value\":\"T\"}\n"
             "{\"type\":\"register\",\"step\":0,\"agent\":\"skill\",\"name\":\"s\",\"condition\":[[\"a\",\"T\"]],"
             "\"add\":[],\"delete\":[],\"max_invocations\":3}\n"
             "{\"type\":\"register\",\"step\":0,\"agent\":\"skill\",\"name\":\"u\",\"condition\":[],"
             "\"add\":[],\"delete\":[],\"max_invocations\":3}\n"
             "{\"type\":\"step\",\"step\":1,\"before\":{\"s\":20,\"u\":0},\"after\":null,\"selected\":null,\"threshold\":40.5,"
             "\"flows\":[{\"from\":\"a\",\"to\":\"s\",\"kind\":\"state\",\"amount\":20,\"via\":\"a\"}]}\n"
             "{\"type\":\"command\",\"step\":1,\"command\":\"ASNR-set logging off\"}\n"
             "{\"type\":\"reopened\",\"step\":3,\"threshold\":36.45,\"note\":\"logging was switched off and on again\"}\n"
             "{\"type\":\"param\",\"step\":3,\"name\":\"theta\",\"value\":45}\n"
             "{\"type\":\"register\",\"step\":3,\"agent\":\"sensor\",\"proposition\":\"a\",\"value\":\"T\"}\n"
             "{\"type\":\"register\",\"step\":3,\"agent\":\"skill\",\"name\":\"s\",\"condition\":[[\"a\",\"T\"]],"
             "\"add\":[],\"delete\":[],\"max_invocations\":3}\n"
             "{\"type\":\"register\",\"step\":3,\"agent\":\"skill\",\"name\":\"t\",\"condition\":[[\"a\",\"T\"]],"
             "\"add\":[],\"delete\":[],\"max_invocations\":3}\n"
             "{\"type\":\"tunable\",\"step\":3,\"name\":\"logging\",\"value\":\"jsonl\"}\n"
             "{\"type\":\"command\",\"step\":3,\"command\":\"ASNR-spread-for 1\"}\n"
             "{\"type\":\"step\",\"step\":4,\"before\":{\"s\":40,\"t\":30},\"after\":null,\"selected\":\"s\",\"threshold\":45,"
             "\"flows\":[{\"from\":\"a\",\"to\":\"s\",\"kind\":\"state\",\"amount\":10,\"via\":\"a\"}]}\n");
  Outcome summary = run("asn-log", {"summary", trace});
  INFO(summary.out << summary.err);
  CHECK(summary.status == 0);
  CHECK(contains(summary.out, "after 3    the log goes on here: logging was switched off and on again"));
  // The start's registrations are told once, the replayed ones not at all.
  CHECK(summary.out.find("registered") == summary.out.rfind("registered"));
  CHECK(contains(summary.out, "start      registered 1 sensor, 0 goals, 2 skills"));
  CHECK(!contains(summary.out, "set theta"));
  CHECK(contains(summary.out, "selected s (activation 40, threshold 36.45)"));
  CHECK(contains(line_starting(summary.out, "u"), "(amputated)"));  // gone meanwhile: not in the replay
  CHECK(!contains(line_starting(summary.out, "s"), "(amputated)"));
  Outcome flows = run("asn-log", {"flows", trace, "--step", "4"});
  INFO(flows.out << flows.err);
  CHECK(flows.status == 0);
  CHECK(contains(flows.out, "threshold in force: 36.45;"));
  Outcome graph = run("asn-log", {"graph", trace, "-o", dir.file("gap.dot")});
  INFO(graph.err);
  CHECK(graph.status == 0);
  const std::string dot = read_file(dir.file("gap.dot"));
  CHECK(!node_line(dot, "\"skill:t\"").empty());
  CHECK(node_line(dot, "\"skill:u\"").empty());
  Outcome steps = run("asn-log", {"steps", trace, "--from", "4"});
  INFO(steps.out << steps.err);
  CHECK(steps.status == 0);
  CHECK(contains(steps.out, "logging was switched off and on again (threshold 36.450000):\n"));
  CHECK(contains(steps.out, "registered skill <t>."));
}

TEST_CASE("plot draws a skill whose name begins with a quote") {
  Scratch dir;
  std::string trace = dir.file("quotes.jsonl");
  // Names may hold ' (and `): gnuplot reads a title that begins '' as an empty string.
  write_file(trace,
             "{\"type\":\"register\",\"step\":0,\"agent\":\"skill\",\"name\":\"'q'\",\"condition\":[],"
             "\"add\":[],\"delete\":[],\"max_invocations\":3}\n"
             "{\"type\":\"register\",\"step\":0,\"agent\":\"skill\",\"name\":\"it's`x`\",\"condition\":[],"
             "\"add\":[],\"delete\":[],\"max_invocations\":3}\n"
             "{\"type\":\"step\",\"step\":1,\"before\":{\"'q'\":0,\"it's`x`\":0},\"after\":null,\"selected\":null,"
             "\"threshold\":40.5}\n");
  Outcome r = run("asn-log", {"plot", trace, "-o", dir.file("q.svg")});
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  const std::string svg = svg_text(read_file(dir.file("q.svg")));
  CHECK(contains(svg, ">'q'<"));
  CHECK(contains(svg, ">it's`x`<"));
}

namespace {

// The column (counted in characters, CJK ones two wide) where `part` begins in `line`.
std::size_t column_of(const std::string& line, const std::string& part) {
  std::size_t at = line.find(part), col = 0;
  for (std::size_t i = 0; i < at && i < line.size(); ++i) {
    auto b = static_cast<unsigned char>(line[i]);
    if ((b & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte
    col += b >= 0xE3 && b <= 0xE9 ? 2 : 1;  // U+3000..U+9FFF: CJK, two columns
  }
  return col;
}

}  // namespace

TEST_CASE("summary and flows keep their columns with goal flows and names in UTF-8") {
  Scratch dir;
  write_file(dir.file("wide.tcl"),
             "ASNR-register-sensor a T\n"
             "ASNR-register-goal b T\n"
             "ASNR-register-skill plain-skill {{a T}} {{b T}}\n"
             "ASNR-register-skill \u00fcn\u00ef-\u6280\u80fd {{a T}} {{b T}}\n"
             "ASNR-spread-for 2\n");
  REQUIRE(run("asnr", {"--script", dir.file("wide.tcl"), "--log-dir", dir.path}).status == 0);
  const std::string trace = dir.file("wide.jsonl"), wide = "\u00fcn\u00ef-\u6280\u80fd";

  Outcome summary = run("asn-log", {"summary", trace});
  REQUIRE(summary.status == 0);
  std::string plain_row = line_starting(summary.out, "plain-skill"), wide_row = line_starting(summary.out, wide);
  REQUIRE(!plain_row.empty());
  REQUIRE(!wide_row.empty());
  // Both rows' selection counts end in the same column as the header's "selected".
  std::string header = line_starting(summary.out, "skill");
  CHECK(column_of(plain_row, " 0 ") + 1 == column_of(header, "selected") + 7);
  CHECK(column_of(wide_row, " 0 ") + 1 == column_of(header, "selected") + 7);

  Outcome flows = run("asn-log", {"flows", trace, "--step", "2"});
  INFO(flows.out << flows.err);
  REQUIRE(flows.status == 0);
  // Every flow's amount starts in one column: state lines, and goal lines with their " = T".
  std::vector<std::size_t> amounts;
  for (const auto& l : lines(flows.out))
    if (contains(l, " -> ")) amounts.push_back(column_of(l, " +") + 1);
  REQUIRE(amounts.size() == 4);
  for (auto c : amounts) CHECK(c == amounts[0]);
  // The ranking's gains, right-aligned, end in one column.
  std::string ranked_plain = line_starting(flows.out, "plain-skill"), ranked_wide = line_starting(flows.out, wide);
  REQUIRE(!ranked_wide.empty());
  auto end_of_gain = [](const std::string& l) {
    std::size_t at = l.find(" +");
    return column_of(l, " +") + l.substr(at + 1).find(' ');
  };
  CHECK(end_of_gain(ranked_plain) == end_of_gain(ranked_wide));
}

TEST_CASE("summary tells a goal removed and registered again as one goal, with one verdict") {
  Scratch dir;
  write_file(dir.file("again.tcl"),
             "ASNR-register-sensor a T\n"
             "ASNR-register-sensor b F\n"
             "ASNR-register-goal b T\n"
             "ASNR-register-skill s {{a T}} {{b T}}\n"
             "ASNR-spread-for 2\n"
             "ASNR-amputate {b T}\n"
             "ASNR-spread-for 2\n"
             "ASNR-register-goal b T\n"
             "ASNR-spread-for 2\n"
             "ASNR-update-sensor-value {b T}\n"
             "ASNR-spread-for 1\n");
  REQUIRE(run("asnr", {"--script", dir.file("again.tcl"), "--log-dir", dir.path}).status == 0);
  Outcome r = run("asn-log", {"summary", dir.file("again.jsonl")});
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  CHECK(contains(r.out, "  after 2    goal b = T removed\n  after 4    registered goal b = T\n"));
  CHECK(contains(r.out, "\ngoals:\n  b = T: achieved after step 6\n\n"));
}

TEST_CASE("a skill still executing when its log goes on again is executing in flows, graph and summary") {
  Scratch dir;
  // s is selected at step 9, while the logs are off, and never completes; they go on after step 12.
  write_file(dir.file("busy.tcl"),
             "ASNR-register-sensor a T\n"
             "ASNR-register-goal b T\n"
             "ASNR-register-skill s {{a T}} {{b T}}\n"
             "ASNR-set logging off\n"
             "ASNR-spread-for 12\n"
             "ASNR-set logging all\n"
             "ASNR-spread-for 1\n");
  REQUIRE(run("asnr", {"--script", dir.file("busy.tcl"), "--log-dir", dir.path}).status == 0);
  const std::string trace = dir.file("busy.jsonl");
  REQUIRE(!contains(read_file(trace), "\"selected\":\"s\""));
  CHECK(contains(read_file(trace), "\"name\":\"s\",\"condition\":[[\"a\",\"T\"]],\"add\":[[\"b\",\"T\"]],"
                                   "\"delete\":[],\"max_invocations\":3,\"executing\":true}"));
  Outcome flows = run("asn-log", {"flows", trace, "--step", "13"});
  INFO(flows.out << flows.err);
  REQUIRE(flows.status == 0);
  CHECK(ends_with(line_starting(flows.out, "s"), "  executing"));
  REQUIRE(run("asn-log", {"graph", trace, "--step", "13", "-o", dir.file("busy.dot")}).status == 0);
  CHECK(contains(node_line(read_file(dir.file("busy.dot")), "\"skill:s\""), "(executing)"));
  // summary: the registrations before the first step are told once, though the network is
  // told again, and s is still executing where the trace ends (selected while logs were off).
  Outcome summary = run("asn-log", {"summary", trace});
  INFO(summary.out);
  REQUIRE(summary.status == 0);
  CHECK(contains(summary.out, "registered 1 sensor, 1 goal, 1 skill\n"));
  CHECK(contains(summary.out, "\nstill executing where the trace ends: s\n"));
  CHECK(contains(summary.out, "the log goes on here: "));
}

TEST_CASE("summary names the skills still executing where a trace ends, with their selections") {
  Scratch dir;
  const std::string net =
      "ASNR-register-sensor a T\n"
      "ASNR-register-goal b T\n"
      "ASNR-register-skill s {{a T}} {{b T}}\n"
      "ASNR-spread-for 9\n"
      "ASNR-mark-skill-as-completed s\n";
  // Selected again after its completion, and never completed again.
  write_file(dir.file("open.tcl"), net + "ASNR-spread-for 9\n");
  write_file(dir.file("done.tcl"), net);
  REQUIRE(run("asnr", {"--script", dir.file("open.tcl"), "--log-dir", dir.path}).status == 0);
  REQUIRE(run("asnr", {"--script", dir.file("done.tcl"), "--log-dir", dir.path}).status == 0);
  const std::string trace = read_file(dir.file("open.jsonl"));
  std::string at = trace.substr(0, trace.rfind("\"selected\":\"s\""));
  REQUIRE(contains(at, "\"type\":\"completed\""));  // the last selection came after the completion
  at = at.substr(at.rfind("\"step\":") + 7);
  at = at.substr(0, at.find(','));
  Outcome open = run("asn-log", {"summary", dir.file("open.jsonl")});
  INFO(open.out);
  REQUIRE(open.status == 0);
  CHECK(contains(open.out, "\nstill executing where the trace ends: s (selected at step " + at + ")\n"));
  Outcome done = run("asn-log", {"summary", dir.file("done.jsonl")});
  INFO(done.out);
  REQUIRE(done.status == 0);
  CHECK(contains(done.out, "completed s"));
  CHECK_FALSE(contains(done.out, "still executing"));
}

TEST_CASE("steps tells the agents a served registry amputated, as its text log does") {
  Scratch dir;
  // As a served registry writes them: a skill that unregistered, then the agents of a
  // connection that broke, each amputated-agent record before the network's amputation.
  write_file(dir.file("served.jsonl"),
             "{\"type\":\"register\",\"step\":0,\"agent\":\"sensor\",\"proposition\":\"a\",\"value\":\"T\"}\n"
             "{\"type\":\"register\",\"step\":0,\"agent\":\"goal\",\"proposition\":\"b\",\"value\":\"T\"}\n"
             "{\"type\":\"register\",\"step\":0,\"agent\":\"skill\",\"name\":\"s\",\"condition\":[[\"a\",\"T\"]],"
             "\"add\":[[\"b\",\"T\"]],\"delete\":[],\"max_invocations\":3}\n"
             "{\"type\":\"register\",\"step\":0,\"agent\":\"skill\",\"name\":\"t\",\"condition\":[[\"a\",\"T\"]],"
             "\"add\":[[\"b\",\"T\"]],\"delete\":[],\"max_invocations\":3}\n"
             "{\"type\":\"step\",\"step\":1,\"before\":{\"s\":90,\"t\":90},\"after\":{\"s\":20,\"t\":20},"
             "\"selected\":null,\"threshold\":40.5}\n"
             "{\"type\":\"amputated-agent\",\"step\":1,\"agent\":\"skill <s>\",\"reason\":\"unregistered by its agent\"}\n"
             "{\"type\":\"amputated\",\"step\":1,\"agent\":\"skill\",\"name\":\"s\"}\n"
             "{\"type\":\"step\",\"step\":2,\"before\":{\"t\":90},\"after\":{\"t\":20},\"selected\":null,"
             "\"threshold\":36.45}\n"
             "{\"type\":\"amputated-agent\",\"step\":2,\"agent\":\"control agent 1\",\"reason\":\"connection broke\"}\n"
             "{\"type\":\"amputated-agent\",\"step\":2,\"agent\":\"goal <b T>\",\"reason\":\"connection broke\"}\n"
             "{\"type\":\"goal\",\"step\":2,\"change\":\"removed\",\"proposition\":\"b\",\"value\":\"T\"}\n");
  Outcome all = run("asn-log", {"steps", dir.file("served.jsonl")});
  INFO(all.out << all.err);
  REQUIRE(all.status == 0);
  CHECK(contains(all.out, "amputating agent <s>: unregistered by its agent\namputated skill <s> from the skill network.\n"));
  CHECK(contains(all.out, "amputating agent <control-1>: connection broke\n"));
  CHECK(contains(all.out, "amputating agent <b T>: connection broke\n"));
  // --skill t leaves out the other skill's amputation, not the other agents'.
  Outcome only_t = run("asn-log", {"steps", dir.file("served.jsonl"), "--skill", "t"});
  REQUIRE(only_t.status == 0);
  CHECK_FALSE(contains(only_t.out, "amputating agent <s>"));
  CHECK(contains(only_t.out, "amputating agent <b T>: connection broke\n"));
}

TEST_CASE("summary tells a skill whose execution failed before the completion that ends it") {
  Scratch dir;
  write_file(dir.file("fail.tcl"),
             "ASNR-register-sensor a T\n"
             "ASNR-register-goal b T\n"
             "ASNR-register-skill s {{a T}} {{b T}}\n"
             "ASNR-spread-for 9\n");
  REQUIRE(run("asnr", {"--script", dir.file("fail.tcl"), "--log-dir", dir.path}).status == 0);
  std::string trace = read_file(dir.file("fail.jsonl"));
  REQUIRE(contains(trace, "\"selected\":\"s\""));
  // What a served registry writes when the body's ASNA-execute is answered with an error.
  trace += "{\"type\":\"execute-failed\",\"step\":9,\"skill\":\"s\",\"reason\":\"its ASNA-execute was "
           "answered with an error\"}\n";
  trace += "{\"type\":\"completed\",\"step\":9,\"skill\":\"s\",\"before\":20,\"activation\":20,\"cur\":0,"
           "\"max\":3,\"true\":0,\"made\":1}\n";
  write_file(dir.file("failed.jsonl"), trace);
  Outcome r = run("asn-log", {"summary", dir.file("failed.jsonl")});
  INFO(r.out);
  REQUIRE(r.status == 0);
  const std::string failed = line_starting(r.out, "after");
  CHECK(words(failed) == std::vector<std::string>{"after", "9", "did", "not", "execute", "s:", "its",
                                                  "ASNA-execute", "was", "answered", "with", "an",
                                                  "error"});
  const auto at = r.out.find("did not execute s");
  REQUIRE(at != std::string::npos);
  CHECK(r.out.find("completed s: activation 20 -> 20") > at);
}

TEST_CASE("steps writes a failed execution's line as the registry's text log does") {
  Scratch dir;
  write_file(dir.file("fail.tcl"),
             "ASNR-register-sensor a T\n"
             "ASNR-register-goal b T\n"
             "ASNR-register-skill s {{a T}} {{b T}}\n"
             "ASNR-spread-for 9\n");
  REQUIRE(run("asnr", {"--script", dir.file("fail.tcl"), "--log-dir", dir.path}).status == 0);
  std::string trace = read_file(dir.file("fail.jsonl"));
  trace += "{\"type\":\"execute-failed\",\"step\":9,\"skill\":\"s\",\"reason\":\"its ASNA-execute was "
           "answered with an error\"}\n";
  trace += "{\"type\":\"completed\",\"step\":9,\"skill\":\"s\",\"before\":20,\"activation\":20,\"cur\":0,"
           "\"max\":3,\"true\":0,\"made\":1}\n";
  write_file(dir.file("failed.jsonl"), trace);
  const std::string said =
      "\nskill <s> did not execute: its ASNA-execute was answered with an error; its execution ends "
      "as a completion would\n";
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, std::vector<std::string>{"--skill", "s"}}) {
    std::vector<std::string> words{"steps", dir.file("failed.jsonl"), "--from", "9"};
    words.insert(words.end(), extra.begin(), extra.end());
    Outcome r = run("asn-log", words);
    INFO(r.out);
    CHECK(r.status == 0);
    CHECK(contains(r.out, said));
  }
}
