// asn-log diff RUN1 RUN2: walks both traces record by record and reports
// the first place they part, like cmp: exit 0 identical, 1 different,
// 2 trouble (a file missing, or lines that could not be read).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "run_reader.hpp"

namespace asn::logtool {

namespace {

const char* kHelp =
    "usage: asn-log diff RUN1 RUN2 [--steps-only] [--tolerance R] [--quiet]\n"
    "Compares two runs record by record and reports the first step where they diverge\n"
    "and how (which activations, selection, threshold or flows differ, or which event).\n"
    "Exit status 0 when identical, 1 when they differ, 2 on trouble.\n"
    "  --steps-only    compare only the step records (ignore commands and events)\n"
    "  --tolerance R   numbers equal when |a-b| <= R * max(1, |a|, |b|) (default 0: exact)\n"
    "  --quiet, -q     print nothing; the exit status tells\n";

constexpr std::size_t kMaxShown = 12;

struct Comparer {
  double tolerance;
  std::vector<std::string> found;

  bool same_number(double a, double b) const {
    if (a == b) return true;
    return std::fabs(a - b) <= tolerance * std::max({1.0, std::fabs(a), std::fabs(b)});
  }

  static std::string show(const Json& j) {
    if (j.is_null()) return "null";
    if (j.is_string()) return j.get<std::string>();
    return j.dump();
  }

  void note(const std::string& path, const std::string& what) {
    if (found.size() < kMaxShown) found.push_back(path + ": " + what);
    else if (found.size() == kMaxShown) found.push_back("...");
  }

  void compare(const Json& a, const Json& b, const std::string& path) {
    if (a.is_number() && b.is_number()) {
      if (!same_number(a.get<double>(), b.get<double>()))
        note(path, show(a) + " vs " + show(b));
      return;
    }
    if (a.type() != b.type()) {
      note(path, show(a) + " vs " + show(b));
      return;
    }
    if (a.is_object()) {
      // Keys looked up through an index: ordered_json's own find is a linear
      // search, the square of a step record's skills.
      const auto& ma = a.get_ref<const Json::object_t&>();
      const auto& mb = b.get_ref<const Json::object_t&>();
      std::unordered_map<std::string_view, const Json*> in_a, in_b;
      in_a.reserve(ma.size());
      in_b.reserve(mb.size());
      for (const auto& [k, v] : ma) in_a.emplace(k, &v);
      for (const auto& [k, v] : mb) in_b.emplace(k, &v);
      for (const auto& [k, v] : ma) {
        auto it = in_b.find(k);
        if (it == in_b.end()) note(path + "." + k, show(v) + " vs (absent)");
        else compare(v, *it->second, path + "." + k);
      }
      for (const auto& [k, v] : mb)
        if (!in_a.contains(k)) note(path + "." + k, "(absent) vs " + show(v));
    } else if (a.is_array()) {
      std::size_t n = std::min(a.size(), b.size());
      for (std::size_t i = 0; i < n; ++i) compare(a[i], b[i], path + "[" + std::to_string(i) + "]");
      if (a.size() != b.size())
        note(path, std::to_string(a.size()) + " entries vs " + std::to_string(b.size()));
    } else if (a != b) {
      note(path, show(a) + " vs " + show(b));
    }
  }
};

// Where a record sits in the run's time line.
std::string when(const Record& r) {
  if (r.type == "step") return "step " + std::to_string(r.step);
  return "a " + r.type + " record after step " + std::to_string(r.step);
}

bool next_wanted(RunReader& reader, Record& rec, bool steps_only) {
  while (reader.next(rec))
    if (!steps_only || rec.type == "step") return true;
  return false;
}

}  // namespace

int cmd_diff(const Words& words) {
  Args args = parse_args(words, {{"--steps-only", false}, {"--tolerance", true},
                                 {"--quiet", false}, {"-q", false}});
  if (args.help) {
    std::cout << kHelp;
    return kOk;
  }
  expect_positional(args, 2, "RUN1 and RUN2");
  bool steps_only = args.has("--steps-only");
  bool quiet = args.has("--quiet") || args.has("-q");
  Comparer cmp{args.real("--tolerance", 0.0), {}};
  int status = kOk;
  try {
    RunReader a(resolve_run(args.positional[0])), b(resolve_run(args.positional[1]));
    Record ra, rb;
    std::uint64_t records = 0, steps = 0;
    std::string verdict;
    for (;;) {
      bool ha = next_wanted(a, ra, steps_only), hb = next_wanted(b, rb, steps_only);
      if (!ha && !hb) break;
      if (ha != hb) {
        const Record& r = ha ? ra : rb;
        const RunReader& longer = ha ? a : b;
        const RunReader& shorter = ha ? b : a;
        verdict = "runs differ at " + when(r) + ": " + shorter.path() + " ends after " +
                  std::to_string(records) + " records, " + longer.path() + ":" +
                  std::to_string(r.line) + " goes on\n";
        break;
      }
      cmp.found.clear();
      cmp.compare(ra.json, rb.json, ra.type);
      if (!cmp.found.empty()) {
        verdict = "runs differ at " + when(ra) + " (" + a.path() + ":" + std::to_string(ra.line) +
                  ", " + b.path() + ":" + std::to_string(rb.line) + "), " + a.path() + " vs " +
                  b.path() + ":\n";
        for (const auto& f : cmp.found) verdict += "  " + f + "\n";
        break;
      }
      ++records;
      if (ra.type == "step") ++steps;
    }
    if (!verdict.empty()) {
      status = kFailure;
      if (!quiet) std::fputs(verdict.c_str(), stdout);
    } else if (!quiet) {
      std::printf("%s and %s are identical (%llu records, %llu steps%s)\n", a.path().c_str(),
                  b.path().c_str(), static_cast<unsigned long long>(records),
                  static_cast<unsigned long long>(steps), steps_only ? ", steps only" : "");
    }
    if (a.errors() || b.errors()) status = kUsage;
  } catch (const Failure& e) {
    std::cerr << "asn-log: " << e.what() << '\n';
    return kUsage;
  }
  return status;
}

}  // namespace asn::logtool
