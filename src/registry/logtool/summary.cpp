// asn-log summary RUN: the story of a run, printed as it is read (memory
// stays proportional to the number of agents, not of steps), then one
// line per skill.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "mirror.hpp"
#include "run_reader.hpp"

namespace asn::logtool {

namespace {

const char* kHelp =
    "usage: asn-log summary RUN\n"
    "The story of a run: each selection with its step, the skill's activation and the\n"
    "threshold it beat; completions, sensor changes, disabled, enabled and amputated\n"
    "skills, registrations after the start, parameter changes, and goals as they become\n"
    "achieved. Then, per skill: times selected, first and last selection, completions and\n"
    "peak activation (after decay, the value selection compares with the threshold).\n"
    "Skills still executing where the trace ends (a registry killed, a script that\n"
    "ends before their completion) are named after the count of steps.\n"
    "RUN is a .jsonl trace or a registry name in $ASN_LOG_DIR (default ./asn-logs).\n";

struct SkillStats {
  std::string name;
  std::uint64_t selected = 0, first = 0, last = 0, completions = 0, peak_step = 0;
  double peak = 0;
  bool amputated = false;
  std::uint64_t amputated_after = 0;  // the step it was amputated after
};

struct Goal {
  std::string proposition, value;
  bool achieved = false;
  std::uint64_t achieved_after = 0;  // last step before it became achieved
  bool ever_achieved = false;        // at some point of the run (kept when it is removed)
  bool removed = false;
};

class Story {
 public:
  void record(const Record& rec);
  void step(const StepRecord& s);
  void finish(std::uint64_t errors);

 private:
  SkillStats& skill(const std::string& name);
  void line(const std::string& when, const std::string& what);
  void flush_registrations();
  void check_goals(std::uint64_t step);
  bool holds(const Goal& g) const;

  std::vector<SkillStats> skills_;
  std::map<std::string, std::size_t, std::less<>> index_;
  std::map<std::string, std::string, std::less<>> sensors_;
  std::vector<Goal> goals_;
  std::uint64_t pending_sensors_ = 0, pending_goals_ = 0, pending_skills_ = 0;
  std::string pending_params_;  // "gamma 70, phi 20, ..." set before the first step
  std::uint64_t steps_ = 0, first_step_ = 0, last_step_ = 0, selections_ = 0, commands_ = 0;
  ThresholdInForce threshold_;
  std::string start_ = "start";  // when the first registrations happened, as printed
  bool started_ = false;
  // After a "reopened" record mid-run (a log switched on again): the network
  // it goes on with is told again, which is not news, up to the next command or step.
  bool replay_ = false;
  std::uint64_t records_ = 0;  // records read so far, not counting steps
  std::set<std::string> executing_;  // selected (or replayed as executing), not yet completed
  std::map<std::string, std::uint64_t, std::less<>> selected_at_;  // the step of that selection
};

SkillStats& Story::skill(const std::string& name) {
  auto it = index_.find(name);
  if (it != index_.end()) return skills_[it->second];
  index_.emplace(name, skills_.size());
  skills_.push_back({name});
  return skills_.back();
}

void Story::line(const std::string& when, const std::string& what) {
  std::printf("  %-10s %s\n", when.c_str(), what.c_str());
}

std::string after(std::uint64_t step) {
  return step == 0 ? std::string("start") : "after " + std::to_string(step);
}

void Story::flush_registrations() {
  if (!pending_params_.empty()) line(start_, "parameters " + pending_params_);
  pending_params_.clear();
  if (!pending_sensors_ && !pending_goals_ && !pending_skills_) return;
  auto count = [](std::uint64_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  line(start_, "registered " + count(pending_sensors_, "sensor") + ", " +
                    count(pending_goals_, "goal") + ", " + count(pending_skills_, "skill"));
  pending_sensors_ = pending_goals_ = pending_skills_ = 0;
}

bool Story::holds(const Goal& g) const {
  auto it = sensors_.find(g.proposition);
  return it != sensors_.end() && it->second == g.value;
}

void Story::check_goals(std::uint64_t step) {
  for (auto& g : goals_) {
    if (g.removed) continue;
    bool now = holds(g);
    if (now == g.achieved) continue;
    g.achieved = now;
    if (now) {
      g.achieved_after = step;
      g.ever_achieved = true;
    }
    if (started_ || step > 0)
      line(after(step), "goal " + g.proposition + " = " + g.value +
                            (now ? " achieved" : " no longer achieved"));
  }
}

void Story::record(const Record& rec) {
  const Json& j = rec.json;
  const std::string& t = rec.type;
  std::string when = after(rec.step);
  ++records_;
  threshold_.record(rec);
  track_executing(rec, executing_);
  if (t == "register") {
    std::string agent = text_of(j, "agent");
    if (agent == "skill") {
      skill(text_of(j, "name")).amputated = false;
      selected_at_.erase(text_of(j, "name"));  // a replayed execution began before this file
    }
    if (agent == "sensor") sensors_[text_of(j, "proposition")] = text_of(j, "value");
    if (agent == "goal") {
      Goal g{text_of(j, "proposition"), text_of(j, "value")};
      auto same = std::find_if(goals_.begin(), goals_.end(), [&](const Goal& o) {
        return o.proposition == g.proposition && o.value == g.value;
      });
      // Agents that register a goal already held share it: one goal, told once.
      if (same != goals_.end() && !same->removed) return;
      // One removed and registered again (a goal agent's value going T, F, T) is the same
      // goal back, with what it reached before: one verdict, not one per registration.
      if (same != goals_.end()) same->removed = false;
      else goals_.push_back(g);
    }
    if (!started_) {
      (agent == "skill" ? pending_skills_ : agent == "goal" ? pending_goals_ : pending_sensors_)++;
    } else if (!replay_) {
      std::string name = agent == "skill" ? text_of(j, "name") : text_of(j, "proposition");
      if (agent == "goal") name += " = " + text_of(j, "value");
      line(when, "registered " + agent + " " + name);
    }
    check_goals(rec.step);
    return;
  }
  if (t == "command") {
    ++commands_;
    replay_ = false;
    return;
  }
  if (t == "reopened") {
    line(when, (records_ > 1 ? "the log goes on here: " : "the log begins here: ") + text_of(j, "note"));
    // The network is told again in full next: what was registered before the first step is
    // not registered twice.
    if (!started_) {
      pending_sensors_ = pending_goals_ = pending_skills_ = 0;
      pending_params_.clear();
      goals_.clear();
    }
    start_ = when;
    // Every skill there is now is registered again next; the others left meanwhile.
    for (auto& k : skills_) {
      if (!k.amputated) k.amputated_after = rec.step;
      k.amputated = true;
    }
    replay_ = started_;
    return;
  }
  if (replay_ && (t == "param" || t == "weight" || t == "follower" || t == "disabled")) return;
  if (t == "param" && !started_) {
    auto v = j.find("value");
    std::string name = text_of(j, "name");
    if (!pending_params_.empty()) pending_params_ += ", ";
    pending_params_ += name + " " + (v == j.end() ? "?" : v->is_string() ? v->get<std::string>() : v->dump());
    return;
  }
  // Records the story does not tell (an error, a tunable, an execute) do not cut the
  // registrations before the first step in two: a refused registration between two
  // taken ones used to split "registered ..." into a line for each side.
  static const std::set<std::string> kTold = {"sensor",    "completed", "disabled", "enabled",
                                              "amputated", "goal",      "param",    "run-ended",
                                              "follower",  "weight",    "execute-failed"};
  if (!kTold.count(t)) return;
  if (!started_) flush_registrations();
  if (t == "sensor") {
    sensors_[text_of(j, "proposition")] = text_of(j, "value");
    line(when, "sensor " + text_of(j, "proposition") + " = " + text_of(j, "value"));
    check_goals(rec.step);
  } else if (t == "completed") {
    std::string name = text_of(j, "skill");
    ++skill(name).completions;
    std::string what = "completed " + name;
    if (auto b = j.find("before"), a = j.find("activation");
        b != j.end() && a != j.end() && b->is_number() && a->is_number())
      what += ": activation " + short_number(b->get<double>()) + " -> " +
              short_number(a->get<double>());
    line(when, what);
  } else if (t == "execute-failed") {
    // The completion that follows is the registry's, not the skill's: say why first.
    line(when, "did not execute " + text_of(j, "skill") + ": " + text_of(j, "reason"));
  } else if (t == "disabled" || t == "enabled") {
    line(when, t + " " + text_of(j, "skill"));
  } else if (t == "amputated") {
    std::string agent = text_of(j, "agent"), name = text_of(j, "name");
    if (agent == "skill") {
      skill(name).amputated = true;
      skill(name).amputated_after = rec.step;
    }
    if (agent == "sensor") sensors_.erase(name);
    line(when, "amputated " + (agent.empty() ? std::string("skill") : agent) + " " + name);
    check_goals(rec.step);
  } else if (t == "goal") {
    std::string p = text_of(j, "proposition"), v = text_of(j, "value");
    if (text_of(j, "change") == "removed")
      for (auto& g : goals_)
        if (g.proposition == p && g.value == v) g.removed = true;
    line(when, "goal " + p + " = " + v + " " + text_of(j, "change"));
  } else if (t == "param") {
    std::string name = text_of(j, "name");
    auto v = j.find("value");
    std::string value = v == j.end() ? "?" : v->is_string() ? v->get<std::string>() : v->dump();
    line(when, "set " + name + " to " + value);
  } else if (t == "run-ended") {
    line(when, "the run ends: " + text_of(j, "reason"));
  } else if (t == "follower") {
    line(when, "follower " + text_of(j, "from") + " -> " + text_of(j, "to"));
  } else if (t == "weight") {
    auto w = j.find("weight");
    line(when, "weight of " + text_of(j, "kind") + " " + text_of(j, "name") + " set to " +
                   (w == j.end() ? "?" : w->dump()));
  }
}

void Story::step(const StepRecord& s) {
  if (!started_) flush_registrations();
  started_ = true;
  replay_ = false;
  if (!steps_) first_step_ = s.step;
  ++steps_;
  last_step_ = s.step;
  for (const auto& l : final_levels(s)) {
    SkillStats& k = skill(l.skill);
    if (l.activation > k.peak || k.peak_step == 0) {
      k.peak = l.activation;
      k.peak_step = s.step;
    }
  }
  if (!s.selected.empty()) {
    ++selections_;
    executing_.insert(s.selected);
    selected_at_[s.selected] = s.step;
    SkillStats& k = skill(s.selected);
    if (!k.selected) k.first = s.step;
    ++k.selected;
    k.last = s.step;
    double a = 0;
    for (const auto& l : final_levels(s))
      if (l.skill == s.selected) a = l.activation;
    line("step " + std::to_string(s.step), "selected " + s.selected + " (activation " +
                                               short_number(a) + ", threshold " +
                                               short_number(threshold_.value()) + ")");
  }
  threshold_.stepped(s);
}

void Story::finish(std::uint64_t errors) {
  flush_registrations();
  std::printf("\n%llu steps", static_cast<unsigned long long>(steps_));
  if (steps_)
    std::printf(" (%llu to %llu)", static_cast<unsigned long long>(first_step_),
                static_cast<unsigned long long>(last_step_));
  std::printf(", %llu selections, %llu commands", static_cast<unsigned long long>(selections_),
              static_cast<unsigned long long>(commands_));
  if (errors) std::printf(", %llu unreadable lines", static_cast<unsigned long long>(errors));
  std::printf("\n");
  if (!executing_.empty()) {
    // An execution the trace never saw end: a registry killed, or a run stopped, mid-execution.
    std::string names;
    for (const auto& name : executing_) {
      auto at = selected_at_.find(name);
      names += (names.empty() ? "" : ", ") + name;
      if (at != selected_at_.end()) names += " (selected at step " + std::to_string(at->second) + ")";
    }
    std::printf("still executing where the trace ends: %s\n", names.c_str());
  }

  if (!goals_.empty()) {
    std::printf("\ngoals:\n");
    for (const auto& g : goals_) {
      // A served run ends with its agents leaving: a goal removed then
      // still says whether the dude got there first.
      const std::string reached = g.achieved_after == 0 ? "achieved from the start"
                                                        : "achieved after step " + std::to_string(g.achieved_after);
      std::string state = g.removed ? (g.ever_achieved ? reached + ", then removed" : "removed, never achieved")
                          : g.achieved ? reached
                                       : g.ever_achieved ? "no longer achieved (" + reached + ")"
                                                         : "not achieved";
      std::printf("  %s = %s: %s\n", g.proposition.c_str(), g.value.c_str(), state.c_str());
    }
  }

  std::size_t width = 5;
  for (const auto& k : skills_) width = std::max(width, columns(k.name));
  std::printf("\n  %s %8s %6s %6s %11s %14s %6s\n", padded("skill", width).c_str(), "selected",
              "first", "last", "completions", "peak", "at");
  for (const auto& k : skills_) {
    std::string first = k.selected ? std::to_string(k.first) : "-";
    std::string last = k.selected ? std::to_string(k.last) : "-";
    std::string peak = k.peak_step ? short_number(k.peak) : "-";
    std::string at = k.peak_step ? std::to_string(k.peak_step) : "-";
    std::printf("  %s %8llu %6s %6s %11llu %14s %6s%s\n", padded(k.name, width).c_str(),
                static_cast<unsigned long long>(k.selected), first.c_str(), last.c_str(),
                static_cast<unsigned long long>(k.completions), peak.c_str(), at.c_str(),
                // Not the skills that left with the run's end, after its last step.
                k.amputated && (k.amputated_after < last_step_ || last_step_ == 0) ? "  (amputated)" : "");
  }
}

}  // namespace

int cmd_summary(const Words& words) {
  Args args = parse_args(words, {});
  if (args.help) {
    std::cout << kHelp;
    return kOk;
  }
  expect_positional(args, 1, "RUN");
  RunReader reader(resolve_run(args.positional[0]), /*skip_flows=*/true);
  std::printf("run %s\n", reader.path().c_str());
  Story story;
  StepRecord s;
  while (next_step(reader, s, [&](const Record& rec) { story.record(rec); })) story.step(s);
  story.finish(reader.errors());
  return finish(reader.errors());
}

}  // namespace asn::logtool
