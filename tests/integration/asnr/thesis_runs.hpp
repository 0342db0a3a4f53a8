// The thesis' logged runs (thesis-logs.json) turned into registry commands,
// and the check of a registry's JSONL trace against what the thesis logged.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace asnr_test {

using nlohmann::json;

inline json thesis_logs() {
  std::ifstream in(ASN_THESIS_LOGS);
  return json::parse(in);
}

inline std::string tcl_list(const json& pairs) {
  std::string s = "{";
  for (const auto& p : pairs) {
    s += "{" + p[0].get<std::string>() + " " + p[1].get<std::string>() + "} ";
  }
  if (s.size() > 1) s.pop_back();
  return s + "}";
}

inline std::string register_skill(const json& sk) {
  return "ASNR-register-skill " + sk["name"].get<std::string>() + " " + tcl_list(sk["condition"]) +
         " " + tcl_list(sk["add"]) + " " + tcl_list(sk["delete"]);
}

// One event of events_before_step as the command that causes it.
inline std::string event_command(const json& e) {
  if (e.contains("sense")) {
    return "ASNR-update-sensor-value {" + e["sense"][0].get<std::string>() + " " +
           e["sense"][1].get<std::string>() + "}";
  }
  if (e.contains("complete")) return "ASNR-mark-skill-as-completed " + e["complete"].get<std::string>();
  if (e.contains("disable")) return "ASNR-disable " + e["disable"].get<std::string>();
  if (e.contains("amputate")) return "ASNR-amputate " + e["amputate"].get<std::string>();
  return register_skill(e["register-skill"]);
}

// The run as a timeline: before step t, events (t) then the steps up to the next event.
struct Segment {
  std::vector<json> events;
  int steps = 0;
};

inline std::vector<Segment> timeline(const json& ex) {
  std::vector<Segment> out;
  int total = ex["steps"].get<int>();
  const json& ev = ex["events_before_step"];
  for (int t = 1; t <= total; ++t) {
    std::string key = std::to_string(t);
    if (out.empty() || ev.contains(key)) {
      out.push_back({});
      if (ev.contains(key)) out.back().events = ev[key].get<std::vector<json>>();
    }
    out.back().steps++;
  }
  return out;
}

// The whole example as an asnr --script.
inline std::string as_script(const json& ex) {
  std::ostringstream s;
  s << "# generated from thesis-logs.json\n";
  for (const auto& p : ex["sensors"]) {
    s << "ASNR-register-sensor " << p[0].get<std::string>() << " " << p[1].get<std::string>() << "\n";
  }
  for (const auto& g : ex["goals"]) {
    s << "ASNR-register-goal " << g[0].get<std::string>() << " " << g[1].get<std::string>() << "\n";
  }
  for (const auto& sk : ex["skills"]) s << register_skill(sk) << "\n";
  for (const Segment& seg : timeline(ex)) {
    for (const json& e : seg.events) s << event_command(e) << "\n";
    s << "ASNR-spread-for " << seg.steps << "\n";
  }
  return s.str();
}

// step number -> its "step" record.
inline std::map<int, json> step_records(const std::string& jsonl_path) {
  std::map<int, json> out;
  std::ifstream in(jsonl_path);
  std::string line;
  while (std::getline(in, line)) {
    json j = json::parse(line);
    if (j["type"] == "step") out[j["step"].get<int>()] = j;
  }
  return out;
}

inline bool close_to(double got, double want) {
  return std::fabs(got - want) / std::max(1.0, std::fabs(want)) <= 1e-5;
}

// Every logged value, selection and threshold; returns the mismatches.
inline std::vector<std::string> compare(const json& ex, const std::map<int, json>& steps) {
  std::vector<std::string> bad;
  for (const auto& [key, want] : ex["logged"].items()) {
    int t = std::stoi(key);
    auto it = steps.find(t);
    if (it == steps.end()) {
      bad.push_back("no record of step " + key);
      continue;
    }
    const json& got = it->second;
    for (const char* phase : {"before", "after"}) {
      if (want[phase].is_null() != got[phase].is_null()) {
        bad.push_back("step " + key + " " + phase + ": decay differs");
        continue;
      }
      if (want[phase].is_null()) continue;
      for (const auto& [skill, v] : want[phase].items()) {
        if (!got[phase].contains(skill) || !close_to(got[phase][skill].get<double>(), v.get<double>())) {
          bad.push_back("step " + key + " " + phase + " " + skill + ": got " +
                        (got[phase].contains(skill) ? got[phase][skill].dump() : "nothing") +
                        ", thesis " + v.dump());
        }
      }
    }
  }
  for (const auto& [key, want] : ex["logged_thresholds"].items()) {
    auto it = steps.find(std::stoi(key));
    if (it == steps.end() || !close_to(it->second["threshold"].get<double>(), want.get<double>())) {
      bad.push_back("threshold at step " + key);
    }
  }
  for (const auto& [key, want] : ex["logged_selections"].items()) {
    auto it = steps.find(std::stoi(key));
    if (it == steps.end() || it->second["selected"] != want) bad.push_back("selection at step " + key);
  }
  return bad;
}

}  // namespace asnr_test
