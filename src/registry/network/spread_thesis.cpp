// The flows of one step as the 1991 registry computed them (algorithm.md
// B): every link between skills goes through a proposition, whatever value
// each entry gives it, and a skill may be linked to itself.
#include <algorithm>

#include "impl.hpp"

namespace asn::net {

void Network::Impl::spread_thesis(bool report) {
  const Params& P = params;
  const double* a = act.data();
  double* in = inc.data();
  const Id n = static_cast<Id>(skills.size());

  // Input from the state: phi / #C(p) / #c_x per true condition.
  for (Id p : sensors) {
    const Prop& pr = props[p];
    const auto C = lists[kCond].at(p);
    if (C.empty()) continue;
    const double base = pr.sensor_weight * P.phi / static_cast<double>(C.size());
    for (const Ref& r : C) {
      if (r.value != pr.sensor_value) continue;
      const double amt = base / r.n;
      in[r.slot] += amt;
      if (report) emit(FlowKind::state, pr.name, r.slot, amt, pr.name, values[r.value]);
    }
    last_visits += C.size();
  }

  // Goals feed every skill with exactly the goal on its add list; achieved
  // goals take from every skill with exactly the goal on its delete list.
  for (const Goal& g : goals) {
    const Prop& pr = props[g.prop];
    const PvCounts& c = pvs[g.pv];
    if (c.add > 0) {
      const double base = g.weight * P.gamma / c.add;
      for (const Ref& r : lists[kAdd].at(g.prop)) {
        if (r.value != g.value) continue;
        const double amt = base / r.n;
        in[r.slot] += amt;
        if (report) emit(FlowKind::goal, pr.name, r.slot, amt, pr.name, values[g.value]);
      }
      last_visits += lists[kAdd].at(g.prop).size();
    }
    if (c.del > 0 && pr.sensor_value == g.value) {
      const double base = g.weight * P.delta / c.del;
      for (const Ref& r : lists[kDel].at(g.prop)) {
        if (r.value != g.value) continue;
        const double amt = std::min(base / r.n, a[r.slot]);
        in[r.slot] -= amt;
        if (report) emit(FlowKind::protected_goal, pr.name, r.slot, amt, pr.name, values[g.value]);
      }
      last_visits += lists[kDel].at(g.prop).size();
    }
  }

  const double fwd = P.phi / P.gamma;
  const double con = P.delta / P.gamma;
  for (Id x = 0; x < n; ++x) {
    const Skill& sx = skills[x];
    const double ax = a[x] * weight[x];
    if (ax > 0.0) {
      // Backward and forward: every entry on the proposition's list gets the
      // same share, divided by its own skill's #a / #c. The shares are summed
      // per proposition here and handed out in one pass after this loop.
      if (!executable[x]) {
        // Backward: to every add entry on the proposition of a false condition.
        for (const Entry& e : list(x, kCond)) {
          if (is_true(e)) continue;
          const auto A = lists[kAdd].at(e.prop);
          if (A.empty()) continue;
          const double base = ax / static_cast<double>(A.size());
          share_back[e.prop] += base;
          if (report)
            for (const Ref& r : A)
              emit(FlowKind::backward, sx.name, r.slot, base / r.n, props[e.prop].name,
                   values[e.value]);
          last_visits += A.size();
        }
      } else {
        // Forward: to every condition entry on the proposition of a false add entry.
        for (const Entry& e : list(x, kAdd)) {
          if (is_true(e)) continue;
          const auto C = lists[kCond].at(e.prop);
          if (C.empty()) continue;
          const double base = ax * fwd / static_cast<double>(C.size());
          share_fwd[e.prop] += base;
          if (report)
            for (const Ref& r : C)
              emit(FlowKind::forward, sx.name, r.slot, base / r.n, props[e.prop].name,
                   values[e.value]);
          last_visits += C.size();
        }
      }
      if (executing[x] && !sx.followers.empty()) {
        const double base = ax * fwd / static_cast<double>(sx.followers.size());
        for (const auto& [to, w] : sx.followers) {
          const Id y = slot_of.at(to);
          const double amt = base * w;
          in[y] += amt;
          if (report) emit(FlowKind::follower, sx.name, y, amt, {}, {});
        }
        last_visits += sx.followers.size();
      }
    }

    // Conflicters: what x's true conditions owe each skill that deletes
    // their propositions, summed per pair, then clamped once per pair.
    // (A zero-activation x owes nothing, but the 1991 log still printed
    // the pair, so it is walked when someone listens.)
    if (!(ax > 0.0) && !report) continue;
    const std::uint32_t st = next_stamp();
    touched.clear();
    for (const Entry& e : list(x, kCond)) {
      if (!is_true(e)) continue;
      const auto D = lists[kDel].at(e.prop);
      if (D.empty()) continue;
      const double base = ax * con / static_cast<double>(D.size());
      for (const Ref& r : D) {
        if (r.slot == x) continue;
        Owed& o = owed[r.slot];
        if (o.stamp != st) {
          o = Owed{st, e.prop, 0.0};
          touched.push_back(r.slot);
        }
        o.amount += base / r.n;
      }
      last_visits += D.size();
    }
    if (touched.empty()) continue;
    bool marked = false;
    for (Id y : touched) {
      // Maes' exception: a weaker x does not take from a y whose true
      // condition sits on a proposition x itself deletes.
      if (a[x] < a[y]) {
        if (!marked) {
          for (const Entry& e : list(x, kDel)) prop_stamp[e.prop] = st;
          marked = true;
        }
        const auto cy = list(y, kCond);
        if (std::any_of(cy.begin(), cy.end(),
                        [&](const Entry& e) { return prop_stamp[e.prop] == st && is_true(e); }))
          continue;
      }
      const double amt = std::min(owed[y].amount, a[y]);
      in[y] -= amt;
      if (report) emit(FlowKind::conflicter, sx.name, y, amt, props[owed[y].via].name, {});
    }
  }

  // Hand out the backward and forward shares summed above.
  const Id props_n = static_cast<Id>(props.size());
  for (Id p = 0; p < props_n; ++p) {
    if (share_back[p] != 0.0) {
      for (const Ref& r : lists[kAdd].at(p)) in[r.slot] += share_back[p] / r.n;
      share_back[p] = 0.0;
    }
    if (share_fwd[p] != 0.0) {
      for (const Ref& r : lists[kCond].at(p)) in[r.slot] += share_fwd[p] / r.n;
      share_fwd[p] = 0.0;
    }
  }
}

}  // namespace asn::net
