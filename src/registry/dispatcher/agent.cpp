#include "asn/dispatcher/agent.hpp"

namespace asn::reg {

std::string_view to_string(Role r) {
  switch (r) {
    case Role::newcomer: return "newcomer";
    case Role::daemon: return "daemon";
    case Role::control: return "control";
    case Role::goal: return "goal";
    case Role::sensor: return "sensor";
    case Role::skill: return "skill";
    case Role::script: return "script";
  }
  return "?";
}

std::string Agent::label() const {
  switch (role) {
    case Role::skill: return "skill <" + name + ">";
    case Role::sensor: return "sensor <" + name + ">";
    case Role::goal: return "goal <" + name + " " + value + ">";
    default: return "control agent " + std::to_string(tag);
  }
}

std::string Agent::log_name() const {
  if (role == Role::control) return "control-" + std::to_string(tag);
  if (role == Role::goal && !value.empty()) return name + " " + value;
  return name;
}

}  // namespace asn::reg
