#pragma once
// The agent commands of asna: ASNA-become-sensor / -goal / -skill / -unregistered-agent,
// ASNA-send, ASNA-set-sensor, ASNA-skill-completed, ASNA-disable, ASNA-enable, ASNA-kill,
// ASNA-agents and ASNA-history. docs/asna.md, "Agent commands", describes each one.
#include <cstddef>

#include <tcl.h>

namespace asna {

// Installs the ASNA- commands in interp (an asna::CommandInstaller), sets
// ::asna::daemon_host / ::asna::daemon_port from ASN_DAEMON (default 127.0.0.1 9500) and
// ::asna::reconnect_seconds (30), and loads the shared secret ASN_SECRET_FILE names. Fails,
// with the reason in the result, when ASN_DAEMON does not parse or the secret file is unfit.
int register_agent_commands(Tcl_Interp* interp);

// How many agents interp's asna holds, live and gone: once no command runs, at most the live
// ones and the last 256 gone (docs/asna.md, "Fault drills and bookkeeping").
std::size_t agents_held(Tcl_Interp* interp);

}  // namespace asna
