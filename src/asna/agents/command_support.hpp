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

// "agent agent1 is gone: WHY" (errorCode ASNA GONE handle) and TCL_ERROR.
int gone_error(Tcl_Interp* interp, const Agent& a);

// While a's registry is being reached again, serves events until it is back (at most until
// a.back_by). TCL_OK if a can be used; TCL_ERROR if it is gone, or the wait ended.
int await_agent(Tcl_Interp* interp, Agent& a);

// What a command does when the registry's connection breaks before the answer came and asna
// reconnects: fail saying so (it may or may not have taken effect), send it again to the
// registry once it is back (safe to repeat), or count it as done, because the reconnection
// itself sends it again (registrations, tick subscriptions) or the new registry has no use
// for it (the completion of a skill it never started).
enum class AfterLoss { fail, resend, replayed };

// How long a registry has to answer a registration, a sensor's new value or a completion
// (commands it answers at once); ASNA-send waits as long as its command takes.
inline constexpr std::chrono::milliseconds kAnswerTimeout{15000};

// Sends command from agent a (once it is not reconnecting) and waits for the registry's
// answer (no timeout if none). TCL_OK with the answer as interp's result; TCL_ERROR when the
// registry refused it (the result names the registry and its reason), the connection is gone,
// or the wait ended.
int agent_request(Tcl_Interp* interp, Agent& a, Tcl_Obj* command,
                  std::optional<std::chrono::milliseconds> timeout = std::nullopt,
                  AfterLoss after = AfterLoss::fail);

// Checks that a has role r, else an error naming what the command needs.
int require_role(Tcl_Interp* interp, const Agent& a, Role r, const char* command);

}  // namespace asna
