// Event records back into network calls.
#include "mirror.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>

namespace asn::logtool {

namespace {

std::string pv_list(const Json& j, const char* key, asn::net::PvList& out) {
  auto it = j.find(key);
  if (it == j.end()) return {};
  if (!it->is_array()) return std::string("\"") + key + "\" is not a list of [proposition, value]";
  for (const auto& pv : *it) {
    if (!pv.is_array() || pv.size() != 2 || !pv[0].is_string() || !pv[1].is_string())
      return std::string("\"") + key + "\" holds an entry that is not [proposition, value]";
    out.push_back({pv[0].get<std::string>(), pv[1].get<std::string>()});
  }
  return {};
}

std::string need(const Json& j, const char* key, std::string& out) {
  out = text_of(j, key);
  return out.empty() ? std::string("no string \"") + key + "\"" : std::string();
}

// Numbers as Network::set reads them; strings as they are.
std::string value_text(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return asn::net::format_number(v.get<double>());
  return v.dump();
}

}  // namespace

void track_executing(const Record& rec, std::set<std::string>& executing) {
  const Json& j = rec.json;
  if (rec.type == "completed") executing.erase(text_of(j, "skill"));
  if (rec.type == "amputated") executing.erase(text_of(j, "name"));
  if (rec.type == "reopened") executing.clear();
  if (rec.type == "register" && text_of(j, "agent") == "skill") {
    auto it = j.find("executing");
    if (it != j.end() && it->is_boolean() && it->get<bool>()) executing.insert(text_of(j, "name"));
  }
}

bool Mirror::ever_registered(std::string_view skill) const {
  return std::find(all_skills_.begin(), all_skills_.end(), skill) != all_skills_.end();
}

std::string Mirror::apply(const Record& rec) {
  const Json& j = rec.json;
  const std::string& t = rec.type;
  std::string why;
  asn::net::Status st;
  if (t == "reopened") {
    // The network is told again from here on (a log opened or switched on again mid-run).
    net_ = asn::net::Network();
  } else if (t == "register") {
    std::string agent = text_of(j, "agent");
    if (agent == "skill") {
      asn::net::SkillSpec spec;
      if (!(why = need(j, "name", spec.name)).empty()) return why;
      for (auto [key, list] : {std::pair{"condition", &spec.condition}, {"add", &spec.add},
                               {"delete", &spec.del}})
        if (!(why = pv_list(j, key, *list)).empty()) return why;
      if (auto m = j.find("max_invocations"); m != j.end() && m->is_number_integer()) {
        // get<int> of 4294967297 is 1: a count past an int's range is refused, not wrapped.
        if (m->is_number_unsigned() ? m->get<std::uint64_t>() > INT_MAX : m->get<std::int64_t>() < 1)
          return "\"max_invocations\" is not a whole number from 1 to " + std::to_string(INT_MAX);
        spec.max_invocations = m->get<int>();
      }
      st = net_.register_skill(spec);
      if (st.ok() && !ever_registered(spec.name)) all_skills_.push_back(spec.name);
    } else if (agent == "sensor" || agent == "goal") {
      std::string p, v;
      if (!(why = need(j, "proposition", p)).empty()) return why;
      if (!(why = need(j, "value", v)).empty()) return why;
      st = agent == "sensor" ? net_.register_sensor(p, v) : net_.register_goal(p, v);
    } else {
      return "\"agent\" must be skill, sensor or goal";
    }
  } else if (t == "amputated") {
    std::string name;
    if (!(why = need(j, "name", name)).empty()) return why;
    st = text_of(j, "agent") == "sensor" ? net_.amputate_sensor(name) : net_.amputate(name);
  } else if (t == "sensor") {
    std::string p, v;
    if (!(why = need(j, "proposition", p)).empty()) return why;
    if (!(why = need(j, "value", v)).empty()) return why;
    st = net_.update_sensor(p, v);
  } else if (t == "goal") {
    std::string p, v;
    if (!(why = need(j, "proposition", p)).empty()) return why;
    if (!(why = need(j, "value", v)).empty()) return why;
    st = text_of(j, "change") == "removed" ? net_.remove_goal(p, v) : net_.register_goal(p, v);
  } else if (t == "disabled" || t == "enabled") {
    std::string s;
    if (!(why = need(j, "skill", s)).empty()) return why;
    st = t == "disabled" ? net_.disable(s) : net_.enable(s);
  } else if (t == "follower") {
    std::string from, to;
    if (!(why = need(j, "from", from)).empty()) return why;
    if (!(why = need(j, "to", to)).empty()) return why;
    auto w = j.find("weight");
    st = net_.add_follower(from, to, w != j.end() && w->is_number() ? w->get<double>() : 1.0);
  } else if (t == "weight") {
    std::string kind, name;
    if (!(why = need(j, "kind", kind)).empty()) return why;
    if (!(why = need(j, "name", name)).empty()) return why;
    auto w = j.find("weight");
    if (w == j.end() || !w->is_number()) return "weight record has no number \"weight\"";
    if (kind == "sensor") {
      st = net_.set_sensor_weight(name, w->get<double>());
    } else if (kind == "skill") {
      st = net_.set_skill_weight(name, w->get<double>());
    } else if (kind == "goal") {
      // A goal is named "proposition value".
      auto space = name.rfind(' ');
      if (space == std::string::npos) return "a goal's weight record names no \"proposition value\"";
      st = net_.set_goal_weight(name.substr(0, space), name.substr(space + 1), w->get<double>());
    } else {
      return "weight record of unknown kind \"" + kind + "\"";
    }
  } else if (t == "param") {
    std::string name;
    if (!(why = need(j, "name", name)).empty()) return why;
    auto v = j.find("value");
    if (v == j.end()) return "param record has no \"value\"";
    st = net_.set(name, value_text(*v));
  }
  return st.error;
}

}  // namespace asn::logtool
