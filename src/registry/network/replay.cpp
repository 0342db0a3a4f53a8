// The network as it is now, told to one observer as events: what a log
// opened in the middle of a run begins with, so it reads on its own.
#include "impl.hpp"

namespace asn::net {

void Network::replay(Observer& o) const {
  for (const char* const* n = param_names(); *n; ++n) o.on_param(*this, *n, *get(*n).value);
  for (const SensorInfo& s : sensors()) {
    o.on_register_sensor(*this, s.proposition, s.value);
    if (s.weight != 1.0) o.on_weight(*this, "sensor", s.proposition, s.weight);
  }
  for (const GoalInfo& g : goals()) {
    o.on_register_goal(*this, g.proposition, g.value);
    if (g.weight != 1.0) o.on_weight(*this, "goal", g.proposition + " " + g.value, g.weight);
  }
  const std::vector<SkillInfo> all = skills();
  for (const SkillInfo& s : all) {
    o.on_register_skill(*this, s.name);
    if (s.weight != 1.0) o.on_weight(*this, "skill", s.name, s.weight);
    if (s.disabled) o.on_disabled(*this, s.name);
  }
  // Followers once every skill they name is known.
  for (const SkillInfo& s : all)
    for (const auto& [to, w] : s.followers) o.on_follower(*this, s.name, to, w);
}

}  // namespace asn::net
