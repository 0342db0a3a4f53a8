// ASNA-send handle command: one registry-side command through an agent; the registry's answer
// is the result (ASNR-spread-for n answers once the n steps have run).
#include "command_support.hpp"
#include "commands.hpp"
#include "manager.hpp"

namespace asna {

int send_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc != 3) {
        Tcl_WrongNumArgs(interp, 1, objv, "handle command");
        return TCL_ERROR;
    }
    Agent* a = static_cast<Manager*>(data)->find(interp, objv[1]);
    if (a == nullptr) return TCL_ERROR;
    return agent_request(interp, *a, objv[2]);
}

}  // namespace asna
