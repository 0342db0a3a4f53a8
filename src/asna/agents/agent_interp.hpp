#pragma once
// The interpreter each agent runs its scripts in (a child of the main interpreter named after
// the agent's handle): aliases for every ASNA- command, `self` (the agent's handle) and
// `main script...` (evaluates in the main interpreter at global level, where the world lives).
#include <tcl.h>

#include "agent.hpp"

namespace asna {

// The agent's interpreter, created with its aliases on first use. nullptr, with why, if the
// agent is gone or Tcl refuses.
Tcl_Interp* agent_interp(Agent& a, std::string& why);

// Evaluates script, the agent's option `what` (-body, -on-tick, -init), at the agent
// interpreter's global level with ::step set (when step >= 0), creating the interpreter first
// if need be. TCL_OK, or TCL_ERROR with the errorInfo in error, ending with the line of the
// script that failed: ("-body" script of agent4 line 3).
int run_agent_script(Agent& a, const char* what, const std::string& script, long step,
                     std::string& error);

}  // namespace asna
