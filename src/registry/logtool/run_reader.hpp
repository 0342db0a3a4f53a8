// Reading a registry's JSONL trace one line at a time, never the whole file:
// a million-step run costs the memory of one line. A line that is not a
// well-formed record is reported on stderr as "asn-log: FILE:LINE: why",
// skipped, and counted, so a command can finish its job and then fail.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "asn/network/params.hpp"

namespace asn::logtool {

// Object keys keep the order the registry wrote them in (skill order).
using Json = nlohmann::ordered_json;

// RUN as the user gave it: a path ending in ".jsonl" (or naming an existing
// file), else a registry name looked up as $ASN_LOG_DIR/NAME.jsonl
// (default ./asn-logs).
std::string resolve_run(std::string_view run);

struct Record {
  Json json;               // an object with a string "type" and a whole "step"
  std::string type;
  std::uint64_t step = 0;
  std::uint64_t line = 0;  // 1-based line number in the file
};

class RunReader {
 public:
  // Throws Failure when the file cannot be opened. With skip_flows the
  // step records' "flows" arrays are dropped while parsing (faster when a
  // command does not look at them).
  explicit RunReader(std::string path, bool skip_flows = false);

  // The next well-formed record; false at the end of the file.
  bool next(Record& rec);

  // A first pass that will read the file again reports nothing (but counts).
  void set_quiet(bool quiet) { quiet_ = quiet; }

  const std::string& path() const { return path_; }
  std::uint64_t errors() const { return errors_; }
  // Reports a problem with a record that parsed but does not make sense.
  // The first kListedErrors are listed, then one line says the rest are not.
  void complain(std::uint64_t line, std::string_view why);
  static constexpr std::uint64_t kListedErrors = 100;

 private:
  std::string path_;
  std::ifstream in_;
  bool skip_flows_;
  bool quiet_ = false;
  std::uint64_t line_no_ = 0;
  std::uint64_t errors_ = 0;
  std::string buf_;
};

// A string field of a record, or empty when absent or not a string.
std::string text_of(const Json& j, const char* key);

// A step record, checked and typed.
struct Level {
  std::string skill;
  double activation;
};

struct FlowRecord {
  std::string kind;  // state goal protected_goal backward forward follower conflicter
  std::string from, to, via, value;
  double amount = 0;
};

struct StepRecord {
  std::uint64_t step = 0;
  std::uint64_t line = 0;    // where it is in the file
  std::vector<Level> before;
  std::vector<Level> after;  // empty when no decay was needed
  bool decayed = false;
  std::string selected;      // empty when nothing was selected
  double threshold = 0;
  bool has_flows = false;
  std::vector<FlowRecord> flows;
  // A step with more flows than the registry's log-flow-limit lists none:
  // how many it had, and the limit (both 0 when the flows are listed).
  std::uint64_t flows_omitted = 0;
  std::uint64_t flow_limit = 0;
};

// Checks a "step" record's fields; an empty string means it is well formed.
std::string parse_step(const Json& j, StepRecord& out);

// The activation the selection compared with the threshold: after decay
// when the step decayed, else before.
const std::vector<Level>& final_levels(const StepRecord& s);

// Reads the next step record, reporting malformed ones; other records are
// handed to `other` when it is not null.
template <class OnOther>
bool next_step(RunReader& reader, StepRecord& step, OnOther&& other) {
  Record rec;
  while (reader.next(rec)) {
    if (rec.type != "step") {
      other(rec);
      continue;
    }
    std::string why = parse_step(rec.json, step);
    step.line = rec.line;
    if (why.empty()) return true;
    reader.complain(rec.line, "step record: " + why);
  }
  return false;
}

// %g-style short text for a number in tables ("12.5", "73.333336").
std::string short_number(double v);

// How many columns a name takes in a table: one per UTF-8 character, two for
// the wide ones (CJK, Hangul, full-width forms); a byte that is not UTF-8 one.
std::size_t columns(std::string_view text);
// `text` and blanks up to `width` columns (printf's %-*s counts bytes, so a
// name with accented letters or CJK characters used to pull its row's columns left).
std::string padded(std::string_view text, std::size_t width);

// The threshold in force for the next step, as the records tell it: theta
// at the start and after ASNR-set theta, else the last step's. A log opened
// again mid-run gives its own in its "reopened" record; the parameters
// replayed after it list theta as the reset value, not as a change.
class ThresholdInForce {
 public:
  void record(const Record& rec);  // every record that is not a step
  void stepped(const StepRecord& s) {
    value_ = s.threshold;
    replay_ = false;
  }
  double value() const { return value_; }

 private:
  double value_ = asn::net::Params{}.theta;  // the registry's default, if no record says
  bool replay_ = false;  // between a "reopened" record and the next command or step
};

}  // namespace asn::logtool
