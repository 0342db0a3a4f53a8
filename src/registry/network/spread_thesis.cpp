// The flows of one step as the 1991 registry computed them (algorithm.md
// B): every link between skills goes through a proposition, whatever value
// each entry gives it, and a skill may be linked to itself.
//
// One walk over each skill's conditions does its state input, its backward
// shares and what it is owed by conflicters; backward and forward shares
// are summed per proposition and handed out at the end. With Report (an
// observer listens) every flow is also reported one by one, in the order
// the 1991 log printed them: state, goals, then skill by skill.
#include <algorithm>

#include "impl.hpp"

namespace asn::net {

void Network::Impl::spread_thesis(bool report) {
  if (report) spread_thesis_as<true>();
  else spread_thesis_as<false>();
}

template <bool Report>
void Network::Impl::spread_thesis_as() {
  const Params& P = params;
  const double* a = act.data();
  double* in = inc.data();
  const Id n = static_cast<Id>(skills.size());
  std::uint64_t visits = 0;

  // Input from the state: phi / #C(p) / #c_x per true condition, given in
  // the walk below; the per-proposition part is worked out here.
  for (Id p : sensors) {
    const Prop& pr = props[p];
    const auto C = lists[kCond].at(p);
    visits += C.size();
    if (C.empty()) continue;
    state_in[p] = pr.sensor_weight * P.phi / static_cast<double>(C.size());
    if constexpr (Report)
      for (const Ref& r : C)
        if (r.value == pr.sensor_value)
          emit(FlowKind::state, pr.name, r.slot, state_in[p] / r.n, pr.name, values[r.value]);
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
        if constexpr (Report) emit(FlowKind::goal, pr.name, r.slot, amt, pr.name, values[g.value]);
      }
      visits += lists[kAdd].size(g.prop);
    }
    if (c.del > 0 && pr.sensor_value == g.value) {
      const double base = g.weight * P.delta / c.del;
      for (const Ref& r : lists[kDel].at(g.prop)) {
        if (r.value != g.value) continue;
        const double amt = std::min(base / r.n, a[r.slot]);
        in[r.slot] -= amt;
        if constexpr (Report)
          emit(FlowKind::protected_goal, pr.name, r.slot, amt, pr.name, values[g.value]);
      }
      visits += lists[kDel].size(g.prop);
    }
  }

  const double fwd = P.phi / P.gamma;
  const double con = P.delta / P.gamma;
  for (Id x = 0; x < n; ++x) {
    const Skill& sx = skills[x];
    const double ax = a[x] * weight[x];
    const bool sends = ax > 0.0;
    // A zero-activation x owes nothing, but the 1991 log still printed its
    // conflicter pairs, so they are walked when someone listens.
    const bool owes = sends || Report;
    const std::uint32_t st = owes ? next_stamp() : 0;
    touched.clear();

    const auto cond = list(x, kCond);
    double state = 0.0;
    for (const Entry& e : cond) {
      if (e.truth) {
        state += state_in[e.prop];
        if (!owes) continue;
        // Conflicters: what this true condition is owed by every skill that
        // deletes its proposition, summed per skill, clamped once below.
        const auto D = lists[kDel].at(e.prop);
        visits += D.size();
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
      } else if (sends) {
        // Backward: the same share to every add entry on the proposition,
        // divided by its own skill's #a when handed out.
        const auto A = lists[kAdd].at(e.prop);
        visits += A.size();
        if (A.empty()) continue;
        const double base = ax / static_cast<double>(A.size());
        share_back[e.prop] += base;
        if constexpr (Report)
          for (const Ref& r : A)
            emit(FlowKind::backward, sx.name, r.slot, base / r.n, props[e.prop].name,
                 values[e.value]);
      }
    }
    if (state != 0.0) in[x] += state / static_cast<double>(cond.size());

    if (sends && executable[x]) {
      // Forward: the same share to every condition entry on the proposition
      // of a false add entry, divided by its own skill's #c when handed out.
      for (const Entry& e : list(x, kAdd)) {
        if (e.truth) continue;
        const auto C = lists[kCond].at(e.prop);
        visits += C.size();
        if (C.empty()) continue;
        const double base = ax * fwd / static_cast<double>(C.size());
        share_fwd[e.prop] += base;
        if constexpr (Report)
          for (const Ref& r : C)
            emit(FlowKind::forward, sx.name, r.slot, base / r.n, props[e.prop].name,
                 values[e.value]);
      }
    }
    if (sends && executing[x] && !sx.followers.empty()) {
      const double base = ax * fwd / static_cast<double>(sx.followers.size());
      for (const auto& [to, w] : sx.followers) {
        const Id y = slot_of.at(to);
        const double amt = base * w;
        in[y] += amt;
        if constexpr (Report) emit(FlowKind::follower, sx.name, y, amt, {}, {});
      }
      visits += sx.followers.size();
    }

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
                        [&](const Entry& e) { return prop_stamp[e.prop] == st && e.truth; }))
          continue;
      }
      const double amt = std::min(owed[y].amount, a[y]);
      in[y] -= amt;
      if constexpr (Report) emit(FlowKind::conflicter, sx.name, y, amt, props[owed[y].via].name, {});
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
  last_visits += visits;
}

}  // namespace asn::net
