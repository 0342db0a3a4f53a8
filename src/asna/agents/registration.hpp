#pragma once
// The commands that make a registry know an agent as asna holds it now: its registration
// (a sensor with its latest value, a skill with its lists and -max-invocations), then what it
// asked for since (ticks, a withdrawn goal). Sent once when the agent is made, and again, all
// of them, to a registry that restarted.
#include <string>
#include <vector>

#include "agent.hpp"

namespace asna {

// The registration command, as a Tcl list.
std::string registration_command(const Agent& a);

// Everything to send after the registration, in order.
std::vector<std::string> follow_up_commands(const Agent& a);

}  // namespace asna
