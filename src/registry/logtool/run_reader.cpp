// Streaming JSONL: one getline, one parse, one record.
#include "run_reader.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <unordered_set>

#include "cli.hpp"
#include "json_builder.hpp"

namespace asn::logtool {

std::string resolve_run(std::string_view run) {
  std::string s(run);
  if (s.ends_with(".jsonl") || s.find('/') != std::string::npos) return s;
  std::error_code ec;
  if (std::filesystem::is_regular_file(s, ec)) return s;
  const char* dir = std::getenv("ASN_LOG_DIR");
  std::string base = dir && *dir ? dir : "./asn-logs";
  return base + "/" + s + ".jsonl";
}

RunReader::RunReader(std::string path, bool skip_flows)
    : path_(std::move(path)), in_(path_, std::ios::binary), skip_flows_(skip_flows) {
  std::error_code ec;
  if (std::filesystem::is_directory(path_, ec))  // it would open, and read as an empty run
    throw Failure("cannot open " + path_ + ": it is a directory, not a run (a .jsonl file, or a name in "
                  "$ASN_LOG_DIR, default ./asn-logs)");
  if (!in_) throw Failure("cannot open " + path_ + ": no such run (a .jsonl file, or a name in "
                          "$ASN_LOG_DIR, default ./asn-logs)");
}

void RunReader::complain(std::uint64_t line, std::string_view why) {
  ++errors_;
  if (quiet_ || errors_ > kListedErrors + 1) return;
  // A file that is no trace (the text log, a binary) would print a line for each of its lines.
  if (errors_ > kListedErrors) {
    std::cerr << "asn-log: " << path_ << ": more than " << kListedErrors
              << " unreadable lines: the rest are not listed (is it a registry's .jsonl trace?)\n";
  } else {
    std::cerr << "asn-log: " << path_ << ':' << line << ": " << why << '\n';
  }
}

// nlohmann's messages start with "[json.exception.parse_error.101] parse
// error at line 1, column 7: "; keep only the column and the reason. The
// builder's own refusal (a line nested too deep) is said as it is.
static std::string parse_message(const char* what) {
  std::string m = what;
  if (m.rfind("[json.exception.", 0) != 0) return m;
  if (auto col = m.find("column "); col != std::string::npos) m = m.substr(col);
  return "malformed JSON at " + m;
}

bool RunReader::next(Record& rec) {
  while (std::getline(in_, buf_)) {
    ++line_no_;
    bool truncated = in_.eof();  // the last line had no newline
    if (!buf_.empty() && buf_.back() == '\r') buf_.pop_back();
    if (buf_.find_first_not_of(" \t") == std::string::npos) continue;
    if (std::string error; !build_json(buf_, skip_flows_, rec.json, error)) {
      complain(line_no_, (truncated ? "truncated record (the file ends mid-line): " : "") +
                             parse_message(error.c_str()));
      continue;
    }
    const Json& j = rec.json;
    if (!j.is_object()) {
      complain(line_no_, "a record must be a JSON object");
      continue;
    }
    auto type = j.find("type");
    if (type == j.end() || !type->is_string()) {
      complain(line_no_, "record has no string \"type\"");
      continue;
    }
    auto step = j.find("step");
    if (step == j.end() || !step->is_number_unsigned()) {
      complain(line_no_, "record has no whole-number \"step\"");
      continue;
    }
    rec.type = type->get<std::string>();
    rec.step = step->get<std::uint64_t>();
    rec.line = line_no_;
    return true;
  }
  return false;
}

std::string text_of(const Json& j, const char* key) {
  auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

static std::string levels(const Json& j, const char* field, std::vector<Level>& out) {
  out.clear();
  if (!j.is_object()) return std::string("\"") + field + "\" is not an object of skill levels";
  std::unordered_set<std::string_view> seen;
  seen.reserve(j.size());
  for (const auto& [name, v] : j.get_ref<const Json::object_t&>()) {
    if (!v.is_number())
      return std::string("\"") + field + "\" level of skill '" + name + "' is not a number";
    if (!seen.insert(name).second)
      return std::string("\"") + field + "\" lists skill '" + name + "' twice";
    out.push_back({name, v.get<double>()});
  }
  return {};
}

static std::string text_field(const Json& f, const char* key, std::string& out, bool required) {
  auto it = f.find(key);
  if (it == f.end() || it->is_null()) {
    out.clear();
    return required ? std::string("flow has no \"") + key + "\"" : std::string();
  }
  if (!it->is_string()) return std::string("flow \"") + key + "\" is not a string";
  out = it->get<std::string>();
  return {};
}

std::string parse_step(const Json& j, StepRecord& out) {
  out.step = j.at("step").get<std::uint64_t>();
  auto before = j.find("before");
  if (before == j.end()) return "no \"before\"";
  if (auto why = levels(*before, "before", out.before); !why.empty()) return why;
  auto after = j.find("after");
  if (after == j.end()) return "no \"after\"";
  out.decayed = !after->is_null();
  out.after.clear();
  if (out.decayed)
    if (auto why = levels(*after, "after", out.after); !why.empty()) return why;
  auto selected = j.find("selected");
  if (selected == j.end() || !(selected->is_null() || selected->is_string()))
    return "\"selected\" must be a skill name or null";
  out.selected = selected->is_null() ? std::string() : selected->get<std::string>();
  auto threshold = j.find("threshold");
  if (threshold == j.end() || !threshold->is_number()) return "\"threshold\" is not a number";
  out.threshold = threshold->get<double>();
  out.flows.clear();
  out.flows_omitted = out.flow_limit = 0;
  for (auto [key, dst] : {std::pair{"flows_omitted", &out.flows_omitted}, {"flow_limit", &out.flow_limit}}) {
    auto it = j.find(key);
    if (it == j.end()) continue;
    if (!it->is_number_unsigned()) return std::string("\"") + key + "\" is not a whole number";
    *dst = it->get<std::uint64_t>();
  }
  auto flows = j.find("flows");
  out.has_flows = flows != j.end();
  if (!out.has_flows) return {};
  if (!flows->is_array()) return "\"flows\" is not an array";
  for (const auto& f : *flows) {
    if (!f.is_object()) return "a flow is not an object";
    FlowRecord r;
    for (auto [key, dst, required] : {std::tuple{"kind", &r.kind, true}, {"from", &r.from, true},
                                      {"to", &r.to, true}, {"via", &r.via, false},
                                      {"value", &r.value, false}})
      if (auto why = text_field(f, key, *dst, required); !why.empty()) return why;
    auto amount = f.find("amount");
    if (amount == f.end() || !amount->is_number()) return "flow \"amount\" is not a number";
    r.amount = amount->get<double>();
    out.flows.push_back(std::move(r));
  }
  return {};
}

const std::vector<Level>& final_levels(const StepRecord& s) {
  return s.decayed ? s.after : s.before;
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

static bool wide(char32_t c) {
  return (c >= 0x1100 && c <= 0x115F) || (c >= 0x2E80 && c <= 0x303E) || (c >= 0x3041 && c <= 0xA4CF) ||
         (c >= 0xAC00 && c <= 0xD7A3) || (c >= 0xF900 && c <= 0xFAFF) || (c >= 0xFE30 && c <= 0xFE4F) ||
         (c >= 0xFF00 && c <= 0xFF60) || (c >= 0xFFE0 && c <= 0xFFE6) || (c >= 0x1F300 && c <= 0x1F64F) ||
         (c >= 0x20000 && c <= 0x3FFFD);
}

std::size_t columns(std::string_view text) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < text.size();) {
    auto b = static_cast<unsigned char>(text[i]);
    std::size_t len = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
    bool whole = len > 0 && i + len <= text.size();
    for (std::size_t k = 1; whole && k < len; ++k)
      whole = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    if (!whole) {  // not UTF-8: one column for the byte
      ++n;
      ++i;
      continue;
    }
    char32_t c = len == 1 ? b : b & (0x7F >> len);
    for (std::size_t k = 1; k < len; ++k) c = (c << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
    n += wide(c) ? 2 : 1;
    i += len;
  }
  return n;
}

std::string padded(std::string_view text, std::size_t width) {
  std::string out(text);
  for (std::size_t n = columns(text); n < width; ++n) out += ' ';
  return out;
}

void ThresholdInForce::record(const Record& rec) {
  auto number = [&](const char* key) {
    auto it = rec.json.find(key);
    return it != rec.json.end() && it->is_number() ? std::optional<double>(it->get<double>()) : std::nullopt;
  };
  if (rec.type == "reopened") {
    if (auto th = number("threshold")) value_ = *th;
    replay_ = true;
  } else if (rec.type == "command") {
    replay_ = false;
  } else if (rec.type == "param" && !replay_ && text_of(rec.json, "name") == "theta") {
    if (auto theta = number("value")) value_ = *theta;
  }
}

}  // namespace asn::logtool
