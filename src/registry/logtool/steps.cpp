// asn-log steps RUN [--from N] [--to M] [--skill S ...]: the thesis-style
// text of a range of steps, written by the logs library's own TextLog from
// the trace's records, so the wording is the text log's.
#include <climits>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "asn/logs/text_log.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "flow_kinds.hpp"
#include "mirror.hpp"
#include "run_reader.hpp"

namespace asn::logtool {

namespace {

const char* kHelp =
    "usage: asn-log steps RUN [--from N] [--to M] [--skill S]...\n"
    "Prints steps N to M (default: all) as the thesis-style text log does:\n"
    "'**** Time Step [N]:', one line per flow, the activations before and after decay,\n"
    "the selection and the threshold, with the events between the steps.\n"
    "  --from N    first step to print (events just before it included)\n"
    "  --to M      last step to print\n"
    "  --skill S   only flows from or to S, S's activation lines and S's own events;\n"
    "              repeat for several skills\n";

using asn::net::SkillLevel;

class StepPrinter {
 public:
  StepPrinter(RunReader& reader, const Args& args)
      : reader_(reader),
        from_(args.number("--from", 1)),
        to_(args.number("--to", UINT64_MAX)),
        skills_(args.values("--skill").begin(), args.values("--skill").end()),
        text_(skills_.empty() ? std::cout : held_) {
    if (from_ > to_) throw UsageError("--from " + std::to_string(from_) + " is after --to " +
                                      std::to_string(to_));
  }

  void event(const Record& rec) {
    bool show = rec.step + 1 >= from_ && rec.step < to_ && concerns(rec);
    auto& net = mirror_.net();
    if (show) net.add_observer(&text_);
    std::string why = mirror_.apply(rec);
    if (show) net.remove_observer(&text_);
    if (!why.empty() && rec.type != "param")
      reader_.complain(rec.line, rec.type + " record: " + why);
    if (!show) return;
    const Json& j = rec.json;
    if (rec.type == "command") {
      text_.command(text_of(j, "command"));
    } else if (rec.type == "error") {
      text_.note("error: " + text_of(j, "error"));  // as the registry wrote it
    } else if (rec.type == "amputated-agent") {
      text_.note("amputating agent <" + log_name(text_of(j, "agent")) + ">: " + text_of(j, "reason"));
    } else if (rec.type == "execute-failed") {  // as the registry wrote it
      text_.note("skill <" + text_of(j, "skill") + "> did not execute: " + text_of(j, "reason") +
                 "; its execution ends as a completion would");
    } else if (rec.type == "reopened") {
      auto th = j.find("threshold");
      text_.reopened(text_of(j, "note"), th != j.end() && th->is_number() ? th->get<double>() : 0.0);
    } else if (rec.type == "completed") {
      auto num = [&](const char* k) {
        auto it = j.find(k);
        return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
      };
      // The reset formula's counts are ints in the registry; a number past an int's
      // range (1e300) made the conversion undefined.
      auto count = [&](const char* k) {
        auto it = j.find(k);
        if (it == j.end()) return 0;
        if (it->is_number_unsigned() && it->get<std::uint64_t>() <= INT_MAX) return it->get<int>();
        reader_.complain(rec.line, std::string("completed record: \"") + k +
                                       "\" is not a whole number from 0 to " + std::to_string(INT_MAX));
        return 0;
      };
      text_.on_completed(net, text_of(j, "skill"), num("before"), num("activation"), count("cur"),
                         count("max"), count("true"), count("made"));
    } else if (rec.type == "param" && !why.empty()) {
      auto v = j.find("value");
      text_.on_param(net, text_of(j, "name"),
                     v == j.end() ? "" : v->is_string() ? v->get<std::string>() : v->dump());
    }
  }

  // Prints s if it is in the range; says whether it was.
  bool step(const StepRecord& s) {
    if (s.step < from_ || s.step > to_) return false;
    const auto& net = mirror_.net();
    text_.on_step_begin(net, s.step);
    if (s.flows_omitted > 0) text_.flows_omitted(s.flows_omitted, s.flow_limit);
    for (const auto& f : s.flows) {
      auto kind = parse_kind(f.kind);
      if (!kind) {
        reader_.complain(s.line, "unknown flow kind '" + f.kind + "'");
        continue;
      }
      if (wanted(f.from) || wanted(f.to)) text_.on_flow(net, to_flow(f, *kind));
    }
    auto before = levels(s.before), after = levels(s.after);
    asn::net::StepReport r{s.step, before, after, s.decayed, s.selected, s.threshold,
                           !s.selected.empty()};
    text_.on_step_end(net, r);
    return true;
  }

  bool past_end(std::uint64_t step) const { return step > to_; }

  // "step 5", "step 5 or later", "step from 5 to 9", "step up to 9": the range asked for.
  std::string range() const {
    if (from_ == to_) return "step " + std::to_string(from_);
    if (to_ == UINT64_MAX) return "step " + std::to_string(from_) + " or later";
    if (from_ <= 1) return "step up to " + std::to_string(to_);
    return "step from " + std::to_string(from_) + " to " + std::to_string(to_);
  }

  const std::ostringstream& held() const { return held_; }

  // Names given with --skill that the run never registered.
  std::vector<std::string> unknown_skills() const {
    std::vector<std::string> out;
    for (const auto& s : skills_)
      if (!mirror_.ever_registered(s)) out.push_back(s);
    return out;
  }

 private:
  bool wanted(std::string_view skill) const {
    return skills_.empty() || skills_.count(std::string(skill));
  }

  // With --skill, events about other skills are left out.
  bool concerns(const Record& rec) const {
    if (skills_.empty()) return true;
    const Json& j = rec.json;
    if (rec.type == "register" || rec.type == "amputated")
      return text_of(j, "agent") != "skill" || wanted(text_of(j, "name"));
    if (rec.type == "completed" || rec.type == "disabled" || rec.type == "enabled" ||
        rec.type == "execute-failed")
      return wanted(text_of(j, "skill"));
    if (rec.type == "follower") return wanted(text_of(j, "from")) || wanted(text_of(j, "to"));
    if (rec.type == "amputated-agent") {
      const std::string agent = text_of(j, "agent");
      return agent.rfind("skill <", 0) != 0 || wanted(log_name(agent));
    }
    return true;
  }

  // The text log's name for an agent from the trace's label: "skill <s>" is s, "goal <p v>"
  // is "p v", "control agent 3" is control-3.
  static std::string log_name(const std::string& label) {
    if (label.rfind("control agent ", 0) == 0) return "control-" + label.substr(14);
    const auto open = label.find(" <");
    if (open == std::string::npos || label.back() != '>') return label;
    return label.substr(open + 2, label.size() - open - 3);
  }

  std::vector<SkillLevel> levels(const std::vector<Level>& ls) const {
    std::vector<SkillLevel> out;
    for (const auto& l : ls)
      if (wanted(l.skill)) out.push_back({l.skill, l.activation});
    return out;
  }

  RunReader& reader_;
  std::uint64_t from_, to_;
  std::set<std::string> skills_;
  Mirror mirror_;
  // With --skill, the text waits until the run shows every skill named exists.
  std::ostringstream held_;
  asn::logs::TextLog text_;
};

}  // namespace

int cmd_steps(const Words& words) {
  Args args = parse_args(words, {{"--from", true}, {"--to", true}, {"--skill", true}});
  if (args.help) {
    std::cout << kHelp;
    return kOk;
  }
  expect_positional(args, 1, "RUN");
  RunReader reader(resolve_run(args.positional[0]));
  StepPrinter printer(reader, args);
  StepRecord s;
  std::uint64_t first = 0, last = 0;
  bool printed = false;
  while (next_step(reader, s, [&](const Record& rec) { printer.event(rec); })) {
    if (first == 0) first = s.step;
    last = s.step;
    if (printer.past_end(s.step)) break;  // steps only grow: stop reading
    printed = printer.step(s) || printed;
  }
  auto unknown = printer.unknown_skills();
  for (const auto& name : unknown)
    std::cerr << "asn-log: " << reader.path() << ": no skill '" << name << "' in this run\n";
  if (!unknown.empty()) return kFailure;
  std::cout << printer.held().str();
  // A range that holds no step of the run (a step past its end, say) is a step that is not
  // there, as for flows and graph; without --from and --to, a run with no step prints its events.
  if (!printed && (args.has("--from") || args.has("--to"))) {
    std::cout.flush();
    std::cerr << "asn-log: " << reader.path() << ": no " << printer.range() << " in this run"
              << (last == 0                 ? ""
                  : !printer.past_end(last)     ? " (its last step is " + std::to_string(last) + ")"
                  : printer.past_end(first)     ? " (its first step is " + std::to_string(first) + ")"
                                                : "")  // a gap: the log was off for those steps
              << '\n';
    return kFailure;
  }
  return finish(reader.errors());
}

}  // namespace asn::logtool
