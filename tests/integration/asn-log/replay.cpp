// The thesis' event timelines through asn::net::Network and asn::logs::JsonlLog.
#include "replay.hpp"

#include <cstdio>
#include <fstream>

#include "asn/logs/jsonl_log.hpp"
#include "asn/network/network.hpp"

namespace asnlog_test {

using nlohmann::json;

const json& thesis_logs() {
  static const json j = [] {
    std::ifstream in(ASN_THESIS_LOGS);
    return json::parse(in);
  }();
  return j;
}

namespace {

asn::net::PvList pvs(const json& l) {
  asn::net::PvList out;
  for (const auto& e : l) out.push_back({e.at(0).get<std::string>(), e.at(1).get<std::string>()});
  return out;
}

asn::net::SkillSpec skill(const json& s) {
  return {s.at("name").get<std::string>(), pvs(s.at("condition")), pvs(s.at("add")),
          pvs(s.at("delete")), std::nullopt};
}

std::string check(const asn::net::Status& st, const std::string& what) {
  return st.ok() ? std::string() : what + ": " + st.error;
}

std::string events(asn::net::Network& net, const json& ex, int t) {
  const auto& all = ex.at("events_before_step");
  auto it = all.find(std::to_string(t));
  if (it == all.end()) return {};
  for (const auto& ev : *it) {
    std::string why;
    if (ev.contains("sense"))
      why = check(net.update_sensor(ev["sense"].at(0).get<std::string>(),
                                    ev["sense"].at(1).get<std::string>()), ev.dump());
    else if (ev.contains("complete"))
      why = net.complete(ev["complete"].get<std::string>()).error;
    else if (ev.contains("disable"))
      why = check(net.disable(ev["disable"].get<std::string>()), ev.dump());
    else if (ev.contains("amputate"))
      why = check(net.amputate(ev["amputate"].get<std::string>()), ev.dump());
    else if (ev.contains("register-skill"))
      why = check(net.register_skill(skill(ev["register-skill"])), ev.dump());
    else
      why = "unknown event " + ev.dump();
    if (!why.empty()) return why;
  }
  return {};
}

}  // namespace

std::string replay(const std::string& name, const std::string& path) {
  const json& ex = thesis_logs().at("examples").at(name);
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return "cannot write " + path;
  asn::logs::JsonlLog log(f);
  asn::net::Network net;
  net.add_observer(&log);
  std::string why;
  const auto& p = thesis_logs().at("params");
  for (const char* k : {"gamma", "phi", "delta", "pi", "theta"})
    if (why.empty()) why = check(net.set(k, p.at(k).dump()), k);
  if (why.empty()) why = check(net.set("theta-decay", p.at("theta_decay").dump()), "theta-decay");
  for (const auto& s : ex.at("sensors"))
    if (why.empty())
      why = check(net.register_sensor(s.at(0).get<std::string>(), s.at(1).get<std::string>()), "sensor");
  for (const auto& g : ex.at("goals"))
    if (why.empty())
      why = check(net.register_goal(g.at(0).get<std::string>(), g.at(1).get<std::string>()), "goal");
  for (const auto& s : ex.at("skills"))
    if (why.empty()) why = check(net.register_skill(skill(s)), "skill");
  int steps = ex.at("steps").get<int>();
  for (int t = 1; t <= steps + 1 && why.empty(); ++t) {
    why = events(net, ex, t);
    if (why.empty() && t <= steps) {
      log.command(net, "ASNR-spread-for 1");
      net.step();
    }
  }
  std::fclose(f);
  return why;
}

namespace {

std::string tcl_pvs(const json& l) {
  std::string out = "{";
  for (const auto& e : l)
    out += (out.size() > 1 ? " {" : "{") + e.at(0).get<std::string>() + " " +
           e.at(1).get<std::string>() + "}";
  return out + "}";
}

std::string tcl_skill(const json& s) {
  return "ASNR-register-skill " + s.at("name").get<std::string>() + " " + tcl_pvs(s.at("condition")) +
         " " + tcl_pvs(s.at("add")) + " " + tcl_pvs(s.at("delete")) + "\n";
}

}  // namespace

std::string thesis_script(const std::string& name) {
  const json& ex = thesis_logs().at("examples").at(name);
  const auto& p = thesis_logs().at("params");
  std::string out;
  for (const char* k : {"gamma", "phi", "delta", "pi", "theta"})
    out += std::string("ASNR-set ") + k + " " + p.at(k).dump() + "\n";
  out += "ASNR-set theta-decay " + p.at("theta_decay").dump() + "\n";
  for (const auto& s : ex.at("sensors"))
    out += "ASNR-register-sensor " + s.at(0).get<std::string>() + " " + s.at(1).get<std::string>() + "\n";
  for (const auto& g : ex.at("goals"))
    out += "ASNR-register-goal " + g.at(0).get<std::string>() + " " + g.at(1).get<std::string>() + "\n";
  for (const auto& s : ex.at("skills")) out += tcl_skill(s);
  int steps = ex.at("steps").get<int>(), pending = 0;
  const auto& all = ex.at("events_before_step");
  for (int t = 1; t <= steps + 1; ++t) {
    auto it = all.find(std::to_string(t));
    if (it != all.end()) {
      if (pending) out += "ASNR-spread-for " + std::to_string(pending) + "\n";
      pending = 0;
      for (const auto& ev : *it) {
        if (ev.contains("sense"))
          out += "ASNR-update-sensor-value {" + ev["sense"].at(0).get<std::string>() + " " +
                 ev["sense"].at(1).get<std::string>() + "}\n";
        else if (ev.contains("complete"))
          out += "ASNR-mark-skill-as-completed " + ev["complete"].get<std::string>() + "\n";
        else if (ev.contains("disable"))
          out += "ASNR-disable " + ev["disable"].get<std::string>() + "\n";
        else if (ev.contains("amputate"))
          out += "ASNR-amputate " + ev["amputate"].get<std::string>() + "\n";
        else if (ev.contains("register-skill"))
          out += tcl_skill(ev["register-skill"]);
      }
    }
    if (t <= steps) ++pending;
  }
  if (pending) out += "ASNR-spread-for " + std::to_string(pending) + "\n";
  return out;
}

}  // namespace asnlog_test
