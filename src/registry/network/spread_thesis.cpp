// The flows of one step as the 1991 registry computed them (algorithm.md
// B): every link between skills goes through a proposition, whatever value
// each entry gives it, and a skill may be linked to itself.
//
// The skills of a large network are cut into two lanes (one for a small
// network), which two threads can run at once. A lane walks its skills
// and sums what they send into its own arrays: one walk over a skill's
// conditions does its backward shares (summed per proposition, as every
// add entry on it gets the same share) and what it is owed by conflicters.
// Then the lanes' backward shares are added up, and each skill takes its
// state input (kept between steps, see weigh_skill_state) and its part of
// the shares of the propositions it adds. With
// Pass::report every flow is also reported, and handed on at the end in
// the order the 1991 log printed them (Impl::hand_on_flows); Pass::count
// walks as report does and only counts them.
#include <algorithm>

#include "impl.hpp"

namespace asn::net {

void Network::Impl::lay_lanes(unsigned K) {
  const Id n = static_cast<Id>(skills.size());
  const Id np = static_cast<Id>(props.size());
  lanes.resize(K);
  for (unsigned t = 0; t < K; ++t) {
    Lane& L = lanes[t];
    L.lo = static_cast<Id>(std::uint64_t{n} * t / K);
    L.hi = static_cast<Id>(std::uint64_t{n} * (t + 1) / K);
    L.plo = static_cast<Id>(std::uint64_t{np} * t / K);
    L.phi = static_cast<Id>(std::uint64_t{np} * (t + 1) / K);
    L.in.resize(n);
    L.back.resize(np);
    L.prop_stamp.resize(np, 0);
  }
}

void Network::Impl::spread_thesis(Pass pass, bool settles) {
  const Params& P = params;
  const bool report = pass == Pass::report, count = pass == Pass::count;
  const Id n = static_cast<Id>(skills.size());
  // The lanes depend on the network's size only, so every run of a network
  // adds the same numbers in the same order, on one thread or several,
  // observed or not: the results are the same to the last bit.
  const unsigned K = n < kParallelFrom ? 1 : kLanes;
  const unsigned T = report ? 1 : std::min(threads, K);
  lay_lanes(K);

  if (report) {
    // The state's flows (the lanes' walk gives them).
    std::uint64_t rank = 0;
    for (Id p : sensors) {
      const Prop& pr = props[p];
      const auto C = lists[kCond].at(p);
      for (const Ref& r : C)
        if (r.value == pr.sensor_value)
          emit(FlowKind::state, rank, 0, pr.name, r.slot, state_part(p) / r.n, pr.name,
               values[r.value]);
      ++rank;
    }
  }

  // Goals feed every skill with exactly the goal on its add list; achieved
  // goals take from every skill with exactly the goal on its delete list.
  const double* a = act.data();
  std::uint64_t rank = 0;
  for (const Goal& g : goals) {
    const Prop& pr = props[g.prop];
    ++rank;
    const PvCounts& c = pvs[g.pv];
    if (c.add > 0) {
      const double base = g.weight * P.gamma / c.add;
      for (const Ref& r : lists[kAdd].at(g.prop)) {
        if (r.value != g.value) continue;
        const double amt = base / r.n;
        inc[r.slot] += amt;
        if (report) emit(FlowKind::goal, rank, 0, pr.name, r.slot, amt, pr.name, values[g.value]);
        if (count) ++flows;
      }
      last_visits += lists[kAdd].size(g.prop);
    }
    if (c.del > 0 && pr.sensor_value == g.value) {
      const double base = g.weight * P.delta / c.del;
      for (const Ref& r : lists[kDel].at(g.prop)) {
        if (r.value != g.value) continue;
        const double amt = std::min(base / r.n, a[r.slot]);
        inc[r.slot] -= amt;
        if (report)
          emit(FlowKind::protected_goal, rank, 0, pr.name, r.slot, amt, pr.name, values[g.value]);
        if (count) ++flows;
      }
      last_visits += lists[kDel].size(g.prop);
    }
  }

  // The skills' flows, lane by lane: on this thread, or one thread a lane.
  if (state_weighed != state_version || state_phi != P.phi) {
    weigh_state();
    for (Id x = 0; x < n; ++x) weigh_skill_state(x);
    std::fill(stale.begin(), stale.end(), 0);
  } else {
    for (Id x : stale_slots) {
      weigh_skill_state(x);
      stale[x] = 0;
    }
  }
  stale_slots.clear();
  last_visits += state_visits;
  // A lane's skills are settled by the thread that gathered them: no other
  // thread reads their sums or writes their activations by then.
  auto finish = [this, settles](unsigned t) {
    gather_thesis(t);
    if (settles) settle_lane(t);
  };
  if (T == 1) {
    for (Lane& L : lanes) send_thesis(L, pass);
    for (unsigned t = 0; t < K; ++t) add_up_shares(t);
    for (unsigned t = 0; t < K; ++t) finish(t);
  } else {
    if (!crew || crew->size() != T) crew = std::make_unique<Crew>(T);
    crew->run([this, pass, &finish](unsigned t) {
      send_thesis(lanes[t], pass);
      crew->sync();
      add_up_shares(t);
      crew->sync();
      finish(t);
    });
  }
  for (const Lane& L : lanes) {
    last_visits += L.visits;
    flows += L.flows;
  }
  if (report) hand_on_flows();
}

// Input from the state: phi / #C(p) / #c_x per true condition. The
// per-proposition part, phi / #C(p) weighted, and each skill's sum of it
// are kept while nothing they depend on changes: a step works them out
// again for every skill after a change to phi, the sensors, their weights
// or the condition lists, and otherwise only for the skills whose
// conditions a sensor event made true or false.
double Network::Impl::state_part(Id p) const {
  return props[p].sensor_weight * params.phi / static_cast<double>(lists[kCond].size(p));
}

void Network::Impl::weigh_state() {
  std::uint64_t visits = 0;
  for (Id p : sensors) {
    const std::size_t nc = lists[kCond].size(p);
    visits += nc;
    if (nc > 0) state_in[p] = state_part(p);
  }
  state_visits = visits;
  state_weighed = state_version;
  state_phi = params.phi;
}

void Network::Impl::weigh_skill_state(Id x) {
  const auto cond = list(x, kCond);
  double state = 0.0;
  for (const Entry& e : cond)
    if (e.truth) state += state_in[e.prop];
  state_of[x] = state != 0.0 ? state / static_cast<double>(cond.size()) : 0.0;
}

void Network::Impl::send_thesis(Lane& L, Pass pass) {
  switch (pass) {
    case Pass::silent: return send_thesis<Pass::silent>(L);
    case Pass::count: return send_thesis<Pass::count>(L);
    case Pass::report: return send_thesis<Pass::report>(L);
  }
}

template <Pass Mode>
void Network::Impl::send_thesis(Lane& L) {
  constexpr bool Report = Mode == Pass::report, Count = Mode == Pass::count;
  const Params& P = params;
  const double* a = act.data();
  double* in = L.in.data();
  double* back = L.back.data();
  std::fill(L.in.begin(), L.in.end(), 0.0);
  std::fill(L.back.begin(), L.back.end(), 0.0);
  L.debts.size_for(skills.size());
  std::uint64_t visits = 0, counted = 0;

  const double fwd = P.phi / P.gamma;
  const double con = P.delta / P.gamma;
  for (Id x = L.lo; x < L.hi; ++x) {
    const Skill& sx = skills[x];
    const double ax = a[x] * weight[x];
    const bool sends = ax > 0.0;
    // A zero-activation x owes nothing, but the 1991 log still printed its
    // conflicter pairs, so they are walked when someone listens.
    const bool owes = sends || Report || Count;
    L.debts.start();

    const auto cond = list(x, kCond);
    for (const Entry& e : cond) {
      if (e.truth) {
        if constexpr (Count) ++counted;  // the state's flow to this entry
        if (!owes) continue;
        // Conflicters: what this true condition is owed by every skill that
        // deletes its proposition, summed per skill, clamped once below.
        const auto D = lists[kDel].at(e.prop);
        visits += D.size();
        if (D.empty()) continue;
        const double base = ax * con / static_cast<double>(D.size());
        for (const Ref& r : D)
          if (r.slot != x) L.debts.add(r.slot, e.prop, base / r.n);
      } else if (sends) {
        // Backward: the same share to every add entry on the proposition,
        // divided by its own skill's #a when handed out.
        const auto A = lists[kAdd].at(e.prop);
        visits += A.size();
        if (A.empty()) continue;
        const double base = ax / static_cast<double>(A.size());
        back[e.prop] += base;
        if constexpr (Count) counted += A.size();
        if constexpr (Report)
          for (const Ref& r : A)
            emit(FlowKind::backward, sx.id, &e - cond.data(), sx.name, r.slot, base / r.n,
                 props[e.prop].name, values[value_of(e)]);
      }
    }

    if (sends && executable[x]) {
      // Forward: to every condition entry on the proposition of a false add
      // entry (few skills are executable, so sent one by one).
      const auto add = list(x, kAdd);
      for (const Entry& e : add) {
        if (e.truth) continue;
        const auto C = lists[kCond].at(e.prop);
        visits += C.size();
        if (C.empty()) continue;
        const double base = ax * fwd / static_cast<double>(C.size());
        if constexpr (Count) counted += C.size();
        for (const Ref& r : C) {
          const double amt = base / r.n;
          in[r.slot] += amt;
          if constexpr (Report)
            emit(FlowKind::forward, sx.id, &e - add.data(), sx.name, r.slot, amt,
                 props[e.prop].name, values[value_of(e)]);
        }
      }
    }
    if (sends && executing[x] && !sx.followers.empty()) {
      const double base = ax * fwd / static_cast<double>(sx.followers.size());
      for (std::size_t link = 0; link < sx.followers.size(); ++link) {
        const auto& [to, w] = sx.followers[link];
        const Id y = slot_of.at(to);
        const double amt = base * w;
        in[y] += amt;
        if constexpr (Report) emit(FlowKind::follower, sx.id, link, sx.name, y, amt, {}, {});
      }
      visits += sx.followers.size();
      if constexpr (Count) counted += sx.followers.size();
    }

    std::uint64_t del_bits = 0;
    const auto debts = L.debts.fold();
    if (!debts.empty())
      for (const Entry& e : list(x, kDel)) del_bits |= prop_bit(e.prop);
    std::uint32_t st = 0;  // stamps x's deleted propositions, once needed
    for (const auto& [y, via, owed] : debts) {
      // Maes' exception: a weaker x does not take from a y whose true
      // condition sits on a proposition x itself deletes (the bits rule
      // most y out without reading y's conditions). & rather than &&: the
      // comparison alone is a coin toss, the two together are rarely true.
      if ((a[x] < a[y]) & ((true_bits[y] & del_bits) != 0)) {
        if (st == 0) {
          st = L.next_stamp();
          for (const Entry& e : list(x, kDel)) L.prop_stamp[e.prop] = st;
        }
        const auto cy = list(y, kCond);
        if (std::any_of(cy.begin(), cy.end(),
                        [&](const Entry& e) { return L.prop_stamp[e.prop] == st && e.truth; }))
          continue;
      }
      const double amt = std::min(owed, a[y]);
      in[y] -= amt;
      if constexpr (Count) ++counted;
      if constexpr (Report)
        emit(FlowKind::conflicter, sx.id, 0, sx.name, y, amt, props[via].name, {});
    }
  }
  L.visits = visits;
  L.flows = counted;
}

// Every lane's backward shares into lane 0's, for lane t's propositions.
void Network::Impl::add_up_shares(unsigned t) {
  double* back = lanes[0].back.data();
  for (unsigned u = 1; u < lanes.size(); ++u)
    for (Id p = lanes[t].plo; p < lanes[t].phi; ++p) back[p] += lanes[u].back[p];
}

// Lane t's skills take their state input, what every lane sent them, and
// their part of the backward share of each proposition they add (lane 0
// holds the sums).
void Network::Impl::gather_thesis(unsigned t) {
  const Lane& L = lanes[t];
  const double* back = lanes[0].back.data();
  // Every lane's flows to x, added in lane order (kLanes at most).
  const double* in[kLanes];
  const std::size_t K = lanes.size();
  for (std::size_t u = 0; u < K; ++u) in[u] = lanes[u].in.data();
  for (Id x = L.lo; x < L.hi; ++x) {
    double got = state_of[x];
    for (std::size_t u = 0; u < K; ++u) got += in[u][x];
    const auto add = list(x, kAdd);
    double share = 0.0;
    for (const Entry& e : add) share += back[e.prop];
    if (share != 0.0) got += share / static_cast<double>(add.size());
    inc[x] += got;
  }
}

}  // namespace asn::net
