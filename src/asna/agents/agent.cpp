#include "agent.hpp"

namespace asna {

const char* role_name(Role r) {
    switch (r) {
        case Role::sensor: return "sensor";
        case Role::goal: return "goal";
        case Role::skill: return "skill";
        case Role::unregistered: return "unregistered";
    }
    return "?";
}

std::string Agent::describe() const {
    std::string d = handle + " (" + role_name(role);
    if (role == Role::sensor || role == Role::goal) d += " " + proposition;
    if (role == Role::skill) d += " " + skill;
    return d + " of registry " + registry + ")";
}

}  // namespace asna
