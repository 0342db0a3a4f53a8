#pragma once
// What every agent command shares: error results, the daemon address arguments, and sending a
// registry-side command from an agent and waiting for the answer.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include <tcl.h>

#include "agent.hpp"

namespace asna {

// Sets interp's result to message (and errorCode ASNA code) and returns TCL_ERROR.
int fail(Tcl_Interp* interp, const std::string& message, const char* code = "USAGE");

// host (non-empty) and port (1-65535) as given to the ASNA-become- commands.
int parse_daemon_address(Tcl_Interp* interp, Tcl_Obj* host, Tcl_Obj* port, std::string& h,
                         std::uint16_t& p);

// Sends command from agent a and waits for the registry's answer (no timeout if none).
// TCL_OK with the answer as interp's result; TCL_ERROR when the registry refused it (the
// result names the registry and its reason), the connection is gone, or the wait ended.
int agent_request(Tcl_Interp* interp, Agent& a, Tcl_Obj* command,
                  std::optional<std::chrono::milliseconds> timeout = std::nullopt);

// Checks that a has role r, else an error naming what the command needs.
int require_role(Tcl_Interp* interp, const Agent& a, Role r, const char* command);

}  // namespace asna
