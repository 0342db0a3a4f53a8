// Construction, interning, observers, sensors, goals and parameters.
#include <algorithm>
#include <cmath>

#include "impl.hpp"
#include "quoted.hpp"

namespace asn::net {

Network::Network(Params params) : impl_(std::make_unique<Impl>()) {
  impl_->self = this;
  impl_->params = params;
  impl_->threshold = params.theta;
}
Network::~Network() = default;
Network::Network(Network&& o) noexcept : impl_(std::move(o.impl_)) {
  if (impl_) impl_->self = this;
}
Network& Network::operator=(Network&& o) noexcept {
  impl_ = std::move(o.impl_);
  if (impl_) impl_->self = this;
  return *this;
}

// --- interning ---------------------------------------------------------------

Id Network::Impl::intern_prop(std::string_view name) {
  auto it = prop_ids.find(name);
  if (it != prop_ids.end()) return it->second;
  Id id;
  if (!free_props.empty()) {  // a slot nothing names any more: its lists are empty already
    id = free_props.back();
    free_props.pop_back();
    props[id] = Prop{};
    state_in[id] = 0.0;
  } else {
    id = static_cast<Id>(props.size());
    props.emplace_back();
    for (auto& l : lists) l.add({});
    state_in.push_back(0.0);
  }
  props[id].name = std::string(name);
  prop_ids.emplace(std::string(name), id);
  return id;
}

void Network::Impl::release_prop(Id p) {
  Prop& pr = props[p];
  if (pr.name.empty() || pr.has_sensor || pr.effect_skills > 0) return;
  for (const auto& l : lists)
    if (l.size(p) > 0) return;
  for (const Goal& g : goals)
    if (g.prop == p) return;
  prop_ids.erase(prop_ids.find(pr.name));
  pr.name.clear();
  free_props.push_back(p);
}

Id Network::Impl::intern_value(std::string_view v) {
  auto it = value_ids.find(v);
  if (it != value_ids.end()) return it->second;
  Id id = static_cast<Id>(values.size());
  values.emplace_back(v);
  value_ids.emplace(std::string(v), id);
  // A sensor may report it already; no entry names it yet, so no truth flips.
  for (Id p : sensors)
    if (props[p].sensor_value == kUnnamed && props[p].sensor_text == v) props[p].sensor_value = id;
  return id;
}

Id Network::Impl::sensed(std::string_view v) const {
  const Id id = find_value(v);
  return id == kNone ? kUnnamed : id;
}

static std::uint64_t pv_key(Id prop, Id value) {
  return (static_cast<std::uint64_t>(prop) << 32) | value;
}

Id Network::Impl::intern_pv(Id prop, Id value) {
  auto [it, fresh] = pv_ids.try_emplace(pv_key(prop, value), static_cast<Id>(pvs.size()));
  if (fresh) {
    pvs.push_back(PvCounts{prop, value});
    // A sensor may already measure this pv: the effects step wants its id.
    if (props[prop].sensor_value == value) props[prop].sensor_pv = it->second;
  }
  return it->second;
}

Id Network::Impl::find_prop(std::string_view name) const {
  auto it = prop_ids.find(name);
  return it == prop_ids.end() ? kNone : it->second;
}

Id Network::Impl::find_value(std::string_view v) const {
  auto it = value_ids.find(v);
  return it == value_ids.end() ? kNone : it->second;
}

Id Network::Impl::find_pv(Id prop, Id value) const {
  if (prop == kNone || value == kNone) return kNone;
  auto it = pv_ids.find(pv_key(prop, value));
  return it == pv_ids.end() ? kNone : it->second;
}

Id Network::Impl::find_slot(std::string_view name) const {
  auto it = skill_ids.find(name);
  if (it == skill_ids.end()) return kNone;
  return slot_of.at(it->second);
}

const std::vector<Id>& Network::Impl::slots_in_order() const {
  if (order_dirty || order.size() != skills.size()) {
    order.resize(skills.size());
    for (Id i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [this](Id a, Id b) { return skills[a].id < skills[b].id; });
    order_dirty = false;
  }
  return order;
}

void Network::Impl::reset_stamps_if_needed() {
  // Called between steps, so no stamp in use can be cleared.
  for (Lane& l : lanes) {
    if (l.stamp_no < 0x7fffffffu) continue;
    std::fill(l.prop_stamp.begin(), l.prop_stamp.end(), 0);
    std::fill(l.slot_stamp.begin(), l.slot_stamp.end(), 0);
    l.stamp_no = 0;
  }
}

// A sensor's value changed: every entry on p whose truth flips learns it,
// and its skill's counts follow, so the step never looks the value up; a
// skill with a condition that flipped has its state input worked out again
// at the next step (stale_slots).
void Network::Impl::sense(Id p, Id v) {
  const Id old = props[p].sensor_value;
  props[p].sensor_value = v;
  props[p].sensor_pv = v == kNone ? kNone : find_pv(p, v);
  if (old == v) return;
  for (int k = 0; k < 4; ++k) {
    const auto pl = lists[k].at(p);
    for (Id i = 0; i < pl.size(); ++i) {
      const Ref& r = pl[i];
      if (r.value != old && r.value != v) continue;
      const bool now = r.value == v;
      const auto es = list(r.slot, k);
      const auto at = places_of(r.slot, k);
      for (std::size_t j = 0; j < es.size(); ++j)
        if (es[j].prop == p && at[j] == i) es[j].truth = now;
      if (k == kCond) {
        now ? --false_conds[r.slot] : ++false_conds[r.slot];
        true_bits[r.slot] = bits_of_true(list(r.slot, kCond));
        if (!stale[r.slot]) {
          stale[r.slot] = 1;
          stale_slots.push_back(r.slot);
        }
      }
      if (k == kEff) now ? --open_effects[r.slot] : ++open_effects[r.slot];
    }
  }
}

// --- observers -------------------------------------------------------------

void Network::add_observer(Observer* obs) {
  if (obs && std::find(impl_->observers.begin(), impl_->observers.end(), obs) ==
                 impl_->observers.end())
    impl_->observers.push_back(obs);
}

void Network::remove_observer(Observer* obs) {
  auto& v = impl_->observers;
  v.erase(std::remove(v.begin(), v.end(), obs), v.end());
}

// --- sensors -------------------------------------------------------------------

static Status check_pv(std::string_view what, std::string_view p, std::string_view v) {
  if (p.empty()) return Status::fail(std::string(what) + ": the proposition is empty");
  if (v.empty())
    return Status::fail(std::string(what) + ": the value of " + quoted(p) + " is empty");
  return Status::success();
}

Status Network::register_sensor(std::string_view proposition, std::string_view value) {
  if (auto s = check_pv("sensor", proposition, value); !s.ok()) return s;
  Impl& m = *impl_;
  Id p = m.intern_prop(proposition);
  Prop& pr = m.props[p];
  if (!pr.has_sensor) {
    pr.has_sensor = true;
    m.sensors.push_back(p);
  }
  pr.sensor_text = std::string(value);
  m.sense(p, m.sensed(value));
  ++m.state_version;
  for (Observer* o : m.observers) o->on_register_sensor(*this, proposition, value);
  return Status::success();
}

Status Network::update_sensor(std::string_view proposition, std::string_view value) {
  Impl& m = *impl_;
  Id p = m.find_prop(proposition);
  if (p == kNone || !m.props[p].has_sensor)
    return Status::fail("no sensor measures " + quoted(proposition));
  if (value.empty()) return Status::fail("sensor " + quoted(proposition) + ": the value is empty");
  m.props[p].sensor_text = std::string(value);
  m.sense(p, m.sensed(value));
  for (Observer* o : m.observers) o->on_sensor(*this, proposition, value);
  return Status::success();
}

Status Network::amputate_sensor(std::string_view proposition) {
  Impl& m = *impl_;
  Id p = m.find_prop(proposition);
  if (p == kNone || !m.props[p].has_sensor)
    return Status::fail("no sensor measures " + quoted(proposition));
  Prop& pr = m.props[p];
  pr.has_sensor = false;
  m.sense(p, kNone);
  pr.sensor_text.clear();
  pr.sensor_weight = 1.0;
  m.sensors.erase(std::find(m.sensors.begin(), m.sensors.end(), p));
  ++m.state_version;
  for (Observer* o : m.observers) o->on_amputate_sensor(*this, proposition);
  m.release_prop(p);
  return Status::success();
}

Status Network::set_sensor_weight(std::string_view proposition, double w) {
  Impl& m = *impl_;
  Id p = m.find_prop(proposition);
  if (p == kNone || !m.props[p].has_sensor)
    return Status::fail("no sensor measures " + quoted(proposition));
  if (!std::isfinite(w) || w < 0 || w > kMaxMagnitude)
    return Status::fail("a weight must be a number from 0 to 1e15, not " + format_number(w));
  m.props[p].sensor_weight = w;
  ++m.state_version;
  for (Observer* o : m.observers) o->on_weight(*this, "sensor", proposition, w);
  return Status::success();
}

// --- goals -------------------------------------------------------------------

static std::vector<Goal>::iterator find_goal(Network::Impl& m, std::string_view p,
                                             std::string_view v) {
  Id pid = m.find_prop(p), vid = m.find_value(v);
  return std::find_if(m.goals.begin(), m.goals.end(),
                      [&](const Goal& g) { return g.prop == pid && g.value == vid; });
}

Status Network::register_goal(std::string_view proposition, std::string_view value) {
  if (auto s = check_pv("goal", proposition, value); !s.ok()) return s;
  Impl& m = *impl_;
  if (find_goal(m, proposition, value) == m.goals.end()) {
    Id p = m.intern_prop(proposition), v = m.intern_value(value);
    m.goals.push_back(Goal{p, v, m.intern_pv(p, v), 1.0});
  }
  for (Observer* o : m.observers) o->on_register_goal(*this, proposition, value);
  return Status::success();
}

Status Network::remove_goal(std::string_view proposition, std::string_view value) {
  Impl& m = *impl_;
  auto it = find_goal(m, proposition, value);
  if (it == m.goals.end())
    return Status::fail("no goal " + quoted(std::string(proposition) + " " + std::string(value)));
  const Id p = it->prop;
  m.goals.erase(it);
  for (Observer* o : m.observers) o->on_remove_goal(*this, proposition, value);
  m.release_prop(p);
  return Status::success();
}

Status Network::set_goal_weight(std::string_view proposition, std::string_view value, double w) {
  Impl& m = *impl_;
  auto it = find_goal(m, proposition, value);
  std::string name = std::string(proposition) + " " + std::string(value);
  if (it == m.goals.end()) return Status::fail("no goal " + quoted(name));
  if (!std::isfinite(w) || w < 0 || w > kMaxMagnitude)
    return Status::fail("a weight must be a number from 0 to 1e15, not " + format_number(w));
  it->weight = w;
  for (Observer* o : m.observers) o->on_weight(*this, "goal", name, w);
  return Status::success();
}

bool Network::goal_achieved(std::string_view proposition, std::string_view value) const {
  Id p = impl_->find_prop(proposition), v = impl_->find_value(value);
  return p != kNone && v != kNone && impl_->props[p].sensor_value == v;
}

bool Network::all_goals_achieved() const {
  for (const Goal& g : impl_->goals)
    if (impl_->props[g.prop].sensor_value != g.value) return false;
  return true;
}

// --- threads -------------------------------------------------------------------

Status Network::set_threads(unsigned n) {
  if (n < 1 || n > 64) return Status::fail("threads must be 1 to 64, not " + std::to_string(n));
  impl_->threads = n;
  return Status::success();
}

unsigned Network::threads() const { return impl_->threads; }

// --- parameters ----------------------------------------------------------------

const Params& Network::params() const { return impl_->params; }

Status Network::set_semantics(Semantics s) {
  impl_->params.semantics = s;
  for (Observer* o : impl_->observers) o->on_param(*this, "semantics", to_string(s));
  return Status::success();
}

Status Network::set(std::string_view name, std::string_view value) {
  Impl& m = *impl_;
  if (name == "semantics") {
    auto s = parse_semantics(value);
    if (!s.ok()) return Status::fail(s.error);
    return set_semantics(*s.value);
  }
  if (name == "threshold" || name == "n" || name == "step")
    return Status::fail(std::string(name) + " is read-only" +
                        (name == "threshold" ? " (set theta)" : ""));
  Params p = m.params;
  double* slot = nullptr;
  if (name == "gamma") slot = &p.gamma;
  else if (name == "phi") slot = &p.phi;
  else if (name == "delta") slot = &p.delta;
  else if (name == "pi") slot = &p.pi;
  else if (name == "theta") slot = &p.theta;
  else if (name == "theta-decay") slot = &p.theta_decay;
  else if (name != "max-invocations") return Status::fail("unknown parameter " + quoted(name));
  auto num = parse_number(value);
  if (!num.ok()) return Status::fail(std::string(name) + ": " + num.error);
  if (auto c = check_param(name, *num.value); !c.ok()) return c;
  if (slot) *slot = *num.value;
  else p.max_invocations = static_cast<int>(*num.value);
  m.params = p;
  if (name == "theta") m.threshold = p.theta;
  std::string shown = *get(name).value;
  for (Observer* o : m.observers) o->on_param(*this, name, shown);
  return Status::success();
}

Status Network::set_params(const Params& p) {
  const std::pair<const char*, double> all[] = {
      {"gamma", p.gamma}, {"phi", p.phi}, {"delta", p.delta}, {"pi", p.pi},
      {"theta", p.theta}, {"theta-decay", p.theta_decay},
      {"max-invocations", static_cast<double>(p.max_invocations)}};
  for (auto& [n, v] : all)
    if (auto c = check_param(n, v); !c.ok()) return c;
  bool theta_changed = p.theta != impl_->params.theta;
  impl_->params = p;
  if (theta_changed) impl_->threshold = p.theta;
  for (auto& [n, v] : all)
    for (Observer* o : impl_->observers) o->on_param(*this, n, *get(n).value);
  for (Observer* o : impl_->observers) o->on_param(*this, "semantics", to_string(p.semantics));
  return Status::success();
}

Result<std::string> Network::get(std::string_view name) const {
  const Impl& m = *impl_;
  const Params& p = m.params;
  auto num = [](double v) { return Result<std::string>::success(format_number(v)); };
  if (name == "gamma") return num(p.gamma);
  if (name == "phi") return num(p.phi);
  if (name == "delta") return num(p.delta);
  if (name == "pi") return num(p.pi);
  if (name == "theta") return num(p.theta);
  if (name == "theta-decay") return num(p.theta_decay);
  if (name == "semantics") return Result<std::string>::success(std::string(to_string(p.semantics)));
  if (name == "max-invocations") return Result<std::string>::success(std::to_string(p.max_invocations));
  if (name == "threshold") return num(m.threshold);
  if (name == "n") return Result<std::string>::success(std::to_string(m.skills.size()));
  if (name == "step") return Result<std::string>::success(std::to_string(m.step_no));
  return Result<std::string>::fail("unknown parameter " + quoted(name));
}

}  // namespace asn::net
