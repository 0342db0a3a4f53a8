// asn-log plot RUN -o FILE.png|FILE.svg [--skill S]...: activation of each
// skill over time with gnuplot. The trace is read twice, streaming: once to
// learn the skills, once to write the data files gnuplot reads, so a
// million-step run never sits in memory.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "run_reader.hpp"
#include "spawn.hpp"

namespace asn::logtool {

namespace {

const char* kHelp =
    "usage: asn-log plot RUN -o FILE.png|FILE.svg [--skill S]...\n"
    "Draws each skill's activation over time (after decay: the value selection\n"
    "compares), the threshold in force at each step as a thick black line, selections\n"
    "as circles, and below it completions, sensor changes and disabled/amputated skills\n"
    "as ticks between steps. Needs gnuplot (pngcairo and svg terminals).\n"
    "  -o FILE     the picture; .png or .svg\n"
    "  --skill S   plot only S; repeat for several skills\n";

// Ten colours told apart easily, then the same ten with another dash type.
const char* const kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string colour(std::size_t i) { return kColours[i % 10]; }
long rgb(std::size_t i) { return std::stol(colour(i).substr(1), nullptr, 16); }
int dash(std::size_t i) { return static_cast<int>(i / 10 % 5) + 1; }

// A gnuplot single-quoted string: only ' needs escaping, doubled. gnuplot
// reads a leading '' as an empty string and fails on the rest, so a leading
// ' is joined on as a string expression ("'" . 'rest').
std::string quote(const std::string& s) {
  if (!s.empty() && s[0] == '\'') return "(\"'\" . " + quote(s.substr(1)) + ")";
  std::string out = "'";
  for (char c : s) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

struct Survey {
  std::vector<std::string> skills;  // registration order
  std::uint64_t first = 0, last = 0, steps = 0, bad_lines = 0;
};

Survey survey(const std::string& path) {
  RunReader reader(path, /*skip_flows=*/true);
  reader.set_quiet(true);  // the second pass reports the bad lines
  Survey sv;
  std::set<std::string> seen;
  auto add = [&](const std::string& name) {
    if (!name.empty() && seen.insert(name).second) sv.skills.push_back(name);
  };
  StepRecord s;
  while (next_step(reader, s, [&](const Record& rec) {
    if (rec.type == "register" && text_of(rec.json, "agent") == "skill")
      add(text_of(rec.json, "name"));
  })) {
    if (!sv.steps) sv.first = s.step;
    ++sv.steps;
    sv.last = s.step;
    for (const auto& l : s.before) add(l.skill);
  }
  sv.bad_lines = reader.errors();
  return sv;
}

// The picture grows with the legend, one line per skill (and two more)
// outside the plot; cairo draws nothing taller than kCairoMax pixels.
constexpr std::size_t kCairoMax = 32767, kAroundLegend = 180, kLegendLine = 17;
constexpr std::size_t kMostInPng = (kCairoMax - kAroundLegend) / kLegendLine - 2;
int picture_height(std::size_t skills) {
  return static_cast<int>(std::max<std::size_t>(560, kAroundLegend + kLegendLine * (skills + 2)));
}

// Rows of the event panel, bottom to top.
enum Row { kCompleted = 1, kSensor = 2, kDisabled = 3 };

}  // namespace

int cmd_plot(const Words& words) {
  Args args = parse_args(words, {{"-o", true}, {"--skill", true}});
  if (args.help) {
    std::cout << kHelp << "A PNG holds the legend of at most " << kMostInPng
              << " skills; for more, name some or write .svg.\n";
    return kOk;
  }
  expect_positional(args, 1, "RUN");
  if (!args.has("-o")) throw UsageError("-o FILE.png or -o FILE.svg is required");
  std::string out = args.value("-o");
  Format format = format_of(out, /*allow_dot=*/false);
  std::string path = resolve_run(args.positional[0]);

  Survey sv = survey(path);
  if (!sv.steps) {
    // No second pass: the bad lines (a file that is no trace, say) are told now.
    if (sv.bad_lines) {
      RunReader reader(path, /*skip_flows=*/true);
      for (Record rec; reader.next(rec);) {
      }
    }
    throw Failure(path + ": no step records: nothing to plot");
  }
  std::vector<std::string> skills = sv.skills;
  if (args.has("--skill")) {
    skills.clear();
    for (const auto& s : args.values("--skill")) {
      if (std::find(sv.skills.begin(), sv.skills.end(), s) == sv.skills.end())
        throw Failure(path + ": no skill '" + s + "' in this run");
      if (std::find(skills.begin(), skills.end(), s) == skills.end()) skills.push_back(s);
    }
  }
  if (format == Format::png && skills.size() > kMostInPng)
    throw Failure(path + ": " + std::to_string(skills.size()) +
                  " skills are more than one PNG holds (" + std::to_string(kMostInPng) +
                  "): name the ones to plot with --skill S, or write .svg");
  std::size_t longest = 9;
  for (const auto& k : skills) longest = std::max(longest, k.size());
  int key_px = static_cast<int>(longest) * 7 + 60;
  int width = 900 + key_px;
  int height = picture_height(skills.size());
  double right = 1.0 - static_cast<double>(key_px) / width;
  check_writable(out);
  std::map<std::string, std::size_t, std::less<>> column;  // skill -> index in `skills`
  for (std::size_t i = 0; i < skills.size(); ++i) column[skills[i]] = i;

  // Second pass: the data files.
  TempDir tmp;
  std::ofstream act(tmp.file("activation.dat")), sel(tmp.file("selections.dat")),
      ev(tmp.file("events.dat"));
  act.precision(9);
  sel.precision(9);
  ev << "-10 -10\n";  // one point outside the panel, so the event plot is never empty
  RunReader reader(path, /*skip_flows=*/true);
  ThresholdInForce threshold;
  std::uint64_t selections = 0;
  std::vector<double> row(skills.size());
  StepRecord s;
  auto event = [&](const Record& rec) {
    double x = static_cast<double>(rec.step) + 0.5;  // between this step and the next
    if (rec.type == "completed") ev << x << ' ' << kCompleted << '\n';
    if (rec.type == "sensor") ev << x << ' ' << kSensor << '\n';
    if (rec.type == "disabled" || (rec.type == "amputated" && text_of(rec.json, "agent") != "sensor"))
      ev << x << ' ' << kDisabled << '\n';
    threshold.record(rec);
  };
  while (next_step(reader, s, event)) {
    std::fill(row.begin(), row.end(), NAN);
    for (const auto& l : final_levels(s))
      if (auto it = column.find(l.skill); it != column.end()) row[it->second] = l.activation;
    act << s.step << ' ' << threshold.value();
    for (double a : row) {
      if (std::isnan(a)) act << " NaN";
      else act << ' ' << a;
    }
    act << '\n';
    if (auto it = column.find(s.selected); it != column.end() && !std::isnan(row[it->second])) {
      sel << s.step << ' ' << row[it->second] << ' ' << rgb(it->second) << '\n';
      ++selections;
    }
    threshold.stepped(s);
  }
  act.close();
  sel.close();
  ev.close();

  double split = 170.0 / height;  // the event panel's share of the height

  std::ofstream gp(tmp.file("plot.gp"));
  gp << "set encoding utf8\n";
  if (format == Format::png)
    gp << "set terminal pngcairo noenhanced size " << width << ',' << height
       << " font 'Sans,9'\n";
  else
    gp << "set terminal svg noenhanced size " << width << ',' << height
       << " font 'Sans,9' background '#ffffff'\n";
  gp << "set output " << quote(out) << "\n";
  double x0 = static_cast<double>(sv.first) - 0.5, x1 = static_cast<double>(sv.last) + 0.5;
  gp << "set multiplot\n"
     << "set lmargin at screen " << 130.0 / width << "\nset rmargin at screen " << right << "\n"
     << "set xrange [" << x0 << ':' << x1 << "]\n"
     << "set tmargin at screen 0.94\nset bmargin at screen " << split + 0.02 << "\n"
     << "set title " << quote("Activation over time: " + path) << "\n"
     << "set ylabel 'activation'\nset format x ''\nset grid ytics lc rgb '#dddddd'\n"
     << "set key outside right top vertical Left reverse noautotitle spacing 1.1\n"
     << "set yrange [0:*]\nset offsets 0, 0, graph 0.05, 0\n";
  std::string data = quote(tmp.file("activation.dat"));
  gp << "plot " << data << " using 1:2 with lines lw 2.5 lc rgb '#000000' title 'threshold'";
  for (std::size_t i = 0; i < skills.size(); ++i)
    gp << ", \\\n  " << data << " using 1:" << i + 3 << " with lines lw 1.5 lc rgb '"
       << colour(i) << "' dt " << dash(i) << " title " << quote(skills[i]);
  if (selections) {
    std::string sd = quote(tmp.file("selections.dat"));
    gp << ", \\\n  " << sd << " using 1:2:3 with points pt 7 ps 1.4 lc rgb variable notitle"
       << ", \\\n  " << sd << " using 1:2 with points pt 6 ps 1.4 lw 1.5 lc rgb '#000000'"
       << " title 'selected'";
  }
  gp << "\n";
  gp << "unset title\nunset key\nset tmargin at screen " << split << "\nset bmargin at screen " << 50.0 / height << "\n"
     << "set format x '%g'\nset xlabel 'step'\nset ylabel ''\nset yrange [0.5:3.5]\nset offsets 0,0,0,0\n"
     << "set ytics ('completed' 1, 'sensor changed' 2, 'disabled/amputated' 3)\n"
     << "unset grid\nset grid xtics lc rgb '#eeeeee'\n"
     << "plot " << quote(tmp.file("events.dat"))
     << " using 1:($2-0.3):(0):(0.6) with vectors nohead lw 2 lc rgb '#444444'\n"
     << "unset multiplot\n";
  gp.close();

  run_program({"gnuplot", tmp.file("plot.gp")});
  check_written(out, "gnuplot");
  return finish(reader.errors());
}

}  // namespace asn::logtool
