// ASNA-kill handle: the agent is gone. Its registry connection closes when no other agent uses
// it; otherwise the agent unregisters. Either way the registry amputates it at once.
#include "command_support.hpp"
#include "commands.hpp"
#include "manager.hpp"

namespace asna {

int kill_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc != 2) {
        Tcl_WrongNumArgs(interp, 1, objv, "handle");
        return TCL_ERROR;
    }
    Manager& m = *static_cast<Manager*>(data);
    Agent* a = m.find(interp, objv[1]);
    if (a == nullptr) return TCL_ERROR;
    m.kill(*a, "killed by ASNA-kill");
    Tcl_ResetResult(interp);
    return TCL_OK;
}

}  // namespace asna
