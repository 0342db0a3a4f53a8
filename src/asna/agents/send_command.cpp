// ASNA-send handle command: one registry-side command through an agent; the registry's answer
// is the result (ASNR-spread-for n answers once the n steps have run). While the agent's
// registry is being reached again, it waits for it.
#include "command_support.hpp"
#include "commands.hpp"
#include "manager.hpp"
#include "sent_commands.hpp"

namespace asna {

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
    const int code = agent_request(interp, *a, command);
    if (code == TCL_OK) note_sent(m, *a, command);
    Tcl_DecrRefCount(command);
    return code;
}

}  // namespace asna
