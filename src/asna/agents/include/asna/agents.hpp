#pragma once
// The agent commands of asna: ASNA-become-sensor / -goal / -skill / -unregistered-agent,
// ASNA-send, ASNA-set-sensor, ASNA-skill-completed, ASNA-disable, ASNA-enable, ASNA-kill,
// ASNA-agents and ASNA-history. docs/asna.md, "Agent commands", describes each one.
#include <tcl.h>

namespace asna {

// Installs the ASNA- commands in interp (an asna::CommandInstaller), sets
// ::asna::daemon_host / ::asna::daemon_port from ASN_DAEMON (default 127.0.0.1 9500) and
// ::asna::reconnect_seconds (30), and loads the shared secret ASN_SECRET_FILE names. Fails,
// with the reason in the result, when ASN_DAEMON does not parse or the secret file is unfit.
int register_agent_commands(Tcl_Interp* interp);

}  // namespace asna
