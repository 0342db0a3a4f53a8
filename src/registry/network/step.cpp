// One time step (algorithm.md A): flows, clamp, decay, selection,
// threshold. The flows themselves are in spread_thesis.cpp and
// spread_effects.cpp.
#include <algorithm>

#include "impl.hpp"

namespace asn::net {

void Network::Impl::emit(FlowKind kind, std::uint64_t from_rank, std::size_t group,
                         std::string_view from, Id to_slot, double amount,
                         std::string_view via_name, std::string_view value) {
  ++flows;
  const Skill& to = skills[to_slot];
  held.push_back({kind, from_rank, static_cast<std::uint32_t>(group), to.id,
                  Flow{kind, from, to.name, amount, via_name, value}});
}

void Network::Impl::hand_on_flows() {
  auto before = [](const HeldFlow& a, const HeldFlow& b) {
    if (a.kind != b.kind) return a.kind < b.kind;
    if (a.from != b.from) return a.from < b.from;
    if (a.group != b.group) return a.group < b.group;
    return a.to < b.to;
  };
  if (!std::is_sorted(held.begin(), held.end(), before))
    std::stable_sort(held.begin(), held.end(), before);
  for (const HeldFlow& h : held)
    for (Observer* o : observers) o->on_flow(*self, h.flow);
  held.clear();
  // A very large step's flows are not kept for the small ones after it.
  if (held.capacity() > (1u << 16)) held.shrink_to_fit();
}

// Executable now: every condition true and, under effects, something to
// change (a skill that can change nothing is not executable). The counts
// are kept by the sensor events (Impl::sense).
// (queries.cpp's info() asks the same of one skill.)
void Network::Impl::mark_executable() {
  // Written without && so the loop has no branch to mispredict, and on
  // local pointers: a byte store may alias anything, so the vectors would
  // be read again at every skill.
  const std::uint8_t thesis = params.semantics == Semantics::thesis;
  const std::uint32_t* fc = false_conds.data();
  const std::uint32_t* oe = open_effects.data();
  std::uint8_t* ex = executable.data();
  const std::size_t n = skills.size();
  for (std::size_t x = 0; x < n; ++x) ex[x] = (fc[x] == 0) & (thesis | (oe[x] > 0));
}

// a(t) = max(0, a(t-1) + flows), the "before decay" values, for skills
// [lo, hi); returns their sum. A function of its own, on local pointers, so
// the running sum stays in a register (inside step() it was kept on the
// stack). The thesis step settles lane by lane, each lane on its thread,
// and adds the lanes' sums in lane order (settled), however it ran.
double Network::Impl::settle(Id lo, Id hi) {
  double* a = act.data();
  const double* in = inc.data();
  double sum = 0.0;
  for (Id x = lo; x < hi; ++x) {
    double v = a[x] + in[x];
    v = v > 0.0 ? v : 0.0;
    a[x] = v;
    sum += v;
  }
  return sum;
}

void Network::Impl::settle_lane(unsigned t) {
  Lane& L = lanes[t];
  L.settled = settle(L.lo, L.hi);
}

double Network::Impl::settled() const {
  double sum = 0.0;
  for (const Lane& L : lanes) sum += L.settled;
  return sum;
}

void Network::Impl::clear_flows() {
  std::fill(inc.begin(), inc.end(), 0.0);
  last_visits = 0;
  flows = 0;
}

StepResult Network::step() {
  Impl& m = *impl_;
  const bool report = !m.observers.empty();
  // Whether anyone wants flows, and the most flows any of them lists (0:
  // one of them lists every flow).
  bool flows = false, all = false;
  std::uint64_t limit = 0;
  for (const Observer* o : m.observers) {
    if (!o->wants_flows()) continue;
    flows = true;
    all = all || o->flow_limit() == 0;
    limit = std::max(limit, o->flow_limit());
  }
  if (all) limit = 0;
  const std::uint64_t number = m.step_no + 1;
  for (Observer* o : m.observers) o->on_step_begin(*this, number);

  const std::size_t n = m.skills.size();
  m.clear_flows();
  m.reset_stamps_if_needed();
  m.mark_executable();
  double sum = 0.0;
  if (m.params.semantics == Semantics::effects) {
    m.spread_effects(flows);
    sum = m.settle(0, static_cast<Id>(n));
  } else if (flows && limit != 0) {
    // Every observer lists at most `limit` flows: count them first, on
    // every thread; only if some observer will list them, step again
    // reporting each (both give the same numbers to the bit).
    m.spread_thesis(Pass::count, false);
    if (m.flows <= limit) {
      m.clear_flows();
      m.spread_thesis(Pass::report, true);
    } else {
      for (unsigned t = 0; t < m.lanes.size(); ++t) m.settle_lane(t);
    }
    sum = m.settled();
  } else {
    m.spread_thesis(flows ? Pass::report : Pass::silent, true);
    sum = m.settled();
  }
  m.total_visits += m.last_visits;

  std::vector<SkillLevel> before;
  if (report) {
    before.reserve(n);
    for (Id x : m.slots_in_order()) before.push_back({m.skills[x].name, m.act[x]});
  }

  // Decay keeps the total at n * pi once it exceeds it. Selection: the most
  // active eligible skill at or above the threshold; ties go to the
  // earliest registered. One pass does both.
  const double target = static_cast<double>(n) * m.params.pi;
  const bool decayed = sum > target;
  const double f = decayed ? target / sum : 1.0;
  Id best = kNone;
  for (Id x = 0; x < n; ++x) {
    if (decayed) m.act[x] *= f;
    if (!m.executable[x] || m.executing[x] || m.disabled[x] || m.act[x] < m.threshold) continue;
    if (best == kNone || m.act[x] > m.act[best] ||
        (m.act[x] == m.act[best] && m.skills[x].id < m.skills[best].id))
      best = x;
  }
  StepResult r;
  r.step = number;
  r.decayed = decayed;
  if (best != kNone) {
    Skill& s = m.skills[best];
    s.cur = (m.last_selected == s.id) ? m.run_length : 0;
    m.run_length = (m.last_selected == s.id) ? m.run_length + 1 : 1;
    m.last_selected = s.id;
    m.executing[best] = 1;
    m.threshold = m.params.theta;
    r.selected = s.name;
  } else {
    m.threshold *= m.params.theta_decay;
  }
  r.threshold = m.threshold;
  m.step_no = number;

  if (report) {
    std::vector<SkillLevel> after;
    if (decayed) {
      after.reserve(n);
      for (Id x : m.slots_in_order()) after.push_back({m.skills[x].name, m.act[x]});
    }
    StepReport rep{number, before, after, decayed, r.selected, m.threshold, best != kNone, m.flows};
    for (Observer* o : m.observers) o->on_step_end(*this, rep);
  }
  return r;
}

}  // namespace asn::net
