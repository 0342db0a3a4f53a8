// asn-log flows RUN --step N [--to S]: every activation transfer of one
// step, grouped by kind, with the proposition each went through, then the
// ranking that decided the selection: "why was this skill chosen?".
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "flow_kinds.hpp"
#include "mirror.hpp"
#include "run_reader.hpp"

namespace asn::logtool {

namespace {

const char* kHelp =
    "usage: asn-log flows RUN --step N [--to S]\n"
    "Every flow of step N grouped by kind (state, goals, protected goals, backward,\n"
    "forward, followers, conflicters): source, target, amount (+ gained, - taken away)\n"
    "and the proposition it went through. Then each skill's gains, losses and\n"
    "activation, ranked, with the threshold the selection compared them with.\n"
    "  --step N   the step to explain (required)\n"
    "  --to S     only the flows into skill S\n";

struct Totals {
  double gained = 0, lost = 0;
};

// Whether a skill could be selected in this step, from the rebuilt network
// (sensor values, disabled flags) and the selections and completions so far.
std::string state_of(const asn::net::Network& net, const std::string& skill,
                     const std::set<std::string>& executing) {
  auto k = net.skill(skill);
  if (!k) return "";
  if (k->disabled) return "disabled";
  if (executing.count(skill)) return "executing";
  std::string missing;
  for (const auto& c : k->condition)
    if (net.sensor_value(c.proposition) != c.value)
      missing += (missing.empty() ? "" : ", ") + c.proposition + " " + c.value;
  if (!missing.empty()) return "not executable: wants " + missing;
  if (net.params().semantics == asn::net::Semantics::effects) {
    bool changes = false;
    for (const auto* l : {&k->add, &k->del})
      for (const auto& e : *l) changes = changes || net.sensor_value(e.proposition) != e.value;
    if (!changes) return "not executable: changes nothing";
  }
  return "executable";
}

// "from -> to", "goal = v -| to": the first column of a flow's line.
std::string link_of(const FlowRecord& f, asn::net::FlowKind kind) {
  std::string from = f.from;
  if (!f.value.empty()) from += " = " + f.value;  // goals name their value
  return from + (takes_away(kind) ? " -| " : " -> ") + f.to;
}

void print_flows(const StepRecord& s, const std::string& only_to, RunReader& reader) {
  std::size_t width = 4;
  for (const auto& f : s.flows)
    if (auto kind = parse_kind(f.kind)) width = std::max(width, columns(link_of(f, *kind)));
  for (auto kind : kFlowKinds) {
    std::vector<const FlowRecord*> mine;
    for (const auto& f : s.flows)
      if (parse_kind(f.kind) == kind && (only_to.empty() || f.to == only_to)) mine.push_back(&f);
    if (mine.empty()) continue;
    std::printf("%s:\n", std::string(heading(kind)).c_str());
    for (const FlowRecord* f : mine) {
      std::string link = link_of(*f, kind);
      bool plain = f->via.empty() || (kind == asn::net::FlowKind::state && f->via == f->from);
      std::string via = plain ? "" : "  via " + f->via;
      char amount[64];
      std::snprintf(amount, sizeof amount, "%c%-14.6f", takes_away(kind) ? '-' : '+', f->amount);
      std::string text = amount;
      if (via.empty()) text.erase(text.find_last_not_of(' ') + 1);  // no trailing blanks
      std::printf("  %s %s%s\n", padded(link, width).c_str(), text.c_str(), via.c_str());
    }
  }
  for (const auto& f : s.flows)
    if (!parse_kind(f.kind)) reader.complain(s.line, "unknown flow kind '" + f.kind + "'");
}

// A total the skill gained or lost, with its sign; nothing at all is plain 0, not "-0".
std::string signed_total(char sign, double v) {
  return v == 0 ? "0" : sign + short_number(v);
}

void print_ranking(const StepRecord& s, const std::string& only_to, double threshold_in_force,
                   const asn::net::Network& net, const std::set<std::string>& executing) {
  std::map<std::string, Totals, std::less<>> totals;
  for (const auto& f : s.flows) {
    auto kind = parse_kind(f.kind);
    if (!kind) continue;
    (takes_away(*kind) ? totals[f.to].lost : totals[f.to].gained) += f.amount;
  }
  std::vector<Level> ranked = final_levels(s);
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const Level& a, const Level& b) { return a.activation > b.activation; });
  std::size_t width = 5;
  for (const auto& l : ranked) width = std::max(width, columns(l.skill));
  std::printf("\nactivation (ranked after decay; flows use the previous step's levels):\n");
  std::printf("  %s %12s %12s %14s %14s\n", padded("skill", width).c_str(), "gained", "lost",
              "before decay", "after decay");
  for (const auto& l : ranked) {
    if (!only_to.empty() && l.skill != only_to) continue;
    double before = 0;
    for (const auto& b : s.before)
      if (b.skill == l.skill) before = b.activation;
    const Totals& t = totals[l.skill];
    std::string after = s.decayed ? short_number(l.activation) : "(no decay)";
    std::string state = l.skill == s.selected ? "SELECTED" : state_of(net, l.skill, executing);
    std::printf("  %s %12s %12s %14s %14s  %s\n", padded(l.skill, width).c_str(),
                signed_total('+', t.gained).c_str(), signed_total('-', t.lost).c_str(),
                short_number(before).c_str(), after.c_str(), state.c_str());
  }
  std::printf("\nthreshold in force: %s; ", short_number(threshold_in_force).c_str());
  if (s.selected.empty())
    std::printf("nothing selected (no executable skill reached it); threshold lowered to %s\n",
                short_number(s.threshold).c_str());
  else
    std::printf("selected %s, the most active executable skill at or above it; threshold reset "
                "to %s\n",
                s.selected.c_str(), short_number(s.threshold).c_str());
}

}  // namespace

int cmd_flows(const Words& words) {
  Args args = parse_args(words, {{"--step", true}, {"--to", true}});
  if (args.help) {
    std::cout << kHelp;
    return kOk;
  }
  expect_positional(args, 1, "RUN");
  if (!args.has("--step")) throw UsageError("--step N is required");
  std::uint64_t wanted = args.number("--step", 0);
  std::string only_to = args.value("--to");
  RunReader reader(resolve_run(args.positional[0]));

  ThresholdInForce threshold;
  std::uint64_t last = 0;
  StepRecord s;
  bool found = false;
  Mirror mirror;
  std::set<std::string> executing;
  auto params = [&](const Record& rec) {
    track_executing(rec, executing);
    std::string why = mirror.apply(rec);
    if (!why.empty() && rec.type != "param") reader.complain(rec.line, rec.type + " record: " + why);
    threshold.record(rec);
  };
  while (next_step(reader, s, params)) {
    last = s.step;
    if (s.step == wanted) {
      found = true;
      break;
    }
    threshold.stepped(s);
    if (!s.selected.empty()) executing.insert(s.selected);
  }
  if (!found) {
    std::cerr << "asn-log: " << reader.path() << ": no step " << wanted << " in this run"
              << (last ? " (its last step is " + std::to_string(last) + ")" : "") << '\n';
    return kFailure;
  }
  if (s.flows_omitted > 0) {
    std::cerr << "asn-log: " << reader.path() << ':' << s.line << ": step " << wanted << " had "
              << s.flows_omitted << " flows, more than the registry's log-flow-limit of " << s.flow_limit
              << ", so its flows were not listed; to see them, run again after ASNR-set log-flow-limit 0\n";
    return kFailure;
  }
  if (!s.has_flows) {
    std::cerr << "asn-log: " << reader.path() << ':' << s.line << ": step " << wanted
              << " has no flows: the registry wrote this trace without them\n";
    return kFailure;
  }
  bool known = only_to.empty();
  for (const auto& l : s.before) known = known || l.skill == only_to;
  if (!known) {
    std::cerr << "asn-log: " << reader.path() << ": no skill '" << only_to << "' at step "
              << wanted << '\n';
    return kFailure;
  }
  std::printf("step %llu of %s%s\n", static_cast<unsigned long long>(wanted), reader.path().c_str(),
              only_to.empty() ? "" : (", flows into " + only_to).c_str());
  print_flows(s, only_to, reader);
  print_ranking(s, only_to, threshold.value(), mirror.net(), executing);
  return finish(reader.errors());
}

}  // namespace asn::logtool
