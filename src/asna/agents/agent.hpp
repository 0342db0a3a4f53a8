#pragma once
// One agent hosted by asna: its role, what it registered, its registry connection and tag, and
// its own Tcl interpreter (a child of asna's main interpreter, named after the handle).
#include <cstdint>
#include <memory>
#include <string>

#include <tcl.h>

#include "link.hpp"

namespace asna {

enum class Role { sensor, goal, skill, unregistered };
const char* role_name(Role r);

struct Agent {
    std::string handle;  // "agent3"
    Role role = Role::unregistered;
    std::string registry;  // the registry's name
    std::shared_ptr<Link> link;
    std::uint32_t tag = 0;
    std::string proposition;  // sensor and goal
    std::string value;        // sensor and goal: the value registered or last set
    std::string skill;        // skill: its name
    std::string body;         // skill: run on ASNA-execute
    std::string on_tick;      // unregistered: run on ASNA-tick (subscribes to ticks)
    Tcl_Interp* interp = nullptr;
    bool disabled = false;
    unsigned long ignored = 0;  // registry messages ignored while disabled
    std::string gone;  // why the agent no longer works (killed, amputated, connection lost)

    // "agent3 (sensor door-is-open)", for messages.
    std::string describe() const;
};

}  // namespace asna
