// asn-log graph RUN -o FILE.png|FILE.svg|FILE.dot [--step N]: the skill
// network as Graphviz draws it. The network is rebuilt from the trace's
// registrations and amputations (up to step N when given); links follow
// the run's semantics, styled as in the thesis' figures: solid arrows
// excite, dashed ones inhibit.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "mirror.hpp"
#include "output.hpp"
#include "run_reader.hpp"
#include "spawn.hpp"

namespace asn::logtool {

namespace {

const char* kHelp =
    "usage: asn-log graph RUN -o FILE.png|FILE.svg|FILE.dot [--step N]\n"
    "Draws the skill network: sensors (ellipses, left), skills (boxes), goals (octagons,\n"
    "right). Solid arrows are excitatory links (sensor to skill, skill to successor\n"
    "labelled with the proposition, goal to the skills that achieve it, followers in\n"
    "bold); dashed ones ending in a bar are inhibitory (conflicters, protected goals).\n"
    "Links follow the run's semantics (thesis: through propositions, whatever the value).\n"
    "  -o FILE    .png or .svg (rendered by Graphviz dot), or .dot (the graph's text)\n"
    "  --step N   the network as it was at step N, skills filled by their activation\n"
    "             after that step (the selected one outlined thick), sensors with their\n"
    "             values, true conditions' links dark and achieved goals green;\n"
    "             without it, the network as it was at the run's last step\n";

using asn::net::PvList;
using asn::net::Semantics;
using asn::net::SkillInfo;

// Text from the trace inside a DOT string: quotes and backslashes escaped.
std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

// A DOT string of already escaped text (which may hold \n line breaks).
std::string q(const std::string& escaped) { return "\"" + escaped + "\""; }

std::string skill_id(const std::string& n) { return q("skill:" + esc(n)); }
std::string sensor_id(const std::string& p) { return q("sensor:" + esc(p)); }
// A goal as "p = v": names hold no space, so no two goals share an id ("a=b" = "c" and "a" = "b=c"
// both made goal:a=b=c, and were drawn as one node).
std::string goal_id(const std::string& p, const std::string& v) { return q("goal:" + esc(p) + " = " + esc(v)); }

// One drawn link between two skills, with every proposition it goes through.
struct Link {
  std::set<std::string> via;
};
enum class LinkKind { successor, conflicter };
using LinkMap = std::map<std::tuple<std::string, std::string, LinkKind>, Link>;

// Entries by proposition (or exact pv): which skill has one there, and its
// value, so the links cost in proportion to their number rather than to
// the square of the skills.
struct Holder {
  const SkillInfo* skill;
  const std::string* value;
};
using Index = std::unordered_map<std::string, std::vector<Holder>>;

const std::vector<Holder>& holders(const Index& index, const std::string& key) {
  static const std::vector<Holder> none;
  auto it = index.find(key);
  return it == index.end() ? none : it->second;
}

std::string pv_key(const asn::net::PvPair& e) { return e.proposition + '\0' + e.value; }

// algorithm.md B: links go through the proposition only, self-links allowed
// for successors; no skill inhibits itself.
void links_thesis(const std::vector<SkillInfo>& skills, LinkMap& out) {
  Index needs, deletes;
  for (const auto& y : skills) {
    for (const auto& c : y.condition) needs[c.proposition].push_back({&y, &c.value});
    for (const auto& d : y.del) deletes[d.proposition].push_back({&y, &d.value});
  }
  for (const auto& x : skills) {
    for (const auto& a : x.add)
      for (const Holder& y : holders(needs, a.proposition))
        out[{x.name, y.skill->name, LinkKind::successor}].via.insert(a.proposition);
    for (const auto& c : x.condition)
      for (const Holder& y : holders(deletes, c.proposition))
        if (y.skill != &x)
          out[{x.name, y.skill->name, LinkKind::conflicter}].via.insert(c.proposition);
  }
}

// algorithm.md C: add and delete entries are effects p := v, matched by
// exact pv; never a link to oneself.
void links_effects(const std::vector<SkillInfo>& skills, LinkMap& out) {
  Index needs, changes;  // conditions by exact pv; effects by proposition
  for (const auto& y : skills) {
    for (const auto& c : y.condition) needs[pv_key(c)].push_back({&y, &c.value});
    for (const PvList* l : {&y.add, &y.del})
      for (const auto& e : *l) changes[e.proposition].push_back({&y, &e.value});
  }
  for (const auto& x : skills) {
    for (const PvList* l : {&x.add, &x.del})
      for (const auto& e : *l)
        for (const Holder& y : holders(needs, pv_key(e)))
          if (y.skill != &x)
            out[{x.name, y.skill->name, LinkKind::successor}].via.insert(e.proposition);
    for (const auto& c : x.condition)
      for (const Holder& y : holders(changes, c.proposition))
        if (y.skill != &x && *y.value != c.value)
          out[{x.name, y.skill->name, LinkKind::conflicter}].via.insert(c.proposition);
  }
}

std::string join(const std::set<std::string>& s) {
  std::string out;
  for (const auto& v : s) out += (out.empty() ? "" : "\\n") + esc(v);
  return out;
}

// White to orange by the share of the step's highest activation.
std::string heat(double a, double top) {
  double t = top > 0 ? std::clamp(a / top, 0.0, 1.0) : 0.0;
  auto mix = [&](int from, int to) { return static_cast<int>(from + (to - from) * t + 0.5); };
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", mix(255, 0xf0), mix(255, 0x8c), mix(255, 0x3c));
  return buf;
}

struct Picture {
  const Mirror& mirror;
  std::string title;
  const StepRecord* step = nullptr;  // colour by this step when set
  std::set<std::string> executing;
};

void write_dot(std::ostream& o, const Picture& pic, int dpi) {
  const auto& net = pic.mirror.net();
  auto skills = net.skills();
  auto sensors = net.sensors();
  auto goals = net.goals();
  bool thesis = net.params().semantics == Semantics::thesis;

  o << "digraph " << q(esc(pic.title)) << " {\n"
    << "  graph [rankdir=LR, fontname=\"Helvetica\", fontsize=13, labelloc=t, nodesep=0.25,"
       " ranksep=0.7, label=" << q(esc(pic.title) + "\\n" + (thesis ? "thesis" : "effects") +
                                   " semantics; solid: excitatory, dashed: inhibitory") << (dpi ? ", dpi=" + std::to_string(dpi) : "") << "];\n"
    << "  node [fontname=\"Helvetica\", fontsize=11];\n"
    << "  edge [fontname=\"Helvetica\", fontsize=8, arrowsize=0.7];\n";

  std::map<std::string, double> level;
  double top = 0;
  if (pic.step)
    for (const auto& l : final_levels(*pic.step)) {
      level[l.skill] = l.activation;
      top = std::max(top, l.activation);
    }

  for (const auto& s : sensors)
    o << "  " << sensor_id(s.proposition) << " [shape=ellipse, style=filled, fillcolor=\"#eef3fb\","
      << " label=" << q(esc(s.proposition + " = " + s.value)) << "];\n";
  for (const auto& g : goals)
    o << "  " << goal_id(g.proposition, g.value) << " [shape=doubleoctagon, style=filled, fillcolor="
      << (g.achieved ? "\"#b7e4c7\"" : "\"#f3f3f3\"")
      << ", label=" << q("goal\\n" + esc(g.proposition + " = " + g.value) + (g.achieved ? "\\n(achieved)" : ""))
      << "];\n";

  for (const auto& k : skills) {
    std::string label = esc(k.name);
    std::string fill = "#ffffff";
    std::string extra;
    if (pic.step) {
      auto it = level.find(k.name);
      if (it != level.end()) {
        label += "\\n" + short_number(it->second);
        fill = heat(it->second, top);
      }
      if (pic.step->selected == k.name) extra += ", penwidth=3";
      if (pic.executing.count(k.name)) label += "\\n(executing)";
    }
    if (k.disabled) {
      label += "\\n(disabled)";
      extra += ", color=\"#999999\", fontcolor=\"#666666\"";
    }
    o << "  " << skill_id(k.name) << " [shape=box, style=\"rounded,filled" << (k.disabled ? ",dashed" : "")
      << "\", fillcolor=\"" << fill << "\", label=" << q(label) << extra << "];\n";
  }

  // Sensors feed the skills that name them in a condition.
  for (const auto& k : skills)
    for (const auto& c : k.condition) {
      auto v = net.sensor_value(c.proposition);
      if (!v) continue;
      bool on = *v == c.value;
      std::string colour = pic.step ? (on ? "#333333" : "#cccccc") : "#888888";
      o << "  " << sensor_id(c.proposition) << " -> " << skill_id(k.name) << " [color=\"" << colour
        << "\"" << (c.value != "T" ? ", label=" + q("= " + esc(c.value)) : "") << "];\n";
    }

  // Goals: drawn from the right (dir=back) so they sit after the skills.
  for (const auto& g : goals)
    for (const auto& k : skills) {
      asn::net::PvPair pv{g.proposition, g.value};
      bool achiever = std::find(k.add.begin(), k.add.end(), pv) != k.add.end() ||
                      (!thesis && std::find(k.del.begin(), k.del.end(), pv) != k.del.end());
      bool undoer = false;
      if (thesis) {
        undoer = std::find(k.del.begin(), k.del.end(), pv) != k.del.end();
      } else {
        for (const auto* l : {&k.add, &k.del})
          for (const auto& e : *l) undoer = undoer || (e.proposition == g.proposition && e.value != g.value);
      }
      if (achiever)
        o << "  " << skill_id(k.name) << " -> " << goal_id(g.proposition, g.value)
          << " [dir=back, color=\"#2f855a\", penwidth=1.5];\n";
      if (undoer)
        o << "  " << skill_id(k.name) << " -> " << goal_id(g.proposition, g.value)
          << " [dir=back, arrowtail=tee, style=dashed, color=\"#2f855a\"];\n";
    }

  LinkMap links;
  if (thesis) links_thesis(skills, links);
  else links_effects(skills, links);
  for (const auto& [key, link] : links) {
    const auto& [from, to, kind] = key;
    bool inhibit = kind == LinkKind::conflicter;
    o << "  " << skill_id(from) << " -> " << skill_id(to) << " [label=" << q(join(link.via))
      << (inhibit ? ", style=dashed, arrowhead=tee, color=\"#c53030\", fontcolor=\"#c53030\""
                  : ", color=\"#2b6cb0\", fontcolor=\"#2b6cb0\"")
      << "];\n";
  }
  for (const auto& k : skills)
    for (const auto& [to, w] : k.followers)
      o << "  " << skill_id(k.name) << " -> " << skill_id(to) << " [style=bold, color=\"#6b46c1\", label="
        << q("follower" + (w != 1.0 ? " x" + short_number(w) : "")) << "];\n";
  o << "}\n";
}

}  // namespace

int cmd_graph(const Words& words) {
  Args args = parse_args(words, {{"-o", true}, {"--step", true}});
  if (args.help) {
    std::cout << kHelp;
    return kOk;
  }
  expect_positional(args, 1, "RUN");
  if (!args.has("-o")) throw UsageError("-o FILE.png, FILE.svg or FILE.dot is required");
  std::string out = args.value("-o");
  Format format = format_of(out, /*allow_dot=*/true);
  bool at_step = args.has("--step");
  std::uint64_t wanted = args.number("--step", 0);
  RunReader reader(resolve_run(args.positional[0]), /*skip_flows=*/true);

  Mirror mirror;
  Picture pic{mirror, reader.path(), nullptr, {}};
  std::set<std::string> executing;
  StepRecord s, found;
  bool have_step = false;
  std::uint64_t last = 0;
  auto apply = [&](const Record& rec) {
    track_executing(rec, executing);
    std::string why = mirror.apply(rec);
    if (!why.empty() && rec.type != "param") reader.complain(rec.line, rec.type + " record: " + why);
  };
  // Events logged after step N-1 happened before step N: they shape it.
  // Without --step the network drawn is the one of the last step: the
  // events after it (a served run ends with its agents leaving, which
  // would leave nothing to draw) wait for a step that never comes.
  std::vector<Record> pending;
  auto event = [&](const Record& rec) {
    if (!at_step) pending.push_back(rec);
    else if (rec.step < wanted) apply(rec);
  };
  while (next_step(reader, s, event)) {
    for (const Record& rec : pending) apply(rec);
    pending.clear();
    last = s.step;
    if (!s.selected.empty()) executing.insert(s.selected);
    if (at_step && s.step == wanted) {
      found = s;
      have_step = true;
      break;
    }
  }
  if (!at_step && last == 0)
    for (const Record& rec : pending) apply(rec);  // no step at all: the network registered
  if (at_step && !have_step) {
    std::cerr << "asn-log: " << reader.path() << ": no step " << wanted << " in this run"
              << (last ? " (its last step is " + std::to_string(last) + ")" : "") << '\n';
    return kFailure;
  }
  if (have_step) {
    pic.step = &found;
    pic.executing = executing;
    pic.title += ", step " + std::to_string(wanted);
  }
  if (mirror.net().skills().empty() && mirror.net().sensors().empty())
    throw Failure(reader.path() + ": no registrations: there is no network to draw");

  check_writable(out);
  if (format == Format::dot) {
    std::ofstream o(out);
    write_dot(o, pic, 0);
    if (!o.flush()) throw Failure("cannot write " + out);
    return finish(reader.errors());
  }
  TempDir tmp;
  std::string dot_file = tmp.file("network.dot");
  {
    std::ofstream o(dot_file);
    write_dot(o, pic, format == Format::png ? 80 : 0);  // 80 dpi: legible, and small files
  }
  run_program({"dot", format == Format::png ? "-Tpng" : "-Tsvg", "-o", out, dot_file});
  check_written(out, "dot");
  return finish(reader.errors());
}

}  // namespace asn::logtool
