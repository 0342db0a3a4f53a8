// ASNA-send handle command: one registry-side command through an agent; the registry's answer
// is the result (ASNR-spread-for n answers once the n steps have run). While the agent's
// registry is being reached again, it waits for it.
#include <cstdio>
#include <string_view>

#include "command_support.hpp"
#include "commands.hpp"
#include "manager.hpp"
#include "sent_commands.hpp"
#include "note.hpp"

namespace asna {
namespace {

// Ctrl-C on ASNA-send $u {ASNR-spread-for n} ends the wait; the user wants the steps to stop
// too, not to go on unseen.
void stop_steps(Agent& a, Tcl_Obj* command) {
    Tcl_Obj** w = nullptr;
    int n = 0;
    if (Tcl_ListObjGetElements(nullptr, command, &n, &w) != TCL_OK || n != 2 ||
        std::string_view(Tcl_GetString(w[0])) != "ASNR-spread-for" || !a.link || a.link->closed())
        return;
    send_unawaited(*a.link, a.tag, "ASNR-stop-spreading");
    note("asna: interrupted: %s asked registry %s to stop spreading\n", a.handle.c_str(),
         a.registry.c_str());
}

}  // namespace

int send_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc != 3) {
        Tcl_WrongNumArgs(interp, 1, objv, "handle command");
        return TCL_ERROR;
    }
    Manager& m = *static_cast<Manager*>(data);
    Agent* a = m.find(interp, objv[1]);
    if (a == nullptr) return TCL_ERROR;
    // Not repeated when the connection breaks under it: it may have taken effect already.
    Tcl_Obj* command = objv[2];
    Tcl_IncrRefCount(command);
    // Messages that come while the registry answers its ASNR-unregister are no longer the
    // agent's: a skill's body run then reported its completion from a tag the registry had let go.
    a->leaving = unregisters(command);
    const int code = agent_request(interp, *a, command);
    a->leaving = false;
    // An agent that unregistered is gone, as after ASNA-kill: asna used to keep it, listed in
    // ASNA-agents and registered again after a registry restart, while its commands were
    // refused as a newcomer's.
    if (code == TCL_OK && note_sent(m, *a, command)) m.kill(*a, "unregistered by ASNR-unregister", false);
    if (code != TCL_OK && std::string_view(Tcl_GetStringResult(interp)) == "interrupted") stop_steps(*a, command);
    Tcl_DecrRefCount(command);
    return code;
}

}  // namespace asna
