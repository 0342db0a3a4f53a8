// ASNA-disable / ASNA-enable handle: fault drills. A disabled agent ignores the registry as a
// broken one would: no answer to pings, execute messages or ticks. Its own commands still work.
#include "command_support.hpp"
#include "commands.hpp"
#include "manager.hpp"

namespace asna {
namespace {

int set_disabled(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[], bool off) {
    if (objc != 2) {
        Tcl_WrongNumArgs(interp, 1, objv, "handle");
        return TCL_ERROR;
    }
    Agent* a = static_cast<Manager*>(data)->find(interp, objv[1]);
    if (a == nullptr) return TCL_ERROR;
    a->disabled = off;
    Tcl_ResetResult(interp);
    return TCL_OK;
}

}  // namespace

int disable_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    return set_disabled(data, interp, objc, objv, true);
}

int enable_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    return set_disabled(data, interp, objc, objv, false);
}

}  // namespace asna
