// Loads the thesis' four logged runs (tests/reference/thesis-logs.json) and drives a
// network through one of them: the networks, the event timeline, the steps.
#pragma once

#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "asn/network/network.hpp"

namespace thesis {

inline const nlohmann::json& logs() {
  static const nlohmann::json j = [] {
    std::ifstream in(ASN_THESIS_LOGS);
    REQUIRE(in.good());
    return nlohmann::json::parse(in);
  }();
  return j;
}

inline asn::net::PvList pvs(const nlohmann::json& l) {
  asn::net::PvList out;
  for (const auto& e : l) out.push_back({e.at(0).get<std::string>(), e.at(1).get<std::string>()});
  return out;
}

inline asn::net::SkillSpec skill(const nlohmann::json& s) {
  return {s.at("name").get<std::string>(), pvs(s.at("condition")), pvs(s.at("add")),
          pvs(s.at("delete")), std::nullopt};
}

// Parameters of the file, registration of sensors, goals, skills in file order.
inline void build(asn::net::Network& net, const nlohmann::json& ex) {
  const auto& p = logs().at("params");
  asn::net::Params params;
  params.gamma = p.at("gamma");
  params.phi = p.at("phi");
  params.delta = p.at("delta");
  params.pi = p.at("pi");
  params.theta = p.at("theta");
  params.theta_decay = p.at("theta_decay");
  REQUIRE(net.set_params(params).ok());
  for (const auto& s : ex.at("sensors"))
    REQUIRE(net.register_sensor(s.at(0).get<std::string>(), s.at(1).get<std::string>()).ok());
  for (const auto& g : ex.at("goals"))
    REQUIRE(net.register_goal(g.at(0).get<std::string>(), g.at(1).get<std::string>()).ok());
  for (const auto& s : ex.at("skills")) REQUIRE(net.register_skill(skill(s)).ok());
}

// The events logged before step t, applied in order.
inline void events_before(asn::net::Network& net, const nlohmann::json& ex, int t) {
  const auto& all = ex.at("events_before_step");
  auto it = all.find(std::to_string(t));
  if (it == all.end()) return;
  for (const auto& ev : *it) {
    INFO("event before step " << t << ": " << ev.dump());
    if (ev.contains("sense")) {
      REQUIRE(net.update_sensor(ev["sense"].at(0).get<std::string>(),
                                ev["sense"].at(1).get<std::string>()).ok());
    } else if (ev.contains("complete")) {
      REQUIRE(net.complete(ev["complete"].get<std::string>()).ok());
    } else if (ev.contains("disable")) {
      REQUIRE(net.disable(ev["disable"].get<std::string>()).ok());
    } else if (ev.contains("enable")) {
      REQUIRE(net.enable(ev["enable"].get<std::string>()).ok());
    } else if (ev.contains("amputate")) {
      REQUIRE(net.amputate(ev["amputate"].get<std::string>()).ok());
    } else if (ev.contains("register-skill")) {
      REQUIRE(net.register_skill(skill(ev["register-skill"])).ok());
    } else {
      FAIL("unknown event kind in thesis-logs.json: " << ev.dump());
    }
  }
}

inline bool close(double got, double want, double tol = 1e-5) {
  double d = got > want ? got - want : want - got;
  double scale = want > 1.0 || want < -1.0 ? (want < 0 ? -want : want) : 1.0;
  return d / scale <= tol;
}

}  // namespace thesis
