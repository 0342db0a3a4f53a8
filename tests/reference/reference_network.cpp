#include "reference_network.hpp"

#include <algorithm>
#include <cmath>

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

bool holds(const PvList& l, const PvPair& pv) { return std::find(l.begin(), l.end(), pv) != l.end(); }
}  // namespace

void ReferenceNetwork::set(const std::string& name, double v) {
  if (name == "gamma") gamma_ = v;
  if (name == "phi") phi_ = v;
  if (name == "delta") delta_ = v;
  if (name == "pi") pi_ = v;
  if (name == "theta") theta_ = threshold_ = v;
  if (name == "theta-decay") theta_decay_ = v;
}

void ReferenceNetwork::register_sensor(const std::string& p, const std::string& v) {
  measured_[p] = v;
}

void ReferenceNetwork::amputate_sensor(const std::string& p) {
  measured_.erase(p);
  sensor_weight_.erase(p);
}

void ReferenceNetwork::register_goal(const std::string& p, const std::string& v) {
  for (const Goal& g : goals_)
    if (g.pv == PvPair{p, v}) return;
  goals_.push_back({{p, v}, 1.0});
}

void ReferenceNetwork::remove_goal(const std::string& p, const std::string& v) {
  std::erase_if(goals_, [&](const Goal& g) { return g.pv == PvPair{p, v}; });
}

void ReferenceNetwork::set_goal_weight(const std::string& p, const std::string& v, double w) {
  for (Goal& g : goals_)
    if (g.pv == PvPair{p, v}) g.weight = w;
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

void ReferenceNetwork::amputate(const std::string& name) {
  std::erase_if(skills_, [&](const Skill& s) { return s.name == name; });
  for (Skill& s : skills_)
    std::erase_if(s.followers, [&](const auto& f) { return f.first == name; });
}

void ReferenceNetwork::add_follower(const std::string& from, const std::string& to, double w) {
  Skill* x = find(from);
  for (auto& f : x->followers)
    if (f.first == to) {
      f.second = w;
      return;
    }
  x->followers.emplace_back(to, w);
}

ReferenceNetwork::Skill* ReferenceNetwork::find(const std::string& name) {
  for (Skill& s : skills_)
    if (s.name == name) return &s;
  return nullptr;
}

bool ReferenceNetwork::is_true(const PvPair& pv) const {
  auto it = measured_.find(pv.proposition);
  return it != measured_.end() && it->second == pv.value;
}

double ReferenceNetwork::sensor_weight(const std::string& p) const {
  auto it = sensor_weight_.find(p);
  return it == sensor_weight_.end() ? 1.0 : it->second;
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
  for (const auto& s : skills_) k += holds(list(s, which), pv);
  return k;
}

PvList ReferenceNetwork::effects(const Skill& s) const {
  PvList e = s.a;
  e.insert(e.end(), s.d.begin(), s.d.end());
  return unique(e);
}

bool ReferenceNetwork::has_effect(const Skill& s, const PvPair& pv) const {
  return holds(s.a, pv) || holds(s.d, pv);
}

bool ReferenceNetwork::undoes(const Skill& s, const PvPair& pv) const {
  for (const PvPair& e : effects(s))
    if (e.proposition == pv.proposition && e.value != pv.value) return true;
  return false;
}

std::size_t ReferenceNetwork::achievers(const PvPair& pv) const {
  std::size_t k = 0;
  for (const auto& s : skills_) k += has_effect(s, pv);
  return k;
}

std::size_t ReferenceNetwork::wanters(const PvPair& pv) const { return count_exact(kC, pv); }

std::size_t ReferenceNetwork::undoers(const PvPair& pv) const {
  std::size_t k = 0;
  for (const auto& s : skills_) k += undoes(s, pv);
  return k;
}

void ReferenceNetwork::close(double x, double y) {
  if (std::abs(x - y) <= 1e-9 * std::max({1.0, std::abs(x), std::abs(y)})) ++close_calls_;
}

std::string ReferenceNetwork::step() {
  const std::size_t n = skills_.size();
  std::vector<double> a(n), in(n, 0.0);
  for (std::size_t x = 0; x < n; ++x) a[x] = skills_[x].activation;
  close_calls_ = 0;

  if (effects_)
    spread_effects(a, in);
  else
    spread_thesis(a, in);

  // Clamp at 0, then decay to n * pi.
  double sum = 0.0;
  for (std::size_t x = 0; x < n; ++x) {
    skills_[x].activation = std::max(0.0, a[x] + in[x]);
    sum += skills_[x].activation;
  }
  const double target = static_cast<double>(n) * pi_;
  decayed_ = sum > target;
  if (decayed_)
    for (auto& s : skills_) s.activation *= target / sum;

  // Selection: the highest eligible at or above the threshold; ties to
  // the earliest registered (the lowest index here).
  Skill* best = nullptr;
  for (auto& s : skills_) {
    if (!s.executable || s.executing || s.disabled) continue;
    close(s.activation, threshold_);
    if (s.activation < threshold_) continue;
    if (best) close(s.activation, best->activation);
    if (!best || s.activation > best->activation) best = &s;
  }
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

// algorithm.md B: links through the proposition only, any value.
void ReferenceNetwork::spread_thesis(const std::vector<double>& a, std::vector<double>& in) {
  const std::size_t n = skills_.size();
  auto index = [&](const std::string& name) {
    for (std::size_t y = 0; y < n; ++y)
      if (skills_[y].name == name) return y;
    return n;
  };

  // Input from the state, the goals and the protected goals.
  for (std::size_t x = 0; x < n; ++x)
    for (const auto& j : skills_[x].c)
      if (is_true(j))
        in[x] += sensor_weight(j.proposition) * phi_ /
                 static_cast<double>(count_on(kC, j.proposition)) /
                 static_cast<double>(skills_[x].c.size());
  for (const Goal& g : goals_) {
    for (std::size_t x = 0; x < n; ++x)
      if (holds(skills_[x].a, g.pv))
        in[x] += g.weight * gamma_ / static_cast<double>(count_exact(kA, g.pv)) /
                 static_cast<double>(skills_[x].a.size());
    if (!is_true(g.pv)) continue;
    for (std::size_t x = 0; x < n; ++x)
      if (holds(skills_[x].d, g.pv))
        in[x] -= std::min(g.weight * delta_ / static_cast<double>(count_exact(kD, g.pv)) /
                              static_cast<double>(skills_[x].d.size()),
                          a[x]);
  }

  for (auto& s : skills_)
    s.executable = std::all_of(s.c.begin(), s.c.end(), [&](const PvPair& j) { return is_true(j); });

  for (std::size_t x = 0; x < n; ++x) {
    const Skill& sx = skills_[x];
    const double ax = a[x] * sx.weight;
    if (!sx.executable) {
      // Backward, through every false condition.
      for (const auto& j : sx.c) {
        if (is_true(j)) continue;
        const double nA = static_cast<double>(count_on(kA, j.proposition));
        for (std::size_t y = 0; y < n; ++y)
          for (const auto& e : skills_[y].a)
            if (e.proposition == j.proposition)
              in[y] += ax / nA / static_cast<double>(skills_[y].a.size());
      }
    } else {
      // Forward, through every false add entry.
      for (const auto& j : sx.a) {
        if (is_true(j)) continue;
        const double nC = static_cast<double>(count_on(kC, j.proposition));
        for (std::size_t y = 0; y < n; ++y)
          for (const auto& e : skills_[y].c)
            if (e.proposition == j.proposition)
              in[y] += ax * phi_ / gamma_ / nC / static_cast<double>(skills_[y].c.size());
      }
    }
    if (sx.executing)
      for (const auto& [to, w] : sx.followers)
        in[index(to)] += ax * w * phi_ / gamma_ / static_cast<double>(sx.followers.size());

    // Conflicters: every other skill deleting the proposition of a true
    // condition of x.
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
          owed += ax * delta_ / gamma_ / static_cast<double>(count_on(kD, j.proposition)) /
                  static_cast<double>(sy.d.size());
        }
      }
      if (!linked) continue;
      // Maes' exception: a weaker x spares a y whose true condition is on
      // a proposition x deletes.
      bool guarded = false;
      for (const auto& e : sy.c)
        for (const auto& k : sx.d)
          if (e.proposition == k.proposition && is_true(e)) guarded = true;
      if (guarded && owed > 0.0 && a[y] > 0.0) {  // otherwise nothing to take either way
        close(a[x], a[y]);
        if (a[x] < a[y]) continue;
      }
      in[y] -= std::min(owed, a[y]);
    }
  }
}

// algorithm.md C: effects p := v, links by exact pv, no skill sends to
// itself, disabled skills neither send nor receive.
void ReferenceNetwork::spread_effects(const std::vector<double>& a, std::vector<double>& in) {
  const std::size_t n = skills_.size();
  auto live = [&](std::size_t x) { return !skills_[x].disabled; };
  auto ne = [&](std::size_t x) { return static_cast<double>(effects(skills_[x]).size()); };

  for (std::size_t x = 0; x < n; ++x) {
    if (!live(x)) continue;
    for (const auto& j : skills_[x].c)
      if (is_true(j))
        in[x] += sensor_weight(j.proposition) * phi_ / static_cast<double>(wanters(j)) /
                 static_cast<double>(skills_[x].c.size());
  }
  for (const Goal& g : goals_) {
    for (std::size_t x = 0; x < n; ++x) {
      if (!live(x)) continue;
      if (!is_true(g.pv) && has_effect(skills_[x], g.pv))
        in[x] += g.weight * gamma_ / static_cast<double>(achievers(g.pv)) / ne(x);
      if (is_true(g.pv) && undoes(skills_[x], g.pv))
        in[x] -= g.weight * delta_ / static_cast<double>(undoers(g.pv)) / ne(x);
    }
  }

  for (auto& s : skills_) {
    const PvList e = effects(s);
    s.executable = std::all_of(s.c.begin(), s.c.end(), [&](const PvPair& j) { return is_true(j); }) &&
                   std::any_of(e.begin(), e.end(), [&](const PvPair& j) { return !is_true(j); });
  }

  for (std::size_t x = 0; x < n; ++x) {
    if (!live(x)) continue;
    const Skill& sx = skills_[x];
    const double ax = a[x] * sx.weight;
    const PvList ex = effects(sx);
    for (std::size_t y = 0; y < n; ++y) {
      if (y == x || !live(y)) continue;
      const Skill& sy = skills_[y];
      if (!sx.executable)
        for (const auto& j : sx.c)
          if (!is_true(j) && has_effect(sy, j))
            in[y] += ax / static_cast<double>(achievers(j)) / ne(y);
      if (sx.executable)
        for (const auto& j : ex)
          if (!is_true(j) && holds(sy.c, j))
            in[y] += ax * phi_ / gamma_ / static_cast<double>(wanters(j)) /
                     static_cast<double>(sy.c.size());
      if (sx.executing)
        for (const auto& [to, w] : sx.followers)
          if (to == sy.name)
            in[y] += ax * w * phi_ / gamma_ / static_cast<double>(sx.followers.size());

      double owed = 0.0;
      bool linked = false;
      for (const auto& j : sx.c)
        if (is_true(j) && undoes(sy, j)) {
          linked = true;
          owed += ax * delta_ / gamma_ / static_cast<double>(undoers(j)) / ne(y);
        }
      if (!linked) continue;
      bool guarded = false;
      for (const auto& j : sy.c)
        if (is_true(j))
          for (const auto& e : ex)
            if (e.proposition == j.proposition && e.value != j.value) guarded = true;
      if (guarded && owed > 0.0 && a[y] > 0.0) {  // otherwise nothing to take either way
        close(a[x], a[y]);
        if (a[x] < a[y]) continue;
      }
      in[y] -= std::min(owed, a[y]);
    }
    // A follower link to x itself (x -> x).
    if (sx.executing)
      for (const auto& [to, w] : sx.followers)
        if (to == sx.name)
          in[x] += ax * w * phi_ / gamma_ / static_cast<double>(sx.followers.size());
  }
}

void ReferenceNetwork::complete(const std::string& name) {
  Skill* s = find(name);
  s->executing = false;
  const double made = static_cast<double>(s->a.size() + s->d.size());
  double hits = 0;
  for (const auto& e : s->a) hits += is_true(e);
  for (const auto& e : s->d) hits += is_true(e);
  if (made > 0 && s->cur < s->max_invocations) {
    const double m = s->max_invocations;
    s->activation *= std::clamp(1.0 - (m / (m - s->cur)) * (hits / made), 0.0, 1.0);
  } else {
    s->activation = 0.0;
  }
}

}  // namespace asn::bench
