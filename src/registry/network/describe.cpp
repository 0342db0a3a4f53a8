// The network as text, for ASNR-show-network and ASNR-show-agent. Sensors
// are printed the way the 1991 registry printed them: the sensor's pv, then
// its sk_c / sk_a / sk_d lists (every entry of every skill naming the
// proposition, whatever its value).
#include <algorithm>
#include <utility>

#include "impl.hpp"
#include "quoted.hpp"

namespace asn::net {

namespace {

std::string pv_text(const PvList& l) {
  std::string s;
  for (const PvPair& p : l) s += (s.empty() ? "{" : " {") + p.proposition + " " + p.value + "}";
  return s.empty() ? "(none)" : s;
}

void sensor_block(const Network::Impl& m, Id p, std::string& out) {
  const Prop& pr = m.props[p];
  out += "sensor info:\n  sensor pv:\n";
  if (pr.has_sensor)
    out += "    pv pair: proposition = " + pr.name + " value = " + pr.sensor_text + "\n";
  else
    out += "    proposition = " + pr.name + " has no sensor\n";
  static const char* tag[3] = {"sk_c", "sk_a", "sk_d"};
  for (int k = 0; k < 3; ++k) {
    const auto refs = m.lists[k].at(p);
    if (refs.empty()) {
      out += std::string("  ") + tag[k] + " list is empty.\n";
      continue;
    }
    // In registration order: by skill, then by the entry's place in its list.
    std::vector<std::pair<std::uint64_t, std::size_t>> key(refs.size());
    std::vector<Ref> l(refs.begin(), refs.end());
    for (Id pos = 0; pos < refs.size(); ++pos) {
      const auto entries = m.list(refs[pos].slot, k);
      const auto at = m.places_of(refs[pos].slot, k);
      std::size_t i = 0;
      while (entries[i].prop != p || at[i] != pos) ++i;
      key[pos] = {m.skills[refs[pos].slot].id, i};
    }
    std::vector<Id> by(refs.size());
    for (Id i = 0; i < by.size(); ++i) by[i] = i;
    std::sort(by.begin(), by.end(), [&](Id a, Id b) { return key[a] < key[b]; });
    for (Id i = 0; i < by.size(); ++i) l[i] = refs[by[i]];
    out += std::string("  ") + tag[k] + " list:\n";
    for (const Ref& r : l) {
      out += std::string("    ") + tag[k] + " member: skill name = " + m.skills[r.slot].name + "\n";
      out += "      pv pair: proposition = " + pr.name + " value = " + m.values[r.value] + "\n";
    }
  }
}

void skill_block(const Network& net, const SkillInfo& s, std::string& out) {
  (void)net;
  out += "skill <" + s.name + "> activation = " + format_number(s.activation);
  if (s.executable) out += ", executable";
  if (s.executing) out += ", executing";
  if (s.disabled) out += ", disabled";
  out += ", max-invocations = " + std::to_string(s.max_invocations);
  if (s.weight != 1.0) out += ", weight = " + format_number(s.weight);
  out += "\n  condition list: " + pv_text(s.condition) + "\n";
  out += "  add list: " + pv_text(s.add) + "\n";
  out += "  delete list: " + pv_text(s.del) + "\n";
  if (!s.followers.empty()) {
    out += "  followers:";
    for (const auto& [to, w] : s.followers) out += " <" + to + "> (weight " + format_number(w) + ")";
    out += "\n";
  }
}

void goal_line(const GoalInfo& g, std::string& out) {
  out += "goal <" + g.proposition + "> = <" + g.value + ">" +
         (g.achieved ? " achieved (protected)" : " not achieved");
  if (g.weight != 1.0) out += ", weight = " + format_number(g.weight);
  out += "\n";
}

}  // namespace

std::string Network::describe_sensor(std::string_view proposition) const {
  Id p = impl_->find_prop(proposition);
  if (p == kNone) return {};
  std::string out;
  sensor_block(*impl_, p, out);
  return out;
}

std::string Network::describe() const {
  const Impl& m = *impl_;
  std::string out = "network: n = " + std::to_string(m.skills.size()) +
                    ", step = " + std::to_string(m.step_no) +
                    ", threshold = " + format_number(m.threshold) + "\n";
  out += "parameters:";
  for (const char* const* n = param_names(); *n; ++n) out += std::string(" ") + *n + " = " + *get(*n).value;
  out += "\nsensors:\n";
  if (m.sensors.empty()) out += "(none)\n";
  for (Id p : m.sensors) sensor_block(m, p, out);
  bool header = false;
  for (Id p = 0; p < m.props.size(); ++p) {
    const Prop& pr = m.props[p];
    if (pr.has_sensor || (m.lists[kCond].size(p) == 0 && m.lists[kAdd].size(p) == 0 && m.lists[kDel].size(p) == 0))
      continue;
    if (!header) out += "propositions no sensor measures:\n";
    header = true;
    sensor_block(m, p, out);
  }
  out += "goals:\n";
  auto gs = goals();
  if (gs.empty()) out += "(none)\n";
  for (const GoalInfo& g : gs) goal_line(g, out);
  out += "skills:\n";
  auto ss = skills();
  if (ss.empty()) out += "(none)\n";
  for (const SkillInfo& s : ss) skill_block(*this, s, out);
  return out;
}

Result<std::string> Network::describe_agent(std::string_view name) const {
  std::string out;
  if (auto s = skill(name)) {
    skill_block(*this, *s, out);
    return Result<std::string>::success(out);
  }
  if (sensor_value(name)) return Result<std::string>::success(describe_sensor(name));
  // A goal is named "proposition value".
  auto sp = name.rfind(' ');
  if (sp != std::string_view::npos) {
    for (const GoalInfo& g : goals())
      if (g.proposition == name.substr(0, sp) && g.value == name.substr(sp + 1)) {
        goal_line(g, out);
        return Result<std::string>::success(out);
      }
  }
  return Result<std::string>::fail("no skill, sensor or goal named " + quoted(name));
}

}  // namespace asn::net
