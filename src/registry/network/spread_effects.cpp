// The flows of one step with add and delete entries read as effects
// "p := v" (algorithm.md C). Links match exact pvs; a skill never sends to
// itself; disabled skills neither send nor receive.
#include <algorithm>

#include "impl.hpp"

namespace asn::net {

void Network::Impl::spread_effects(bool report) {
  const Params& P = params;
  const double* a = act.data();
  double* in = inc.data();
  const std::uint8_t* off = disabled.data();
  const Id n = static_cast<Id>(skills.size());
  // One thread: lane 0's scratch, with a second per-slot stamp.
  lay_lanes(1);
  Lane& L = lanes[0];
  L.slot_stamp.resize(n, 0);
  L.debts.size_for(n);
  std::uint32_t* stamp2 = L.slot_stamp.data();
  // Skills with an effect that undoes (p, v): any other value of p.
  auto undoers = [&](Id prop, Id pv) {
    return props[prop].effect_skills - (pv == kNone ? 0u : pvs[pv].single);
  };

  // State: phi / M(j) / #c_x per true condition j.
  std::uint64_t rank = 0;
  for (Id p : sensors) {
    const Prop& pr = props[p];
    ++rank;
    if (pr.sensor_pv == kNone || pvs[pr.sensor_pv].cond == 0) continue;
    const double base = pr.sensor_weight * P.phi / pvs[pr.sensor_pv].cond;
    for (const Ref& r : lists[kCond].at(p)) {
      if (r.value != pr.sensor_value || off[r.slot]) continue;
      const double amt = base / r.n;
      in[r.slot] += amt;
      if (report) emit(FlowKind::state, rank, 0, pr.name, r.slot, amt, pr.name, values[r.value]);
    }
    last_visits += lists[kCond].at(p).size();
  }

  // Goals not yet achieved feed their achievers; achieved ones take from
  // every skill with an effect that would undo them (once per skill).
  rank = 0;
  for (const Goal& g : goals) {
    const Prop& pr = props[g.prop];
    const auto E = lists[kEff].at(g.prop);
    ++rank;
    if (pr.sensor_value != g.value) {
      if (pvs[g.pv].effect == 0) continue;
      const double base = g.weight * P.gamma / pvs[g.pv].effect;
      for (const Ref& r : E) {
        if (r.value != g.value || off[r.slot]) continue;
        const double amt = base / r.n;
        in[r.slot] += amt;
        if (report) emit(FlowKind::goal, rank, 0, pr.name, r.slot, amt, pr.name, values[g.value]);
      }
    } else {
      const std::uint32_t u = undoers(g.prop, g.pv);
      if (u == 0) continue;
      const double base = g.weight * P.delta / u;
      const std::uint32_t st = L.next_stamp();
      for (const Ref& r : E) {
        if (r.value == g.value || off[r.slot] || stamp2[r.slot] == st) continue;
        stamp2[r.slot] = st;
        const double amt = base / r.n;
        in[r.slot] -= amt;
        if (report)
          emit(FlowKind::protected_goal, rank, 0, pr.name, r.slot, amt, pr.name, values[g.value]);
      }
    }
    last_visits += E.size();
  }

  const double fwd = P.phi / P.gamma;
  const double con = P.delta / P.gamma;
  for (Id x = 0; x < n; ++x) {
    if (off[x]) continue;
    const Skill& sx = skills[x];
    const double ax = a[x] * weight[x];
    if (ax > 0.0) {
      if (!executable[x]) {
        // Backward: to every other skill with the false condition as an effect.
        const auto cond = list(x, kCond);
        for (const Entry& e : cond) {
          if (is_true(e) || pvs[e.pv].effect == 0) continue;
          const auto E = lists[kEff].at(e.prop);
          const double base = ax / pvs[e.pv].effect;
          const Id v = value_of(e);
          for (const Ref& r : E) {
            if (r.value != v || r.slot == x || off[r.slot]) continue;
            const double amt = base / r.n;
            in[r.slot] += amt;
            if (report)
              emit(FlowKind::backward, sx.id, &e - cond.data(), sx.name, r.slot, amt,
                   props[e.prop].name, values[v]);
          }
          last_visits += E.size();
        }
      } else {
        // Forward: to every other skill with the not-yet-true effect as a condition.
        const auto eff = list(x, kEff);
        for (const Entry& e : eff) {
          if (is_true(e) || pvs[e.pv].cond == 0) continue;
          const auto C = lists[kCond].at(e.prop);
          const double base = ax * fwd / pvs[e.pv].cond;
          const Id v = value_of(e);
          for (const Ref& r : C) {
            if (r.value != v || r.slot == x || off[r.slot]) continue;
            const double amt = base / r.n;
            in[r.slot] += amt;
            if (report)
              emit(FlowKind::forward, sx.id, &e - eff.data(), sx.name, r.slot, amt,
                   props[e.prop].name, values[v]);
          }
          last_visits += C.size();
        }
      }
      if (executing[x] && !sx.followers.empty()) {
        const double base = ax * fwd / static_cast<double>(sx.followers.size());
        for (std::size_t link = 0; link < sx.followers.size(); ++link) {
          const auto& [to, w] = sx.followers[link];
          const Id y = slot_of.at(to);
          if (off[y]) continue;
          const double amt = base * w;
          in[y] += amt;
          if (report) emit(FlowKind::follower, sx.id, link, sx.name, y, amt, {}, {});
        }
        last_visits += sx.followers.size();
      }
    }
    if (!(ax > 0.0)) continue;  // owes nothing

    // Conflicters: each true condition j of x is owed by every other skill
    // with an effect undoing j (once per j and skill); clamped per pair.
    L.debts.start();
    for (const Entry& e : list(x, kCond)) {
      if (!is_true(e)) continue;
      const std::uint32_t u = undoers(e.prop, e.pv);
      if (u == 0) continue;
      const auto E = lists[kEff].at(e.prop);
      const double base = ax * con / u;
      const std::uint32_t st2 = L.next_stamp();
      const Id v = value_of(e);
      for (const Ref& r : E) {
        const Id y = r.slot;
        if (r.value == v || y == x || off[y] || stamp2[y] == st2) continue;
        stamp2[y] = st2;
        L.debts.add(y, e.prop, base / r.n);
      }
      last_visits += E.size();
    }
    std::uint64_t eff_bits = 0;
    const auto debts = L.debts.fold();
    if (!debts.empty())
      for (const Entry& f : list(x, kEff)) eff_bits |= prop_bit(f.prop);
    for (const auto& [y, via, owed] : debts) {
      // Maes' exception: a weaker x does not take from a y with a true
      // condition that one of x's effects would undo (the bits rule most y
      // out without reading y's conditions).
      if (a[x] < a[y] && (true_bits[y] & eff_bits) != 0) {
        const auto cy = list(y, kCond);
        const auto ex = list(x, kEff);
        bool guarded = std::any_of(cy.begin(), cy.end(), [&](const Entry& c) {
          return is_true(c) && std::any_of(ex.begin(), ex.end(), [&](const Entry& f) {
                   return f.prop == c.prop && f.pv != c.pv;
                 });
        });
        if (guarded) continue;
      }
      const double amt = std::min(owed, a[y]);
      in[y] -= amt;
      if (report) emit(FlowKind::conflicter, sx.id, 0, sx.name, y, amt, props[via].name, {});
    }
  }
  if (report) hand_on_flows();
}

}  // namespace asn::net
