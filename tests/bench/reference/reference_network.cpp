#include "reference_network.hpp"

#include <algorithm>

namespace asn::bench {

using asn::net::PvList;
using asn::net::PvPair;

namespace {
enum { kC = 0, kA = 1, kD = 2 };

PvList unique(const PvList& in) {
  PvList out;
  for (const auto& pv : in)
    if (std::find(out.begin(), out.end(), pv) == out.end()) out.push_back(pv);
  return out;
}
}  // namespace

void ReferenceNetwork::register_sensor(const std::string& p, const std::string& v) {
  measured_[p] = v;
}

void ReferenceNetwork::register_goal(const std::string& p, const std::string& v) {
  PvPair g{p, v};
  if (std::find(goals_.begin(), goals_.end(), g) == goals_.end()) goals_.push_back(g);
}

void ReferenceNetwork::register_skill(const asn::net::SkillSpec& spec) {
  Skill s;
  s.name = spec.name;
  s.c = unique(spec.condition);
  s.a = unique(spec.add);
  s.d = unique(spec.del);
  if (spec.max_invocations) s.max_invocations = *spec.max_invocations;
  skills_.push_back(std::move(s));
}

bool ReferenceNetwork::is_true(const PvPair& pv) const {
  auto it = measured_.find(pv.proposition);
  return it != measured_.end() && it->second == pv.value;
}

const PvList& ReferenceNetwork::list(const Skill& s, int which) const {
  return which == kC ? s.c : which == kA ? s.a : s.d;
}

std::size_t ReferenceNetwork::count_on(int which, const std::string& p) const {
  std::size_t k = 0;
  for (const auto& s : skills_)
    for (const auto& e : list(s, which)) k += e.proposition == p;
  return k;
}

std::size_t ReferenceNetwork::count_exact(int which, const PvPair& pv) const {
  std::size_t k = 0;
  for (const auto& s : skills_) {
    const auto& l = list(s, which);
    k += std::find(l.begin(), l.end(), pv) != l.end();
  }
  return k;
}

std::string ReferenceNetwork::step() {
  const std::size_t n = skills_.size();
  std::vector<double> a(n), in(n, 0.0);
  for (std::size_t x = 0; x < n; ++x) a[x] = skills_[x].activation;

  // 1. Input from the state, the goals and the protected goals.
  for (std::size_t x = 0; x < n; ++x)
    for (const auto& j : skills_[x].c)
      if (is_true(j))
        in[x] += phi_ / static_cast<double>(count_on(kC, j.proposition)) /
                 static_cast<double>(skills_[x].c.size());
  for (const auto& g : goals_) {
    for (std::size_t x = 0; x < n; ++x) {
      const auto& ax = skills_[x].a;
      if (std::find(ax.begin(), ax.end(), g) != ax.end())
        in[x] += gamma_ / static_cast<double>(count_exact(kA, g)) / static_cast<double>(ax.size());
    }
    if (!is_true(g)) continue;
    for (std::size_t x = 0; x < n; ++x) {
      const auto& dx = skills_[x].d;
      if (std::find(dx.begin(), dx.end(), g) != dx.end())
        in[x] -= std::min(delta_ / static_cast<double>(count_exact(kD, g)) /
                              static_cast<double>(dx.size()),
                          a[x]);
    }
  }

  // 2. Executable = every condition true.
  for (auto& s : skills_)
    s.executable = std::all_of(s.c.begin(), s.c.end(), [&](const PvPair& j) { return is_true(j); });

  // 3. Backward, forward, conflicters (no follower links here).
  for (std::size_t x = 0; x < n; ++x) {
    const Skill& sx = skills_[x];
    if (!sx.executable) {
      for (const auto& j : sx.c) {
        if (is_true(j)) continue;
        const double nA = static_cast<double>(count_on(kA, j.proposition));
        for (std::size_t y = 0; y < n; ++y)
          for (const auto& e : skills_[y].a)
            if (e.proposition == j.proposition)
              in[y] += a[x] / nA / static_cast<double>(skills_[y].a.size());
      }
    } else {
      for (const auto& j : sx.a) {
        if (is_true(j)) continue;
        const double nC = static_cast<double>(count_on(kC, j.proposition));
        for (std::size_t y = 0; y < n; ++y)
          for (const auto& e : skills_[y].c)
            if (e.proposition == j.proposition)
              in[y] += a[x] * phi_ / gamma_ / nC / static_cast<double>(skills_[y].c.size());
      }
    }
    std::vector<const PvPair*> true_c;
    for (const auto& j : sx.c)
      if (is_true(j)) true_c.push_back(&j);
    for (std::size_t y = 0; y < n; ++y) {
      if (y == x) continue;
      const Skill& sy = skills_[y];
      double owed = 0.0;
      bool linked = false;
      for (const PvPair* jp : true_c) {
        const PvPair& j = *jp;
        for (const auto& e : sy.d) {
          if (e.proposition != j.proposition) continue;
          linked = true;
          owed += a[x] * delta_ / gamma_ / static_cast<double>(count_on(kD, j.proposition)) /
                  static_cast<double>(sy.d.size());
        }
      }
      if (!linked) continue;
      // Maes' exception: a weaker x spares a y whose true condition is on
      // a proposition x deletes.
      bool spared = false;
      if (a[x] < a[y])
        for (const auto& e : sy.c)
          for (const auto& k : sx.d)
            if (e.proposition == k.proposition && is_true(e)) spared = true;
      if (!spared) in[y] -= std::min(owed, a[y]);
    }
  }

  // 4. Clamp at 0; 5. decay to n * pi.
  double sum = 0.0;
  for (std::size_t x = 0; x < n; ++x) {
    skills_[x].activation = std::max(0.0, a[x] + in[x]);
    sum += skills_[x].activation;
  }
  const double target = static_cast<double>(n) * pi_;
  if (sum > target)
    for (auto& s : skills_) s.activation *= target / sum;

  // 6. Selection: the highest eligible at or above the threshold; ties to
  // the earliest registered (the lowest index here).
  Skill* best = nullptr;
  for (auto& s : skills_)
    if (s.executable && !s.executing && s.activation >= threshold_ &&
        (!best || s.activation > best->activation))
      best = &s;
  if (!best) {
    threshold_ *= theta_decay_;
    return {};
  }
  best->cur = last_selected_ == best->name ? run_length_ : 0;
  run_length_ = last_selected_ == best->name ? run_length_ + 1 : 1;
  last_selected_ = best->name;
  best->executing = true;
  threshold_ = theta_;
  return best->name;
}

void ReferenceNetwork::complete(const std::string& name) {
  for (auto& s : skills_) {
    if (s.name != name) continue;
    s.executing = false;
    const double made = static_cast<double>(s.a.size() + s.d.size());
    double hits = 0;
    for (const auto& e : s.a) hits += is_true(e);
    for (const auto& e : s.d) hits += is_true(e);
    if (made > 0 && s.cur < s.max_invocations) {
      const double m = s.max_invocations;
      s.activation *= std::clamp(1.0 - (m / (m - s.cur)) * (hits / made), 0.0, 1.0);
    } else {
      s.activation = 0.0;
    }
  }
}

}  // namespace asn::bench
