// ASNA-interp handle: the path of the agent's own interpreter (for `interp eval`), creating it
// if the agent has not needed it yet.
#include "agent_interp.hpp"
#include "commands.hpp"
#include "manager.hpp"

namespace asna {

int interp_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc != 2) {
        Tcl_WrongNumArgs(interp, 1, objv, "handle");
        return TCL_ERROR;
    }
    Manager& m = *static_cast<Manager*>(data);
    Agent* a = m.find(interp, objv[1]);
    if (a == nullptr) return TCL_ERROR;
    std::string why;
    if (agent_interp(*a, why) == nullptr) {
        Tcl_SetObjResult(interp, Tcl_NewStringObj((a->handle + ": " + why).c_str(), -1));
        return TCL_ERROR;
    }
    Tcl_SetObjResult(interp, Tcl_NewStringObj(a->handle.c_str(), -1));
    return TCL_OK;
}

}  // namespace asna
