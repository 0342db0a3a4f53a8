// Read-only views of the network for the dispatcher and the logs.
#include "impl.hpp"

namespace asn::net {

namespace {

PvList to_pvs(const Network::Impl& m, std::span<const Entry> l) {
  PvList out;
  out.reserve(l.size());
  for (const Entry& e : l) out.push_back({m.props[e.prop].name, m.values[m.value_of(e)]});
  return out;
}

SkillInfo info(const Network::Impl& m, Id x) {
  const Skill& s = m.skills[x];
  SkillInfo i;
  i.name = s.name;
  i.condition = to_pvs(m, m.list(x, kCond));
  i.add = to_pvs(m, m.list(x, kAdd));
  i.del = to_pvs(m, m.list(x, kDel));
  i.activation = m.act[x];
  // Worked out now, as the step will: the step's own flags are those of the last step, stale
  // after a sensor event (and all false before the first step).
  i.executable = m.false_conds[x] == 0 &&
                 (m.params.semantics == Semantics::thesis || m.open_effects[x] > 0);
  i.executing = m.executing[x];
  i.disabled = m.disabled[x];
  i.max_invocations = s.max_invocations;
  i.weight = m.weight[x];
  for (const auto& [to, w] : s.followers) i.followers.emplace_back(m.skills[m.slot_of.at(to)].name, w);
  return i;
}

}  // namespace

std::size_t Network::skill_count() const { return impl_->skills.size(); }
std::uint64_t Network::steps() const { return impl_->step_no; }
double Network::threshold() const { return impl_->threshold; }
std::uint64_t Network::last_step_link_visits() const { return impl_->last_visits; }
std::uint64_t Network::total_link_visits() const { return impl_->total_visits; }

std::vector<SkillInfo> Network::skills() const {
  std::vector<SkillInfo> out;
  out.reserve(impl_->skills.size());
  for (Id x : impl_->slots_in_order()) out.push_back(info(*impl_, x));
  return out;
}

std::optional<SkillInfo> Network::skill(std::string_view name) const {
  Id x = impl_->find_slot(name);
  if (x == kNone) return std::nullopt;
  return info(*impl_, x);
}

bool Network::has_skill(std::string_view name) const { return impl_->find_slot(name) != kNone; }

std::optional<double> Network::activation(std::string_view name) const {
  Id x = impl_->find_slot(name);
  if (x == kNone) return std::nullopt;
  return impl_->act[x];
}

std::vector<SensorInfo> Network::sensors() const {
  std::vector<SensorInfo> out;
  for (Id p : impl_->sensors) {
    const Prop& pr = impl_->props[p];
    out.push_back({pr.name, pr.sensor_text, pr.sensor_weight});
  }
  return out;
}

std::size_t Network::value_count() const { return impl_->values.size(); }

std::size_t Network::proposition_count() const { return impl_->prop_ids.size(); }

std::optional<std::string> Network::sensor_value(std::string_view proposition) const {
  Id p = impl_->find_prop(proposition);
  if (p == kNone || !impl_->props[p].has_sensor) return std::nullopt;
  return impl_->props[p].sensor_text;
}

std::vector<GoalInfo> Network::goals() const {
  std::vector<GoalInfo> out;
  for (const Goal& g : impl_->goals)
    out.push_back({impl_->props[g.prop].name, impl_->values[g.value],
                   impl_->props[g.prop].sensor_value == g.value, g.weight});
  return out;
}

}  // namespace asn::net
