// Registration and amputation of skills, in time proportional to the
// entries touched; disable / enable; completion; followers and weights.
#include <algorithm>
#include <cmath>

#include "impl.hpp"
#include "quoted.hpp"

namespace asn::net {

namespace {

// The pv counter a list kind feeds.
std::uint32_t& counter(PvCounts& c, int kind) {
  switch (kind) {
    case kCond: return c.cond;
    case kAdd: return c.add;
    case kDel: return c.del;
    default: return c.effect;
  }
}

}  // namespace

Status Network::register_skill(const SkillSpec& spec) {
  Impl& m = *impl_;
  if (spec.name.empty()) return Status::fail("a skill needs a name");
  if (m.skill_ids.count(spec.name)) return Status::fail("skill " + quoted(spec.name) + " is already registered");
  const char* list_names[3] = {"condition", "add", "delete"};
  const PvList* lists[3] = {&spec.condition, &spec.add, &spec.del};
  for (int k = 0; k < 3; ++k)
    for (const PvPair& e : *lists[k]) {
      if (e.proposition.empty())
        return Status::fail("skill " + quoted(spec.name) + ": an entry of its " + list_names[k] +
                            " list has an empty proposition");
      if (e.value.empty())
        return Status::fail("skill " + quoted(spec.name) + ": " + quoted(e.proposition) +
                            " on its " + list_names[k] + " list has an empty value");
    }
  int max_inv = spec.max_invocations.value_or(m.params.max_invocations);
  if (max_inv < 1)
    return Status::fail("skill " + quoted(spec.name) + ": max-invocations must be >= 1, not " +
                        std::to_string(max_inv));

  Id slot = static_cast<Id>(m.skills.size());
  Skill sk;
  sk.name = spec.name;
  sk.id = m.next_id++;
  sk.max_invocations = max_inv;
  // The three lists, a repeated pv dropped (first kept).
  std::vector<Entry> list[4];
  for (int k = 0; k < 3; ++k)
    for (const PvPair& e : *lists[k]) {
      Id p = m.intern_prop(e.proposition), v = m.intern_value(e.value);
      Id pv = m.intern_pv(p, v);
      auto& l = list[k];
      if (std::any_of(l.begin(), l.end(), [&](const Entry& x) { return x.pv == pv; })) continue;
      l.push_back(Entry{p, pv, m.props[p].sensor_value == v});
    }
  // Effects: add and delete entries together, distinct.
  for (int k = kAdd; k <= kDel; ++k)
    for (const Entry& e : list[k]) {
      auto& l = list[kEff];
      if (std::none_of(l.begin(), l.end(), [&](const Entry& x) { return x.pv == e.pv; }))
        l.push_back(Entry{e.prop, e.pv, e.truth});
    }
  // Hook every entry onto its proposition's list and count it.
  std::vector<Id> at[4];
  for (int k = 0; k < 4; ++k)
    for (const Entry& e : list[k]) {
      at[k].push_back(static_cast<Id>(m.lists[k].size(e.prop)));
      m.lists[k].push(e.prop, Ref{slot, m.value_of(e), static_cast<std::uint32_t>(list[k].size())});
      ++counter(m.pvs[e.pv], k);
    }
  ++m.state_version;  // the condition lists grew
  // Per proposition: does this skill have effects on it, and only one?
  const auto& eff = list[kEff];
  for (Id i = 0; i < eff.size(); ++i) {
    bool first = std::none_of(eff.begin(), eff.begin() + i,
                              [&](const Entry& x) { return x.prop == eff[i].prop; });
    if (!first) continue;
    ++m.props[eff[i].prop].effect_skills;
    auto same = std::count_if(eff.begin(), eff.end(),
                              [&](const Entry& x) { return x.prop == eff[i].prop; });
    if (same == 1) ++m.pvs[eff[i].pv].single;
  }

  m.skill_ids.emplace(sk.name, sk.id);
  m.slot_of.emplace(sk.id, slot);
  m.skills.push_back(std::move(sk));
  for (int k = 0; k < 4; ++k) {
    m.entries[k].add(list[k]);
    m.places[k].add(at[k]);
  }
  m.act.push_back(0.0);
  m.inc.push_back(0.0);
  m.weight.push_back(1.0);
  m.executable.push_back(0);
  auto untrue = [](const std::vector<Entry>& l) {
    return static_cast<std::uint32_t>(std::count_if(l.begin(), l.end(), [](const Entry& e) { return !e.truth; }));
  };
  m.false_conds.push_back(untrue(list[kCond]));
  m.true_bits.push_back(m.bits_of_true(list[kCond]));
  m.state_of.push_back(0.0);  // worked out at the next step: state_version moved
  m.stale.push_back(0);
  m.open_effects.push_back(untrue(list[kEff]));
  m.executing.push_back(0);
  m.disabled.push_back(0);
  if (!m.order_dirty) m.order.push_back(slot);
  for (Observer* o : m.observers) o->on_register_skill(*this, spec.name);
  return Status::success();
}

Status Network::amputate(std::string_view name) {
  Impl& m = *impl_;
  Id slot = m.find_slot(name);
  if (slot == kNone) return Status::fail("no skill " + quoted(name));
  Skill& sk = m.skills[slot];
  std::string gone = sk.name;
  std::vector<Id> named;  // its propositions, given back below if nothing else names them
  for (int k = 0; k < 4; ++k)
    for (const Entry& e : m.list(slot, k)) named.push_back(e.prop);

  // Uncount and unhook its entries (swap-remove inside each prop list).
  const auto eff = m.list(slot, kEff);
  for (Id i = 0; i < eff.size(); ++i) {
    bool first = std::none_of(eff.begin(), eff.begin() + i,
                              [&](const Entry& x) { return x.prop == eff[i].prop; });
    if (!first) continue;
    --m.props[eff[i].prop].effect_skills;
    auto same = std::count_if(eff.begin(), eff.end(),
                              [&](const Entry& x) { return x.prop == eff[i].prop; });
    if (same == 1) --m.pvs[eff[i].pv].single;
  }
  for (int k = 0; k < 4; ++k) {
    const auto es = m.list(slot, k);
    const auto at = m.places_of(slot, k);
    for (std::size_t i = 0; i < es.size(); ++i) {
      const Entry& e = es[i];
      const Id pos = at[i];
      --counter(m.pvs[e.pv], k);
      const auto pl = m.lists[k].at(e.prop);
      const Id end = static_cast<Id>(pl.size() - 1);
      if (pos != end) {
        // The last reference fills the hole; its entry learns where it went.
        const Ref last = pl[end];
        const auto moved = m.list(last.slot, k);
        const auto moved_at = m.places_of(last.slot, k);
        for (std::size_t j = 0; j < moved.size(); ++j)
          if (moved[j].prop == e.prop && moved_at[j] == end) moved_at[j] = pos;
        pl[pos] = last;
      }
      m.lists[k].pop(e.prop);
    }
  }
  ++m.state_version;  // the condition lists shrank
  // Follower links at either end.
  for (auto& [to, w] : sk.followers) {
    (void)w;
    auto& l = m.skills[m.slot_of.at(to)].leaders;
    l.erase(std::find(l.begin(), l.end(), sk.id));
  }
  for (std::uint64_t from : sk.leaders) {
    auto& f = m.skills[m.slot_of.at(from)].followers;
    f.erase(std::find_if(f.begin(), f.end(), [&](const auto& x) { return x.first == sk.id; }));
  }
  if (m.last_selected == sk.id) {
    m.last_selected = 0;
    m.run_length = 0;
  }
  m.skill_ids.erase(m.skill_ids.find(gone));
  m.slot_of.erase(sk.id);

  // Move the last skill into the hole and repoint its references.
  Id last = static_cast<Id>(m.skills.size() - 1);
  if (slot != last) {
    m.skills[slot] = std::move(m.skills[last]);
    Skill& moved = m.skills[slot];
    for (int k = 0; k < 4; ++k)
      for (std::size_t i = 0; i < m.list(last, k).size(); ++i)
        m.lists[k].at(m.list(last, k)[i].prop)[m.places_of(last, k)[i]].slot = slot;
    m.slot_of[moved.id] = slot;
    auto move_one = [&](auto& v) { v[slot] = v[last]; };
    move_one(m.act);
    move_one(m.weight);
    move_one(m.executable);
    move_one(m.false_conds);
    move_one(m.true_bits);
    move_one(m.state_of);
    move_one(m.stale);
    move_one(m.open_effects);
    move_one(m.executing);
    move_one(m.disabled);
  }
  for (int k = 0; k < 4; ++k) {
    m.entries[k].remove(slot);
    m.places[k].remove(slot);
  }
  auto pop = [](auto& v) { v.pop_back(); };
  m.skills.pop_back();
  pop(m.act);
  pop(m.inc);
  pop(m.weight);
  pop(m.executable);
  pop(m.false_conds);
  pop(m.true_bits);
  pop(m.state_of);
  pop(m.stale);
  pop(m.open_effects);
  pop(m.executing);
  pop(m.disabled);
  m.order_dirty = true;
  for (Observer* o : m.observers) o->on_amputated(*this, gone);
  for (Id p : named) m.release_prop(p);
  return Status::success();
}

Status Network::disable(std::string_view name) {
  Id slot = impl_->find_slot(name);
  if (slot == kNone) return Status::fail("no skill " + quoted(name));
  if (impl_->disabled[slot] == 1) return Status::success();  // nothing changes, nothing to log
  impl_->disabled[slot] = 1;
  for (Observer* o : impl_->observers) o->on_disabled(*this, name);
  return Status::success();
}

Status Network::enable(std::string_view name) {
  Id slot = impl_->find_slot(name);
  if (slot == kNone) return Status::fail("no skill " + quoted(name));
  if (impl_->disabled[slot] == 0) return Status::success();  // nothing changes, nothing to log
  impl_->disabled[slot] = 0;
  for (Observer* o : impl_->observers) o->on_enabled(*this, name);
  return Status::success();
}

Result<double> Network::complete(std::string_view name) {
  Impl& m = *impl_;
  Id slot = m.find_slot(name);
  if (slot == kNone) return Result<double>::fail("no skill " + quoted(name));
  if (!m.executing[slot])
    return Result<double>::fail("skill " + quoted(name) + " is not executing");
  const Skill& sk = m.skills[slot];
  int made = static_cast<int>(m.list(slot, kAdd).size() + m.list(slot, kDel).size());
  int truth = 0;
  for (int k = kAdd; k <= kDel; ++k)
    for (const Entry& e : m.list(slot, k)) truth += m.is_true(e) ? 1 : 0;
  double before = m.act[slot];
  double a = 0.0;
  // Appendix A: the more of its predictions came true, the less activation
  // the skill keeps; repeated invocations keep less still.
  if (made > 0 && sk.cur < sk.max_invocations) {
    double mx = sk.max_invocations, cur = sk.cur;
    double f = 1.0 - (mx / (mx - cur)) * (static_cast<double>(truth) / made);
    a = before * std::clamp(f, 0.0, 1.0);
  }
  m.act[slot] = a;
  m.executing[slot] = 0;
  for (Observer* o : m.observers)
    o->on_completed(*this, name, before, a, sk.cur, sk.max_invocations, truth, made);
  return Result<double>::success(a);
}

Status Network::add_follower(std::string_view from, std::string_view to, double weight) {
  Impl& m = *impl_;
  Id fs = m.find_slot(from), ts = m.find_slot(to);
  if (fs == kNone) return Status::fail("no skill " + quoted(from));
  if (ts == kNone) return Status::fail("no skill " + quoted(to));
  if (!std::isfinite(weight) || weight < 0 || weight > kMaxMagnitude)
    return Status::fail("a follower weight must be a number from 0 to 1e15, not " +
                        format_number(weight));
  Skill& x = m.skills[fs];
  std::uint64_t to_id = m.skills[ts].id;
  auto it = std::find_if(x.followers.begin(), x.followers.end(),
                         [&](const auto& f) { return f.first == to_id; });
  if (it != x.followers.end()) {
    it->second = weight;
  } else {
    x.followers.emplace_back(to_id, weight);
    m.skills[ts].leaders.push_back(x.id);
  }
  for (Observer* o : m.observers) o->on_follower(*this, from, to, weight);
  return Status::success();
}

Status Network::set_skill_weight(std::string_view name, double w) {
  Id slot = impl_->find_slot(name);
  if (slot == kNone) return Status::fail("no skill " + quoted(name));
  if (!std::isfinite(w) || w < 0 || w > kMaxMagnitude)
    return Status::fail("a weight must be a number from 0 to 1e15, not " + format_number(w));
  impl_->weight[slot] = w;
  for (Observer* o : impl_->observers) o->on_weight(*this, "skill", name, w);
  return Status::success();
}

}  // namespace asn::net
